#pragma once
// NLopt's LD_SLSQP through its C interface: an owning handle set up once, then optimize()
// calls that allocate nothing on our side (the C++ wrapper copies bounds and the start into
// std::vectors on every call and reports stops by exceptions). NLopt's SLSQP itself mallocs
// its work arrays inside each nlopt_optimize call.
#include <nlopt.h>

#include <stdexcept>

namespace tss::inverse {

class NloptSlsqp {
 public:
  using Objective = nlopt_func;
  using Constraints = nlopt_mfunc;

  explicit NloptSlsqp(unsigned dimension) : opt_(nlopt_create(NLOPT_LD_SLSQP, dimension)) {
    if (!opt_) throw std::runtime_error("nlopt_create(LD_SLSQP) failed");
  }
  ~NloptSlsqp() { nlopt_destroy(opt_); }
  NloptSlsqp(const NloptSlsqp&) = delete;
  NloptSlsqp& operator=(const NloptSlsqp&) = delete;

  void set_objective(Objective f, void* data) { check(nlopt_set_min_objective(opt_, f, data)); }
  void add_equalities(unsigned m, Constraints c, void* data, const double* tolerances) {
    check(nlopt_add_equality_mconstraint(opt_, m, c, data, tolerances));
  }
  void add_inequalities(unsigned m, Constraints c, void* data, const double* tolerances) {
    check(nlopt_add_inequality_mconstraint(opt_, m, c, data, tolerances));
  }
  void set_xtol_rel(double tol) { check(nlopt_set_xtol_rel(opt_, tol)); }
  void set_maxeval(int n) { check(nlopt_set_maxeval(opt_, n)); }
  void set_bounds(const double* lower, const double* upper) {
    check(nlopt_set_lower_bounds(opt_, lower));
    check(nlopt_set_upper_bounds(opt_, upper));
  }
  // From a callback: end the current optimize() (which then returns NLOPT_FORCED_STOP).
  void force_stop() { nlopt_force_stop(opt_); }

  // x: start in, result out. Returns NLopt's status code (negative on failure or stop).
  nlopt_result optimize(double* x, double& objective_value) {
    return nlopt_optimize(opt_, x, &objective_value);
  }

 private:
  static void check(nlopt_result r) {
    if (r < 0) throw std::runtime_error("NLopt set-up failed");
  }
  nlopt_opt opt_;
};

}  // namespace tss::inverse
