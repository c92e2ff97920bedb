#pragma once
// The macro that compiles (or declares compiled, with `extern`) the solvers for one model
// type. A model's folder uses it twice: in a header of extern declarations, so that a
// translation unit flying that model does not compile the solvers again, and in one source
// file beside the model that instantiates them (see include/tss/models/*/compiled.hpp).
// Nothing here names a model.
#include "tss/inverse/solve.hpp"

// The solver classes and both solve overloads for one model type; `extern` or nothing.
#define TSS_SOLVERS_FOR_MODEL(EXTERN, MODEL)                                                    \
  EXTERN template class tss::inverse::SlowConditions<MODEL>;                                    \
  EXTERN template class tss::inverse::SquareSlowProblem<MODEL>;                                 \
  EXTERN template class tss::inverse::HeldSlowProblem<MODEL>;                                   \
  EXTERN template class tss::inverse::SlowProblem<MODEL>;                                       \
  EXTERN template class tss::inverse::FastProblem<MODEL>;                                       \
  EXTERN template class tss::inverse::TssSolver<MODEL>;                                         \
  EXTERN template class tss::inverse::LoSolver<MODEL>;                                          \
  EXTERN template tss::inverse::InverseResult tss::inverse::solve(                              \
      const MODEL&, const tss::trajectory::DesiredTrajectory&, const tss::inverse::Constraint&, \
      const tss::inverse::SolveOptions&);                                                       \
  EXTERN template tss::inverse::InverseResult tss::inverse::solve(                              \
      const MODEL&, const tss::trajectory::DesiredTrajectory&, const tss::inverse::Constraint&, \
      const tss::inverse::SolveOptions&, const tss::model::StateOf<MODEL>&,                     \
      const tss::core::Control&);
