#pragma once
// A weak stabilising feedback for simulated frequency sweeps of a bare airframe that is
// unstable at hover (as a flight-test pilot keeps the aircraft near trim during a sweep): the
// discrete linear-quadratic regulator of the linearisation, u = u_trim - K (x - x_trim), with
// Bryson weights (1 / largest acceptable excursion^2). The excursions allowed are large and the
// control weight high, so the loop closes well below the sweep's band of interest (about 1-20
// rad/s) and barely moves the off-axis controls there; the frequency response is identified
// from the control actually applied, so the on-axis feedback does not bias it.
#include <Eigen/Dense>

namespace tss::hq {

struct StabilizerWeights {
  double velocity_mps = 2.0;
  double rate_rad_s = 0.5;
  double attitude_rad = 0.1;
  double position_m = 20.0;
  double control_fraction = 0.5;  // of each control's full range
};

// K (4 x n) for x' = A x + B u sampled every dt_s; control_range: max - min per control.
// Compiled once (src/hq/stabilizer.cpp: the matrix exponential and the Riccati iteration).
Eigen::MatrixXd stabilizing_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                 const Eigen::Vector4d& control_range, double dt_s,
                                 const StabilizerWeights& w = {});

}  // namespace tss::hq
