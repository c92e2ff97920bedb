#pragma once
// A JSBSim rotorcraft as a model of the library (optional: built with -DTSS_WITH_JSBSIM=ON
// against JSBSim from its source distribution, scripts/setup --jsbsim; docs/jsbsim.md).
//
// JSBSim is a time-stepping engine, not a right-hand side: its derivative for a state and
// controls is obtained by setting them as the initial condition (FGInitialCondition: Euler
// angles, north-east-down velocity, body rates, altitude), running the initial condition, then
// repeating one step with integration suspended until the accelerations change by less than
// settle_tolerance: the hidden states (rotor inflow lag, the control system's lag filters, the
// downwash) reach what they are for that state. A derivative that does not settle in
// max_settle_runs is an exception (the run ends `aborted` with that message), never a stale
// value.
//
// The state is the library's 12 rigid-body states in SI units (JSBSim's feet converted); the
// controls are the pilot's four inputs fcs/aileron-cmd-norm (delta_A), fcs/elevator-cmd-norm
// (delta_B), fcs/collective-cmd-norm (delta_C) and fcs/rudder-cmd-norm (delta_P), in the
// ranges of JsbsimOptions (the AH-1S's: -1..1, the collective 0..1).
// The main rotor's speed is dictated (a copy of the aircraft with <ExternalRPM> on every rotor
// that has none, made in a temporary directory and removed with the model), at the rotor
// files' nominal rpm, as the AH-1S's own trim tables were made. JSBSim's Earth is round and
// rotating; the library's is flat: the difference (Coriolis and transport terms, about 1e-3
// m/s^2 at 60 kt) is part of what the model is.
#include <functional>
#include <string>
#include <vector>

#include "tss/models/function/function_model.hpp"

namespace tss::model::jsbsim {

struct JsbsimOptions {
  std::string root_dir;  // JSBSim's tree: aircraft/, engine/, systems/
  std::string aircraft = "ah1s";
  double settle_step_s = 1.0 / 30.0;  // JSBSim's dt while settling (0.1 s oscillates)
  int max_settle_runs = 2000;
  double settle_tolerance = 1e-12;        // largest change of an acceleration, ft/s^2 or rad/s^2
  double altitude_of_origin_ft = 1000.0;  // above sea level at R_D = 0 (the trim table's column)
  // The simulator's input shaping off: the AH-1S's rotor_control.xml shapes the pilot's inputs
  // for a joystick's feel (fcs/adj/center-sensitivity 1.5: sgn(x)|x|^1.5 on the cyclic and
  // pedals, whose slope is zero at centre; fcs/adj/collective-profile 1: an S-shaped table on
  // the collective) and says 1 and 0 are the unmodified inputs. Set to those (where the aircraft
  // has the properties), the pilot inputs map linearly onto the same rotor-input ranges: a
  // zero slope would make the fast problem's Newton step singular where a cyclic input crosses
  // zero (the paper's side-step diverges there with it on).
  bool unshaped_inputs = true;
  // The pilot inputs' ranges (delta_A, delta_B, delta_C, delta_P), the model's control limits.
  // The AH-1S's (Systems/rotor_control.xml): each channel clips its input to -1..1, but the
  // collective's 0..1 is its rotor range (0.14..0.36 rad; below 0 the profile table is flat and
  // unshaped the collective would go under the shaped aircraft's lowest pitch).
  core::Control input_min{-1.0, -1.0, 0.0, -1.0};
  core::Control input_max{1.0, 1.0, 1.0, 1.0};

  bool is_valid(std::string* why = nullptr) const;
};

// The aircraft flown as a 12-state function model. Throws std::runtime_error when JSBSim cannot
// load it (the message names the path). The model's copies share one FGFDMExec (calls are
// serialized); a copy may outlive the others.
FunctionModel<12> make_jsbsim_model(const JsbsimOptions& options);

// The aircraft's own steady-flight trim at ground speed V (kt) and the origin's altitude, from
// its tables when it has them (the AH-1S's Systems/steady_flight_data.xml: fcs/automatic/*
// trim commands and ap/afcs/automatic/{phi,theta}-trim-rad), in the model's control units.
struct TableTrim {
  bool available = false;
  double phi_rad = 0.0, theta_rad = 0.0;
  core::Control controls = core::Control::Zero();  // the four cmd-norm inputs
  core::Control rotor_controls_rad =
      core::Control::Zero();  // lateral, longitudinal, collective, tail
};
TableTrim table_trim(const JsbsimOptions& options, double speed_kt);

// The rotor inputs (rad: lateral, longitudinal, collective, tail rotor) the aircraft's control
// system makes of the pilot's inputs u at state x, settled: what the trim tables list.
core::Control rotor_controls_rad(const JsbsimOptions& options,
                                 const core::StateVector<double, 12>& x, const core::Control& u);

// Any of JSBSim's properties (names as in its files: "aero/downwash-window-ht", ...) at each
// (state, pilot inputs) point, settled as the derivative is: what the aircraft's own functions
// make of the flight, for looking into a run (tss_jsbsim_fly_and_replay --properties).
// Throws std::invalid_argument naming a property the aircraft does not have.
struct StateAndControls {
  core::StateVector<double, 12> state;
  core::Control controls;
};
std::vector<std::vector<double>> settled_properties(const JsbsimOptions& options,
                                                    const std::vector<StateAndControls>& points,
                                                    const std::vector<std::string>& names);

// JSBSim flying a control history by its own time stepping (not the settle-loop derivative):
// the aircraft loaded with a step of step_s (its lags' coefficients are fixed at load), from x0
// (its hidden states settled there first), with the pilot's inputs controls(t) held over each
// step, for duration_s. The positions are north-east-down from x0's position (JSBSim's distance
// from the start and its altitude), m; the rotor inputs (lateral, longitudinal, collective, tail
// rotor, rad) are what the control system's lags made of the inputs by then; the pilot inputs
// are those applied over the step that starts there (none after the last sample).
struct Replay {
  std::vector<double> time_s;
  std::vector<core::Vector3<double>> position_NED_m;
  std::vector<core::Control> rotor_controls_rad;
  std::vector<core::Control> pilot_inputs;
};
Replay replay(const JsbsimOptions& options, const core::StateVector<double, 12>& x0,
              const std::function<core::Control(double t_s)>& controls, double duration_s,
              double step_s);

// The same, closed loop: the pilot's inputs of each step are controls(t, x) for JSBSim's state x
// at its start, in the library's units and layout (north-east-down positions from x0's as above,
// JSBSim's NED velocity, Euler angles and body rates): a tracking feedback
// (tss/sim/tracking_feedback.hpp) about an inverse solution, or any law of the user's.
using StateFeedbackControls =
    std::function<core::Control(double t_s, const core::StateVector<double, 12>& x)>;
Replay replay(const JsbsimOptions& options, const core::StateVector<double, 12>& x0,
              const StateFeedbackControls& controls, double duration_s, double step_s);

}  // namespace tss::model::jsbsim
