// tss_inverse._core: the compiled part of the Python package. It parses and solves through
// the C++ library with the GIL released and hands the CSV, the report and the arrays to
// Python; everything else of the package is Python (python/tss_inverse).
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/unique_ptr.h>
#include <nanobind/stl/vector.h>

#include <chrono>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "interrupt.hpp"
#include "numpy_copy.hpp"
#include "python_model.hpp"
#include "run.hpp"
#include "tss/core/state.hpp"
#include "tss/environment/local_air.hpp"
#include "tss/inverse/summary.hpp"
#include "tss/io/agility.hpp"
#include "tss/io/hq_report.hpp"
#include "tss/io/input_error.hpp"
#include "tss/io/model_file.hpp"
#include "tss/io/response_type_file.hpp"
#include "tss/io/trim_report.hpp"
#include "tss/trajectory/builtin_kinds.hpp"

namespace nb = nanobind;
using tss::python::Run;

namespace {

using Matrix = nb::ndarray<nb::numpy, double, nb::ndim<2>>;

// A row-major rows x cols numpy array that owns `values`.
Matrix to_numpy(std::vector<double> values, std::size_t rows, std::size_t cols) {
  auto* owned = new std::vector<double>(std::move(values));
  nb::capsule owner(owned, [](void* p) noexcept { delete static_cast<std::vector<double>*>(p); });
  return Matrix(owned->data(), {rows, cols}, owner);
}

std::vector<tss::io::Override> to_overrides(
    const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::vector<tss::io::Override> overrides;
  for (const auto& [key, value] : pairs) overrides.push_back({key, value});
  return overrides;
}

// Runs f, an input problem (io::InputError) becoming std::invalid_argument (Python's
// ValueError) with the command's words.
template <class F>
auto input_errors_as_value_errors(F&& f) {
  try {
    return f();
  } catch (const tss::io::InputError& e) {
    throw std::invalid_argument(std::string("error: ") + e.what());
  }
}

// Runs f(source) on a Python model (python_model.hpp): the source is built with the GIL held
// (it reads the adapter), f runs without it (the model's calls take it back). `source` is
// declared before `release`, so that it lets go of the Python callables with the GIL held.
template <class F>
auto with_python_model(const nb::object& model, F&& f) {
  const tss::io::ModelSource source = tss::python::python_model_source(model);
  nb::gil_scoped_release release;
  return f(source);
}

// A Python progress callable (or None) as the solver's progress hook, called with the GIL as
// (flown s, duration s); a stop raised in it stops the solve, anything else ends it aborted.
// The handle is borrowed: the caller's argument outlives the solve.
tss::inverse::ProgressCallback progress_hook(nb::handle progress) {
  if (progress.is_none()) return {};
  return [progress](double t_s, double duration_s) {
    nb::gil_scoped_acquire gil;
    try {
      progress(t_s, duration_s);
    } catch (const nb::python_error& e) {
      tss::python::rethrow_python_error(e, "progress(t_s, duration_s)");
    }
  };
}

std::unique_ptr<Run> solve(const std::string& text, const std::string& label,
                           const std::string& base_directory,
                           const std::vector<std::pair<std::string, std::string>>& overrides,
                           nb::handle progress) {
  return std::make_unique<Run>(tss::python::solve_maneuver(
      text, label, base_directory, to_overrides(overrides), nullptr, progress_hook(progress)));
}

// The agility boundary (io/agility.hpp) as JSON text; bad input is a ValueError as solve's.
std::string min_time_json(const std::string& text, const std::string& label,
                          const std::string& base_directory,
                          const std::vector<std::pair<std::string, std::string>>& overrides,
                          double relative_tolerance, double max_factor) {
  tss::io::AgilityOptions options;
  options.relative_tolerance = relative_tolerance;
  options.max_factor = max_factor;
  return input_errors_as_value_errors([&] {
    return tss::io::agility_json(tss::io::find_agility_boundary(text, label, base_directory,
                                                                to_overrides(overrides), options));
  });
}

// The same with a Python model flown instead of the file's (python_model.hpp).
std::string min_time_json_with_model(
    const std::string& text, const std::string& label, const std::string& base_directory,
    const std::vector<std::pair<std::string, std::string>>& overrides, double relative_tolerance,
    double max_factor, const nb::object& model) {
  tss::io::AgilityOptions options;
  options.relative_tolerance = relative_tolerance;
  options.max_factor = max_factor;
  return with_python_model(model, [&](const tss::io::ModelSource& source) {
    return input_errors_as_value_errors([&] {
      return tss::io::agility_json(tss::io::find_agility_boundary(
          text, label, base_directory, to_overrides(overrides), options, &source));
    });
  });
}

// The C++ path of solve() timed in C++ alone, n times: the reference of the overhead benchmark.
double cpp_solve_seconds(const std::string& text, const std::string& label,
                         const std::string& base_directory, int repetitions) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repetitions; ++i)
    tss::python::solve_maneuver(text, label, base_directory, {});
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// trim() and analyze() of the package: the command's --json reports, from the library (no
// process). An input problem is std::invalid_argument with the command's words.
// environment_yaml: a document with an `environment:` section (the package writes it as JSON,
// which is YAML), or "" for calm ISA sea-level air.
tss::env::Environment environment_of(const std::string& environment_yaml) {
  if (environment_yaml.empty()) return {};
  return tss::io::parse_environment(environment_yaml, "environment");
}

