// Property-based tests over maneuver files: a generator with a fixed seed writes random but
// well-formed files (the four built-in trajectory kinds, each parameter present or left to
// its default, values across and beyond their valid ranges: zero, negative, huge, tiny,
// non-finite; the three helicopters, linear and nonlinear; every method and scheme; both
// integrators), reads each
// through the I/O layer and flies it through the library entry point. Properties:
//  - nothing throws but io::InputError, and an InputError names this file, a line that
//    exists in it, and a field of the file or its section;
//  - a run that is ok has finite states, controls within their limits and end time = the
//    maneuver's duration; a run that is not ok says why, and its flight ends at or before
//    the failure it states;
//  - every case's work is bounded: its derivative evaluations within a set-up allowance plus
//    the method's known cost per simulated second (work_of; never a wall-clock time, which
//    depends on the machine).
// The suite's cost is planned by the generator, which draws the solver first: an hour of
// flight (the longest valid duration) only on the linear models in stop mode with RK4, and a
// short stated duration for LO and the integration method held on a nonlinear model (the
// expensive pairs). TSS_PROPERTY_PROFILE=1 prints each case's work and CPU time.
// A failing case is shrunk (keys dropped one at a time while it still fails) and printed as
// the smallest maneuver file that fails, ready to paste into a regression test.
// TSS_PROPERTY_CASES sets the number of cases (default 1000; the asan pass runs fewer).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixtures.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/maneuver_file.hpp"
#include "tss/io/solve_maneuver.hpp"
#include "tss/models/compiled_models.hpp"
#include "tss/trajectory/builtin_kinds.hpp"

namespace {

using namespace tss;

// A maneuver file as sections of "key: value" lines, so that it can be shrunk key by key.
struct Entry {
  std::string section;  // "model", "trajectory", "constraint", "solver"
  std::string key;
  std::string value;
};

std::string text_of(const std::vector<Entry>& entries) {
  std::ostringstream out;
  for (const char* section : {"model", "trajectory", "constraint", "solver"}) {
    bool opened = false;
    for (const auto& e : entries) {
      if (e.section != section) continue;
      if (!opened) out << section << ":\n";
      opened = true;
      out << "  " << e.key << ": " << e.value << "\n";
    }
  }
  return out.str();
}

class Generator {
 public:
  explicit Generator(unsigned seed) : rng_(seed) {}

