// The sweep's stabilising regulator (stabilizer.hpp).
#include "tss/hq/stabilizer.hpp"

#include <algorithm>
#include <unsupported/Eigen/MatrixFunctions>

namespace tss::hq {

Eigen::MatrixXd stabilizing_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                 const Eigen::Vector4d& control_range, double dt_s,
                                 const StabilizerWeights& w) {
  const Eigen::Index n = A.rows(), m = B.cols();
  // Zero-order-hold discretisation from the matrix exponential of [[A, B], [0, 0]] dt.
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * dt_s;
  M.topRightCorner(n, m) = B * dt_s;
  const Eigen::MatrixXd E = M.exp();
  const Eigen::MatrixXd Ad = E.topLeftCorner(n, n), Bd = E.topRightCorner(n, m);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);  // internal states (rotor, inflow): free
  const auto inv2 = [](double v) { return 1.0 / (v * v); };
  for (int i = 0; i < 3; ++i) {
    q(i) = inv2(w.velocity_mps);
    q(3 + i) = inv2(w.rate_rad_s);
    q(6 + i) = inv2(w.attitude_rad);
    q(9 + i) = inv2(w.position_m);
  }
  Eigen::VectorXd r(m);
  for (Eigen::Index i = 0; i < m; ++i) r(i) = inv2(w.control_fraction * control_range(i));
  const Eigen::MatrixXd Q = q.asDiagonal(), R = r.asDiagonal();
  Eigen::MatrixXd P = Q, K = Eigen::MatrixXd::Zero(m, n);
  for (int k = 0; k < 200000; ++k) {  // the Riccati difference equation to its fixed point
    const Eigen::MatrixXd S = R + Bd.transpose() * P * Bd;
    K = S.ldlt().solve(Bd.transpose() * P * Ad);
    const Eigen::MatrixXd next = Q + Ad.transpose() * P * (Ad - Bd * K);
    const double change = (next - P).norm() / std::max(1.0, next.norm());
    P = 0.5 * (next + next.transpose());
    if (change < 1e-12) break;
  }
  return K;
}

}  // namespace tss::hq
