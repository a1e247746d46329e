#pragma once
/// \file
/// Pure functions on uniformly sampled series: digital Butterworth low-pass filters as
/// second-order sections (bilinear transform with pre-warping) and zero-phase forward–backward
/// filtering, usable on simulated and measured signals alike (methods.md §6).

#include <vector>

namespace ancat::postprocess {

/// One second-order section y = (b0 + b1 z⁻¹ + b2 z⁻²)/(1 + a1 z⁻¹ + a2 z⁻²) x.
struct Biquad {
  double b0 = 1.0, b1 = 0.0, b2 = 0.0;  ///< numerator
  double a1 = 0.0, a2 = 0.0;            ///< denominator (a0 = 1)
};

/// Digital Butterworth low-pass of `order` (1–12) with cut-off `cutoff_hz` at sampling rate
/// `sample_rate_hz` (cutoff below Nyquist); |H(f)|² = 1/(1 + (tan(πf/fs)/tan(πfc/fs))^(2N)).
std::vector<Biquad> butterworth_lowpass(int order, double cutoff_hz, double sample_rate_hz);

/// Causal filtering through the sections, each started in its steady state for x[0].
std::vector<double> filter(const std::vector<Biquad>& sections, const std::vector<double>& x);

/// Zero-phase filtering: forward, then backward (gain |H|², no phase shift), with odd
/// extension of `padding` samples at both ends (default: three periods of the cut-off) to keep
/// the edges free of start-up transients.
std::vector<double> filtfilt(const std::vector<Biquad>& sections, const std::vector<double>& x, int padding);

/// Convenience: zero-phase Butterworth low-pass (order, cut-off) with the default padding.
std::vector<double> lowpass_zero_phase(const std::vector<double>& x, double sample_rate_hz, double cutoff_hz,
                                       int order = 4);

}  // namespace ancat::postprocess