  // The solver is drawn first, so that the maneuver can be sized for its cost: the suite's
  // cost is planned (see kLongValidDurationS and CappedDuration below), not left to chance.
  std::vector<Entry> maneuver() {
    std::vector<Entry> solver;
    const std::string method = pick({"tss", "tss", "lo", "integration"});
    solver.push_back({"solver", "method", method});
    if (chance(0.3)) solver.push_back({"solver", "drift_correction", pick({"true", "false"})});
    const bool cvode = chance(0.1) && pick({"rk4", "cvode"}) == std::string("cvode");
    if (cvode || chance(0.05)) solver.push_back({"solver", "integrator", cvode ? "cvode" : "rk4"});
    if (chance(0.15))
      solver.push_back({"solver", "slow_step", pick({"0.125", "0.25", "0.5", "0.3"})});
    if (chance(0.1)) solver.push_back({"solver", "lo_delay", pick({"0.25", "0.5", "0.3", "0"})});
    if (chance(0.1)) solver.push_back({"solver", "jacobian_update", pick({"carried", "fresh"})});
    const std::string saturation =
        chance(0.3) ? pick({"stop", "hold", "hold", "clamp"}) : std::string("stop");
    if (saturation != "stop" || chance(0.05))
      solver.push_back({"solver", "saturation", saturation});
    const bool hold = saturation == "hold";

    std::vector<Entry> e;
    // The linear tables twice as often as the nonlinear models (whose solves cost 14 times more).
    e.push_back({"model", "builtin",
                 pick({"bo105", "lynx", "puma", "bo105", "lynx", "puma", "bo105_nonlinear",
                       "lynx_nonlinear", "puma_nonlinear"})});
    const bool nonlinear = e.back().value.find("nonlinear") != std::string::npos;
    if (chance(0.2)) e.push_back({"model", "trim_speed", number(0.0, 60.0)});
    // An hour of flight (the longest valid duration) only where it costs under a second of CPU:
    // the linear models in stop mode with RK4 (CVODE costs 30 times more; hold mode 10-50).
    const bool long_allowed = !nonlinear && !cvode && !hold;
    // LO and the integration method held at the limits on a nonlinear model cost up to 0.9 s
    // of CPU per simulated second (measured: 40 times the rest): their maneuvers always state
    // a short duration, so that kinds with a `duration` key are drawn.
    const bool capped = nonlinear && hold && method != "tss";
    const auto& kinds = trajectory::builtin_kinds();
    const trajectory::TrajectoryKind& kind =
        capped ? *trajectory::find_builtin_kind("side_step")
               : kinds[std::uniform_int_distribution<std::size_t>(0, kinds.size() - 1)(rng_)];
    e.push_back({"trajectory", "kind", kind.name});
    for (const auto& p : kind.parameters) {  // words: a valid one, or one that is not
      if (p.choices.empty() || !chance(0.5)) continue;
      std::vector<std::string> words = p.choices;
      words.push_back("up");
      e.push_back({"trajectory", p.key,
                   words[std::uniform_int_distribution<std::size_t>(0, words.size() - 1)(rng_)]});
    }
    if (capped) {  // a side-step of at most 7 s whose parts fit (so that it is flown)
      const double start = uniform(0.0, 1.0), step = uniform(2.0, 4.0);
      e.push_back({"trajectory", "start", text_of(start)});
      e.push_back({"trajectory", "step_duration", text_of(step)});
      e.push_back({"trajectory", "duration", text_of(start + step + uniform(0.0, 2.0))});
    }
    for (const auto& p : kind.parameters) {  // numbers, mostly from each one's typical span
      if (!p.choices.empty()) continue;
      const bool set_above = capped && p.key != "distance" && p.key != "altitude";
      if (!set_above && chance(0.5))
        e.push_back({"trajectory", p.key, number(p.typical_min, p.typical_max, long_allowed)});
    }
    if (chance(0.3)) {
      e.push_back({"constraint", chance(0.5) ? "sideslip_deg" : "heading_deg", number(-10, 10)});
    }
    e.insert(e.end(), solver.begin(), solver.end());
    return e;
  }

 private:
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  static std::string text_of(double value) {
    std::ostringstream s;
    s << value;
    return s.str();
  }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  std::string pick(std::initializer_list<const char*> options) {
    std::uniform_int_distribution<std::size_t> d(0, options.size() - 1);
    return *(options.begin() + d(rng_));
  }
  // Mostly inside [lo, hi]; sometimes zero, negative, huge, tiny or non-finite, or (where the
  // run is cheap) 3600, the longest valid duration: an hour of flight.
  std::string number(double lo, double hi, bool long_allowed = false) {
    const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng_);
    if (u < 0.70) {
      std::ostringstream s;
      s << std::uniform_real_distribution<double>(lo, hi)(rng_);
      return s.str();
    }
    const std::string special =
        pick({"0", "-1", "-50", "1e6", "1e12", "1e-9", ".nan", ".inf", "-.inf", "3600"});
    return special == "3600" && !long_allowed ? "1e6" : special;
  }
  std::mt19937 rng_;
};

struct Verdict {
  bool holds = true;
  std::string why;
  enum class Outcome { kRejected, kFlownOk, kFlownNotOk } outcome = Outcome::kRejected;
  std::vector<std::string> classes;  // what was flown (method, model kind, ...): coverage
};

// The classes of flown cases the generator must reach: every method on the linear and the
// nonlinear models, in stop and in hold mode, the paper's scheme and CVODE.
std::vector<std::string> classes_of(const io::Maneuver& m) {
  const std::string method = inverse::to_string(m.solver.method);
  const std::string kind = m.model.as<io::HelisimFile>() ? "nonlinear" : "linear";
  const std::string mode =
      m.solver.tss.saturation == inverse::SaturationMode::kHold ? "hold" : "stop";
  std::vector<std::string> c = {method + " " + kind + " " + mode};
  if (m.solver.method == inverse::Method::kTss && !m.solver.tss.drift_correction)
    c.push_back("tss paper scheme");
  if (m.solver.tss.verification_integrator == sim::Integrator::kCvode) c.push_back("cvode");
  return c;
}

