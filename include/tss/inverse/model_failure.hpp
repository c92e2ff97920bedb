#pragma once
// A model's exception inside a solve (a function model's failure: the user's code raised, gave
// a NaN or the wrong number of values; JSBSim's settle that did not converge) ends the run as
// `aborted` where the computed controls have got to, with that time in the message: what was
// computed and flown before it is kept, as for any other failure.
#include <exception>
#include <string>

#include "tss/core/number_text.hpp"
#include "tss/inverse/result.hpp"

namespace tss::inverse {

inline void record_model_failure(const std::exception& e, double t_s, InverseResult& result) {
  result.status = core::SolverStatus::kAborted;
  result.failure_time_s = t_s;
  result.end_time_s = t_s;
  result.failed_control = -1;
  result.message =
      "inverse simulation aborted at t = " + core::number_text(t_s) + " s: " + e.what();
}

}  // namespace tss::inverse
