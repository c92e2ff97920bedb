#pragma once
// A frequency response from an input and an output record, as flight-test identification
// estimates it: H = G_xy / G_xx from Hann-windowed segments (50 % overlap), with the coherence
// gamma^2 = |G_xy|^2 / (G_xx G_yy) saying where the estimate can be trusted. The window is long
// enough for `cycles_per_window` periods of each frequency (within the record's limits), so a
// low frequency is resolved and a high one averaged over many segments.
#include <complex>
#include <vector>

namespace tss::hq {

// Long windows resolve a lightly damped mode (the Dutch roll near 2 rad/s at 60 kt): with 8
// cycles per window the nonlinear Bo-105's yaw response there came out within 1.45 dB and
// 5.5 deg of its linearisation, with 32 within 0.53 dB and 3.1 deg (tss_inverse hq
// bo105_nonlinear --speed-kt 60 --sweep; docs/hq.md).
struct SpectralOptions {
  double cycles_per_window = 32.0;
  double min_window_s = 4.0;
  int min_windows = 3;  // the window is at most 2 T / (min_windows + 1) of a record of T s
};

struct IdentifiedResponse {
  std::vector<double> omega_rad_s;
  std::vector<std::complex<double>> response;  // H(j omega)
  std::vector<double> coherence;               // gamma^2, 0..1
};

// One record of a multi-input identification: m input channels and one output, sampled alike.
struct MultiInputRecord {
  std::vector<std::vector<double>> inputs;
  std::vector<double> output;
};

// The responses of the output to each of the m inputs at once (multi-input conditioning, as
// CIFER's MISO does): the cross-spectra of every record's windows summed, H = G_xx^-1 G_xy with
// G_xx the m x m input spectral matrix. Records that each excite mainly one input (a sweep per
// axis, the others moved only by a stabilising feedback) make G_xx well conditioned, and the
// off-axis inputs' share of the output is then not counted as the on-axis response's.
// `coherence` is the multiple coherence of the output with all inputs.
struct MultiInputResponse {
  std::vector<double> omega_rad_s;
  std::vector<std::vector<std::complex<double>>> response;  // [frequency][input]
  std::vector<double> coherence;
};
MultiInputResponse estimate_multi_input_response(const std::vector<MultiInputRecord>& records,
                                                 double dt_s,
                                                 const std::vector<double>& omega_rad_s,
                                                 const SpectralOptions& options = {});

// input, output: samples every dt_s (their means are removed); omega_rad_s: where to estimate.
IdentifiedResponse estimate_frequency_response(const std::vector<double>& input,
                                               const std::vector<double>& output, double dt_s,
                                               const std::vector<double>& omega_rad_s,
                                               const SpectralOptions& options = {});

}  // namespace tss::hq
