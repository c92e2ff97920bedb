// The JSBSim adapter (tss/models/jsbsim/jsbsim_model.hpp): an FGFDMExec behind a function
// model, the settle loop, units and layout.
#include "tss/models/jsbsim/jsbsim_model.hpp"

#include <FGFDMExec.h>
#include <initialization/FGInitialCondition.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "tss/core/number_text.hpp"
#include "tss/core/rotation.hpp"
#include "tss/model/rigid_body.hpp"

namespace tss::model::jsbsim {

namespace fs = std::filesystem;

namespace {

constexpr double kFootM = 0.3048;

// The pilot's inputs, in the library's control order (delta_A, delta_B, delta_C, delta_P).
constexpr std::array<const char*, core::kControlSize> kControlProperty = {
    "fcs/aileron-cmd-norm", "fcs/elevator-cmd-norm", "fcs/collective-cmd-norm",
    "fcs/rudder-cmd-norm"};
// The rotor inputs the control system makes of them (lateral, longitudinal, collective, tail).
constexpr std::array<const char*, core::kControlSize> kRotorProperty = {
    "propulsion/engine/lateral-ctrl-rad", "propulsion/engine/longitudinal-ctrl-rad",
    "propulsion/engine/collective-ctrl-rad", "propulsion/engine[1]/antitorque-ctrl-rad"};
// The accelerations the settle loop watches, and converts.
constexpr std::array<const char*, 6> kAcceleration = {
    "accelerations/udot-ft_sec2",  "accelerations/vdot-ft_sec2",  "accelerations/wdot-ft_sec2",
    "accelerations/pdot-rad_sec2", "accelerations/qdot-rad_sec2", "accelerations/rdot-rad_sec2"};

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

double number_in(const std::string& xml, const std::string& element, double fallback) {
  const std::regex pattern("<" + element + "[^>]*>\\s*([-+0-9.eE]+)\\s*</" + element + ">");
  std::smatch m;
  return std::regex_search(xml, m, pattern) ? std::stod(m[1].str()) : fallback;
}

// A copy of the aircraft in a directory of this process, with the rotor speed dictated: every
// rotor file (Engines/*.xml whose element is <rotor>) without <ExternalRPM> gets
// <ExternalRPM> -1 </ExternalRPM>, read from propulsion/engine/x-rpm-dict, which is set to the
// file's nominal rpm times its gear ratio (the engine rpm of the trim tables). Removed with it.
class DictatedRpmCopy {
 public:
  DictatedRpmCopy(const fs::path& aircraft_dir, const std::string& aircraft) {
    static std::atomic<int> count{0};
    root_ = fs::temp_directory_path() /
            ("tss-jsbsim-" + std::to_string(::getpid()) + "-" + std::to_string(count++));
    fs::create_directories(root_);
    fs::copy(aircraft_dir / aircraft, root_ / aircraft, fs::copy_options::recursive);
    const fs::path engines = root_ / aircraft / "Engines";
    if (!fs::is_directory(engines)) return;
    for (const auto& entry : fs::directory_iterator(engines)) {
      std::string xml = read_file(entry.path());
      if (xml.find("<rotor") == std::string::npos || xml.find("<ExternalRPM") != std::string::npos)
        continue;
      const auto end = xml.find("</rotor>");
      if (end == std::string::npos) continue;
      xml.insert(end, "  <ExternalRPM> -1 </ExternalRPM>\n");
      std::ofstream(entry.path()) << xml;
      engine_rpm_ = number_in(xml, "nominalrpm", 0.0) * number_in(xml, "gearratio", 1.0);
    }
  }
  ~DictatedRpmCopy() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  DictatedRpmCopy(const DictatedRpmCopy&) = delete;
  DictatedRpmCopy& operator=(const DictatedRpmCopy&) = delete;
  const fs::path& aircraft_path() const { return root_; }
  double engine_rpm() const { return engine_rpm_; }  // 0: no rotor was changed

