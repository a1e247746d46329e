#include "ancat/postprocess/filters.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace ancat::postprocess {
namespace {

constexpr double kRate = 1000.0;  // Hz

std::vector<double> sine(double frequency, int samples, double phase = 0.0) {
  std::vector<double> x(static_cast<std::size_t>(samples));
  for (int i = 0; i < samples; ++i)
    x[static_cast<std::size_t>(i)] = std::sin(2.0 * std::numbers::pi * frequency * i / kRate + phase);
  return x;
}

/// Amplitude √2·RMS of a sine over the central half (a whole number of periods in these tests).
double central_amplitude(const std::vector<double>& y) {
  double squares = 0.0;
  const std::size_t begin = y.size() / 4, end = 3 * y.size() / 4;
  for (std::size_t i = begin; i < end; ++i) squares += y[i] * y[i];
  return std::sqrt(2.0 * squares / static_cast<double>(end - begin));
}

/// |H(f)|² of the digital Butterworth filter (bilinear transform), the gain of filtfilt.
double squared_gain(double f, double fc, int order) {
  const double ratio = std::tan(std::numbers::pi * f / kRate) / std::tan(std::numbers::pi * fc / kRate);
  return 1.0 / (1.0 + std::pow(ratio, 2 * order));
}

TEST(Butterworth, ZeroPhaseGainMatchesTheAnalyticResponse) {
  for (int order : {2, 3, 4, 6}) {
    const double fc = 20.0;
    for (double f : {2.0, 10.0, 20.0, 35.0, 60.0}) {
      const std::vector<double> y = lowpass_zero_phase(sine(f, 4000), kRate, fc, order);
      const double expected = squared_gain(f, fc, order);
      EXPECT_NEAR(central_amplitude(y), expected, 2e-3 * std::max(expected, 1e-2))
          << "order " << order << ", f = " << f << " Hz";
    }
  }
}

TEST(Butterworth, AtTheCutOffTheZeroPhaseGainIsOneHalf) {
  const std::vector<double> y = lowpass_zero_phase(sine(200.0, 5000), kRate, 200.0, 4);
  EXPECT_NEAR(central_amplitude(y), 0.5, 2e-3);
}

TEST(Butterworth, NoPhaseShiftAndConstantsPassUnchangedToTheEdges) {
  const std::vector<double> x = sine(5.0, 2000, 0.3);
  const std::vector<double> y = lowpass_zero_phase(x, kRate, 20.0, 4);
  // A 5 Hz sine keeps its zero crossings (no delay) within one sample.
  for (std::size_t i = 500; i + 1 < 1500; ++i)
    if ((x[i] > 0.0) != (x[i + 1] > 0.0)) {
      EXPECT_NE((y[i - 1] > 0.0), (y[i + 2] > 0.0)) << "sample " << i;
    }
  const std::vector<double> constant(300, 117.5);
  for (double v : lowpass_zero_phase(constant, kRate, 20.0, 4)) EXPECT_NEAR(v, 117.5, 1e-9);
}

TEST(Butterworth, SymmetricPulseStaysSymmetric) {
  // A Gaussian pulse centred in the record: zero-phase filtering keeps it symmetric about its
  // centre (a causal filter would delay and skew it).
  std::vector<double> x(1001);
  for (int i = 0; i <= 1000; ++i)
    x[static_cast<std::size_t>(i)] = std::exp(-0.5 * std::pow((i - 500) / 8.0, 2));
  const std::vector<double> y = lowpass_zero_phase(x, kRate, 20.0, 4);
  double worst = 0.0;
  for (int k = 1; k <= 400; ++k)
    worst = std::max(worst,
                     std::abs(y[static_cast<std::size_t>(500 - k)] - y[static_cast<std::size_t>(500 + k)]));
  EXPECT_LT(worst, 1e-9);
  EXPECT_EQ(std::max_element(y.begin(), y.end()) - y.begin(), 500);
  const std::vector<double> causal = filter(butterworth_lowpass(4, 20.0, kRate), x);
  EXPECT_GT(std::max_element(causal.begin(), causal.end()) - causal.begin(), 505);  // the causal pass delays
}

TEST(Butterworth, RejectsCutOffAboveNyquist) {
  EXPECT_THROW(butterworth_lowpass(4, 600.0, kRate), std::invalid_argument);
  EXPECT_THROW(butterworth_lowpass(0, 20.0, kRate), std::invalid_argument);
}

}  // namespace
}  // namespace ancat::postprocess
