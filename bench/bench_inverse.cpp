// Inverse methods on the paper's maneuvers (Bo-105). Model, trajectory and trim are built in
// set-up; only the solve (with its verifying simulation) is timed.
#include <benchmark/benchmark.h>

#include <map>

#include "tss/io/model_file.hpp"
#include "tss/models/compiled_models.hpp"
#include "tss/trajectory/maneuvers.hpp"

using namespace tss;

namespace {

struct Case {
  model::LinearAeroModel model;
  trajectory::DesiredTrajectoryPtr desired;
  inverse::Constraint constraint;
  model::TrimResult trim;
};

Case make_case(trajectory::DesiredTrajectoryPtr desired, inverse::Constraint constraint) {
  static const model::Helicopter bo105 = io::load_builtin_model("bo105");
  const double V0 = desired->at(0.0).velocity.norm();
  Case c{model::make_model(bo105, V0 > 1.0 ? 30.87 : 0.0), std::move(desired), constraint, {}};
  c.trim = inverse::initial_trim(c.model, *c.desired);
  return c;
}

const Case& hurdle_hop(int stretch = 1) {
  static std::map<int, Case> cases;
  if (!cases.count(stretch)) {
    const auto hop = trajectory::HurdleHop{}.stretched(stretch);
    cases.emplace(stretch, make_case(trajectory::make_trajectory(hop),
                                     {inverse::ExtraCondition::kSideslip, 0.0}));
  }
  return cases.at(stretch);
}

const Case& side_step() {
  static const Case c = make_case(trajectory::make_trajectory(trajectory::SideStep{}),
                                  {inverse::ExtraCondition::kHeading, 0.0});
  return c;
}

void report(benchmark::State& state, const inverse::InverseResult& r, double duration_s) {
  state.counters["rhs_evaluations"] = static_cast<double>(r.stats.rhs_total());
  state.counters["forward_sims"] =
      static_cast<double>(r.stats.rhs_total()) / (4.0 * 32.0 * duration_s);
  state.counters["ok"] = r.ok() ? 1.0 : 0.0;
}

void run_tss(benchmark::State& state, const Case& c, inverse::TssOptions options) {
  inverse::InverseResult r;
  for (auto _ : state) {
    r = inverse::TssSolver(c.model, *c.desired, c.constraint, options)
            .solve(c.trim.state, c.trim.control);
    benchmark::DoNotOptimize(r.flown.state.back());
  }
  report(state, r, c.desired->duration_s());
}

void run_lo(benchmark::State& state, const Case& c, double delay_s) {
  inverse::LoOptions options;
  options.delay_s = delay_s;
  inverse::InverseResult r;
  for (auto _ : state) {
    r = inverse::LoSolver(c.model, *c.desired, c.constraint, options)
            .solve(c.trim.state, c.trim.control);
    benchmark::DoNotOptimize(r.flown.state.back());
  }
  report(state, r, c.desired->duration_s());
}

inverse::TssOptions paper() {
  inverse::TssOptions o;
  o.drift_correction = false;
  return o;
}

inverse::TssOptions slow_step(double dt, int n) {
  inverse::TssOptions o;
  o.slow_step_s = dt;
  o.fast_intervals = n;  // keeps delta_t = 1/16 s
  return o;
}

// Through the entry point from the trimmed state, as the command runs it (trim excluded).
void run_solve(benchmark::State& state, const Case& c, const inverse::SolveOptions& options) {
  inverse::InverseResult r;
  for (auto _ : state) {
    r = inverse::solve(c.model, *c.desired, c.constraint, options, c.trim.state, c.trim.control);
    benchmark::DoNotOptimize(r.flown.state.back());
  }
  report(state, r, c.desired->duration_s());
}

// The CPU comparison of the paper, in three pairs: the paper's (LO as published, SLSQP with
// forward differences at every step, against TSS with fresh Jacobians), the accelerated one
// (Newton LO and TSS, both with carried Jacobians: BM_Lo_* against BM_TssDrift_*), and the
// cross pair (the paper's LO against the accelerated TSS).
inverse::SolveOptions tss_with(numerics::JacobianUpdate update) {
  inverse::SolveOptions o;
  o.tss.jacobian_update = update;
  return o;
}
inverse::SolveOptions paper_lo() {
  inverse::SolveOptions o = tss_with(numerics::JacobianUpdate::kFresh);
  o.method = inverse::Method::kLo;
  o.lo_solver = inverse::LoOptions::StepSolver::kSlsqp;
  return o;
}

// The hurdle-hop on the nonlinear Bo-105, through the entry point from its trim (issue 13's
// target: at most 6 forward-simulation equivalents of derivative evaluations).
struct NonlinearCase {
  model::helisim::QuasiStaticHelisim model{
      io::load_builtin_helisim("bo105_nonlinear").configuration};
  trajectory::DesiredTrajectoryPtr desired = trajectory::make_trajectory(trajectory::HurdleHop{});
  inverse::Constraint constraint{inverse::ExtraCondition::kSideslip, 0.0};
  model::TrimResult trim = inverse::initial_trim(model, *desired);
};
void run_nonlinear(benchmark::State& state, const inverse::SolveOptions& options) {
  static const NonlinearCase c;
  inverse::InverseResult r;
  for (auto _ : state) {
    r = inverse::solve(c.model, *c.desired, c.constraint, options, c.trim.state, c.trim.control);
    benchmark::DoNotOptimize(r.flown.state.back());
  }
  report(state, r, c.desired->duration_s());
}

}  // namespace

