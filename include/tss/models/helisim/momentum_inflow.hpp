#pragma once
// Uniform momentum (Glauert) inflow of a rotor whose thrust is affine in the inflow:
//   2 lambda_i sqrt(mu^2 + (lambda_i - mu_z)^2) = C_T(lambda_i) = c0 + c1 lambda_i,
// all non-dimensional on the tip speed; mu_z is the hub's velocity along the shaft, positive
// down (into the wake), so the total inflow through the disc is lambda = lambda_i - mu_z.
// The blade-element thrust of helisim/ is exactly affine in lambda_i for a given wake skew,
// which is why the solution is a scalar root and not a rotor iteration.
#include <cmath>

namespace tss::model::helisim {

// |lambda_i| change at which the inflow iteration stops: far below what any derivative the
// solvers difference (steps of 1e-7 or larger) can see.
inline constexpr double kInflowTolerance = 1e-13;

// Newton's method safeguarded by bisection on [-1, 1] (an induced velocity beyond the tip
// speed is not a rotor); the residual is negative at -1 and positive at 1 for any thrust a
// rotor of the data can make, so the root is always bracketed.
template <typename Scalar>
Scalar solve_glauert_inflow(const Scalar& c0, const Scalar& c1, const Scalar& mu,
                            const Scalar& mu_z) {
  using std::abs;
  using std::sqrt;
  auto residual = [&](const Scalar& li, Scalar* slope) {
    const Scalar lam = li - mu_z;
    const Scalar V = sqrt(mu * mu + lam * lam + Scalar(1e-30));
    if (slope) *slope = Scalar(2) * V + Scalar(2) * li * lam / V - c1;
    return Scalar(2) * li * V - (c0 + c1 * li);
  };
  Scalar lo(-1), hi(1);
  // Start from the hover or high-speed estimate at the thrust coefficient c0, whichever is
  // smaller.
  Scalar li = c0 >= Scalar(0) ? sqrt(c0 / Scalar(2) + Scalar(1e-30)) : -sqrt(-c0 / Scalar(2));
  if (abs(mu) > Scalar(1e-3)) {
    const Scalar forward = c0 / (Scalar(2) * abs(mu));
    if (abs(forward) < abs(li)) li = forward;
  }
  for (int iteration = 0; iteration < 60; ++iteration) {
    Scalar slope;
    const Scalar g = residual(li, &slope);
    if (g < Scalar(0))
      lo = li;
    else
      hi = li;
    Scalar next = li - g / slope;
    if (!(next > lo && next < hi)) next = Scalar(0.5) * (lo + hi);  // Newton left the bracket
    const Scalar step = next - li;
    li = next;
    if (abs(step) < Scalar(kInflowTolerance)) break;
  }
  return li;
}

// First-harmonic wake-skew gradient (Coleman): lambda_i(r, psi) = lambda_i0 (1 + k_x r cos psi),
// psi from the downwind side, k_x = tan(chi / 2) with chi the wake skew angle from the shaft,
// tan(chi / 2) = mu / (V + lambda).
template <typename Scalar>
Scalar coleman_gradient(const Scalar& mu, const Scalar& lambda) {
  using std::sqrt;
  const Scalar V = sqrt(mu * mu + lambda * lambda);
  const Scalar denominator = V + lambda;
  if (!(denominator > Scalar(1e-12))) return Scalar(1);  // wake flat on the disc: chi = 90 deg
  return mu / denominator;
}

}  // namespace tss::model::helisim
