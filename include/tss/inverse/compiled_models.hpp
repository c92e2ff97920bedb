#pragma once
// The entry point with the solvers for the shipped linear-aero model already compiled into
// tss_inverse::core (src/inverse/instantiations.cpp): including this instead of solve.hpp
// saves a translation unit that flies LinearAeroModel from compiling them again. Any other
// model is compiled where it is used, from solve.hpp alone.
#include "tss/inverse/solve.hpp"
#include "tss/model/linear_aero_model.hpp"

#ifndef TSS_NO_EXTERN_TEMPLATES
namespace tss::inverse {
extern template class SlowProblem<model::LinearAeroModel>;
extern template class FastProblem<model::LinearAeroModel>;
extern template class TssSolver<model::LinearAeroModel>;
extern template class LoSolver<model::LinearAeroModel>;
extern template InverseResult solve(const model::LinearAeroModel&,
                                    const trajectory::DesiredTrajectory&, const Constraint&,
                                    const SolveOptions&);
extern template InverseResult solve(const model::LinearAeroModel&,
                                    const trajectory::DesiredTrajectory&, const Constraint&,
                                    const SolveOptions&,
                                    const model::StateOf<model::LinearAeroModel>&,
                                    const core::Control&);
}  // namespace tss::inverse
#endif