bool names_a_field_of(const std::string& message, const std::string& text) {
  // "section.key..." with the key or the section present in the file, or a message about
  // the file's own structure.
  for (const char* section : {"model", "trajectory", "constraint", "solver"}) {
    const std::string prefix = std::string(section) + ".";
    if (message.rfind(prefix, 0) == 0 || message.rfind(std::string(section) + ":", 0) == 0) {
      std::string key = message.substr(prefix.size());
      key = key.substr(0, key.find_first_of(" :(.["));
      return text.find(section) != std::string::npos &&
             (key.empty() || text.find(key) != std::string::npos ||
              text.find(std::string(section) + ":") != std::string::npos);
    }
  }
  return message.find("missing required field") != std::string::npos ||
         message.find("unknown key") != std::string::npos;
}

// The work a run may take, counted in derivative evaluations (never a wall-clock time, which
// depends on the machine): a set-up allowance (the trim and the first interval's attempts,
// measured at most 14 256 for a run that fails at once) plus a rate in forward simulations (one
// RK4 flight of the maneuver: 4 evaluations per integration step) per simulated second. The
// methods' known costs (docs, Benchmarks): TSS 3.5-5 on the paper's maneuvers, 13 with fresh
// Jacobians; LO 20-22 at its default look-ahead, which sets its cost (delta_tau / delta_t
// integrations of a step per Newton iteration); the integration method about 8. The generator's
// odd settings cost more, and hold mode more again (the box-constrained Gauss-Newton iterates
// up to its limit, 30 iterations, in every step whose demand is beyond the box: the dearest
// case, the integration method held on the nonlinear Lynx, took 344 forward simulations per
// simulated second). Measured over the 1000 cases, the largest share of its cap a case used
// (`TSS_PROPERTY_PROFILE=1`): TSS 0.33 in stop mode, 0.19 in hold; LO 0.14 and 0.18;
// integration 0.41 and 0.58. The caps catch a solver that loops without bound; a change that
// makes a method several times dearer fails here and must say why.
constexpr double kSetUpEvaluations = 50000.0;
constexpr double kTssRateCap = 60.0;
constexpr double kStepRateCap = 25.0;  // LO and integration, per look-ahead step
constexpr double kHoldFactor = 20.0;   // hold mode: every cap times this

struct Work {
  double evaluations = 0.0;
  double cap = 0.0;
};

Work work_of(const io::Maneuver& m, const inverse::InverseResult& r) {
  const double evaluations_per_forward_second = 4.0 / m.solver.tss.integration_step_s;
  const double look_ahead_steps =  // the integration method looks one step ahead
      m.solver.method == inverse::Method::kLo
          ? std::max(1.0, m.solver.lo_delay_s / m.solver.tss.fast_step_s())
          : 1.0;
  double rate =
      m.solver.method == inverse::Method::kTss ? kTssRateCap : kStepRateCap * look_ahead_steps;
  if (m.solver.tss.saturation == inverse::SaturationMode::kHold) rate *= kHoldFactor;
  return {static_cast<double>(r.stats.rhs_total()),
          kSetUpEvaluations + rate * evaluations_per_forward_second * r.end_time_s};
}

