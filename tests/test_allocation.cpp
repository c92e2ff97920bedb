// The derivative function and one RK4 step allocate nothing: Eigen's runtime check and a
// global allocation counter both stay silent inside the hot calls.
#define EIGEN_RUNTIME_NO_MALLOC
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "model_fixtures.hpp"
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

TEST(Allocation, TheCounterSeesAnAllocation) {
  // The counter must not be vacuous.
  const long before = g_allocations.load();
  auto* v = new std::vector<double>(100);
  delete v;
  EXPECT_GE(g_allocations.load() - before, 2);
}
