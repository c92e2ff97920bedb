#include "tss/io/run_output.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "mte_json.hpp"
#include "pilot_stick_report.hpp"
#include "tss/core/units.hpp"
#include "tss/inverse/run_air.hpp"
#include "tss/inverse/summary.hpp"
#include "tss/io/mte_report.hpp"
#include "tss/model/rigid_body.hpp"

namespace tss::io {

namespace {

std::ofstream open_for_writing(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  return out;
}

// Whether the flown control `role` is held at one of its limits at time t (hold mode).
bool held_at(const inverse::InverseResult& r, int role, double t) {
  for (const auto& s : r.saturations) {
    if (s.control == role && inverse::holds_flown_control(s.problem) && t >= s.start_s - 1e-9 &&
        t < s.end_s - 1e-9)
      return true;
  }
  return false;
}

using detail::number_or_null;

// The environment section of the report: what the file asked for and what it made (the air
// at the start, the turbulence's intensities and scales).
nlohmann::json environment_object(const env::Environment& e,
                                  const trajectory::DesiredTrajectory& desired) {
  nlohmann::json j;
  j["altitude_m"] = e.atmosphere.altitude_m;
  j["temperature_offset_K"] = e.atmosphere.temperature_offset_K;
  const auto start = desired.at(0.0).position;
  const env::AirState a =
      env::isa_air(e.atmosphere.altitude_of(start(2)), e.atmosphere.temperature_offset_K);
  j["start_air"] = {{"density_kgpm3", a.density_kgpm3},
                    {"density_ratio", a.density_ratio},
                    {"pressure_Pa", a.pressure_Pa},
                    {"temperature_K", a.temperature_K}};
  j["ground_altitude_m"] =
      e.ground_altitude_m ? nlohmann::json(*e.ground_altitude_m) : nlohmann::json(nullptr);
  j["start_height_above_ground_m"] = number_or_null(e.height_above_ground_m(start(2)));
  j["ground_effect"] = e.ground_effect && e.has_ground();
  j["wind_speed_mps"] = e.wind.steady.speed_mps;
  j["wind_from_deg"] = core::rad_to_deg(e.wind.steady.from_rad);
  j["gusts"] = e.wind.gusts.size();
  const inverse::RunAir air = inverse::air_for_run(e, desired);
  if (air.get() && air.get()->has_turbulence()) {
    const env::DrydenParameters& p = air.get()->dryden();
    j["turbulence"] = {{"seed", e.wind.turbulence->seed},
                       {"sigma_uvw_mps", {p.sigma_mps[0], p.sigma_mps[1], p.sigma_mps[2]}},
                       {"scale_uvw_m", {p.scale_m[0], p.scale_m[1], p.scale_m[2]}},
                       {"airspeed_mps", p.airspeed_mps}};
  }
  return j;
}

// The unit of a saturation interval's max_excess, in the model's control unit.
std::string excess_unit(inverse::LimitKind kind, model::ControlUnit unit) {
  const std::string u = model::to_string(unit);
  switch (kind) {
    case inverse::LimitKind::kPosition:
      return "native unit (" + u + ")";
    case inverse::LimitKind::kRate:
      return "native unit per s (" + u + "/s)";
    case inverse::LimitKind::kPower:
    case inverse::LimitKind::kTorque:  // the collective past the limit's ceiling
      return "native unit (" + u + ") of the collective";
  }
  return "";
}

}  // namespace

RunTable run_table(const RunDescription& run) {
  using namespace tss::core;
  const auto& r = *run.result;
  const auto& lim = *run.limits;
  RunTable table;
  // Decimals the CSV writes: controls need more than the default 6.
  constexpr int kPlain = 6, kControlDigits = 8, kFlag = 0, kInternalDigits = 9;
  auto column = [&](const std::string& name, int digits) {
    table.columns.push_back(name);
    table.digits.push_back(digits);
  };
  for (const char* name :
       {"t", "R_N", "R_E", "R_D", "R_N_des", "R_E_des", "R_D_des", "V", "beta_deg", "phi_deg",
        "theta_deg", "psi_deg", "p_deg_s", "q_deg_s", "r_deg_s"})
    column(name, kPlain);
  for (const char* name : {"delta_A", "delta_B", "delta_C", "delta_P"})
    column(name, kControlDigits);
  for (const char* name : {"delta_A_frac", "delta_B_frac", "delta_C_frac", "delta_P_frac",
                           "phi_cmd_deg", "theta_cmd_deg", "psi_cmd_deg"})
    column(name, kPlain);
  for (const char* name : {"delta_A_bar", "delta_B_bar", "delta_P_bar"})
    column(name, kControlDigits);
  for (const char* name :
       {"position_error_m", "delta_A_bar_frac", "delta_B_bar_frac", "delta_P_bar_frac"})
    column(name, kPlain);
  for (const char* name : {"delta_A_sat", "delta_B_sat", "delta_C_sat", "delta_P_sat"})
    column(name, kFlag);
  // A model's internal states (none for the linear-aero models) come after the contract's
  // columns, so files of 12-state models keep the original layout.
  for (int i = 0; i < r.flown.internal_size; ++i)
    column("x_internal_" + std::to_string(i), kInternalDigits);
  // In an environment, the air the aircraft flew through (the same field the solve built:
  // the turbulence record is the seed's) and its speed relative to it; beta_deg is relative to
  // the air. Calm ISA sea-level air keeps the original columns.
  const inverse::RunAir air =
      inverse::air_for_run(run.maneuver->solver.environment, *run.maneuver->trajectory);
  if (air.get()) {
    for (const char* name : {"airspeed_mps", "wind_N_mps", "wind_E_mps", "wind_D_mps"})
      column(name, kPlain);
  }

  // Models with power data: what the engines delivered, and (where the model has the limit)
  // what they could, with the margin. Other models keep the columns above.
  const inverse::PowerHistory& power = r.power;
  const bool power_limited = !power.empty() && std::isfinite(power.available_power_W.front());
  const bool torque_limited = !power.empty() && std::isfinite(power.torque_limit_Nm.front());
  if (!power.empty()) {
    column("power_kW", kPlain);
    if (power_limited) {
      column("power_available_kW", kPlain);
      column("power_margin_kW", kPlain);
    }
    column("main_rotor_torque_kNm", kPlain);
    if (torque_limited) {
      column("torque_limit_kNm", kPlain);
      column("torque_margin_kNm", kPlain);
    }
  }

  // With response types: the pilot's stick through their command models (-1..1).
  const std::optional<hq::PilotStick> stick = detail::pilot_stick_of(run);
  if (stick)
    for (const hq::StickAxis& axis : stick->axes) column(axis.column, kPlain);

  table.values.reserve(r.flown.time_s.size() * table.columns.size());
  auto add = [&](double v) { table.values.push_back(v); };
  // One slow record per interval for the two-timescale method; none for LO.
  static const std::vector<inverse::SlowRecord> kNoSlowRecords;
  const std::vector<inverse::SlowRecord>& slow = r.tss() ? r.tss()->slow : kNoSlowRecords;
  std::size_t slow_index = 0;
  for (std::size_t k = 0; k < r.flown.time_s.size(); ++k) {
    const double t = r.flown.time_s[k];
    const State& x = r.flown.state[k];
    // The control applied at this sample (the last sample repeats the one before it).
    const Control& u = r.flown.control[k + 1 < r.flown.control.size() ? k : (k > 0 ? k - 1 : 0)];
    const auto des = run.maneuver->trajectory->at(t);
    const inverse::SlowControl cmd = r.controls_piecewise_constant
                                         ? inverse::SlowControl::Constant(NAN)  // no commands in LO
                                         : r.commands.value(t);
    // The interval this sample is in: the last one that starts at or before it.
    while (slow_index + 1 < slow.size() && slow[slow_index + 1].t_start_s <= t + 1e-9)
      ++slow_index;
    const Vector3<double> bar =
        slow.empty() ? Vector3<double>::Constant(NAN) : slow[slow_index].fast_controls_bar;
    add(t);
    for (int i : {kRN, kRE, kRD}) add(x(i));
    for (int i = 0; i < 3; ++i) add(des.position(i));
    const Vector3<double> wind =
        air.get() ? air.get()->at(t, position_I(x)).wind_I_mps : Vector3<double>::Zero();
    add(velocity_I(x).norm());
    add(rad_to_deg(air.get() ? model::sideslip_in_wind_rad(x, wind) : model::sideslip_rad(x)));
    for (int i : {kPhi, kTheta, kPsi, kP, kQ, kR}) add(rad_to_deg(x(i)));
    for (int c = 0; c < kControlSize; ++c) add(u(c));
    for (int c = 0; c < kControlSize; ++c) add(lim.fraction(c, u(c)));
    for (int i = 1; i <= 3; ++i) add(rad_to_deg(cmd(i)));
    for (int i = 0; i < 3; ++i) add(bar(i));
    add((position_I(x) - des.position).norm());
    add(lim.fraction(kDeltaA, bar(0)));
    add(lim.fraction(kDeltaB, bar(1)));
    add(lim.fraction(kDeltaP, bar(2)));
    // Held at a limit over the control step this row's control is applied on.
    const double t_applied = k + 1 < r.flown.time_s.size() || k == 0 ? t : r.flown.time_s[k - 1];
    for (int c = 0; c < kControlSize; ++c) add(held_at(r, c, t_applied) ? 1.0 : 0.0);
    for (int i = 0; i < r.flown.internal_size; ++i) add(r.flown.internal(k, i));
    if (air.get()) {
      add((velocity_I(x) - wind).norm());
      for (int i = 0; i < 3; ++i) add(wind(i));
    }
    if (!power.empty()) {
      add(power.engine_power_W[k] / 1000.0);
      if (power_limited) {
        add(power.available_power_W[k] / 1000.0);
        add((power.available_power_W[k] - power.engine_power_W[k]) / 1000.0);
      }
      add(power.main_rotor_torque_Nm[k] / 1000.0);
      if (torque_limited) {
        add(power.torque_limit_Nm[k] / 1000.0);
        add((power.torque_limit_Nm[k] - power.main_rotor_torque_Nm[k]) / 1000.0);
      }
    }
    if (stick)
      for (const hq::StickAxis& axis : stick->axes) add(axis.position[k]);
  }
  return table;
}

void write_csv(std::ostream& out, const RunTable& table) {
  const std::size_t cols = table.columns.size();
  for (std::size_t j = 0; j < cols; ++j) out << (j ? "," : "") << table.columns[j];
  out << '\n';
  std::string line;
  for (std::size_t k = 0; k < table.rows(); ++k) {
    line.clear();
    for (std::size_t j = 0; j < cols; ++j) {
      char cell[48];
      std::snprintf(cell, sizeof cell, "%s%.*f", j ? "," : "", table.digits[j],
                    table.values[k * cols + j]);
      line += cell;
    }
    out << line << '\n';
  }
}

void write_csv(const std::string& path, const RunDescription& run) {
  std::ofstream out = open_for_writing(path);
  write_csv(out, run_table(run));
  if (!out) throw std::runtime_error("error while writing '" + path + "'");
}

std::string report_json(const RunDescription& run) {
  const auto& r = *run.result;
  const auto& m = r.metrics;
  const auto& s = r.stats;
  nlohmann::json j;
  j["status"] = inverse::status_name(r);
  j["message"] = r.message;
  j["method"] = inverse::to_string(r.method);
  j["scheme"] = inverse::scheme_name(r);
  j["maneuver"] = run.maneuver->name;
  j["model"] = run.model_name;
  j["control_unit"] = model::to_string(run.limits->unit);  // of the CSV's delta_* columns
  j["cpu_seconds"] = run.cpu_seconds_total;
  j["cpu_seconds_slow"] = s.slow.cpu_seconds;
  j["cpu_seconds_fast"] = s.fast.cpu_seconds;
  j["cpu_seconds_verification"] = s.verification.cpu_seconds;
  j["rhs_evaluations"] = s.rhs_total();
  j["rhs_evaluations_slow"] = s.slow.rhs_evaluations;
  j["rhs_evaluations_fast"] = s.fast.rhs_evaluations;
  j["rhs_evaluations_verification"] = s.verification.rhs_evaluations;
  j["slow_residual_evaluations"] = s.slow_evaluations;
  j["newton_iterations"] = s.newton_iterations;
  j["max_position_error_m"] = m.max_position_error_m;
  j["final_position_error_m"] = m.final_position_error_m;
  j["peak_rates_deg_s"] = {m.peak_rates_deg_s(0), m.peak_rates_deg_s(1), m.peak_rates_deg_s(2)};
  j["final_rates_deg_s"] = {m.final_rates_deg_s(0), m.final_rates_deg_s(1), m.final_rates_deg_s(2)};
  j["control_sign_changes_per_s"] = m.sign_changes_per_s;
  j["saturation_mode"] = inverse::to_string(r.saturation_mode);
  j["saturated"] = r.failed_control >= 0 || !m.within_limits || !r.saturations.empty();
  nlohmann::json intervals = nlohmann::json::array();
  for (const auto& sat : r.saturations) {
    intervals.push_back({{"control", std::string(core::kControlNames[sat.control])},
                         {"limit", inverse::to_string(sat.kind)},
                         {"problem", inverse::to_string(sat.problem)},
                         {"start_s", sat.start_s},
                         {"end_s", sat.end_s},
                         {"max_excess", number_or_null(sat.max_excess)},
                         {"max_excess_unit", excess_unit(sat.kind, run.limits->unit)},
                         {"max_position_error_during_m", sat.max_error_during_m},
                         {"max_position_error_after_m", sat.max_error_after_m}});
  }
  j["saturation_intervals"] = intervals;
  j["held_slow_intervals"] = r.tss() ? r.tss()->held_slow_intervals : 0;
  j["unmet_held_steps"] = r.unmet_held_steps;
  j["recovery_time_s"] = number_or_null(m.recovery_time_s);
  j["saturated_control"] = r.failed_control >= 0
                               ? nlohmann::json(std::string(core::kControlNames[r.failed_control]))
                               : nlohmann::json(nullptr);
  j["saturated_limit"] = r.failed_control >= 0 ? nlohmann::json(inverse::to_string(r.failed_limit))
                                               : nlohmann::json(nullptr);
  j["failure_time_s"] =
      std::isnan(r.failure_time_s) ? nlohmann::json(nullptr) : nlohmann::json(r.failure_time_s);
  j["end_time_s"] = r.end_time_s;
  // The step on which the controls change (the collective of the two-timescale method is a
  // spline: it changes on every sample).
  j["control_step_s"] = r.fast_step_s;
  j["duration_s"] = run.maneuver->trajectory->duration_s();
  j["verification_ok"] = r.verification.ok;
  j["verification_message"] = r.verification.message;
  j["hq_metrics"] = detail::hq_object(hq_metrics_of(run));
  if (const auto stick = detail::pilot_stick_of(run))
    j["pilot_stick"] = detail::pilot_stick_object(*stick, run);
  if (const auto a = assess_mte(run)) j["mte"] = detail::mte_object(*a);
  const env::Environment& environment = run.maneuver->solver.environment;
  if (!environment.is_calm_standard())
    j["environment"] = environment_object(environment, *run.maneuver->trajectory);
  return j.dump(2) + "\n";
}

void write_report(const std::string& path, const RunDescription& run) {
  std::ofstream out = open_for_writing(path);
  out << report_json(run);
  if (!out) throw std::runtime_error("error while writing '" + path + "'");
}

std::string summary_line(const RunDescription& run) {
  return inverse::summary_line(*run.result, run.maneuver->name, run.model_name,
                               run.cpu_seconds_total);
}

}  // namespace tss::io