std::pair<std::string, bool> trim_json(const std::string& model, double speed_mps, bool interpolate,
                                       const std::string& environment_yaml) {
  return input_errors_as_value_errors([&] {
    const auto selection = interpolate ? tss::model::ConditionSelection::kInterpolate
                                       : tss::model::ConditionSelection::kNearest;
    const auto report = tss::io::trim_report(tss::io::load_named_model(model), speed_mps, selection,
                                             environment_of(environment_yaml));
    return std::pair{report.json, report.converged};
  });
}

std::pair<std::string, bool> analysis_json(const std::string& target, double speed_mps,
                                           bool heading, const std::string& environment_yaml) {
  return input_errors_as_value_errors([&] {
    const auto report =
        tss::io::analysis_report(target, speed_mps, heading, environment_of(environment_yaml));
    return std::pair{report.json, report.converged};
  });
}

// The same with a Python model (with_python_model above).
std::unique_ptr<Run> solve_with_model(
    const std::string& text, const std::string& label, const std::string& base_directory,
    const std::vector<std::pair<std::string, std::string>>& overrides, const nb::object& model,
    nb::handle progress) {
  return with_python_model(model, [&](const tss::io::ModelSource& source) {
    return std::make_unique<Run>(tss::python::solve_maneuver(
        text, label, base_directory, to_overrides(overrides), &source, progress_hook(progress)));
  });
}

void check_with_model(const std::string& text, const std::string& label,
                      const std::string& base_directory,
                      const std::vector<std::pair<std::string, std::string>>& overrides,
                      const nb::object& model) {
  with_python_model(model, [&](const tss::io::ModelSource& source) {
    tss::python::parse_or_throw(text, label, base_directory, to_overrides(overrides), &source);
  });
}

std::pair<std::string, bool> trim_json_with_model(const nb::object& model, double speed_mps,
                                                  const std::string& environment_yaml) {
  return with_python_model(model, [&](const tss::io::ModelSource& source) {
    return input_errors_as_value_errors([&] {
      const auto report =
          tss::io::trim_report(source, speed_mps, {}, environment_of(environment_yaml));
      return std::pair{report.json, report.converged};
    });
  });
}

std::pair<std::string, bool> analysis_json_with_model(const nb::object& model, double speed_mps,
                                                      bool heading,
                                                      const std::string& environment_yaml) {
  return with_python_model(model, [&](const tss::io::ModelSource& source) {
    return input_errors_as_value_errors([&] {
      const auto report =
          tss::io::analysis_report(source, speed_mps, heading, environment_of(environment_yaml));
      return std::pair{report.json, report.converged};
    });
  });
}

// hq() of the package: `tss_inverse hq --json`. response_type_yaml: a document with a
// `response_type:` section ("" for the bare airframe); a negative delay or floor: the default
// (the section's delay, else 0; 0.01 rad/s).
tss::hq::SmallAmplitudeOptions hq_options(const std::string& response_type_yaml,
                                          double equivalent_delay_s, double search_floor_rad_s) {
  tss::hq::SmallAmplitudeOptions options;
  if (!response_type_yaml.empty()) {
    const auto section = tss::io::parse_response_type_section(response_type_yaml, "response_type");
    options.response_types = section.types;
    if (section.equivalent_delay_s) options.equivalent_delay_s = *section.equivalent_delay_s;
  }
  if (equivalent_delay_s >= 0.0) options.equivalent_delay_s = equivalent_delay_s;
  if (search_floor_rad_s > 0.0) options.bandwidth.search_floor_rad_s = search_floor_rad_s;
  return options;
}

