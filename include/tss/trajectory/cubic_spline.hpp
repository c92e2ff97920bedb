#pragma once
// Natural cubic spline through (t_k, y_k): C2, for the `table` trajectory kind.
#include <Eigen/Dense>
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
      Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n - 2, n - 2);
      Eigen::VectorXd b(n - 2);
      for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = t_[i] - t_[i - 1], h1 = t_[i + 1] - t_[i];
        A(i - 1, i - 1) = (h0 + h1) / 3.0;
        if (i > 1) A(i - 1, i - 2) = h0 / 6.0;
        if (i + 2 < n) A(i - 1, i) = h1 / 6.0;
        b(i - 1) = (y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0;
      }
      const Eigen::VectorXd m = A.ldlt().solve(b);
      for (std::size_t i = 1; i + 1 < n; ++i) m_[i] = m(i - 1);
    }
  }

  Derivatives3 eval(double t) const override {
    std::size_t k = 0;
    while (k + 2 < t_.size() && t > t_[k + 1]) ++k;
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
