#pragma once
// The quasi-steady fast controls of the slow problem (paper eq. 10): with the slow control
// z = (delta_C, phi, theta, psi) held and omega = 0, the fast controls u_F_bar =
// (delta_A, delta_B, delta_P) that make the angular acceleration vanish, and the
// translational acceleration that follows (eq. 11, u_F_bar's forces included). A model's
// internal states (flapping, inflow, actuators) are fast as well: they are solved for with
// the fast controls, at zero derivative. Newton's chord method with a Jacobian computed once
// per slow interval; one step is exact for the linear-aero model (eq. 20 is that special case).
#include "tss/inverse/command_spline.hpp"
#include "tss/model/model_concept.hpp"
#include "tss/numerics/newton.hpp"
#include "tss/sim/counted_dynamics.hpp"

namespace tss::inverse {

template <model::RotorcraftModel Model>
class QuasiSteadyBalance {
 public:
  static constexpr int kInternal = model::internal_state_size_v<Model>;
  static constexpr int kUnknowns = 3 + kInternal;  // u_F_bar, then the internal states
  using State = model::StateOf<Model>;
  using Unknowns = Eigen::Matrix<double, kUnknowns, 1>;

  struct Outcome {
    core::Vector3<double> fast_controls;   // u_F_bar = (delta_A, delta_B, delta_P)
    core::Vector3<double> acceleration_I;  // V_dot_I, m/s^2
  };

  // Newton stops when the angular acceleration (and internal-state rates) are below this:
  // far below anything that moves the helicopter over one slow interval.
  static constexpr double kTolerance = 1e-13;
  // Chord steps: the linear-aero model needs one (eq. 20 is exact for it); a nonlinear model
  // converges linearly, by about two orders of magnitude per step at the Bo-105's slow
  // intervals, so that 12 reach kTolerance far from the chord's trim (the nonlinear
  // model's test NonlinearSlowProblem).
  static constexpr int kMaxSteps = 12;

  // jacobian_update: kFresh differences the Jacobian at every Newton iterate (the textbook
  // method); otherwise the chord Jacobian of prepare() serves the whole interval.
  QuasiSteadyBalance(sim::CountedDynamics<Model>& dynamics, const State& trim_state,
                     const core::Control& trim_control, bool neglect_fast_control_forces,
                     numerics::JacobianUpdate jacobian_update = numerics::JacobianUpdate::kFixed)
      : f_(dynamics),
        trim_control_(trim_control),
        neglect_(neglect_fast_control_forces),
        update_(jacobian_update == numerics::JacobianUpdate::kFresh
                    ? numerics::JacobianUpdate::kFresh
                    : numerics::JacobianUpdate::kFixed) {
    guess_ << trim_control(core::kDeltaA), trim_control(core::kDeltaB), trim_control(core::kDeltaP);
    guess_.template tail<kInternal>() = trim_state.template tail<kInternal>();
  }

  // The chord Jacobian at the interval's start, from the last solution (the trim's fast
  // controls before the first).
  void prepare(const core::Vector3<double>& position_I, const core::Vector3<double>& velocity_I,
               const SlowControl& z) {
    const State x = state_at(position_I, velocity_I, z);
    auto r = [&](const Unknowns& w, bool) { return residual(x, z, w); };
    numerics::NewtonSettings settings;
    settings.finite_difference_step = 1e-6;
    const Eigen::FullPivLU<Eigen::Matrix<double, kUnknowns, kUnknowns>> lu(
        numerics::finite_difference_jacobian<kUnknowns>(r, guess_, r(guess_, false), settings));
    jacobian_.inverse = lu.inverse();
    jacobian_.valid = true;
  }

  Outcome solve(const core::Vector3<double>& position_I, const core::Vector3<double>& velocity_I,
                const SlowControl& z) {
    const State x = state_at(position_I, velocity_I, z);
    State xdot;
    numerics::NewtonSettings settings;
    settings.max_iterations = kMaxSteps;
    settings.tolerance = kTolerance;
    settings.update = update_;
    settings.finite_difference_step = 1e-6;
    const auto outcome = numerics::solve_newton<kUnknowns>(
        [&](const Unknowns& w, bool) { return residual(x, z, w, &xdot); }, guess_, settings,
        jacobian_);
    // The next solve (a nearby z) starts here: a nonlinear model then needs a step or two.
    if (outcome.status == core::SolverStatus::kConverged) guess_ = outcome.x;
    Outcome q{outcome.x.template head<3>(), core::velocity_I(xdot)};
    if (neglect_) {
      // The paper's Fig. 10 comparison: fast controls at trim in the force equations.
      Unknowns at_trim = outcome.x;
      at_trim.template head<3>() << trim_control_(core::kDeltaA), trim_control_(core::kDeltaB),
          trim_control_(core::kDeltaP);
      State with_trim_controls;
      residual(x, z, at_trim, &with_trim_controls);
      q.acceleration_I = core::velocity_I(with_trim_controls);
    }
    return q;
  }

  static core::Control control_of(const SlowControl& z, const core::Vector3<double>& fast) {
    core::Control u;
    u << fast(0), fast(1), z(0), fast(2);
    return u;
  }

 private:
  static State state_at(const core::Vector3<double>& position_I,
                        const core::Vector3<double>& velocity_I, const SlowControl& z) {
    State x = State::Zero();
    core::velocity_I(x) = velocity_I;
    core::position_I(x) = position_I;
    x(core::kPhi) = z(1);
    x(core::kTheta) = z(2);
    x(core::kPsi) = z(3);
    return x;
  }

  // (omega_dot_B, internal-state derivatives) at x with the unknowns w set; x_dot out.
  Unknowns residual(State x, const SlowControl& z, const Unknowns& w, State* xdot_out = nullptr) {
    x.template tail<kInternal>() = w.template tail<kInternal>();
    const State xdot = f_(x, control_of(z, w.template head<3>()));
    if (xdot_out) *xdot_out = xdot;
    Unknowns r;
    r.template head<3>() = core::rates_B(xdot);
    r.template tail<kInternal>() = xdot.template tail<kInternal>();
    return r;
  }

  sim::CountedDynamics<Model>& f_;
  core::Control trim_control_;
  bool neglect_;
  numerics::JacobianUpdate update_;
  Unknowns guess_;  // where the next solve starts: the last converged solution, at first the trim
  numerics::NewtonJacobian<kUnknowns> jacobian_;
};

}  // namespace tss::inverse