// sweep_duration_s > 0: the frequency-sweep route too, a sweep of that length per control.
std::optional<tss::hq::SweepOptions> sweep_of(double sweep_duration_s) {
  if (!(sweep_duration_s > 0.0)) return std::nullopt;
  tss::hq::SweepOptions o;
  o.duration_s = sweep_duration_s;
  return o;
}

std::pair<std::string, bool> hq_json(const std::string& model, double speed_mps,
                                     const std::string& response_type_yaml,
                                     double equivalent_delay_s, double search_floor_rad_s,
                                     const std::string& environment_yaml,
                                     double sweep_duration_s, const std::string& boundaries) {
  return input_errors_as_value_errors([&] {
    const auto report = tss::io::hq_report(
        model, speed_mps, hq_options(response_type_yaml, equivalent_delay_s, search_floor_rad_s),
        environment_of(environment_yaml), sweep_of(sweep_duration_s), boundaries);
    return std::pair{report.json, report.converged};
  });
}

std::pair<std::string, bool> hq_json_with_model(const nb::object& model, double speed_mps,
                                                const std::string& response_type_yaml,
                                                double equivalent_delay_s,
                                                double search_floor_rad_s,
                                                const std::string& environment_yaml,
                                                double sweep_duration_s,
                                                const std::string& boundaries) {
  return with_python_model(model, [&](const tss::io::ModelSource& source) {
    return input_errors_as_value_errors([&] {
      const auto report = tss::io::hq_report(
          source, speed_mps, hq_options(response_type_yaml, equivalent_delay_s, search_floor_rad_s),
          environment_of(environment_yaml), sweep_of(sweep_duration_s), boundaries);
      return std::pair{report.json, report.converged};
    });
  });
}

// Seconds for `calls` derivatives of `any` at (x, u): the benchmark of a Python model's
// per-call overhead against the same model in C++ (python/bench/bench_python_model.py).
double derivative_seconds(const tss::io::AnyModel& any, const std::vector<double>& x,
                          const std::vector<double>& u, int calls) {
  return std::visit(
      [&](const auto& m) {
        using State = tss::model::StateOf<std::decay_t<decltype(m)>>;
        if (x.size() != static_cast<std::size_t>(State::RowsAtCompileTime) || u.size() != 4)
          throw std::invalid_argument("x: expected the model's state size, u: 4 controls");
        const State state = Eigen::Map<const State>(x.data());
        const tss::core::Control control = Eigen::Map<const tss::core::Control>(u.data());
        volatile double sink = 0.0;  // the calls are not optimized away
        const auto t0 = std::chrono::steady_clock::now();
        for (int k = 0; k < calls; ++k) sink = sink + m.derivative(state, control)(0);
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      },
      any);
}

// A Python model through the library's call path (the GIL taken, the arrays made, checked).
double python_derivative_seconds(const nb::object& model, const std::vector<double>& x,
                                 const std::vector<double>& u, int calls) {
  const tss::io::ModelSource source = tss::python::python_model_source(model);
  nb::gil_scoped_release release;
  return derivative_seconds(tss::io::make_any_model(source, 0.0), x, u, calls);
}

// A built-in model or model file in C++ alone (a table model about speed_mps).
double cpp_derivative_seconds(const std::string& model, double speed_mps,
                              const std::vector<double>& x, const std::vector<double>& u,
                              int calls) {
  return derivative_seconds(tss::io::make_any_model(tss::io::load_named_model(model), speed_mps), x,
                            u, calls);
}

nb::tuple table(const Run& run) {
  tss::io::RunTable t = tss::io::run_table(run.description());
  const std::size_t rows = t.rows(), cols = t.columns.size();
  return nb::make_tuple(t.columns, to_numpy(std::move(t.values), rows, cols));
}

Matrix states(const Run& run) {
  const auto& flown = run.result.flown;
  std::vector<double> values;
  values.reserve(flown.state.size() * tss::core::kStateSize);
  for (const auto& x : flown.state)
    for (int i = 0; i < tss::core::kStateSize; ++i) values.push_back(x(i));
  return to_numpy(std::move(values), flown.state.size(), tss::core::kStateSize);
}

