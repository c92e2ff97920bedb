#pragma once
// Reading maneuver files (see ../shared/reference/maneuver-format.md and README): fills
// plain structs; all numerical work happens elsewhere. Throws io::InputError naming the file,
// line and field of the first problem.
#include <string>

#include "tss/inverse/options.hpp"
#include "tss/model/helicopter.hpp"
#include "tss/trajectory/desired_trajectory.hpp"

namespace tss::io {

enum class Method { kTss, kLo, kIntegration };

struct Maneuver {
  std::string file;
  std::string name;  // `name`, else the file's stem
  std::string stem;  // file name without directory and extension
  model::Helicopter helicopter;
  double trim_speed_mps = -1.0;  // < 0: the trajectory's initial speed
  model::ConditionSelection selection = model::ConditionSelection::kNearest;
  trajectory::DesiredTrajectoryPtr trajectory;
  inverse::Constraint constraint;
  Method method = Method::kTss;
  inverse::TssOptions tss;
  double lo_delay_s = 0.5;
  std::string csv_path;  // output.csv (relative to the current directory), or ""
};

Maneuver load_maneuver_file(const std::string& path);
Maneuver parse_maneuver(const std::string& yaml_text, const std::string& file_label,
                        const std::string& base_directory);

const char* to_string(Method m);

}  // namespace tss::io
