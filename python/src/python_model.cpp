// A Python object as a function model: the GIL-taking calls and their checks.
#include "python_model.hpp"

#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "interrupt.hpp"
#include "numpy_copy.hpp"
#include "tss/core/number_text.hpp"
#include "tss/models/function/plugin.hpp"

namespace nb = nanobind;

namespace tss::python {

namespace {
std::atomic<bool> interrupt_flag{false};
}  // namespace

void request_interrupt() { interrupt_flag = true; }
void clear_interrupt() { interrupt_flag = false; }
bool interrupt_requested() { return interrupt_flag; }

namespace {

// A Python object (a callable, the calm air) the model's copies share: the solvers copy models
// without the GIL, so they copy this shared pointer, never the Python reference; the last copy
// takes the GIL to let go of the object.
class SharedObject {
 public:
  explicit SharedObject(nb::object f) : f_(std::move(f)) {}
  ~SharedObject() {
    nb::gil_scoped_acquire gil;
    f_ = nb::object();
  }
  SharedObject(const SharedObject&) = delete;
  SharedObject& operator=(const SharedObject&) = delete;
  const nb::object& get() const { return f_; }

 private:
  nb::object f_;
};

// "ValueError: the message" of the exception being handled.
std::string exception_text(const nb::python_error& e) {
  std::string type = "exception";
  try {
    type = nb::cast<std::string>(e.type().attr("__name__"));
  } catch (...) {
  }
  std::string value;
  try {
    value = nb::cast<std::string>(nb::str(e.value()));
  } catch (...) {
  }
  return value.empty() ? type : type + ": " + value;
}

}  // namespace

[[noreturn]] void rethrow_python_error(const nb::python_error& e, const std::string& what) {
  if (e.matches(PyExc_KeyboardInterrupt) || e.matches(PyExc_SystemExit) ||
      e.matches(PyExc_MemoryError))
    throw SolveInterrupted{std::current_exception()};
  throw std::runtime_error(what + " raised " + exception_text(e));
}

namespace {

// `result` as N doubles, or a std::runtime_error that says what came back instead. A float64
// array is read as it is; anything else as NumPy sees it, real numbers only (no strings, no
// complex values whose imaginary part a conversion would drop).
template <int N>
core::StateVector<double, N> state_of(const nb::object& result, const std::string& what) {
  using Input = nb::ndarray<double, nb::ndim<1>, nb::device::cpu>;
  Input values;
  if (!nb::try_cast(result, values, false)) {
    nb::object converted;
    std::string not_real;
    try {
      const nb::object array = nb::module_::import_("numpy").attr("asarray")(result);
      const nb::object dtype = array.attr("dtype");
      const auto kind = nb::cast<std::string>(nb::str(dtype.attr("kind")));
      if (kind == "i" || kind == "u" || kind == "f")
        converted = array.attr("astype")("float64");
      else if (kind == "c" || kind == "U" || kind == "S" || kind == "b")
        not_real = nb::cast<std::string>(nb::str(dtype));  // objects: as not an array below
    } catch (const nb::python_error&) {
    }
    if (!not_real.empty())
      throw std::runtime_error(what + " returned values of type " + not_real +
                               ", not real floats");
    if (!converted.is_valid() || !nb::try_cast(converted, values, false)) {
      throw std::runtime_error(what + " returned " +
                               nb::cast<std::string>(nb::str(result.type().attr("__name__"))) +
                               ", not a 1-D array of " + std::to_string(N) + " floats");
    }
  }
  if (values.shape(0) != static_cast<std::size_t>(N)) {
    throw std::runtime_error(what + " returned " + std::to_string(values.shape(0)) +
                             " values, expected the model's state_size " + std::to_string(N));
  }
  core::StateVector<double, N> x_dot;
  const auto view = values.view();
  for (int i = 0; i < N; ++i) x_dot(i) = view(static_cast<std::size_t>(i));
  return x_dot;
}

// The solvers difference the derivative and repeat it: a second call with the same (x, u) that
// answers otherwise (a call counter, noise, a hidden filter) is refused, as a ValueError out of
// the solve (interrupt.hpp), on the model's first call. NaN equals NaN here.
template <int N>
void check_repeatable(const core::StateVector<double, N>& first,
                      const core::StateVector<double, N>& second) {
  for (int i = 0; i < N; ++i) {
    const bool same = first(i) == second(i) || (std::isnan(first(i)) && std::isnan(second(i)));
    if (same) continue;
    const std::string text =
        "error: model.derivative: two calls with the same (x, u) gave different answers (entry " +
        std::to_string(i) + ": " + core::number_text(first(i)) + ", then " +
        core::number_text(second(i)) +
        "): it must be a pure function of x and u, without counters, noise or hidden state";
    PyErr_SetString(PyExc_ValueError, text.c_str());
    throw SolveInterrupted{std::make_exception_ptr(nb::python_error())};
  }
}

template <int N>
model::FunctionModel<N> make_model(const nb::object& adapter) {
  const auto name = nb::cast<std::string>(adapter.attr("name"));
  model::ControlLimits limits;
  const auto low = nb::cast<std::vector<double>>(adapter.attr("control_min"));
  const auto high = nb::cast<std::vector<double>>(adapter.attr("control_max"));
  const auto rate = nb::cast<std::vector<double>>(adapter.attr("control_rate_per_s"));
  for (int i = 0; i < core::kControlSize; ++i) {
    const auto k = static_cast<std::size_t>(i);
    limits.min(i) = low.at(k);
    limits.max(i) = high.at(k);
    limits.rate_per_s(i) = rate.at(k);
  }
  // The adapter checked it is "rad" or "normalised".
  if (nb::cast<std::string>(adapter.attr("control_unit")) == "normalised")
    limits.unit = model::ControlUnit::kNormalised;
  auto derivative = std::make_shared<SharedObject>(adapter.attr("derivative"));
  // derivative(x, u) or, for a model that sees the environment, derivative(x, u, air): the
  // adapter read the signature. Such a model's calm derivative is its call in calm air.
  const bool sees_air = nb::cast<bool>(adapter.attr("derivative_sees_air"));
  const std::string what =
      "model " + name + (sees_air ? ": derivative(x, u, air)" : ": derivative(x, u)");
  auto unchecked = std::make_shared<std::atomic<bool>>(true);  // purity not yet checked
  // Calm air's Python object made once: a flight without an environment passes it to every
  // call (a flight in one makes each call's air).
  const auto calm_air =
      sees_air ? std::make_shared<SharedObject>(nb::cast(env::LocalAir{})) : nullptr;
  // air: the air at the aircraft, or nullptr for calm air.
  auto call = [derivative, what, unchecked, calm_air](const core::StateVector<double, N>& x,
                                                      const core::Control& u,
                                                      const env::LocalAir* air) {
    nb::gil_scoped_acquire gil;
    throw_if_interrupted();  // another thread's model was stopped: this one stops too
    try {
      const nb::object air_object =
          !calm_air ? nb::object() : air ? nb::cast(*air) : calm_air->get();
      const auto once = [&] {
        return air_object.is_valid()
                   ? derivative->get()(numpy_copy(x), numpy_copy(u), air_object)
                   : derivative->get()(numpy_copy(x), numpy_copy(u));
      };
      const auto x_dot = state_of<N>(once(), what);
      if (unchecked->load(std::memory_order_relaxed) && unchecked->exchange(false))
        check_repeatable<N>(x_dot, state_of<N>(once(), what));
      return x_dot;
    } catch (const nb::python_error& e) {
      rethrow_python_error(e, what);
    }
  };
  auto derivative_function = [call](const core::StateVector<double, N>& x,
                                    const core::Control& u) { return call(x, u, nullptr); };
  typename model::FunctionModel<N>::AirDerivativeFunction air_function;
  if (sees_air) {
    air_function = [call](const core::StateVector<double, N>& x, const core::Control& u,
                          const env::LocalAir& air) { return call(x, u, &air); };
  }
  typename model::FunctionModel<N>::TrimGuessFunction guess_function;
  const nb::object guess_attr = adapter.attr("initial_trim_guess");
  if (!guess_attr.is_none()) {
    auto guess = std::make_shared<SharedObject>(guess_attr);
    const std::string guess_what = "model " + name + ": initial_trim_guess(speed_mps)";
    // The adapter returns (phi_rad, theta_rad, [4 controls], [state_size - 12 internal]).
    guess_function = [guess, guess_what](double speed_mps) {
      nb::gil_scoped_acquire gil;
      try {
        const auto t = nb::cast<nb::tuple>(guess->get()(speed_mps));
        model::TrimGuess<N> g;
        g.phi_rad = nb::cast<double>(t[0]);
        g.theta_rad = nb::cast<double>(t[1]);
        const auto controls = nb::cast<std::vector<double>>(t[2]);
        const auto internal = nb::cast<std::vector<double>>(t[3]);
        for (int i = 0; i < core::kControlSize; ++i) g.controls(i) = controls.at(std::size_t(i));
        for (int i = 0; i < g.internal.size(); ++i) g.internal(i) = internal.at(std::size_t(i));
        return g;
      } catch (const nb::python_error& e) {
        rethrow_python_error(e, guess_what);
      }
    };
  }
  return model::FunctionModel<N>(name, limits, std::move(derivative_function),
                                 std::move(guess_function), std::move(air_function));
}

// The compiled size N..kLargest that equals `size`.
template <int N>
io::ModelSource source_of_size(const nb::object& adapter, int size) {
  if constexpr (N > model::kLargestFunctionModelSize) {
    throw std::invalid_argument("error: model.state_size: " + std::to_string(size) +
                                " is not compiled in this build (TSS_FUNCTION_MODEL_ENDS_ONLY)");
  } else if constexpr (!model::kIsCompiledFunctionModelSize<N>) {
    return source_of_size<N + 1>(adapter, size);
  } else {
    if (size == N) return io::ModelSource{io::FunctionModelSource{make_model<N>(adapter)}};
    return source_of_size<N + 1>(adapter, size);
  }
}

}  // namespace

io::ModelSource python_model_source(const nb::object& adapter) {
  const int size = nb::cast<int>(adapter.attr("state_size"));
  if (size < model::kSmallestFunctionModelSize || size > model::kLargestFunctionModelSize) {
    throw std::invalid_argument("error: model.state_size: " + std::to_string(size) +
                                " is not a compiled size (" +
                                std::to_string(model::kSmallestFunctionModelSize) + " to " +
                                std::to_string(model::kLargestFunctionModelSize) +
                                ": the 12 rigid-body states and up to four of the model's own)");
  }
  return source_of_size<model::kSmallestFunctionModelSize>(adapter, size);
}

}  // namespace tss::python