static void BM_Nonlinear_TssDrift_HurdleHop(benchmark::State& s) { run_nonlinear(s, {}); }
static void BM_Nonlinear_TssPaper_HurdleHop(benchmark::State& s) {
  inverse::SolveOptions o;
  o.tss.drift_correction = false;
  run_nonlinear(s, o);
}
static void BM_Nonlinear_Lo_HurdleHop(benchmark::State& s) {
  inverse::SolveOptions o;
  o.method = inverse::Method::kLo;
  run_nonlinear(s, o);
}
static void BM_Nonlinear_PaperLo_HurdleHop(benchmark::State& s) { run_nonlinear(s, paper_lo()); }
BENCHMARK(BM_Nonlinear_TssDrift_HurdleHop)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Nonlinear_TssPaper_HurdleHop)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Nonlinear_Lo_HurdleHop)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Nonlinear_PaperLo_HurdleHop)->Unit(benchmark::kMillisecond);

static void BM_PaperLo_HurdleHop(benchmark::State& s) { run_solve(s, hurdle_hop(), paper_lo()); }
static void BM_PaperLo_SideStep(benchmark::State& s) { run_solve(s, side_step(), paper_lo()); }
static void BM_TssFresh_HurdleHop(benchmark::State& s) {
  run_solve(s, hurdle_hop(), tss_with(numerics::JacobianUpdate::kFresh));
}
static void BM_TssFresh_SideStep(benchmark::State& s) {
  run_solve(s, side_step(), tss_with(numerics::JacobianUpdate::kFresh));
}
BENCHMARK(BM_PaperLo_HurdleHop)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperLo_SideStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TssFresh_HurdleHop)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TssFresh_SideStep)->Unit(benchmark::kMillisecond);

static void BM_TssDrift_HurdleHop(benchmark::State& s) { run_tss(s, hurdle_hop(), {}); }
static void BM_TssPaper_HurdleHop(benchmark::State& s) { run_tss(s, hurdle_hop(), paper()); }
static void BM_Lo_HurdleHop(benchmark::State& s) { run_lo(s, hurdle_hop(), 0.5); }
static void BM_TssDrift_SideStep(benchmark::State& s) { run_tss(s, side_step(), {}); }
static void BM_TssPaper_SideStep(benchmark::State& s) { run_tss(s, side_step(), paper()); }
static void BM_Lo_SideStep(benchmark::State& s) { run_lo(s, side_step(), 0.5); }
static void BM_Integration_SideStep(benchmark::State& s) { run_lo(s, side_step(), 1.0 / 16.0); }
// Delta_t = 0.125 s stands in for the paper's 0.12 s: delta_t must stay a multiple of delta_eta.
static void BM_TssDrift_HurdleHop_SlowStep0125(benchmark::State& s) {
  run_tss(s, hurdle_hop(), slow_step(0.125, 2));
}
static void BM_TssDrift_HurdleHop_SlowStep0250(benchmark::State& s) {
  run_tss(s, hurdle_hop(), slow_step(0.25, 4));
}
static void BM_TssDrift_HurdleHop_SlowStep0500(benchmark::State& s) {
  run_tss(s, hurdle_hop(), slow_step(0.5, 8));
}
static void BM_TssDrift_HurdleHop_Stretch2(benchmark::State& s) { run_tss(s, hurdle_hop(2), {}); }
static void BM_TssDrift_HurdleHop_Stretch4(benchmark::State& s) { run_tss(s, hurdle_hop(4), {}); }

BENCHMARK(BM_TssDrift_HurdleHop)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TssPaper_HurdleHop)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lo_HurdleHop)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TssDrift_SideStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TssPaper_SideStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lo_SideStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Integration_SideStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TssDrift_HurdleHop_SlowStep0125)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TssDrift_HurdleHop_SlowStep0250)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TssDrift_HurdleHop_SlowStep0500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TssDrift_HurdleHop_Stretch2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TssDrift_HurdleHop_Stretch4)->Unit(benchmark::kMillisecond);