Verdict check(const std::vector<Entry>& entries) {
  const std::string text = text_of(entries);
  const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  Verdict v;
  auto fail = [&](const std::string& why) {
    v.holds = false;
    v.why = why;
    return v;
  };
  io::Maneuver m;
  try {
    m = io::parse_maneuver(text, "case.yaml", ".");
  } catch (const io::InputError& e) {
    if (e.file() != "case.yaml") return fail("error names file '" + e.file() + "'");
    if (e.line() < 1 || e.line() > lines)
      return fail("error at line " + std::to_string(e.line()) + " of " + std::to_string(lines));
    if (!names_a_field_of(e.message(), text)) return fail("error names no field: " + e.message());
    return v;
  } catch (const std::exception& e) {
    return fail(std::string("parsing threw ") + e.what());
  }
  inverse::InverseResult r;
  std::string model_name;
  try {
    io::FlownManeuver flown = io::solve_maneuver(m);
    r = std::move(flown.result);
    model_name = flown.model_name;
  } catch (const std::exception& e) {
    return fail(std::string("solve threw ") + e.what());
  }
  const Work work = work_of(m, r);
  if (std::getenv("TSS_PROPERTY_PROFILE")) {  // the cost of each case, to plan the suite's
    std::printf("work %s %s%s: %.1f s flown, %.0f evaluations (cap %.0f), %.3f s CPU\n",
                inverse::to_string(m.solver.method), model_name.c_str(),
                m.solver.tss.saturation == inverse::SaturationMode::kHold ? " hold" : "",
                r.end_time_s, work.evaluations, work.cap, r.stats.cpu_total());
  }
  if (work.evaluations > work.cap)
    return fail("work: " + std::to_string(work.evaluations) + " derivative evaluations, cap " +
                std::to_string(work.cap));
  const double T = m.trajectory->duration_s();
  if (r.ok()) {
    for (const auto& x : r.flown.state)
      if (!x.allFinite()) return fail("ok run with a non-finite state");
    if (!r.metrics.within_limits) return fail("ok run with a control outside its limits");
    if (std::abs(r.end_time_s - std::floor(T / m.solver.tss.slow_step_s + 1e-9) *
                                    m.solver.tss.slow_step_s) > 0.5 &&
        std::abs(r.end_time_s - T) > 0.5)
      return fail("ok run ends at " + std::to_string(r.end_time_s) + " of " + std::to_string(T));
    if (!std::isfinite(r.metrics.max_position_error_m)) return fail("ok run, non-finite error");
    v.outcome = Verdict::Outcome::kFlownOk;
    v.classes = classes_of(m);
  } else {
    v.outcome = Verdict::Outcome::kFlownNotOk;
    v.classes = classes_of(m);
    if (r.message.empty()) return fail("not ok without a message");
    if (!r.flown.time_s.empty() && std::isfinite(r.failure_time_s) &&
        r.flown.time_s.back() > r.failure_time_s + 1e-9)
      return fail("flight goes past the failure time");
  }
  return v;
}

// Drops entries one at a time (never the trajectory kind) while `fails` still holds.
template <typename Fails>
std::vector<Entry> shrink(std::vector<Entry> entries, Fails&& fails) {
  for (bool smaller = true; smaller;) {
    smaller = false;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      if (entries[i].key == "kind") continue;
      std::vector<Entry> candidate = entries;
      candidate.erase(candidate.begin() + static_cast<std::ptrdiff_t>(i));
      if (fails(candidate)) {
        entries = candidate;
        smaller = true;
        break;
      }
    }
  }
  return entries;
}

// The same file through the command: exit 0, 2 or 3 as the library said; exit 2 with
// `error: case.yaml:LINE:`; exit 0 and 3 with a CSV of finite numbers (the documented `nan`
// columns of lo and integration aside) up to the end or failure time the report states, and
// a report whose error figures are the CSV's.
Verdict check_command(const std::vector<Entry>& entries, const Verdict& library, int index) {
  namespace fs = std::filesystem;
  Verdict v;
  auto fail = [&](const std::string& why) {
    v.holds = false;
    v.why = why;
    return v;
  };
  const fs::path dir = fs::temp_directory_path() / ("tss_property_" + std::to_string(index));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "case.yaml") << text_of(entries);
  const auto r = tss_test::run("'" + (dir / "case.yaml").string() + "' -o out.csv --report r.json",
                               "property_" + std::to_string(index));
  const int expected = library.outcome == Verdict::Outcome::kRejected  ? 2
                       : library.outcome == Verdict::Outcome::kFlownOk ? 0
                                                                       : 3;
  if (r.exit_code != expected) {
    return fail("command exit " + std::to_string(r.exit_code) + ", library says " +
                std::to_string(expected) + ": " + r.output);
  }
  if (expected == 2) {
    if (r.output.rfind("error: ", 0) != 0 || r.output.find("case.yaml:") == std::string::npos ||
        r.output.find("case.yaml:0:") != std::string::npos)
      return fail("exit 2 without error: FILE:LINE: " + r.output);
    return v;
  }
  if (!fs::exists(r.dir / "out.csv") || !fs::exists(r.dir / "r.json")) {
    // A failed trim writes nothing: it has no flight.
    if (r.output.find("initial trim failed") != std::string::npos) return v;
    return fail("no CSV or report: " + r.output);
  }
  const auto csv = tss_test::read_csv(r.dir / "out.csv");
  std::ifstream report_file(r.dir / "r.json");
  const auto report = nlohmann::json::parse(report_file);
  const bool lo = report["method"] != "tss";
  for (const auto& [name, column] : csv.columns) {
    const bool may_be_nan = lo && (name.find("_cmd_deg") != std::string::npos ||
                                   name.find("_bar") != std::string::npos);
    for (double value : column)
      if (!std::isfinite(value) && !may_be_nan) return fail("non-finite " + name + " in the CSV");
  }
  double max_error = 0.0;
  for (double e : csv["position_error_m"]) max_error = std::max(max_error, e);
  if (std::abs(max_error - report["max_position_error_m"].get<double>()) > 2e-6)
    return fail("report's max error is not the CSV's");
  if (std::abs(csv["t"].back() - report["end_time_s"].get<double>()) > 1e-6)
    return fail("CSV does not end at the report's end time");
  if (expected == 3 && report["failure_time_s"].is_number() &&
      csv["t"].back() > report["failure_time_s"].get<double>() + 1e-6)
    return fail("CSV goes past the failure time");
  for (const char* c : {"delta_A_frac", "delta_B_frac", "delta_P_frac"})
    for (double f : csv[c])
      if (std::abs(f) > 1.0 + 1e-6) return fail(std::string(c) + " outside -1..1");
  return v;
}

