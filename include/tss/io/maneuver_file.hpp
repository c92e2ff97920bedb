#pragma once
// Reading maneuver files (docs/maneuver-format.md): fills plain structs; all numerical work
// happens elsewhere. Throws io::InputError naming the file, line and field of the first
// problem.
#include <optional>
#include <string>
#include <vector>

#include "tss/inverse/solve_options.hpp"
#include "tss/io/model_registry.hpp"
#include "tss/io/response_type_file.hpp"
#include "tss/mte/performance_standard.hpp"
#include "tss/trajectory/desired_trajectory.hpp"
#include "tss/trajectory/kind.hpp"

namespace tss::io {

using inverse::Method;

// An MTE course's assessment (docs/mte.md): the course (its kind and values, which give the
// mission task element and its clock), the aircraft class (`mte.class`) and the performance
// standard (`mte.standard`, default data/mte/ads33e_gve.yaml).
struct MteSetup {
  const trajectory::TrajectoryKind* kind = nullptr;  // the course's kind (the registry's)
  trajectory::KindValues course_values;              // its parameters as read (or defaulted)
  std::string aircraft_class;
  mte::PerformanceStandard standard;

  const std::string& mission_task() const { return kind->mission_task; }
  trajectory::CourseTiming timing() const { return kind->timing(course_values); }
};

struct Maneuver {
  std::string file;
  std::string name;              // `name`, else the file's stem
  std::string stem;              // file name without directory and extension
  ModelSource model;             // model.builtin or model.file, any plug-in's kind
  double trim_speed_mps = -1.0;  // < 0: the trajectory's initial speed
  model::ConditionSelection selection = model::ConditionSelection::kNearest;
  trajectory::DesiredTrajectoryPtr trajectory;
  inverse::Constraint constraint;
  inverse::SolveOptions solver;  // method, scheme and every solver setting
  std::string csv_path;          // output.csv (relative to the current directory), or ""
  std::optional<MteSetup> mte;   // an ADS-33 course (trajectory.kind ads33_*)
  // The flight control system's response types: the pilot's stick through their command
  // models is written with the flight (hq/pilot_stick.hpp); the solve is the same.
  std::optional<ResponseTypeSection> response_type;

  // The trim speed the aerodynamics are taken about: model.trim_speed, else the trajectory's
  // initial airspeed.
  double aerodynamics_speed_mps() const;
  // The trajectory's initial speed relative to the steady wind (its ground speed in calm air).
  double initial_airspeed_mps() const;
};

// The model the maneuver names, about its trim speed (checked when the file was read, so this
// does not fail for a maneuver from load_maneuver_file).
AnyModel make_any_model(const Maneuver& m);

Maneuver load_maneuver_file(const std::string& path);
Maneuver parse_maneuver(const std::string& yaml_text, const std::string& file_label,
                        const std::string& base_directory);

// One field of a maneuver set from outside the file (the Python package, sweeps): a dotted
// key ("trajectory.height", "solver.method") and its value as YAML text ("30", "lo",
// "[1, 2]"). The value is checked exactly as if the file said it.
struct Override {
  std::string key;
  std::string value_yaml;
};
std::string override_text(const Override& o);  // "override KEY=VALUE", as errors name it
// The maneuver with the overrides applied in order. A problem in the file itself is reported
// at its line as without overrides; a problem an override brings is an InputError at line 0
// whose message starts with override_text(o).
// given_model: a model to fly instead of the one the file names (model.builtin, model.file;
// not read then), such as a function model (tss/models/function); the file's other model
// keys (trim_speed, control_rate_limits_deg_s) apply to it and the environment is checked
// against it.
Maneuver parse_maneuver(const std::string& yaml_text, const std::string& file_label,
                        const std::string& base_directory, const std::vector<Override>& overrides,
                        const ModelSource* given_model = nullptr);

// The file with overrides (the command's flags, Python's keyword overrides).
Maneuver load_maneuver_file(const std::string& path, const std::vector<Override>& overrides);

using inverse::to_string;

}  // namespace tss::io
