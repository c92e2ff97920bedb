#pragma once
// Natural cubic spline through (t_k, y_k): C2, for the `table` trajectory kind.
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "tss/trajectory/scalar_function.hpp"

namespace tss::trajectory {

class CubicSpline final : public ScalarFunction {
 public:
  CubicSpline(std::vector<double> t, std::vector<double> y) : t_(std::move(t)), y_(std::move(y)) {
    const auto n = t_.size();
    if (n < 2 || y_.size() != n) throw std::invalid_argument("spline needs two or more points");
    m_.assign(n, 0.0);  // second derivatives; natural ends
    if (n > 2) {
      // The tridiagonal system of the inner second derivatives, by the Thomas algorithm
      // (O(n): a flight's thousands of samples as well as a table's rows).
      std::vector<double> diagonal(n - 2), upper(n - 2), rhs(n - 2);
      for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = t_[i] - t_[i - 1], h1 = t_[i + 1] - t_[i];
        diagonal[i - 1] = (h0 + h1) / 3.0;
        upper[i - 1] = h1 / 6.0;
        rhs[i - 1] = (y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0;
        if (i > 1) {  // eliminate the sub-diagonal h0 / 6 with the row above
          const double f = (h0 / 6.0) / diagonal[i - 2];
          diagonal[i - 1] -= f * upper[i - 2];
          rhs[i - 1] -= f * rhs[i - 2];
        }
      }
      for (std::size_t i = n - 2; i-- > 0;) {
        const double next = i + 3 < n ? m_[i + 2] : 0.0;
        m_[i + 1] = (rhs[i] - upper[i] * next) / diagonal[i];
      }
    }
  }

  Derivatives3 eval(double t) const override {
    // The interval [t_k, t_k+1] holding t (the first for t <= t_1, the last beyond).
    const auto above = std::lower_bound(t_.begin() + 1, t_.end() - 1, t);
    const std::size_t k = static_cast<std::size_t>(above - t_.begin()) - 1;
    const double h = t_[k + 1] - t_[k];
    // Outside the table: straight on with the end slope. The natural ends have zero curvature,
    // so this stays C2 (the solvers look ahead past the last row, and start at the first).
    if (t < t_.front() || t > t_.back()) {
      const bool before = t < t_.front();
      const double t_end = before ? t_.front() : t_.back();
      const Derivatives3 end = eval(t_end);
      return {end.value + end.d1 * (t - t_end), end.d1, 0.0, 0.0};
    }
    const double a = (t_[k + 1] - t) / h, b = (t - t_[k]) / h;
    const double value = a * y_[k] + b * y_[k + 1] +
                         ((a * a * a - a) * m_[k] + (b * b * b - b) * m_[k + 1]) * h * h / 6.0;
    const double d1 = (y_[k + 1] - y_[k]) / h - (3 * a * a - 1) * h * m_[k] / 6.0 +
                      (3 * b * b - 1) * h * m_[k + 1] / 6.0;
    const double d2 = a * m_[k] + b * m_[k + 1];
    const double d3 = (m_[k + 1] - m_[k]) / h;
    return {value, d1, d2, d3};
  }

 private:
  std::vector<double> t_, y_, m_;
};

}  // namespace tss::trajectory
