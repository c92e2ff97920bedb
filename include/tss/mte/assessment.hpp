#pragma once
// The MTE assessment of a flown run (docs/mte.md): each item of the task's performance
// standard measured on the verifying flight and rated desired / adequate / not met, with the
// basis of the value said (tracked by the inverse simulation, so met by construction up to
// the residual tracking error; flown and not constrained; or a parameter of the course), and
// whether the controls stayed within their limits, and where not, which, which limit, when.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "tss/core/state.hpp"
#include "tss/core/units.hpp"
#include "tss/inverse/options.hpp"
#include "tss/inverse/result.hpp"
#include "tss/mte/performance_standard.hpp"
#include "tss/trajectory/desired_trajectory.hpp"
#include "tss/trajectory/kind.hpp"

namespace tss::mte {

// Where an item's value comes from.
enum class Basis {
  kTracked,  // the inverse simulation prescribes it: met by construction, the value is the
             // residual tracking error of the flown flight
  kFlown,    // not constrained: judged on the flown flight
  kCourse,   // a parameter of the course (its lap time): met as the course was asked
};

inline const char* to_string(Basis b) {
  return b == Basis::kTracked ? "tracked" : b == Basis::kFlown ? "flown" : "course";
}

struct ItemAssessment {
  PerformanceItem item;
  double value = std::numeric_limits<double>::quiet_NaN();  // SI, NaN: not measurable
  Rating rating = Rating::kNotMet;
  Basis basis = Basis::kFlown;
};

// The first limit the controls reached, if any.
struct LimitReached {
  bool reached = false;
  int control = -1;  // core::ControlIndex
  inverse::LimitKind kind = inverse::LimitKind::kPosition;
  double time_s = std::numeric_limits<double>::quiet_NaN();
};

struct MteAssessment {
  std::string mte, aircraft_class, standard, standard_file;
  bool has_standard = false;  // the standard has an entry for this MTE and class
  std::vector<ItemAssessment> items;
  bool flown_to_end = false;  // the run converged and was flown over the whole course
  LimitReached limit;         // within position and rate limits unless reached
  bool feasible() const { return flown_to_end && !limit.reached; }
  // The worst rating of the items (desired when there are none); a flight that did not reach
  // the end of the course has not flown the task: not met, whatever its items say.
  Rating overall() const {
    if (!flown_to_end) return Rating::kNotMet;
    Rating worst = Rating::kDesired;
    for (const auto& i : items) worst = std::max(worst, i.rating);
    return worst;
  }
  // The worst rating of the tracked items (desired when there are none): what the inverse
  // simulation prescribes comes out desired unless the flown flight left the course.
  Rating tracked() const {
    Rating worst = Rating::kDesired;
    for (const auto& i : items)
      if (i.basis == Basis::kTracked) worst = std::max(worst, i.rating);
    return worst;
  }
  // Flown to the end within every limit and within the adequate band of every tracked item:
  // the agility boundary's test (a flight that held its limits by leaving the course does not
  // count as flying it).
  bool flies_course() const { return feasible() && tracked() != Rating::kNotMet; }
};

// What the assessment needs of the run besides the standard.
struct AssessedRun {
  const inverse::InverseResult* result = nullptr;
  const trajectory::DesiredTrajectory* course = nullptr;
  const inverse::Constraint* constraint = nullptr;  // the heading the course asks, if it does
  trajectory::CourseTiming timing;
};

namespace detail {

inline double horizontal_error(const core::State& x, const trajectory::TrajectoryPoint& p) {
  return (core::position_I(x).head<2>() - p.position.head<2>()).norm();
}

inline bool heading_is_set(const AssessedRun& run) {
  return run.constraint->kind == inverse::ExtraCondition::kHeading;
}

// The heading the course asks at time t (rad): its own, or the initial heading where the
// course leaves the heading free.
inline double course_heading(const AssessedRun& run, double t_s) {
  return heading_is_set(run) ? run.constraint->target_rad(t_s)
                             : run.result->flown.state.front()(core::kPsi);
}

// psi at sample k minus psi_ref (rad, wrapped to +-pi).
inline double heading_error(const AssessedRun& run, std::size_t k, double psi_ref) {
  return std::remainder(run.result->flown.state[k](core::kPsi) - psi_ref, 2.0 * std::numbers::pi);
}
inline double heading_error(const AssessedRun& run, std::size_t k) {
  return heading_error(run, k, course_heading(run, run.result->flown.time_s[k]));
}

// The first time from which on the flight stays inside `inside`, minus `from_s`; NaN if it
// never settles before the end of the flight.
template <typename Inside>
double time_to_settle(const AssessedRun& run, double from_s, Inside inside) {
  const auto& f = run.result->flown;
  double settled = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (!inside(k))
      settled = std::numeric_limits<double>::quiet_NaN();
    else if (std::isnan(settled))
      settled = f.time_s[k];
  }
  if (std::isnan(settled)) return settled;
  return std::max(0.0, settled - from_s);
}

inline double desired_bound(const TaskStandard& task, const std::string& item, double fallback) {
  for (const auto& i : task.items) {
    if (i.item == item) return i.desired;
  }
  return fallback;
}

// The value of one item on the flown flight, and its basis.
inline ItemAssessment measure(const PerformanceItem& item, const TaskStandard& task,
                              const AssessedRun& run) {
  const auto& f = run.result->flown;
  const auto& T = run.timing;
  ItemAssessment a;
  a.item = item;
  double worst = 0.0;
  const auto over_run = [&](auto&& deviation) {
    for (std::size_t k = 0; k < f.size(); ++k) worst = std::max(worst, std::abs(deviation(k)));
    return worst;
  };
  const auto course_at = [&](std::size_t k) { return run.course->at(f.time_s[k]); };
  const std::string& n = item.item;
  if (n == "horizontal_position" || n == "track") {
    a.basis = Basis::kTracked;
    a.value = over_run([&](std::size_t k) { return horizontal_error(f.state[k], course_at(k)); });
  } else if (n == "altitude") {
    a.basis = Basis::kTracked;
    a.value = over_run(
        [&](std::size_t k) { return core::position_I(f.state[k])(2) - course_at(k).position(2); });
  } else if (n == "heading") {
    a.basis = heading_is_set(run) ? Basis::kTracked : Basis::kFlown;
    a.value = over_run([&](std::size_t k) { return heading_error(run, k); });
  } else if (n == "final_heading") {
    a.basis = heading_is_set(run) ? Basis::kTracked : Basis::kFlown;
    a.value = over_run(
        [&](std::size_t k) { return f.time_s[k] >= T.task_end_s ? heading_error(run, k) : 0.0; });
  } else if (n == "distance_from_circle") {
    a.basis = Basis::kTracked;
    const Eigen::Vector2d centre(T.circle_north_m, T.circle_east_m);
    a.value = over_run([&](std::size_t k) {
      return (core::position_I(f.state[k]).head<2>() - centre).norm() - T.circle_radius_m;
    });
  } else if (n == "lap_time" || n == "completion_time") {
    a.basis = Basis::kCourse;
    a.value = T.task_end_s - T.task_start_s;
  } else if (n == "airspeed") {
    a.basis = Basis::kFlown;  // still air: the ground speed the course asks, as flown
    double slowest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < f.size(); ++k) {
      if (f.time_s[k] >= T.task_start_s && f.time_s[k] <= T.task_end_s)
        slowest = std::min(slowest, core::velocity_I(f.state[k]).norm());
    }
    a.value = std::isfinite(slowest) ? slowest : std::numeric_limits<double>::quiet_NaN();
  } else if (n == "time_to_stable_hover") {
    a.basis = Basis::kFlown;
    // Stable: within the task's own desired position, altitude and heading bands of the
    // course's final hover (3 ft, 3 ft, 5 deg where the standard gives none) from then on.
    const double pos = desired_bound(task, "horizontal_position", core::feet_to_m(3));
    const double alt = desired_bound(task, "altitude", core::feet_to_m(3));
    const double hdg = std::min(desired_bound(task, "heading", core::deg_to_rad(5)),
                                desired_bound(task, "final_heading", core::deg_to_rad(5)));
    const double t_end = run.course->duration_s();
    const auto end = run.course->at(t_end);
    const double psi_end = course_heading(run, t_end);
    a.value = time_to_settle(run, T.stable_hover_from_s, [&](std::size_t k) {
      const double dz = core::position_I(f.state[k])(2) - end.position(2);
      return horizontal_error(f.state[k], end) <= pos && std::abs(dz) <= alt &&
             std::abs(heading_error(run, k, psi_end)) <= hdg && f.time_s[k] >= T.task_start_s;
    });
    // A flight that stopped early has not shown a stable hover.
    if (f.time_s.empty() || f.time_s.back() < run.course->duration_s() - 1e-9)
      a.value = std::numeric_limits<double>::quiet_NaN();
  }
  a.rating = rate(item, a.value);
  return a;
}

