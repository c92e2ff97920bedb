#pragma once
// The entry point with the solvers for the shipped models already compiled into
// tss_inverse::core (src/inverse/instantiations*.cpp): the linear-aero model and the
// Helisim-level nonlinear model with quasi-static and dynamic inflow. Including this instead
// of solve.hpp saves a translation unit that flies one of them from compiling the solvers
// again. Any other model is compiled where it is used, from solve.hpp alone.
#include "tss/analysis/compiled_models.hpp"
#include "tss/inverse/solve.hpp"
#include "tss/model/helisim/helisim_model.hpp"
#include "tss/model/linear_aero_model.hpp"

// The solver classes and both solve overloads for one model type; `extern` or nothing.
#define TSS_SOLVERS_FOR_MODEL(EXTERN, MODEL)                                              \
  EXTERN template class SlowProblem<MODEL>;                                               \
  EXTERN template class FastProblem<MODEL>;                                               \
  EXTERN template class TssSolver<MODEL>;                                                 \
  EXTERN template class LoSolver<MODEL>;                                                  \
  EXTERN template InverseResult solve(const MODEL&, const trajectory::DesiredTrajectory&, \
                                      const Constraint&, const SolveOptions&);            \
  EXTERN template InverseResult solve(const MODEL&, const trajectory::DesiredTrajectory&, \
                                      const Constraint&, const SolveOptions&,             \
                                      const model::StateOf<MODEL>&, const core::Control&);

namespace tss::inverse {
using QuasiStaticHelisim = model::helisim::HelisimModel<model::helisim::InflowKind::kQuasiStatic>;
using DynamicInflowHelisim = model::helisim::HelisimModel<model::helisim::InflowKind::kDynamic>;
}  // namespace tss::inverse

#ifndef TSS_NO_EXTERN_TEMPLATES
namespace tss::inverse {
TSS_SOLVERS_FOR_MODEL(extern, model::LinearAeroModel)
TSS_SOLVERS_FOR_MODEL(extern, QuasiStaticHelisim)
TSS_SOLVERS_FOR_MODEL(extern, DynamicInflowHelisim)
}  // namespace tss::inverse
#endif