Matrix model_states(const Run& run) {
  const auto& flown = run.result.flown;
  const std::size_t rows = flown.time_s.size(),
                    cols = static_cast<std::size_t>(flown.internal_size);
  std::vector<double> values;
  values.reserve(rows * cols);
  for (std::size_t k = 0; k < rows; ++k)
    for (std::size_t i = 0; i < cols; ++i) values.push_back(flown.internal(k, static_cast<int>(i)));
  return to_numpy(std::move(values), rows, cols);
}

std::string csv_text(const Run& run) {
  std::ostringstream out;
  tss::io::write_csv(out, tss::io::run_table(run.description()));
  return out.str();
}

// The registry of maneuver kinds (tss/trajectory/builtin_kinds.hpp) as plain Python data:
// one dict per kind, its parameters in the order the docs' table lists them.
nb::list trajectory_kinds() {
  nb::list kinds;
  for (const auto& k : tss::trajectory::builtin_kinds()) {
    nb::list parameters;
    for (const auto& p : k.parameters) {
      nb::dict d;
      d["key"] = p.key;
      d["unit"] = p.unit;
      if (p.choices.empty()) {
        d["default"] = p.default_value;
      } else {
        d["default"] = p.choices[static_cast<std::size_t>(p.default_value)];
      }
      d["valid"] = tss::trajectory::valid_text(p);
      nb::list choices;
      for (const auto& c : p.choices) choices.append(c);
      d["choices"] = nb::tuple(choices);
      d["description"] = p.description;
      d["typical"] = nb::make_tuple(p.typical_min, p.typical_max);
      parameters.append(d);
    }
    nb::dict kind;
    kind["name"] = k.name;
    kind["description"] = k.description;
    kind["parameters"] = parameters;
    kind["mission_task"] = k.mission_task;       // "" unless an ADS-33 course
    kind["sets_heading"] = bool(k.heading_rad);  // then a maneuver has no constraint section
    nb::list aggressiveness;
    for (const auto& key : k.aggressiveness_keys) aggressiveness.append(key);
    kind["aggressiveness"] = nb::tuple(aggressiveness);
    kinds.append(kind);
  }
  return kinds;
}

}  // namespace

