#pragma once
// Status of every solver's result value.
#include <string_view>

namespace tss::core {

enum class SolverStatus {
  kConverged,      // residuals within tolerance
  kMaxIterations,  // stopped before the residuals met the tolerance
  kSingular,       // the Jacobian could not be factorised
  kSaturated,      // the solution needs a control outside its limits
  kNonFinite,      // a NaN or infinity appeared
  // Whole runs (inverse::solve) only:
  kInvalidInput,        // the options, trajectory or constraint were rejected before solving
  kTrimFailed,          // the initial trim did not converge or needs a control out of range
  kVerificationFailed,  // the verifying forward simulation failed (non-finite state, CVODE)
  kAborted,             // an exception (out of memory, optimizer set-up) ended the run
};

inline std::string_view to_string(SolverStatus s) {
  switch (s) {
    case SolverStatus::kConverged:
      return "converged";
    case SolverStatus::kMaxIterations:
      return "max_iterations";
    case SolverStatus::kSingular:
      return "singular";
    case SolverStatus::kSaturated:
      return "saturated";
    case SolverStatus::kNonFinite:
      return "non_finite";
    case SolverStatus::kInvalidInput:
      return "invalid_input";
    case SolverStatus::kTrimFailed:
      return "trim_failed";
    case SolverStatus::kVerificationFailed:
      return "verification_failed";
    case SolverStatus::kAborted:
      return "aborted";
  }
  return "unknown";
}

}  // namespace tss::core
