#pragma once
// The pilot's stick of a flown maneuver with a response_type section (hq/pilot_stick.hpp): the
// CSV's stick columns and the report's `pilot_stick` section (run_output.cpp).
#include <nlohmann/json.hpp>
#include <optional>

#include "tss/hq/pilot_stick.hpp"
#include "tss/io/run_output.hpp"

namespace tss::io::detail {

// None without a response_type section or with fewer than three flown samples.
std::optional<hq::PilotStick> pilot_stick_of(const RunDescription& run);

// Per inceptor: its command model, the largest deflection and when it first passes the travel
// (|stick| > 1), and the control metrics of hq_metrics (quickness, margins, RMS rate) on the
// stick's travel from stop to stop.
nlohmann::json pilot_stick_object(const hq::PilotStick& stick, const RunDescription& run);

}  // namespace tss::io::detail