NB_MODULE(_core, m) {
  m.doc() = "Compiled core of tss_inverse (use the tss_inverse package, not this module)";
  // A stopped solve (interrupt.hpp) raises the model's KeyboardInterrupt, SystemExit or
  // MemoryError again; one stopped by another thread's raises KeyboardInterrupt.
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const tss::python::SolveInterrupted& stop) {
      if (stop.cause) {
        try {
          std::rethrow_exception(stop.cause);
        } catch (nb::python_error& e) {
          e.restore();
          return;
        }
      }
      PyErr_SetString(PyExc_KeyboardInterrupt,
                      "the solve was stopped: another one was interrupted");
    }
  });
  m.def("request_interrupt", &tss::python::request_interrupt,
        "Stops every running solve at its next step or model call (solve_many's Ctrl-C).");
  m.def("clear_interrupt", &tss::python::clear_interrupt,
        "Lets solves run again once the stopped ones are done.");
  // The library's own names of the state and control entries (tss/core/state.hpp): the
  // package's STATE_NAMES and CONTROL_NAMES are these, never a copy.
  auto names = [](const auto& table) {
    nb::list list;
    for (const std::string_view name : table) list.append(nb::str(name.data(), name.size()));
    return nb::tuple(list);
  };
  m.attr("STATE_NAMES") = names(tss::core::kStateNames);
  m.attr("CONTROL_NAMES") = names(tss::core::kControlNames);
  m.def("trajectory_kinds", &trajectory_kinds,
        "The built-in maneuver kinds (the registry the YAML reader reads), as dicts.");
  m.def("set_data_directory", &tss::io::set_data_directory, nb::arg("directory"),
        "Where the shipped models are (the package's data/).");
  m.def("solve", &solve, nb::arg("text"), nb::arg("label"), nb::arg("base_directory"),
        nb::arg("overrides"), nb::arg("progress") = nb::none(),
        nb::call_guard<nb::gil_scoped_release>(),
        "Parse a maneuver (YAML text) with (key, YAML value) overrides and solve it.");
  m.def(
      "check",
      [](const std::string& text, const std::string& label, const std::string& base_directory,
         const std::vector<std::pair<std::string, std::string>>& overrides) {
        tss::python::parse_or_throw(text, label, base_directory, to_overrides(overrides));
      },
      nb::arg("text"), nb::arg("label"), nb::arg("base_directory"), nb::arg("overrides"),
      nb::call_guard<nb::gil_scoped_release>(),
      "Parse a maneuver with overrides without solving it (ValueError on bad input).");
  m.def("min_time_json", &min_time_json, nb::arg("text"), nb::arg("label"),
        nb::arg("base_directory"), nb::arg("overrides"), nb::arg("relative_tolerance"),
        nb::arg("max_factor"), nb::call_guard<nb::gil_scoped_release>(),
        "The agility boundary of an ADS-33 course as `tss_inverse mte --min-time --json`.");
  m.def("min_time_json_with_model", &min_time_json_with_model, nb::arg("text"), nb::arg("label"),
        nb::arg("base_directory"), nb::arg("overrides"), nb::arg("relative_tolerance"),
        nb::arg("max_factor"), nb::arg("model"),
        "min_time_json with a Python model flown instead of the file's.");
  m.def("trim_json", &trim_json, nb::arg("model"), nb::arg("speed_mps"), nb::arg("interpolate"),
        nb::arg("environment_yaml"), nb::call_guard<nb::gil_scoped_release>(),
        "The level-flight trim as `tss_inverse trim --json` prints it, and whether it converged");
  m.def("analysis_json", &analysis_json, nb::arg("model_or_maneuver"), nb::arg("speed_mps"),
        nb::arg("heading"), nb::arg("environment_yaml"), nb::call_guard<nb::gil_scoped_release>(),
        "Poles and zeros at trim as `tss_inverse analyze --json` prints them, and convergence");
  m.def("solve_with_model", &solve_with_model, nb::arg("text"), nb::arg("label"),
        nb::arg("base_directory"), nb::arg("overrides"), nb::arg("model"),
        nb::arg("progress") = nb::none(),
        "solve() flying a Python model (the package's checked adapter) instead of the file's.");
  m.def("check_with_model", &check_with_model, nb::arg("text"), nb::arg("label"),
        nb::arg("base_directory"), nb::arg("overrides"), nb::arg("model"),
        "check() with a Python model in place of the file's.");
  m.def("trim_json_with_model", &trim_json_with_model, nb::arg("model"), nb::arg("speed_mps"),
        nb::arg("environment_yaml"), "trim_json() of a Python model.");
  m.def("analysis_json_with_model", &analysis_json_with_model, nb::arg("model"),
        nb::arg("speed_mps"), nb::arg("heading"), nb::arg("environment_yaml"),
        "analysis_json() of a Python model.");
  m.def("hq_json", &hq_json, nb::arg("model"), nb::arg("speed_mps"),
        nb::arg("response_type_yaml"), nb::arg("equivalent_delay_s"),
        nb::arg("search_floor_rad_s"), nb::arg("environment_yaml"), nb::arg("sweep_duration_s"),
        nb::arg("boundaries"), nb::call_guard<nb::gil_scoped_release>(),
        "The small-amplitude criteria as `tss_inverse hq --json` prints them, and convergence");
  m.def("hq_json_with_model", &hq_json_with_model, nb::arg("model"), nb::arg("speed_mps"),
        nb::arg("response_type_yaml"), nb::arg("equivalent_delay_s"),
        nb::arg("search_floor_rad_s"), nb::arg("environment_yaml"), nb::arg("sweep_duration_s"),
        nb::arg("boundaries"), "hq_json() of a Python model.");
  m.def("python_derivative_seconds", &python_derivative_seconds, nb::arg("model"), nb::arg("x"),
        nb::arg("u"), nb::arg("calls"),
        "Seconds for `calls` derivatives of a Python model through the library's call path.");
  m.def("cpp_derivative_seconds", &cpp_derivative_seconds, nb::arg("model"), nb::arg("speed_mps"),
        nb::arg("x"), nb::arg("u"), nb::arg("calls"), nb::call_guard<nb::gil_scoped_release>(),
        "Seconds for `calls` derivatives of a built-in model in C++ alone.");
  m.def("cpp_solve_seconds", &cpp_solve_seconds, nb::arg("text"), nb::arg("label"),
        nb::arg("base_directory"), nb::arg("repetitions"), nb::call_guard<nb::gil_scoped_release>(),
        "Wall time of `repetitions` parses and solves in C++ alone (benchmark reference).");

  // The air a Python model's derivative(x, u, air) receives (environment/local_air.hpp).
  nb::class_<tss::env::LocalAir>(m, "Air",
                                 "The air at the aircraft, given to derivative(x, u, air).")
      .def_prop_ro("density_kgpm3", [](const tss::env::LocalAir& a) { return a.air.density_kgpm3; })
      .def_prop_ro("density_ratio", [](const tss::env::LocalAir& a) { return a.air.density_ratio; },
                   "rho / rho_0, rho_0 ISA's sea-level density")
      .def_prop_ro("temperature_K", [](const tss::env::LocalAir& a) { return a.air.temperature_K; })
      .def_prop_ro("pressure_Pa", [](const tss::env::LocalAir& a) { return a.air.pressure_Pa; })
      .def_prop_ro("speed_of_sound_mps",
                   [](const tss::env::LocalAir& a) { return a.air.speed_of_sound_mps; })
      .def_prop_ro("wind_ned_mps",
                   [](const tss::env::LocalAir& a) {
                     return tss::python::numpy_copy(a.wind_I_mps);
                   },
                   nb::rv_policy::move,  // a new array of its own, not a view into the Air
                   "the air's velocity over the ground at the c.g., north-east-down")
      .def_prop_ro("height_above_ground_m",
                   [](const tss::env::LocalAir& a) { return a.height_above_ground_m; },
                   "of the c.g. (inf without a ground)")
      .def_prop_ro("ground_effect", [](const tss::env::LocalAir& a) { return a.ground_effect; },
                   "whether the model may apply its ground effect")
      .def("__repr__", [](const tss::env::LocalAir& a) {
        std::ostringstream text;
        text << "Air(density_kgpm3=" << a.air.density_kgpm3 << ", wind_ned_mps=["
             << a.wind_I_mps.x() << ", " << a.wind_I_mps.y() << ", " << a.wind_I_mps.z()
             << "], height_above_ground_m=" << a.height_above_ground_m << ")";
        return text.str();
      });

  nb::class_<Run>(m, "Run")
      .def_prop_ro("ok", [](const Run& r) { return r.result.ok(); })
      .def_prop_ro("flown", [](const Run& r) { return tss::io::was_flown(r.result); })
      .def_prop_ro("status",
                   [](const Run& r) { return std::string(tss::inverse::status_name(r.result)); })
      .def_prop_ro("message", [](const Run& r) { return r.result.message; })
      .def_prop_ro("name", [](const Run& r) { return r.maneuver.name; })
      .def_prop_ro("stem", [](const Run& r) { return r.maneuver.stem; })
      .def_prop_ro("csv_path", [](const Run& r) { return r.maneuver.csv_path; })
      .def_prop_ro("model_name", [](const Run& r) { return r.model_name; })
      .def_prop_ro("end_time_s", [](const Run& r) { return r.result.end_time_s; })
      .def_prop_ro("cpu_seconds", [](const Run& r) { return r.cpu_seconds; })
      .def_prop_ro("smallest_control_margin", &tss::python::smallest_control_margin)
      .def_prop_ro("initial_trim_controls",
                   [](const Run& r) {
                     const auto& u = r.result.initial_trim.control;
                     return std::vector<double>(u.data(), u.data() + u.size());
                   })
      .def_prop_ro("initial_trim_state",
                   [](const Run& r) {
                     const auto& x = r.result.initial_trim.state;
                     return std::vector<double>(x.data(), x.data() + x.size());
                   })
      .def("table", &table, "(column names, rows x columns array): the CSV's values")
      .def("states", &states, "the 12 rigid-body states per sample (STATE_NAMES; SI units, rad)")
      .def("model_states", &model_states, "the model's internal states per sample")
      .def("csv_text", &csv_text, nb::call_guard<nb::gil_scoped_release>())
      .def("report_json", [](const Run& r) { return tss::io::report_json(r.description()); })
      .def("summary_line", [](const Run& r) { return tss::io::summary_line(r.description()); });
}