 private:
  fs::path root_;
  double engine_rpm_ = 0.0;
};

// JSBSim's start-up banner goes to standard output, where the command's --json goes: quiet,
// unless JSBSIM_DEBUG asks (FGFDMExec's constructor reads it after this).
bool quiet_jsbsim() {
  JSBSim::FGJSBBase::debug_lvl = 0;
  return true;
}

// One loaded aircraft; every call locks it (JSBSim's state is the call's scratch space).
class Aircraft {
 public:
  explicit Aircraft(const JsbsimOptions& o)
      : options_(o), copy_(fs::path(o.root_dir) / "aircraft", o.aircraft) {
    fdm_.SetRootDir(SGPath(o.root_dir));
    fdm_.SetAircraftPath(SGPath(copy_.aircraft_path().string()));
    fdm_.SetEnginePath(SGPath("engine"));
    fdm_.SetSystemsPath(SGPath("systems"));
    fdm_.Setdt(o.settle_step_s);
    if (!fdm_.LoadModel(o.aircraft))
      throw std::runtime_error("JSBSim could not load aircraft '" + o.aircraft + "' from " +
                               (fs::path(o.root_dir) / "aircraft").string());
    if (copy_.engine_rpm() > 0.0)
      fdm_.SetPropertyValue("propulsion/engine/x-rpm-dict", copy_.engine_rpm());
    if (o.unshaped_inputs) {  // the values rotor_control.xml calls unmodified input
      for (const auto& [property, unmodified] : {std::pair{"fcs/adj/center-sensitivity", 1.0},
                                                 std::pair{"fcs/adj/collective-profile", 0.0}}) {
        if (fdm_.GetPropertyManager()->HasNode(property))
          fdm_.SetPropertyValue(property, unmodified);
      }
    }
  }

  const JsbsimOptions& options() const { return options_; }
  std::mutex& mutex() { return mutex_; }
  JSBSim::FGFDMExec& fdm() { return fdm_; }

  // The state derivative at (x, u): the initial condition, then the settle loop.
  core::StateVector<double, 12> derivative(const core::StateVector<double, 12>& x,
                                           const core::Control& u) {
    const std::lock_guard<std::mutex> lock(mutex_);
    set_state(x);
    for (int i = 0; i < core::kControlSize; ++i)
      fdm_.SetPropertyValue(kControlProperty[static_cast<std::size_t>(i)], u(i));
    fdm_.RunIC();
    const std::array<double, 6> a = settled_accelerations();

    const core::AttitudeMatrices<double> attitude = attitude_of(x);
    const core::Vector3<double> omega_B = core::rates_B(x);
    const core::Vector3<double> v_B = attitude.R_IB.transpose() * core::velocity_I(x);
    const core::Vector3<double> v_B_dot(a[0] * kFootM, a[1] * kFootM, a[2] * kFootM);
    core::StateVector<double, 12> x_dot;
    core::velocity_I(x_dot) = attitude.R_IB * (v_B_dot + omega_B.cross(v_B));
    core::rates_B(x_dot) = core::Vector3<double>(a[3], a[4], a[5]);
    core::euler(x_dot) = attitude.euler_rate * omega_B;
    core::position_I(x_dot) = core::velocity_I(x);
    return x_dot;
  }

  void set_state(const core::StateVector<double, 12>& x) {
    auto ic = fdm_.GetIC();
    // Angles first: the NED velocity set after them is kept as given.
    ic->SetPhiRadIC(x(core::kPhi));
    ic->SetThetaRadIC(x(core::kTheta));
    ic->SetPsiRadIC(x(core::kPsi));
    ic->SetVNorthFpsIC(x(core::kVN) / kFootM);
    ic->SetVEastFpsIC(x(core::kVE) / kFootM);
    ic->SetVDownFpsIC(x(core::kVD) / kFootM);
    ic->SetPRadpsIC(x(core::kP));
    ic->SetQRadpsIC(x(core::kQ));
    ic->SetRRadpsIC(x(core::kR));
    ic->SetAltitudeASLFtIC(options_.altitude_of_origin_ft - x(core::kRD) / kFootM);
  }

  std::array<double, 6> settled_accelerations() {
    std::array<double, 6> last{};
    double change = 0.0;
    for (int run = 0; run < options_.max_settle_runs; ++run) {
      fdm_.SuspendIntegration();
      fdm_.Run();
      fdm_.ResumeIntegration();
      change = 0.0;
      for (std::size_t i = 0; i < last.size(); ++i) {
        const double v = fdm_.GetPropertyValue(kAcceleration[i]);
        change = std::max(change, std::abs(v - last[i]));
        last[i] = v;
      }
      if (!std::isfinite(change)) break;
      if (run > 2 && change < options_.settle_tolerance) return last;
    }
    throw std::runtime_error("JSBSim " + options_.aircraft +
                             ": the hidden states did not settle in " +
                             std::to_string(options_.max_settle_runs) +
                             " runs (last change of an acceleration " + core::number_text(change) +
                             ", tolerance " + core::number_text(options_.settle_tolerance) + ")");
  }

