#pragma once
// Sequential least-squares quadratic programming (NLopt's LD_SLSQP) behind an interface of
// our own: the NLopt header stays in src/numerics/slsqp.cpp, so users of the library never
// see it. The optimizer is set up once; minimize() allocates nothing on our side (NLopt's
// SLSQP mallocs its work array inside each call, which we cannot change).
#include <memory>

namespace tss::numerics {

// What the optimizer sees: n unknowns, an objective, equalities c(x) = 0 and inequalities
// g(x) <= 0. Jacobians are row-major (row i: the gradient of constraint i); a null pointer
// means that no derivative is wanted at this point.
class SlsqpProblem {
 public:
  virtual ~SlsqpProblem() = default;
  virtual double objective(const double* x, double* gradient) = 0;
  virtual void equalities(const double* x, double* values, double* jacobian) = 0;
  virtual void inequalities(const double* x, double* values, double* jacobian) = 0;
};

struct SlsqpSettings {
  double relative_x_tolerance = 1e-12;
  double constraint_tolerance = 1e-10;  // every equality and inequality
  double relative_f_tolerance = 0.0;    // 0: off
};

enum class SlsqpStop {
  kConverged,        // a tolerance was met
  kForcedStop,       // the problem called force_stop()
  kMaxEvaluations,   // the evaluation budget ran out
  kRoundoffLimited,  // no further progress at double precision
  kFailure,          // NLopt reported an error (code in SlsqpOutcome)
};

struct SlsqpOutcome {
  SlsqpStop stop = SlsqpStop::kFailure;
  int nlopt_code = 0;  // NLopt's result code, for messages
  double objective = 0.0;
};

class Slsqp {
 public:
  Slsqp(int unknowns, int equalities, int inequalities, SlsqpProblem& problem,
        const SlsqpSettings& settings = {});
  ~Slsqp();
  Slsqp(const Slsqp&) = delete;
  Slsqp& operator=(const Slsqp&) = delete;

  void set_bounds(const double* lower, const double* upper);
  void set_max_evaluations(int n);
  // From inside a problem callback: end the current minimize().
  void force_stop();
  // x: start in (within the bounds), result out.
  SlsqpOutcome minimize(double* x);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tss::numerics
