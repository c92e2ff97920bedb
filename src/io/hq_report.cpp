// The small-amplitude criteria as JSON (hq_report.hpp).
#include "tss/io/hq_report.hpp"

#include <nlohmann/json.hpp>
#include <optional>

#include "tss/analysis/linear_analysis.hpp"
#include "tss/core/units.hpp"
#include "tss/environment/air_field.hpp"
#include "tss/io/hq_levels_file.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/trim_report.hpp"
#include "hq_sweep.hpp"
#include "trim_air.hpp"
#include "tss/models/compiled_models.hpp"  // the trim analysis compiled once

namespace tss::io {

namespace {

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json axis_json(const hq::AxisCriteria& a) {
  const hq::Bandwidth& b = a.bandwidth;
  nlohmann::json j = {{"omega_bw_gain_rad_s", optional_json(b.omega_bw_gain_rad_s)},
                      {"omega_bw_phase_rad_s", optional_json(b.omega_bw_phase_rad_s)},
                      {"omega_bw_rad_s", optional_json(b.omega_bw_rad_s)},
                      {"omega_180_rad_s", optional_json(b.omega_180_rad_s)},
                      {"phase_delay_s", optional_json(b.phase_delay_s)},
                      {"gain_at_omega_180_dB", optional_json(b.gain_at_omega_180_dB)},
                      {"response", a.source},
                      {"control_sign", a.control_sign}};
  if (!b.undefined_because.empty()) j["undefined_because"] = b.undefined_because;
  return j;
}

nlohmann::json criteria_json(const hq::SmallAmplitudeCriteria& c,
                             const hq::SmallAmplitudeOptions& o) {
  nlohmann::json j;
  j["equivalent_delay_s"] = o.equivalent_delay_s;
  j["search_floor_rad_s"] = o.bandwidth.search_floor_rad_s;
  j["bandwidth"] = {{"roll", axis_json(c.roll)}, {"pitch", axis_json(c.pitch)},
                    {"yaw", axis_json(c.yaw)}};
  j["heave"] = {{"T_hdot_eq_s", c.heave.time_constant_s},
                {"tau_hdot_eq_s", c.heave.delay_s},
                {"K_hdot_mps_per_control_unit", c.heave.gain},
                {"fit_rms_error", c.heave.rms_error},
                {"response_rms", c.heave.rms_response},
                {"fit_duration_s", o.heave_fit_duration_s},
                {"response", c.heave_source}};
  if (!c.heave.note.empty()) j["heave"]["note"] = c.heave.note;
  j["coupling"] = {
      {"pitch_due_to_roll", optional_json(c.coupling.pitch_due_to_roll)},
      {"roll_due_to_pitch", optional_json(c.coupling.roll_due_to_pitch)},
      {"yaw_rate_per_collective_rad_s_per_control_unit",
       optional_json(c.coupling.yaw_rate_per_collective_rad_s_per_control_unit)},
      {"yaw_rate_time_s", o.yaw_due_to_collective_time_s}};
  if (!c.coupling.note.empty()) j["coupling"]["note"] = c.coupling.note;
  return j;
}

// Each chart's Level for the values it judges: per axis (and heave) a list over the charts.
nlohmann::json levels_json(const hq::SmallAmplitudeCriteria& c, const LevelCharts& charts,
                           double search_floor_rad_s) {
  nlohmann::json j;
  j["standard"] = charts.standard;
  j["boundaries"] = charts.path;
  j["note"] = "predicted from boundary lines as data, each with its confidence mark: not "
              "certification data (docs/hq.md)";
  for (const char* key : {"roll", "pitch", "yaw", "heave"}) j[key] = nlohmann::json::array();
  for (const hq::LevelChart& chart : charts.charts) {
    for (const std::string& axis : chart.axes) {
      std::optional<double> x, y;
      std::string bound_note;
      if (chart.criterion == "heave") {
        x = c.heave.time_constant_s;
        y = c.heave.delay_s;
      } else {
        const hq::AxisCriteria& a = axis == "roll" ? c.roll : axis == "pitch" ? c.pitch : c.yaw;
        x = a.bandwidth.omega_bw_rad_s;
        y = a.bandwidth.phase_delay_s;
        if (!x && a.bandwidth.phase_bandwidth_below_floor) {  // below the floor: at most it
          x = search_floor_rad_s;
          bound_note = "omega_bw below the search floor, placed at the floor (an upper bound)";
        }
      }
      const hq::PredictedLevel level = hq::predict_level(chart, x, y);
      nlohmann::json e = {{"criterion", chart.criterion},
                          {"mte_category", chart.mte_category},
                          {"level", level.level ? nlohmann::json(*level.level) : nlohmann::json(nullptr)},
                          {"mark", chart.mark},
                          {"source", chart.source}};
      const std::string note = level.note.empty() ? bound_note
                               : bound_note.empty() ? level.note
                                                    : bound_note + "; " + level.note;
      if (!note.empty()) e["note"] = note;
      j[axis].push_back(e);
    }
  }
  return j;
}

}  // namespace

JsonReport hq_report(const ModelSource& source, double speed_mps,
                     const hq::SmallAmplitudeOptions& options,
                     const env::Environment& environment,
                     const std::optional<hq::SweepOptions>& sweep,
                     const std::string& boundaries_file) {
  if (const char* problem = options.check()) throw std::invalid_argument(problem);
  if (sweep)
    if (const char* problem = sweep->check()) throw std::invalid_argument(problem);
  // Read first: a bad boundaries file is an input error before any work.
  LevelCharts charts = load_level_charts(
      boundaries_file.empty() ? default_level_charts_path() : boundaries_file);
  // The shipped file by its name in the repository, not this machine's path to it.
  if (boundaries_file.empty()) charts.path = "data/hq/ads33e_small_amplitude.yaml (shipped)";
  const AnyModel any = make_any_model(source, detail::table_speed_mps(speed_mps, environment));
  const std::optional<env::LocalAir> air =
      std::visit([&](const auto& m) { return detail::trim_air(m, environment); }, any);
  const model::TrimRequest request{.speed_mps = speed_mps, .air = air};
  nlohmann::json j;
  j["model"] = source.name();
  j["speed_mps"] = speed_mps;
  j["speed_kt"] = core::mps_to_knots(speed_mps);
  analysis::TrimAnalysis a;
  try {
    a = std::visit(
        [&](const auto& m) {
          return analysis::analyze_trim(m, request, inverse::ExtraCondition::kHeading);
        },
        any);
  } catch (const std::exception& failure) {  // a function model's own failure
    j["trim"] = {{"status", std::string(core::to_string(core::SolverStatus::kAborted))},
                 {"message", failure.what()}};
    return {j.dump(2), false};
  }
  j["trim"] = {{"status", std::string(core::to_string(a.trim.status))},
               {"residual", a.trim.residual_norm},
               {"phi_deg", core::rad_to_deg(a.trim.state(core::kPhi))},
               {"theta_deg", core::rad_to_deg(a.trim.state(core::kTheta))}};
  const hq::SmallAmplitudeCriteria criteria = hq::small_amplitude_criteria(a.A, a.B, options);
  j.update(criteria_json(criteria, options));
  j["levels"] = levels_json(criteria, charts, options.bandwidth.search_floor_rad_s);
  if (sweep) {
    try {
      j["sweep"] = detail::sweep_comparison(any, request, a.A, a.B, *sweep);
    } catch (const std::exception& failure) {  // a function model's own failure
      j["sweep"] = {{"message", failure.what()}};
    }
  }
  return {j.dump(2), a.trim.status == core::SolverStatus::kConverged};
}

JsonReport hq_report(const std::string& model_name_or_file, double speed_mps,
                     const hq::SmallAmplitudeOptions& options,
                     const env::Environment& environment,
                     const std::optional<hq::SweepOptions>& sweep,
                     const std::string& boundaries_file) {
  return hq_report(load_named_model(model_name_or_file), speed_mps, options, environment, sweep,
                   boundaries_file);
}

}  // namespace tss::io
