#pragma once
// The `response_type:` section (a file of its own, or a maneuver file's): per axis, the command
// model the flight control system makes the aircraft follow (docs/hq.md), and the equivalent
// delay of actuators and rotor.
//
//   response_type:
//     equivalent_delay_s: 0.1                       # optional
//     roll:  {type: attitude, natural_frequency_rad_s: 4.0, damping: 0.707}
//     pitch: {type: rate, time_constant_s: 0.3}
//     yaw:   {type: rate, time_constant_s: 0.3}
//     heave: {type: rate, time_constant_s: 2.5}     # or leave out: the bare airframe's
#include <optional>
#include <string>

#include "tss/hq/small_amplitude.hpp"

namespace tss::io {

struct ResponseTypeSection {
  hq::ResponseTypes types;
  std::optional<double> equivalent_delay_s;
};

// InputError at the file, line and field for an unknown axis or type, a time constant that is
// not positive, a damping of 0, a missing section.
ResponseTypeSection parse_response_type_section(const std::string& yaml_text,
                                                const std::string& file_label);
ResponseTypeSection load_response_type_file(const std::string& path);

}  // namespace tss::io
