// Trims the installed Bo-105 at 60 kt and checks the trim holds: exit 0 on success.
#include <cstdio>

#include "tss/io/model_file.hpp"
#include "tss/model/trim.hpp"
#include "tss/sim/forward_simulation.hpp"

int main() {
  using namespace tss;
  const auto m = model::make_model(io::load_builtin_model("bo105"), 30.87);
  const auto t = model::trim(m, model::TrimRequest{.speed_mps = 30.87});
  const auto run = sim::simulate(m, t.state, sim::ConstantControl{t.control}, 0.0, 10.0);
  const double drift = (core::position_I(run.state.back()) - core::position_I(t.state) -
                        10.0 * core::velocity_I(t.state))
                           .norm();
  std::printf("consumer: trim %s, 10 s drift %.2e m\n",
              std::string(core::to_string(t.status)).c_str(), drift);
  return t.status == core::SolverStatus::kConverged && drift < 1e-6 ? 0 : 1;
}
