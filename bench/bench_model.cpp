// Unit costs: one model derivative, one 30 s RK4 forward simulation at delta_eta = 1/32 s,
// and one read of each clock a solve could time its phases with.
// Model and trim are built outside the timed loop.
#include <benchmark/benchmark.h>

#include <ctime>

#include "tss/inverse/verification.hpp"
#include "tss/io/model_file.hpp"
#include "tss/model/trim.hpp"
#include "tss/models/helisim/helisim_model.hpp"
#include "tss/sim/forward_simulation.hpp"

using namespace tss;

namespace {
struct Bo105At60kt {
  model::LinearAeroModel model = model::make_model(io::load_builtin_model("bo105"), 30.87);
  model::TrimResult trim = model::trim(model, model::TrimRequest{.speed_mps = 30.87});
};
const Bo105At60kt& fixture() {
  static const Bo105At60kt f;
  return f;
}
}  // namespace

static void BM_ModelDerivative(benchmark::State& state) {
  const auto& f = fixture();
  core::State x = f.trim.state;
  core::Control u = f.trim.control;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(u);
    core::State xdot = f.model.derivative(x, u);
    benchmark::DoNotOptimize(xdot);
  }
}
BENCHMARK(BM_ModelDerivative);

// A 30 s RK4 flight of the trim, the unit of the solvers' forward_sims counters.
template <typename Fixture>
void forward_simulation_30s(benchmark::State& state, const Fixture& f) {
  const sim::ConstantControl u{f.trim.control};
  for (auto _ : state) {
    auto run = sim::simulate(f.model, f.trim.state, u, 0.0, 30.0);
    benchmark::DoNotOptimize(run.state.back());
  }
  state.counters["rhs_evaluations"] = 4.0 * 30.0 * 32.0;
}

static void BM_ForwardSimulation30sRk4(benchmark::State& state) {
  forward_simulation_30s(state, fixture());
}
BENCHMARK(BM_ForwardSimulation30sRk4)->Unit(benchmark::kMicrosecond);

// The nonlinear Bo-105 (issue 13's target: a derivative under 2 us): at 60 kt, in hover, and
// with the dynamic-inflow state (no inflow iteration inside the derivative).
template <typename Model>
struct NonlinearAt {
  Model model{io::load_builtin_helisim("bo105_nonlinear").configuration};
  model::BasicTrimResult<Model::kStateSize> trim;
  explicit NonlinearAt(double speed_mps) {
    model::TrimRequest request{.speed_mps = speed_mps};
    if (speed_mps < 1.0) request.condition = core::ExtraCondition::kHeading;
    trim = model::trim(model, request);
  }
};
using QuasiStatic = model::helisim::HelisimModel<>;
using Dynamic = model::helisim::HelisimModel<model::helisim::InflowKind::kDynamic>;

template <typename Model>
void nonlinear_derivative(benchmark::State& state, double speed_mps) {
  static const NonlinearAt<Model> f(speed_mps);
  auto x = f.trim.state;
  core::Control u = f.trim.control;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(u);
    auto xdot = f.model.derivative(x, u);
    benchmark::DoNotOptimize(xdot);
  }
}
static void BM_NonlinearDerivative60kt(benchmark::State& s) {
  nonlinear_derivative<QuasiStatic>(s, 30.87);
}
static void BM_NonlinearDerivativeHover(benchmark::State& s) {
  nonlinear_derivative<QuasiStatic>(s, 0.0);
}
static void BM_NonlinearDynamicInflowDerivative60kt(benchmark::State& s) {
  nonlinear_derivative<Dynamic>(s, 30.87);
}
BENCHMARK(BM_NonlinearDerivative60kt);
BENCHMARK(BM_NonlinearDerivativeHover);
BENCHMARK(BM_NonlinearDynamicInflowDerivative60kt);

static void BM_NonlinearForwardSimulation30sRk4(benchmark::State& state) {
  static const NonlinearAt<QuasiStatic> f(30.87);
  forward_simulation_30s(state, f);
}
BENCHMARK(BM_NonlinearForwardSimulation30sRk4)->Unit(benchmark::kMicrosecond);

// The two clocks a solve could time its phases with (inverse/verification.hpp).
static void BM_PhaseClockRead(benchmark::State& s) {
  for (auto _ : s) benchmark::DoNotOptimize(tss::inverse::phase_seconds_now());
}
BENCHMARK(BM_PhaseClockRead);

static void BM_CpuClockRead(benchmark::State& s) {
  for (auto _ : s) benchmark::DoNotOptimize(std::clock());
}
BENCHMARK(BM_CpuClockRead);

BENCHMARK_MAIN();
