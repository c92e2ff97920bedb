// The windowed cross-spectral estimate (spectral_estimate.hpp).
#include "tss/hq/spectral_estimate.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace tss::hq {

namespace {

std::vector<double> centred(const std::vector<double>& v) {
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  std::vector<double> c(v);
  for (double& x : c) x -= mean;
  return c;
}

// Samples in one window at omega: long enough for the options' cycles, within the record.
std::size_t window_length(double omega, std::size_t n, double dt_s, const SpectralOptions& o) {
  const double record_s = double(n) * dt_s;
  const double max_window_s = 2.0 * record_s / double(o.min_windows + 1);
  const double window_s = std::clamp(o.cycles_per_window * 2.0 * std::numbers::pi / omega,
                                     std::min(o.min_window_s, max_window_s), max_window_s);
  return std::max<std::size_t>(8, std::size_t(window_s / dt_s));
}

// The Hann-windowed Fourier sum of v[start, start + length) at omega.
std::complex<double> windowed_transform(const std::vector<double>& v, std::size_t start,
                                        std::size_t length, double omega, double dt_s) {
  std::complex<double> sum = 0.0;
  for (std::size_t k = 0; k < length; ++k) {
    const double hann =
        0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * double(k) / double(length - 1));
    sum += v[start + k] * std::polar(hann, -omega * double(k) * dt_s);
  }
  return sum;
}

}  // namespace

MultiInputResponse estimate_multi_input_response(const std::vector<MultiInputRecord>& records,
                                                 double dt_s,
                                                 const std::vector<double>& omega_rad_s,
                                                 const SpectralOptions& options) {
  if (records.empty() || records.front().inputs.empty() || !(dt_s > 0.0))
    throw std::invalid_argument("estimate_multi_input_response: at least one record and input");
  const std::size_t m = records.front().inputs.size();
  struct Centred {
    std::vector<std::vector<double>> inputs;
    std::vector<double> output;
  };
  std::vector<Centred> data;
  for (const auto& r : records) {
    if (r.inputs.size() != m) throw std::invalid_argument("records with different input counts");
    Centred c;
    for (const auto& in : r.inputs) {
      if (in.size() != r.output.size() || in.size() < 16)
        throw std::invalid_argument("input and output records of equal length >= 16");
      c.inputs.push_back(centred(in));
    }
    c.output = centred(r.output);
    data.push_back(std::move(c));
  }
  MultiInputResponse out;
  for (const double w : omega_rad_s) {
    Eigen::MatrixXcd gxx = Eigen::MatrixXcd::Zero(Eigen::Index(m), Eigen::Index(m));
    Eigen::VectorXcd gxy = Eigen::VectorXcd::Zero(Eigen::Index(m));
    double gyy = 0.0;
    for (const Centred& c : data) {
      const std::size_t n = c.output.size();
      const std::size_t length = window_length(w, n, dt_s, options), hop = length / 2;
      for (std::size_t start = 0; start + length <= n; start += hop) {
        Eigen::VectorXcd X(static_cast<Eigen::Index>(m));
        for (std::size_t i = 0; i < m; ++i)
          X(Eigen::Index(i)) = windowed_transform(c.inputs[i], start, length, w, dt_s);
        const std::complex<double> Y = windowed_transform(c.output, start, length, w, dt_s);
        gxx += X.conjugate() * X.transpose();
        gxy += X.conjugate() * Y;
        gyy += std::norm(Y);
      }
    }
    const Eigen::VectorXcd H = gxx.ldlt().solve(gxy);
    out.omega_rad_s.push_back(w);
    out.response.emplace_back(H.data(), H.data() + H.size());
    const double explained = (gxy.adjoint() * H)(0).real();
    out.coherence.push_back(gyy > 0.0 ? std::clamp(explained / gyy, 0.0, 1.0) : 0.0);
  }
  return out;
}

IdentifiedResponse estimate_frequency_response(const std::vector<double>& input,
                                               const std::vector<double>& output, double dt_s,
                                               const std::vector<double>& omega_rad_s,
                                               const SpectralOptions& options) {
  if (input.size() != output.size() || input.size() < 16 || !(dt_s > 0.0))
    throw std::invalid_argument("estimate_frequency_response: records of equal length >= 16");
  const MultiInputResponse miso =
      estimate_multi_input_response({{{input}, output}}, dt_s, omega_rad_s, options);
  IdentifiedResponse r;
  r.omega_rad_s = miso.omega_rad_s;
  r.coherence = miso.coherence;
  for (const auto& h : miso.response) r.response.push_back(h[0]);
  return r;
}

}  // namespace tss::hq
