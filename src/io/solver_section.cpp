// The solver section's keys and the SolveOptions fields they set.
#include "solver_section.hpp"

#include <climits>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <vector>

#include "tss/core/units.hpp"

namespace tss::io::detail {

namespace {

using inverse::SolveOptions;

// One key of the section: the field it sets (its path in SolveOptions, as
// SolveOptions::problem names it) and how its value is read.
struct SolverKey {
  const char* key;
  const char* field;
  std::function<void(const FieldReader&, const YAML::Node&, const std::string&, SolveOptions&)>
      read;
  bool converted = false;  // the file's unit is not the field's (deg/s -> rad/s)
};

// One of a fixed set of words: `solver.predictor: expected taylor, helix or rk4, got 'x'`.
template <typename T>
T word(const FieldReader& r, const YAML::Node& n, const std::string& name,
       std::initializer_list<std::pair<const char*, T>> options) {
  const std::string text = n.Scalar();
  std::string known;
  std::size_t i = 0;
  for (const auto& [w, value] : options) {
    if (text == w) return value;
    known += (i == 0 ? "" : i + 1 == options.size() ? " or " : ", ") + std::string(w);
    ++i;
  }
  r.fail(n, name + ": expected " + known + ", got '" + text + "'");
}

template <typename Member>
SolverKey number_key(const char* key, const char* field, Member member, double scale = 1.0) {
  return {key, field,
          [member, scale](const FieldReader& r, const YAML::Node& n, const std::string& name,
                          SolveOptions& o) { std::invoke(member, o) = scale * r.number(n, name); },
          scale != 1.0};
}
template <typename Member>
SolverKey flag_key(const char* key, const char* field, Member member) {
  return {key, field,
          [member](const FieldReader& r, const YAML::Node& n, const std::string& name,
                   SolveOptions& o) { std::invoke(member, o) = r.flag(n, name); }};
}

const std::vector<SolverKey>& solver_keys() {
  using inverse::LoOptions, inverse::Method, inverse::SaturationMode, inverse::SlowPredictor;
  static const std::vector<SolverKey> keys = {
      {"method", "method",
       [](const FieldReader& r, const YAML::Node& n, const std::string& name, SolveOptions& o) {
         o.method = word<Method>(
             r, n, name,
             {{"tss", Method::kTss}, {"lo", Method::kLo}, {"integration", Method::kIntegration}});
       }},
      number_key("slow_step", "tss.slow_step_s",
                 [](SolveOptions& o) -> double& { return o.tss.slow_step_s; }),
      {"fast_intervals", "tss.fast_intervals",
       [](const FieldReader& r, const YAML::Node& n, const std::string& name, SolveOptions& o) {
         const double v = r.number(n, name);
         if (v != std::floor(v) || std::abs(v) > INT_MAX)  // an int holds it; the range is
           r.fail(n, name + ": must be a positive integer, got " + n.Scalar());  // TssOptions'
         o.tss.fast_intervals = static_cast<int>(v);
       }},
      number_key("integration_step", "tss.integration_step_s",
                 [](SolveOptions& o) -> double& { return o.tss.integration_step_s; }),
      number_key("lo_delay", "lo_delay_s", [](SolveOptions& o) -> double& { return o.lo_delay_s; }),
      flag_key("drift_correction", "tss.drift_correction",
               [](SolveOptions& o) -> bool& { return o.tss.drift_correction; }),
      number_key("drift_bandwidth", "tss.drift_bandwidth_rad_s",
                 [](SolveOptions& o) -> double& { return o.tss.drift_bandwidth_rad_s; }),
      {"predictor", "tss.predictor",
       [](const FieldReader& r, const YAML::Node& n, const std::string& name, SolveOptions& o) {
         o.tss.predictor = word<SlowPredictor>(
             r, n, name, {{"taylor", SlowPredictor::kCubicTaylor},
                                   {"helix", SlowPredictor::kCubicHelix},
                                   {"rk4", SlowPredictor::kRk4}});
       }},
      flag_key("neglect_fast_control_forces", "tss.neglect_fast_control_forces",
               [](SolveOptions& o) -> bool& { return o.tss.neglect_fast_control_forces; }),
      number_key("attitude_filter_frequency", "tss.attitude_filter_frequency_rad_s",
                 [](SolveOptions& o) -> double& { return o.tss.attitude_filter_frequency_rad_s; }),
      number_key("attitude_filter_damping", "tss.attitude_filter_damping",
                 [](SolveOptions& o) -> double& { return o.tss.attitude_filter_damping; }),
      flag_key("attitude_filter_lead", "tss.attitude_filter_lead",
               [](SolveOptions& o) -> bool& { return o.tss.attitude_filter_lead; }),
      number_key("fast_rate_time", "tss.fast_rate_time_s",
                 [](SolveOptions& o) -> double& { return o.tss.fast_rate_time_s; }),
      {"integrator", "tss.verification_integrator",
       [](const FieldReader& r, const YAML::Node& n, const std::string& name, SolveOptions& o) {
         o.tss.verification_integrator = word<sim::Integrator>(
             r, n, name, {{"rk4", sim::Integrator::kRk4}, {"cvode", sim::Integrator::kCvode}});
       }},
      {"jacobian_update", "tss.jacobian_update",
       [](const FieldReader& r, const YAML::Node& n, const std::string& name, SolveOptions& o) {
         o.tss.jacobian_update =
             word<numerics::JacobianUpdate>(r, n, name,
                                            {{"carried", numerics::JacobianUpdate::kCarried},
                                             {"fresh", numerics::JacobianUpdate::kFresh}});
       }},
      {"lo_solver", "lo_solver",
       [](const FieldReader& r, const YAML::Node& n, const std::string& name, SolveOptions& o) {
         o.lo_solver = word<LoOptions::StepSolver>(r, n, name,
                                                   {{"newton", LoOptions::StepSolver::kNewton},
                                                    {"slsqp", LoOptions::StepSolver::kSlsqp}});
       }},
      {"saturation", "tss.saturation",
       [](const FieldReader& r, const YAML::Node& n, const std::string& name, SolveOptions& o) {
         o.tss.saturation = word<SaturationMode>(
             r, n, name, {{"stop", SaturationMode::kStop}, {"hold", SaturationMode::kHold}});
       }},
      number_key("saturation_extra_weight", "tss.hold.extra_weight_m_per_rad",
                 [](SolveOptions& o) -> double& { return o.tss.hold.extra_weight_m_per_rad; }),
      number_key(
          "saturation_attitude_rate", "tss.hold.attitude_rate_rad_s",
          [](SolveOptions& o) -> double& { return o.tss.hold.attitude_rate_rad_s; },
          core::kDegToRad),
      number_key("saturation_rate_time", "tss.hold.fast_rate_time_s",
                 [](SolveOptions& o) -> double& { return o.tss.hold.fast_rate_time_s; }),
      number_key("saturation_horizon", "tss.hold.horizon_s",
                 [](SolveOptions& o) -> double& { return o.tss.hold.horizon_s; }),
  };
  return keys;
}

}  // namespace

void read_solver_section(const FieldReader& r, const YAML::Node& section,
                         inverse::SolveOptions& options) {
  if (!section) return;
  std::vector<const char*> known;
  for (const auto& k : solver_keys()) known.push_back(k.key);
  r.reject_unknown_keys(section, known, "solver");
  for (const auto& k : solver_keys()) {
    if (section[k.key]) k.read(r, section[k.key], std::string("solver.") + k.key, options);
  }
}

void check_solver_options(const FieldReader& r, const YAML::Node& root,
                          const inverse::SolveOptions& options, double duration_s) {
  const auto problem = options.problem(duration_s);
  if (!problem) return;
  const YAML::Node section = root["solver"];
  for (const auto& k : solver_keys()) {
    if (problem->field != k.field) continue;
    const std::string name = std::string("solver.") + k.key;
    if (!section || !section[k.key]) {  // a default the other settings do not fit
      r.fail(section ? section : root, name + ": " + problem->message);
    }
    std::string message = problem->message;
    const auto got = message.rfind(", got ");
    if (k.converted && got != std::string::npos) {  // the value as the file gives it
      message = message.substr(0, got) + ", got " + section[k.key].Scalar();
    }
    r.fail(section[k.key], name + ": " + message);
  }
  r.fail(section ? section : root, "solver: " + problem->text());  // a field no key sets
}

}  // namespace tss::io::detail
