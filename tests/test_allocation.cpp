// The derivative function and one RK4 step allocate nothing: Eigen's runtime check and a
// global allocation counter both stay silent inside the hot calls.
// EIGEN_RUNTIME_NO_MALLOC and TSS_NO_EXTERN_TEMPLATES are set for this executable (CMake).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "model_fixtures.hpp"
#include "tss/inverse/attitude_filter.hpp"
#include "tss/inverse/fast_problem.hpp"
#include "tss/model/helicopter.hpp"
#include "tss/sim/counted_dynamics.hpp"
#include "tss/sim/rk4.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// Replacing the global operator new with malloc/free is valid C++; GCC's heuristic warning
// about it (seen with the sanitizers on) is a false positive here.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace tss;

TEST(Allocation, DerivativeAndRk4StepAllocateNothing) {
  const auto m = model::make_model(test::helicopter("bo105"), 30.87);
  sim::CountedDynamics f(m);
  core::State x = model::reference_state(m.reference());
  const core::Control u = m.reference().controls;
  core::State xdot = core::State::Zero();

  const long before = g_allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 100; ++k) {
    xdot += m.derivative(x, u);
    x = sim::rk4_step(f, x, u, 1.0 / 32.0);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(x.allFinite() && xdot.allFinite());
}

TEST(Allocation, FastProblemIntervalsAllocateNothing) {
  const auto m = model::make_model(test::helicopter("bo105"), 30.87);
  sim::CountedDynamics f(m);
  const inverse::TssOptions options;
  inverse::FastProblem fast(f, options);
  const core::State x0 = model::reference_state(m.reference());
  const core::Control u0 = m.reference().controls;
  inverse::SlowControl z0(u0(core::kDeltaC), x0(core::kPhi), x0(core::kTheta), x0(core::kPsi));
  inverse::CommandSpline commands(0.0, options.slow_step_s, z0);
  inverse::SlowControl pitched = z0;
  pitched(2) += 0.02;  // a pitch-up command to track
  commands.push_node(pitched, inverse::SlowControl::Zero());
  commands.push_node(pitched, inverse::SlowControl::Zero());
  inverse::AttitudeFilter filter(20.0, 1.0, false);
  filter.reset(core::euler(x0));
  core::Vector3<double> u_fast(u0(core::kDeltaA), u0(core::kDeltaB), u0(core::kDeltaP));
  core::State x = x0;

  const long before = g_allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  int converged = 0;
  for (int k = 0; k < 8; ++k) {  // two slow intervals of fast sub-intervals
    const double t = k * options.fast_step_s();
    filter.advance(t, t + options.fast_step_s(), commands);
    const auto r = fast.solve(x, t, commands, filter.attitude(), filter.rate(), u_fast);
    converged += r.status == core::SolverStatus::kConverged;
    u_fast = r.fast_controls;
    x = r.end_state;
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(converged, 8);
  EXPECT_GT(x(core::kTheta), x0(core::kTheta) + 0.005);  // it did pitch up
}

TEST(Allocation, TheCounterSeesAnAllocation) {
  // The counter must not be vacuous.
  const long before = g_allocations.load();
  auto* v = new std::vector<double>(100);
  delete v;
  EXPECT_GE(g_allocations.load() - before, 2);
}
