#pragma once
// A weak stabilising feedback for simulated frequency sweeps of a bare airframe that is
// unstable at hover (as a flight-test pilot keeps the aircraft near trim during a sweep): the
// discrete linear-quadratic regulator of the linearisation, u = u_trim - K (x - x_trim), with
// Bryson weights (1 / largest acceptable excursion^2). The excursions allowed are large and the
// control weight high, so the loop closes well below the sweep's band of interest (about 1-20
// rad/s) and barely moves the off-axis controls there; the frequency response is identified
// from the control actually applied, so the on-axis feedback does not bias it.
#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

namespace tss::hq {

struct StabilizerWeights {
  double velocity_mps = 2.0;
  double rate_rad_s = 0.5;
  double attitude_rad = 0.1;
  double position_m = 20.0;
  double control_fraction = 0.5;  // of each control's full range
};

// K (4 x n) for x' = A x + B u sampled every dt_s; control_range: max - min per control.
inline Eigen::MatrixXd stabilizing_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                        const Eigen::Vector4d& control_range, double dt_s,
                                        const StabilizerWeights& w = {}) {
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
