// NLopt glue of numerics::Slsqp through NLopt's C interface (the C++ wrapper copies bounds
// and the start into std::vectors on every call and reports stops by exceptions).
// An exception from the problem (a function model's failure, say) must not unwind through
// NLopt's C frames: the callbacks catch it, stop NLopt, and minimize() throws it again.
#include "tss/numerics/slsqp.hpp"

#include <nlopt.h>

#include <algorithm>
#include <exception>
#include <limits>
#include <stdexcept>
#include <vector>

namespace tss::numerics {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Slsqp::Impl {
  nlopt_opt opt = nullptr;
  SlsqpProblem* problem = nullptr;
  std::exception_ptr failure;  // the problem's exception, thrown again after NLopt returns

  static void check(nlopt_result r) {
    if (r < 0) throw std::runtime_error("NLopt SLSQP set-up failed");
  }
  // Runs f, or after the first exception stops NLopt and keeps it.
  template <typename F>
  static void guarded(void* data, F&& f) {
    auto* impl = static_cast<Impl*>(data);
    if (impl->failure) return;
    try {
      f(*impl->problem);
    } catch (...) {
      impl->failure = std::current_exception();
      nlopt_force_stop(impl->opt);
    }
  }
  static double objective(unsigned, const double* x, double* grad, void* data) {
    double value = kNaN;
    guarded(data, [&](SlsqpProblem& p) { value = p.objective(x, grad); });
    return value;
  }
  static void equalities(unsigned m, double* result, unsigned, const double* x, double* grad,
                         void* data) {
    guarded(data, [&](SlsqpProblem& p) { p.equalities(x, result, grad); });
    if (static_cast<Impl*>(data)->failure) std::fill(result, result + m, kNaN);
  }
  static void inequalities(unsigned m, double* result, unsigned, const double* x, double* grad,
                           void* data) {
    guarded(data, [&](SlsqpProblem& p) { p.inequalities(x, result, grad); });
    if (static_cast<Impl*>(data)->failure) std::fill(result, result + m, kNaN);
  }
  ~Impl() {
    if (opt) nlopt_destroy(opt);
  }
};

Slsqp::Slsqp(int unknowns, int equalities, int inequalities, SlsqpProblem& problem,
             const SlsqpSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  impl_->problem = &problem;
  impl_->opt = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(unknowns));
  if (!impl_->opt) throw std::runtime_error("nlopt_create(LD_SLSQP) failed");
  Impl::check(nlopt_set_min_objective(impl_->opt, &Impl::objective, impl_.get()));
  const std::vector<double> eq_tol(equalities, settings.constraint_tolerance);
  const std::vector<double> in_tol(inequalities, settings.constraint_tolerance);
  if (equalities > 0) {
    Impl::check(nlopt_add_equality_mconstraint(impl_->opt, static_cast<unsigned>(equalities),
                                               &Impl::equalities, impl_.get(), eq_tol.data()));
  }
  if (inequalities > 0) {
    Impl::check(nlopt_add_inequality_mconstraint(impl_->opt, static_cast<unsigned>(inequalities),
                                                 &Impl::inequalities, impl_.get(), in_tol.data()));
  }
  Impl::check(nlopt_set_xtol_rel(impl_->opt, settings.relative_x_tolerance));
  if (settings.relative_f_tolerance > 0.0) {
    Impl::check(nlopt_set_ftol_rel(impl_->opt, settings.relative_f_tolerance));
  }
}

Slsqp::~Slsqp() = default;

void Slsqp::set_bounds(const double* lower, const double* upper) {
  Impl::check(nlopt_set_lower_bounds(impl_->opt, lower));
  Impl::check(nlopt_set_upper_bounds(impl_->opt, upper));
}

void Slsqp::set_max_evaluations(int n) { Impl::check(nlopt_set_maxeval(impl_->opt, n)); }

void Slsqp::force_stop() { nlopt_force_stop(impl_->opt); }

SlsqpOutcome Slsqp::minimize(double* x) {
  SlsqpOutcome out;
  impl_->failure = nullptr;
  const nlopt_result r = nlopt_optimize(impl_->opt, x, &out.objective);
  if (impl_->failure) std::rethrow_exception(impl_->failure);
  out.nlopt_code = static_cast<int>(r);
  switch (r) {
    case NLOPT_FORCED_STOP:
      out.stop = SlsqpStop::kForcedStop;
      break;
    case NLOPT_MAXEVAL_REACHED:
      out.stop = SlsqpStop::kMaxEvaluations;
      break;
    case NLOPT_ROUNDOFF_LIMITED:
      out.stop = SlsqpStop::kRoundoffLimited;
      break;
    default:
      out.stop = r > 0 ? SlsqpStop::kConverged : SlsqpStop::kFailure;
  }
  return out;
}

}  // namespace tss::numerics
