// The solvers instantiated once for the shipped model, so that the command, the tests and
// the benchmarks do not each compile them again (see the extern declarations in the headers).
#include "tss/inverse/lo_solver.hpp"
#include "tss/inverse/tss_solver.hpp"
#include "tss/model/linear_aero_model.hpp"

namespace tss::inverse {
template class SlowProblem<model::LinearAeroModel>;
template class FastProblem<model::LinearAeroModel>;
template class TssSolver<model::LinearAeroModel>;
template class LoSolver<model::LinearAeroModel>;
}  // namespace tss::inverse
