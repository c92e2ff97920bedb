#pragma once
// The frequency-sweep route of the small-amplitude criteria (hq_report.cpp's --sweep): per
// axis a simulated sweep of the nonlinear model, its identified frequency response beside the
// linearisation's on one grid, and their largest differences where the coherence is high.
#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "tss/hq/frequency_sweep.hpp"
#include "tss/io/model_registry.hpp"
#include "tss/model/trim.hpp"

namespace tss::io::detail {

// The band compared and the coherence a comparison needs (docs/hq.md).
inline constexpr double kSweepCompareLowRadS = 1.0;
inline constexpr double kSweepCompareHighRadS = 20.0;
inline constexpr double kSweepCoherence = 0.8;

// A: B: the linearisation at the trim `request` flies; JSON {"roll": {...}, "pitch", "yaw"}.
nlohmann::json sweep_comparison(const AnyModel& any, const model::TrimRequest& request,
                                const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                const hq::SweepOptions& options);

}  // namespace tss::io::detail
