// The solve-a-maneuver sequence: parse result -> model -> inverse::solve.
#include "tss/io/solve_maneuver.hpp"

#include "tss/models/compiled_models.hpp"  // the solvers compiled once, in tss_inverse::models

namespace tss::io {

FlownManeuver solve_maneuver(const Maneuver& m) {
  const AnyModel model = make_any_model(m);
  FlownManeuver flown{model_name(model), model_limits(model), {}};
  flown.result = std::visit(
      [&](const auto& helicopter) {
        return inverse::solve(helicopter, *m.trajectory, m.constraint, m.solver);
      },
      model);
  return flown;
}

}  // namespace tss::io