int case_count() {
  const char* env = std::getenv("TSS_PROPERTY_CASES");
  return env ? std::max(1, std::atoi(env)) : 1000;
}

}  // namespace

TEST(Properties, EveryGeneratedManeuverGetsAClearAnswer) {
  Generator generate(20261214);
  const int n = case_count();
  int count[3] = {0, 0, 0};          // rejected, flown ok, flown not ok
  std::map<std::string, int> flown;  // per class of classes_of
  for (int i = 0; i < n; ++i) {
    const std::vector<Entry> entries = generate.maneuver();
    const Verdict v = check(entries);
    if (!v.holds) {
      const auto minimal =
          shrink(entries, [](const std::vector<Entry>& e) { return !check(e).holds; });
      ADD_FAILURE() << "case " << i << ": " << v.why << "\nsmallest maneuver that fails ("
                    << check(minimal).why << "):\n"
                    << text_of(minimal);
      continue;
    }
    ++count[static_cast<int>(v.outcome)];
    for (const auto& c : v.classes) ++flown[c];
    // Every 20th case also through the command (a process each: the cost of a run is there).
    if (i % 20 == 0) {
      const Verdict c = check_command(entries, v, i);
      EXPECT_TRUE(c.holds) << "case " << i << " through the command: " << c.why << "\n"
                           << text_of(entries);
    }
  }
  // The generator reaches all three outcomes.
  EXPECT_GT(count[0], n / 20) << "rejected files";
  // (Drawn independently, start, part and duration often do not fit: the consistency checks
  // reject those, so fewer than a fifth of the files are flown.)
  EXPECT_GT(count[1], n / 10) << "files flown ok";
  EXPECT_GT(count[2], n / 50) << "files flown to a stated failure";
  std::printf("%d cases: %d rejected, %d flown ok, %d flown to a stated failure\n", n, count[0],
              count[1], count[2]);
  // ... and flies every method on both kinds of model in both modes, the paper's scheme and
  // CVODE (the full run; a few cases cannot reach them all).
  if (n >= 1000) {
    for (const char* method : {"tss", "lo", "integration"})
      for (const char* kind : {"linear", "nonlinear"})
        for (const char* mode : {"stop", "hold"}) {
          const std::string c = std::string(method) + " " + kind + " " + mode;
          EXPECT_GT(flown[c], 0) << "no case flew " << c;
        }
    EXPECT_GT(flown["tss paper scheme"], 0);
    EXPECT_GT(flown["cvode"], 0);
  }
  for (const auto& [c, k] : flown) std::printf("  flown %s: %d\n", c.c_str(), k);
}

// The shrinker finds the smallest failing file for a property that is known to fail: a
// stand-in property ("no hurdle-hop sets its height") that any file with a height breaks.
TEST(Properties, ShrinkingKeepsOnlyWhatTheFailureNeeds) {
  const std::vector<Entry> entries = {{"model", "builtin", "lynx"},
                                      {"trajectory", "kind", "hurdle_hop"},
                                      {"trajectory", "height", "1e12"},
                                      {"trajectory", "speed", "30"},
                                      {"solver", "method", "lo"}};
  // The real properties hold for this file (rejected, or flown, with a clear answer).
  EXPECT_TRUE(check(entries).holds) << check(entries).why;
  const auto kept = shrink(entries, [](const std::vector<Entry>& e) {
    return text_of(e).find("height") != std::string::npos;
  });
  EXPECT_EQ(text_of(kept), "trajectory:\n  kind: hurdle_hop\n  height: 1e12\n");
}
