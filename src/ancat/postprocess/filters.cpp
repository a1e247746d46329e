#include "ancat/postprocess/filters.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace ancat::postprocess {

std::vector<Biquad> butterworth_lowpass(int order, double cutoff_hz, double sample_rate_hz) {
  if (order < 1 || order > 12) throw std::invalid_argument("Butterworth order must be in [1, 12]");
  if (!(cutoff_hz > 0.0 && cutoff_hz < 0.5 * sample_rate_hz))
    throw std::invalid_argument("cut-off must lie in (0, Nyquist)");
  const double fs2 = 2.0 * sample_rate_hz;
  const double warped = fs2 * std::tan(std::numbers::pi * cutoff_hz / sample_rate_hz);  // rad/s
  std::vector<Biquad> sections;
  // Analog poles s_k = ωc·exp(iπ(2k + N + 1)/(2N)), k = 0…N−1, in conjugate pairs; bilinear z = (fs2 +
  // s)/(fs2 − s).
  for (int k = 0; k < order / 2; ++k) {
    const double angle = std::numbers::pi * (2.0 * k + order + 1.0) / (2.0 * order);
    const std::complex<double> s = warped * std::complex<double>(std::cos(angle), std::sin(angle));
    const std::complex<double> z = (fs2 + s) / (fs2 - s);
    Biquad q;
    q.a1 = -2.0 * z.real();
    q.a2 = std::norm(z);
    // Zeros at z = −1 (double); unit DC gain.
    const double gain = (1.0 + q.a1 + q.a2) / 4.0;
    q.b0 = gain;
    q.b1 = 2.0 * gain;
    q.b2 = gain;
    sections.push_back(q);
  }
  if (order % 2 == 1) {
    const double z = (fs2 - warped) / (fs2 + warped);  // real pole s = −ωc
    Biquad q;
    q.a1 = -z;
    const double gain = (1.0 - z) / 2.0;
    q.b0 = gain;
    q.b1 = gain;
    sections.push_back(q);
  }
  return sections;
}

std::vector<double> filter(const std::vector<Biquad>& sections, const std::vector<double>& x) {
  std::vector<double> y = x;
  if (y.empty()) return y;
  for (const Biquad& q : sections) {
    // Transposed direct form II, started in the steady state of a constant input y[0].
    const double x0 = y[0];
    const double g = (q.b0 + q.b1 + q.b2) / (1.0 + q.a1 + q.a2);
    const double y0 = g * x0;
    double z2 = q.b2 * x0 - q.a2 * y0;
    double z1 = q.b1 * x0 - q.a1 * y0 + z2;
    for (double& v : y) {
      const double in = v;
      const double out = q.b0 * in + z1;
      z1 = q.b1 * in - q.a1 * out + z2;
      z2 = q.b2 * in - q.a2 * out;
      v = out;
    }
  }
  return y;
}

std::vector<double> filtfilt(const std::vector<Biquad>& sections, const std::vector<double>& x, int padding) {
  const auto n = static_cast<long>(x.size());
  if (n < 2) return x;
  const long pad = std::clamp<long>(padding, 0, n - 1);
  std::vector<double> extended;
  extended.reserve(static_cast<std::size_t>(n + 2 * pad));
  for (long i = pad; i >= 1; --i) extended.push_back(2.0 * x[0] - x[static_cast<std::size_t>(i)]);
  extended.insert(extended.end(), x.begin(), x.end());
  for (long i = 1; i <= pad; ++i)
    extended.push_back(2.0 * x[static_cast<std::size_t>(n - 1)] - x[static_cast<std::size_t>(n - 1 - i)]);
  std::vector<double> y = filter(sections, extended);
  std::reverse(y.begin(), y.end());
  y = filter(sections, y);
  std::reverse(y.begin(), y.end());
  return {y.begin() + pad, y.begin() + pad + n};
}

std::vector<double> lowpass_zero_phase(const std::vector<double>& x, double sample_rate_hz, double cutoff_hz,
                                       int order) {
  const int padding = static_cast<int>(std::ceil(3.0 * sample_rate_hz / cutoff_hz));
  return filtfilt(butterworth_lowpass(order, cutoff_hz, sample_rate_hz), x, padding);
}

}  // namespace ancat::postprocess
