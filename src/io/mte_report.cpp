#include "tss/io/mte_report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mte_json.hpp"
#include "tss/core/number_text.hpp"
#include "tss/core/units.hpp"

namespace tss::io {

namespace {

using detail::number_or_null;

using mte::in_unit;

const char* bound_word(mte::BoundKind b) {
  return b == mte::BoundKind::kWithin   ? "within"
         : b == mte::BoundKind::kAtMost ? "at_most"
                                        : "at_least";
}

const char* kAxisNames[3] = {"roll", "pitch", "yaw"};

nlohmann::json quickness_list(const std::vector<mte::Quickness>& list, bool attitude) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& q : list) {
    const double k = attitude ? core::kRadToDeg : 1.0;
    out.push_back({{"start_s", q.start_s},
                   {"end_s", q.end_s},
                   {attitude ? "change_deg" : "displacement_fraction", q.change * k},
                   {attitude ? "peak_rate_deg_s" : "peak_rate_fraction_per_s", q.peak_rate * k},
                   {"quickness_1_s", q.quickness_1_s()}});
  }
  return out;
}

}  // namespace

nlohmann::json detail::mte_object(const mte::MteAssessment& a) {
  nlohmann::json j;
  j["mte"] = a.mte;
  j["class"] = a.aircraft_class;
  j["standard"] = a.standard;
  j["standard_file"] = a.standard_file;
  j["has_standard"] = a.has_standard;
  nlohmann::json items = nlohmann::json::array();
  for (const auto& i : a.items) {
    items.push_back(
        {{"item", i.item.item},
         {"bound", bound_word(i.item.bound)},
         {"unit", i.item.unit},
         {"desired", in_unit(i.item.desired, i.item.unit)},
         {"adequate", i.item.adequate ? nlohmann::json(in_unit(*i.item.adequate, i.item.unit))
                                      : nlohmann::json(nullptr)},
         {"value", number_or_null(in_unit(i.value, i.item.unit))},
         {"rating", mte::to_string(i.rating)},
         {"basis", mte::to_string(i.basis)},
         {"mark", i.item.mark},
         {"source", i.item.source}});
  }
  j["items"] = items;
  j["overall"] = mte::to_string(a.overall());
  j["flown_to_end"] = a.flown_to_end;
  j["feasible"] = a.feasible();
  j["flies_course"] = a.flies_course();
  if (a.limit.reached && a.limit.control >= 0) {
    j["first_limit"] = {{"control", std::string(core::kControlNames[a.limit.control])},
                        {"limit", inverse::to_string(a.limit.kind)},
                        {"time_s", number_or_null(a.limit.time_s)}};
  } else {
    j["first_limit"] = a.limit.reached ? nlohmann::json("a limit (see saturation_intervals)")
                                       : nlohmann::json(nullptr);
  }
  return j;
}

nlohmann::json detail::hq_object(const mte::HqMetrics& m) {
  nlohmann::json j;
  nlohmann::json attitude, control, margins, rms;
  for (int a = 0; a < 3; ++a) attitude[kAxisNames[a]] = quickness_list(m.attitude[a], true);
  for (int i = 0; i < core::kControlSize; ++i) {
    const std::string name(core::kControlNames[i]);
    control[name] = quickness_list(m.control[i], false);
    margins[name] = {{"smallest_fraction", m.margin[i].smallest},
                     {"time_s", m.margin[i].time_s},
                     {"stop", m.margin[i].at_upper ? "upper" : "lower"},
                     {"meets_10_percent_rule", m.margin[i].meets_rule}};
    rms[name] = m.rms_rate[i];
  }
  j["attitude_quickness"] = attitude;
  j["control_quickness"] = control;
  j["control_margins"] = margins;
  j["rms_control_rate_fraction_per_s"] = rms;
  if (m.power) {
    // kW and kN m; null where the model has no such limit.
    auto extreme = [](const mte::Extreme& e, const char* key) {
      const bool known = std::isfinite(e.value);
      return nlohmann::json{{key, known ? nlohmann::json(e.value / 1000.0) : nlohmann::json()},
                            {"time_s", known ? nlohmann::json(e.time_s) : nlohmann::json()}};
    };
    const mte::PowerMetrics& p = *m.power;
    j["power"] = {{"peak_engine_power", extreme(p.peak_engine_power_W, "kW")},
                  {"peak_main_rotor_power", extreme(p.peak_main_rotor_power_W, "kW")},
                  {"peak_main_rotor_torque", extreme(p.peak_main_rotor_torque_Nm, "kNm")},
                  {"smallest_power_margin", extreme(p.smallest_power_margin_W, "kW")},
                  {"smallest_torque_margin", extreme(p.smallest_torque_margin_Nm, "kNm")}};
  }
  return j;
}

namespace {

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char s[48];
  std::snprintf(s, sizeof s, "%.*f", digits, v);
  return s;
}

}  // namespace

std::optional<mte::MteAssessment> assess_mte(const RunDescription& run) {
  const Maneuver& m = *run.maneuver;
  if (!m.mte) return std::nullopt;
  mte::AssessedRun a{run.result, m.trajectory.get(), &m.constraint, m.mte->timing()};
  return mte::assess(m.mte->mission_task(), m.mte->aircraft_class, m.mte->standard, a);
}