 private:
  JsbsimOptions options_;
  DictatedRpmCopy copy_;
  bool quiet_ = quiet_jsbsim();
  JSBSim::FGFDMExec fdm_;
  std::mutex mutex_;
};

}  // namespace

bool JsbsimOptions::is_valid(std::string* why) const {
  auto fail = [&](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  if (!fs::is_directory(fs::path(root_dir) / "aircraft" / aircraft))
    return fail("root_dir: no aircraft/" + aircraft + " under '" + root_dir + "'");
  if (!(settle_step_s > 0.0) || !std::isfinite(settle_step_s))
    return fail("settle_step_s: must be positive");
  if (max_settle_runs < 3) return fail("max_settle_runs: at least 3");
  if (!(settle_tolerance > 0.0)) return fail("settle_tolerance: must be positive");
  if (!std::isfinite(altitude_of_origin_ft)) return fail("altitude_of_origin_ft: not finite");
  if (!input_min.allFinite() || !input_max.allFinite() ||
      !(input_min.array() < input_max.array()).all())
    return fail("input_min, input_max: finite, each minimum below its maximum");
  return true;
}

namespace {
// The tables' trim read from an aircraft loaded for that alone (enabling the tables changes what
// its control system makes of the pilot's inputs).
TableTrim table_trim_of(Aircraft& aircraft, double speed_kt) {
  const std::lock_guard<std::mutex> lock(aircraft.mutex());
  const JsbsimOptions& options = aircraft.options();
  auto& fdm = aircraft.fdm();
  TableTrim t;
  // The AH-1S's steady-flight-data system adds its tables' trim to the pilot's inputs.
  if (!fdm.GetPropertyManager()->HasNode("fcs/automatic/steady-flight-data-enable")) return t;
  fdm.SetPropertyValue("fcs/automatic/steady-flight-data-enable", 1.0);
  for (const char* p : kControlProperty) fdm.SetPropertyValue(p, 0.0);
  auto ic = fdm.GetIC();
  ic->SetAltitudeASLFtIC(options.altitude_of_origin_ft);
  ic->SetVgroundKtsIC(speed_kt);
  fdm.RunIC();
  t.available = true;
  t.phi_rad = fdm.GetPropertyValue("ap/afcs/automatic/phi-trim-rad");
  t.theta_rad = fdm.GetPropertyValue("ap/afcs/automatic/theta-trim-rad");
  const char* trims[] = {"fcs/roll-trim-cmd-norm", "fcs/pitch-trim-cmd-norm",
                         "fcs/collective-trim-cmd-norm", "fcs/yaw-trim-cmd-norm"};
  const char* rotor[] = {
      "fcs/SFD/ap/afcs/lateral-trim-ctrl-rad", "fcs/SFD/ap/afcs/longitudinal-trim-ctrl-rad",
      "fcs/SFD/ap/afcs/collective-trim-ctrl-rad", "fcs/SFD/ap/afcs/antitorque-trim-ctrl-rad"};
  for (int i = 0; i < core::kControlSize; ++i) {
    t.controls(i) = fdm.GetPropertyValue(trims[i]);
    t.rotor_controls_rad(i) = fdm.GetPropertyValue(rotor[i]);
  }
  return t;
}

// JSBSim's state in the library's layout and units, with the replay's position.
core::StateVector<double, 12> stepped_state(JSBSim::FGFDMExec& fdm,
                                            const core::Vector3<double>& position_NED_m) {
  core::StateVector<double, 12> x;
  x(core::kVN) = fdm.GetPropertyValue("velocities/v-north-fps") * kFootM;
  x(core::kVE) = fdm.GetPropertyValue("velocities/v-east-fps") * kFootM;
  x(core::kVD) = fdm.GetPropertyValue("velocities/v-down-fps") * kFootM;
  x(core::kP) = fdm.GetPropertyValue("velocities/p-rad_sec");
  x(core::kQ) = fdm.GetPropertyValue("velocities/q-rad_sec");
  x(core::kR) = fdm.GetPropertyValue("velocities/r-rad_sec");
  x(core::kPhi) = fdm.GetPropertyValue("attitude/phi-rad");
  x(core::kTheta) = fdm.GetPropertyValue("attitude/theta-rad");
  x(core::kPsi) = fdm.GetPropertyValue("attitude/psi-rad");
  core::position_I(x) = position_NED_m;
  return x;
}

}  // namespace

TableTrim table_trim(const JsbsimOptions& options, double speed_kt) {
  Aircraft aircraft(options);
  return table_trim_of(aircraft, speed_kt);
}

std::vector<std::vector<double>> settled_properties(const JsbsimOptions& options,
                                                    const std::vector<StateAndControls>& points,
                                                    const std::vector<std::string>& names) {
  Aircraft aircraft(options);
  for (const auto& n : names) {
    if (!aircraft.fdm().GetPropertyManager()->HasNode(n))
      throw std::invalid_argument("JSBSim " + options.aircraft + ": no property '" + n + "'");
  }
  std::vector<std::vector<double>> values;
  for (const auto& p : points) {
    aircraft.derivative(p.state, p.controls);
    auto& row = values.emplace_back();
    for (const auto& n : names) row.push_back(aircraft.fdm().GetPropertyValue(n));
  }
  return values;
}

core::Control rotor_controls_rad(const JsbsimOptions& options,
                                 const core::StateVector<double, 12>& x, const core::Control& u) {
  const auto row =
      settled_properties(options, {{x, u}},
                         std::vector<std::string>(kRotorProperty.begin(), kRotorProperty.end()))
          .front();
  return Eigen::Map<const core::Control>(row.data());
}

Replay replay(const JsbsimOptions& options, const core::StateVector<double, 12>& x0,
              const std::function<core::Control(double t_s)>& controls, double duration_s,
              double step_s) {
  return replay(
      options, x0,
      StateFeedbackControls(
          [&controls](double t, const core::StateVector<double, 12>&) { return controls(t); }),
      duration_s, step_s);
}

Replay replay(const JsbsimOptions& options, const core::StateVector<double, 12>& x0,
              const StateFeedbackControls& controls, double duration_s, double step_s) {
  // Loaded with the replay's own step: JSBSim fixes its lag filters' coefficients (FGFilter)
  // and the rotor's inflow-lag step (FGRotor) from the step at load time, so a Setdt after
  // loading would advance every lag by the load step on each replay step.
  JsbsimOptions stepped = options;
  stepped.settle_step_s = step_s;
  Aircraft aircraft(stepped);
  aircraft.derivative(x0, controls(0.0, x0));  // the initial condition, hidden states settled
  auto& fdm = aircraft.fdm();
  // North and east from the start by the geocentric latitude and longitude on the sphere of
  // the start's radius (JSBSim's distance-from-start properties are great-circle distances,
  // without sign); over a few km that is the flat Earth of the library within 1e-5.
  const double h0_ft = fdm.GetPropertyValue("position/h-sl-ft");
  const double lat0 = fdm.GetPropertyValue("position/lat-gc-rad");
  const double lon0 = fdm.GetPropertyValue("position/long-gc-rad");
  const double radius_m = fdm.GetPropertyValue("position/radius-to-vehicle-ft") * kFootM;
  Replay r;
  const auto steps = static_cast<long>(std::llround(duration_s / step_s));
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * step_s;
    r.time_s.push_back(t);
    const double lat = fdm.GetPropertyValue("position/lat-gc-rad");
    const double lon = fdm.GetPropertyValue("position/long-gc-rad");
    const core::Vector3<double> position(
        x0(core::kRN) + (lat - lat0) * radius_m,
        x0(core::kRE) + (lon - lon0) * radius_m * std::cos(lat0),
        x0(core::kRD) - (fdm.GetPropertyValue("position/h-sl-ft") - h0_ft) * kFootM);
    r.position_NED_m.push_back(position);
    core::Control& rotor = r.rotor_controls_rad.emplace_back();
    for (int i = 0; i < core::kControlSize; ++i)
      rotor(i) = fdm.GetPropertyValue(kRotorProperty[static_cast<std::size_t>(i)]);
    if (k == steps) break;
    const core::Control u = controls(t, stepped_state(fdm, position));
    r.pilot_inputs.push_back(u);
    for (int i = 0; i < core::kControlSize; ++i)
      fdm.SetPropertyValue(kControlProperty[static_cast<std::size_t>(i)], u(i));
    fdm.Run();
  }
  return r;
}

FunctionModel<12> make_jsbsim_model(const JsbsimOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw std::invalid_argument("JSBSim model: " + why);
  auto aircraft = std::make_shared<Aircraft>(options);
  ControlLimits limits;  // no rate limit: the control system has lags, not rate limits
  limits.min = options.input_min;
  limits.max = options.input_max;
  limits.unit = ControlUnit::kNormalised;  // the pilot's cmd-norm inputs, not angles
  // Trim starts from the aircraft's own tables at the speed, when it has them: read from a
  // second copy, loaded at the first trim and kept for the next.
  auto tables = std::make_shared<std::optional<Aircraft>>();
  auto tables_mutex = std::make_shared<std::mutex>();
  auto guess = [options, tables, tables_mutex](double speed_mps) {
    {
      const std::lock_guard<std::mutex> lock(*tables_mutex);
      if (!tables->has_value()) tables->emplace(options);
    }
    TrimGuess<12> g;
    const TableTrim t = table_trim_of(**tables, speed_mps * 3600.0 / 1852.0);
    if (t.available) {
      g.phi_rad = t.phi_rad;
      g.theta_rad = t.theta_rad;
      g.controls = t.controls;
    }
    return g;
  };
  return FunctionModel<12>(
      "JSBSim " + options.aircraft, limits,
      [aircraft](const core::StateVector<double, 12>& x, const core::Control& u) {
        return aircraft->derivative(x, u);
      },
      guess);
}

}  // namespace tss::model::jsbsim
