// The solvers instantiated once for the shipped linear-aero model, so that the command, the
// tests and the benchmarks do not each compile them again (declared in compiled_models.hpp).
#define TSS_NO_EXTERN_TEMPLATES
#include "tss/inverse/compiled_models.hpp"

namespace tss::inverse {
template class SlowProblem<model::LinearAeroModel>;
template class FastProblem<model::LinearAeroModel>;
template class TssSolver<model::LinearAeroModel>;
template class LoSolver<model::LinearAeroModel>;
template InverseResult solve(const model::LinearAeroModel&, const trajectory::DesiredTrajectory&,
                             const Constraint&, const SolveOptions&);
template InverseResult solve(const model::LinearAeroModel&, const trajectory::DesiredTrajectory&,
                             const Constraint&, const SolveOptions&,
                             const model::StateOf<model::LinearAeroModel>&, const core::Control&);
}  // namespace tss::inverse