mte::HqMetrics hq_metrics_of(const RunDescription& run) {
  // Every control changes once per control step, but the two-timescale collective, a spline.
  const inverse::InverseResult& r = *run.result;
  mte::ControlSteps steps;
  steps.fill(r.fast_step_s);
  if (!r.controls_piecewise_constant) steps[core::kDeltaC] = 0.0;
  mte::HqMetrics m = mte::hq_metrics(r.flown, *run.limits, {}, steps);
  if (!run.result->power.empty())
    m.power = mte::power_metrics(run.result->flown.time_s, run.result->power);
  return m;
}

std::string mte_json(const mte::MteAssessment& a) { return detail::mte_object(a).dump(2); }
std::string hq_metrics_json(const mte::HqMetrics& m) { return detail::hq_object(m).dump(2); }

std::string mte_markdown(const RunDescription& run) {
  std::ostringstream out;
  const auto a = assess_mte(run);
  out << "## " << run.maneuver->name << " on " << run.model_name << "\n\n";
  if (!a) {
    out << "Not a mission task element (the ads33_* kinds are): no assessment.\n\n";
  } else {
    out << "MTE `" << a->mte << "`, class " << a->aircraft_class << ", against " << a->standard
        << " (" << std::filesystem::path(a->standard_file).filename().string() << ")\n\n";
    if (!a->has_standard) {
      out << "The standard has no entry for this MTE and class.\n\n";
    } else {
      out << "| item | value | desired | adequate | rating | basis | mark |\n"
          << "|---|---:|---:|---:|---|---|---|\n";
      for (const auto& i : a->items) {
        const std::string& u = i.item.unit;
        const std::string op = i.item.bound == mte::BoundKind::kWithin   ? "+-"
                               : i.item.bound == mte::BoundKind::kAtMost ? "<= "
                                                                         : ">= ";
        out << "| " << i.item.item << " | " << fixed(in_unit(i.value, u), 2) << " " << u << " | "
            << op << core::number_text(in_unit(i.item.desired, u)) << " | "
            << (i.item.adequate ? op + core::number_text(in_unit(*i.item.adequate, u)) : "-")
            << " | " << mte::to_string(i.rating) << " | " << mte::to_string(i.basis) << " | "
            << i.item.mark << " |\n";
      }
      out << "\nOverall: " << mte::to_string(a->overall()) << ".";
      if (!a->flown_to_end)
        out << " The flight did not reach the end of the course: the task was not flown.";
      if (a->tracked() == mte::Rating::kDesired)
        out << " Tracked items are met by construction; their value is the flown flight's "
               "residual tracking error.\n\n";
      else
        out << " Tracked items are prescribed by the course, but the flown flight left it: their "
               "value is its tracking error.\n\n";
    }
    if (a->flies_course()) {
      out << "Feasible: the controls stay within their position and rate limits.\n\n";
    } else if (a->feasible()) {
      out << "Not feasible: the controls stay within their limits, but the flight leaves the "
             "adequate band of a tracked item.\n\n";
    } else if (a->limit.reached && a->limit.control >= 0) {
      out << "Not feasible: " << core::kControlNames[a->limit.control] << " reaches its "
          << inverse::to_string(a->limit.kind) << " limit at t = " << fixed(a->limit.time_s, 2)
          << " s.\n\n";
    } else {
      out << "Not feasible: " << run.result->message << "\n\n";
    }
  }
  const mte::HqMetrics h = hq_metrics_of(run);
  out << "| control | smallest margin | at | 10 % rule | RMS rate (travel/s) | max quickness (1/s) "
         "|\n"
      << "|---|---:|---:|---|---:|---:|\n";
  for (int i = 0; i < core::kControlSize; ++i) {
    double q = 0.0;
    for (const auto& c : h.control[i]) q = std::max(q, c.quickness_1_s());
    out << "| " << core::kControlNames[i] << " | " << fixed(100 * h.margin[i].smallest, 1) << " % ("
        << (h.margin[i].at_upper ? "upper" : "lower") << ") | " << fixed(h.margin[i].time_s, 2)
        << " s | " << (h.margin[i].meets_rule ? "kept" : "not kept") << " | "
        << fixed(h.rms_rate[i], 4) << " | " << fixed(q, 2) << " |\n";
  }
  if (h.power) {
    const mte::PowerMetrics& p = *h.power;
    out << "\nPeak engine power " << fixed(p.peak_engine_power_W.value / 1000.0, 1)
        << " kW at t = " << fixed(p.peak_engine_power_W.time_s, 2) << " s (main-rotor torque peak "
        << fixed(p.peak_main_rotor_torque_Nm.value / 1000.0, 2) << " kN m); smallest power margin "
        << fixed(p.smallest_power_margin_W.value / 1000.0, 1) << " kW.\n";
  }
  out << "\n| axis | attitude changes | largest change (deg) | max quickness (1/s) |\n"
      << "|---|---:|---:|---:|\n";
  for (int ax = 0; ax < 3; ++ax) {
    double q = 0.0, largest = 0.0;
    for (const auto& c : h.attitude[ax]) {
      q = std::max(q, c.quickness_1_s());
      largest = std::max(largest, std::abs(c.change) * core::kRadToDeg);
    }
    out << "| " << kAxisNames[ax] << " | " << h.attitude[ax].size() << " | " << fixed(largest, 1)
        << " | " << fixed(q, 2) << " |\n";
  }
  return out.str();
}

}  // namespace tss::io
