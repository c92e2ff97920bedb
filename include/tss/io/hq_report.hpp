#pragma once
// The small-amplitude handling-qualities criteria of a model at one trimmed flight condition as
// JSON text: what `tss_inverse hq --json` prints and the Python package's hq() returns, from
// one implementation (docs/hq.md has the definitions and the keys).
#include <optional>
#include <string>

#include "tss/environment/environment.hpp"
#include "tss/hq/frequency_sweep.hpp"
#include "tss/hq/small_amplitude.hpp"
#include "tss/io/model_registry.hpp"
#include "tss/io/trim_report.hpp"

namespace tss::io {

// Level flight at speed_mps over the ground (heading held below 1 m/s of airspeed), in the
// steady air of `environment`. A trim that does not converge gives the criteria anyway, with
// its status (JsonReport::converged false); a model whose derivative throws gives status
// "aborted" and a message. Options that fail their check are an std::invalid_argument.
// With a sweep, the report gains `sweep`: per axis the frequency response identified from a
// simulated sweep of the model beside the linearisation's (the second route, docs/hq.md).
// `levels`: each value's predicted Level from the boundaries file (empty: the shipped one,
// hq_levels_file.hpp), with the boundary's confidence mark.
JsonReport hq_report(const ModelSource& source, double speed_mps,
                     const hq::SmallAmplitudeOptions& options = {},
                     const env::Environment& environment = {},
                     const std::optional<hq::SweepOptions>& sweep = std::nullopt,
                     const std::string& boundaries_file = "");
// The same of a built-in name or a model file.
JsonReport hq_report(const std::string& model_name_or_file, double speed_mps,
                     const hq::SmallAmplitudeOptions& options = {},
                     const env::Environment& environment = {},
                     const std::optional<hq::SweepOptions>& sweep = std::nullopt,
                     const std::string& boundaries_file = "");

}  // namespace tss::io
