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
  }
  return "unknown";
}

}  // namespace tss::core
