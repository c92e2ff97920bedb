#pragma once
// The classic fourth-order Runge-Kutta step for y' = f(t, y), generic in the vector type
// (a model's state, the attitude filter's (y, y_dot), the slow predictor's (R, V)). Every
// integration in the library goes through it. Fixed-size vectors allocate nothing.
namespace tss::numerics {

// f(t, y) -> y_dot, of y's type (or an expression convertible to it).
template <typename Vector, typename Derivative>
Vector rk4_step(Derivative&& f, double t, const Vector& y, double h) {
  const Vector k1 = f(t, y);
  const Vector k2 = f(t + 0.5 * h, Vector(y + 0.5 * h * k1));
  const Vector k3 = f(t + 0.5 * h, Vector(y + 0.5 * h * k2));
  const Vector k4 = f(t + h, Vector(y + h * k3));
  return y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace tss::numerics