inline LimitReached first_limit(const inverse::InverseResult& r) {
  LimitReached l;
  if (r.failed_control >= 0) {
    l = {true, r.failed_control, r.failed_limit, r.failure_time_s};
  }
  for (const auto& s : r.saturations) {  // hold mode: every interval; the earliest counts
    if (!l.reached || s.start_s < l.time_s) l = {true, s.control, s.kind, s.start_s};
  }
  if (!l.reached && !r.metrics.within_limits) l.reached = true;  // found by the metrics only
  return l;
}

}  // namespace detail

inline MteAssessment assess(const std::string& mte, const std::string& aircraft_class,
                            const PerformanceStandard& standard, const AssessedRun& run) {
  MteAssessment out;
  out.mte = mte;
  out.aircraft_class = aircraft_class;
  out.standard = standard.name + (standard.environment.empty() ? "" : " " + standard.environment);
  out.standard_file = standard.file;
  const auto& r = *run.result;
  out.flown_to_end = r.ok();
  out.limit = detail::first_limit(r);
  const TaskStandard* task = standard.find(mte, aircraft_class);
  out.has_standard = task != nullptr;
  if (!task) return out;
  for (const auto& item : task->items) out.items.push_back(detail::measure(item, *task, run));
  return out;
}

}  // namespace tss::mte
