#include "ancat/identification/subspace.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "ancat/identification/preprocess.hpp"
#include "ancat/identification/rayleigh_fit.hpp"
#include "ancat/identification/stabilisation.hpp"

namespace ancat::identification {
namespace {

/// A lightly damped mode of the synthetic structure.
struct TrueMode {
  double f, zeta;
  std::vector<double> shape;  // one entry per channel
};

const std::vector<TrueMode> kModes{
    {1.1, 0.02, {1.0, 0.6}}, {2.7, 0.01, {0.8, -1.0}}, {6.3, 0.015, {0.5, 0.9}}};

/// Platform-independent standard normals (Box–Muller on mt19937_64's 53-bit uniforms).
struct Normal {
  std::mt19937_64 engine;
  explicit Normal(std::uint64_t seed) : engine(seed) {}
  double uniform() { return (static_cast<double>(engine() >> 11) + 0.5) / 9007199254740992.0; }
  double operator()() {
    return std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * std::numbers::pi * uniform());
  }
};

/// Exact state transition of q'' + 2ζω q' + ω² q = 0 over dt: (q, v) → Φ (q, v).
Eigen::Matrix2d transition(const TrueMode& m, double dt) {
  const double w = 2.0 * std::numbers::pi * m.f, s = m.zeta * w, wd = w * std::sqrt(1.0 - m.zeta * m.zeta);
  const double e = std::exp(-s * dt), c = std::cos(wd * dt), sn = std::sin(wd * dt);
  Eigen::Matrix2d phi;
  phi << e * (c + s / wd * sn), e * sn / wd, -e * w * w / wd * sn, e * (c - s / wd * sn);
  return phi;
}

/// Free decay of all modes from unit velocities, `channels` outputs, with white measurement noise
/// of `noise` × the signal's RMS.
Record free_decay(double rate, double duration, int channels, double noise, std::uint64_t seed,
                  const std::vector<TrueMode>& modes = kModes) {
  const auto n = static_cast<Eigen::Index>(duration * rate);
  Record y = Record::Zero(channels, n);
  for (const TrueMode& m : modes) {
    const Eigen::Matrix2d phi = transition(m, 1.0 / rate);
    Eigen::Vector2d x(0.0, 2.0 * std::numbers::pi * m.f * 0.01);
    for (Eigen::Index k = 0; k < n; ++k) {
      for (int c = 0; c < channels; ++c) y(c, k) += m.shape[static_cast<std::size_t>(c)] * x(0);
      x = phi * x;
    }
  }
  Normal normal(seed);
  const double rms = std::sqrt(y.squaredNorm() / static_cast<double>(y.size()));
  for (Eigen::Index k = 0; k < y.size(); ++k) y.data()[k] += noise * rms * normal();
  return y;
}

/// Stationary response to white-noise forcing (an impulse on every mode's velocity each step),
/// with white measurement noise of `noise` × the RMS.
Record ambient(double rate, double duration, int channels, double noise, std::uint64_t seed) {
  const auto n = static_cast<Eigen::Index>(duration * rate);
  Record y = Record::Zero(channels, n);
  Normal normal(seed);
  for (const TrueMode& m : kModes) {
    const Eigen::Matrix2d phi = transition(m, 1.0 / rate);
    Eigen::Vector2d x(0.0, 0.0);
    for (Eigen::Index k = -2000; k < n; ++k) {  // 2000 steps of run-in to the stationary state
      if (k >= 0)
        for (int c = 0; c < channels; ++c) y(c, k) += m.shape[static_cast<std::size_t>(c)] * x(0);
      x = phi * x;
      x(1) += normal();
    }
  }
  const double rms = std::sqrt(y.squaredNorm() / static_cast<double>(y.size()));
  for (Eigen::Index k = 0; k < y.size(); ++k) y.data()[k] += noise * rms * normal();
  return y;
}

/// Every true mode found once, f within 0.5 %, ζ within 10 % (relative); no other mode.
void expect_true_modes(const std::vector<IdentifiedMode>& modes, const std::string& label) {
  ASSERT_EQ(modes.size(), kModes.size()) << label;
  for (std::size_t j = 0; j < kModes.size(); ++j) {
    EXPECT_NEAR(modes[j].frequency_hz, kModes[j].f, 0.005 * kModes[j].f) << label << " mode " << j;
    EXPECT_NEAR(modes[j].damping_ratio, kModes[j].zeta, 0.10 * kModes[j].zeta) << label << " mode " << j;
  }
}

StabilityCriteria band() {
  StabilityCriteria criteria;
  criteria.min_frequency_hz = 0.5;
  criteria.max_frequency_hz = 12.0;
  return criteria;
}

TEST(Subspace, FreeDecayWithNoiseGivesFrequenciesAndDampingOfEveryMode) {
  SubspaceSettings settings;
  settings.method = SubspaceMethod::free_decay;
  settings.max_order = 30;
  for (int channels : {1, 2}) {
    std::vector<Record> passages;
    for (std::uint64_t p = 0; p < 3; ++p) passages.push_back(free_decay(50.0, 30.0, channels, 0.02, 11 + p));
    const SubspaceResult result = identify_poles(passages, 50.0, settings);
    EXPECT_EQ(result.block_rows, 50);  // f_s/(2 f_min)
    const auto status = classify_poles(result, band());
    expect_true_modes(select_modes(result, status, band()), "free decay, l = " + std::to_string(channels));
  }
}

TEST(Subspace, CovarianceDrivenOnAmbientResponseIsUnbiasedWithTheExpectedScatter) {
  // Eight independent 40-minute ambient records (white-noise forcing, 5 % measurement noise, two
  // channels): the frequencies are within 0.5 % in every record; the damping ratio scatters from
  // record to record (statistical error of a finite record, 5-15 % here), so its mean over the
  // records must lie within 3 standard errors and 10 % of the truth.
  SubspaceSettings settings;
  settings.method = SubspaceMethod::covariance;
  settings.max_order = 30;
  settings.block_rows = 100;
  std::vector<std::vector<double>> zeta(kModes.size());
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const SubspaceResult result = identify_poles({ambient(50.0, 2400.0, 2, 0.05, seed)}, 50.0, settings);
    const auto modes = select_modes(result, classify_poles(result, band()), band());
    ASSERT_EQ(modes.size(), kModes.size()) << "record " << seed;
    for (std::size_t j = 0; j < kModes.size(); ++j) {
      EXPECT_NEAR(modes[j].frequency_hz, kModes[j].f, 0.005 * kModes[j].f) << "record " << seed;
      zeta[j].push_back(modes[j].damping_ratio);
      Eigen::VectorXcd truth(2);  // two channels: the mode shapes come out too
      truth << kModes[j].shape[0], kModes[j].shape[1];
      EXPECT_GT(modal_assurance(modes[j].shape, truth), 0.99) << "record " << seed << " mode " << j;
    }
  }
  for (std::size_t j = 0; j < kModes.size(); ++j) {
    double mean = 0.0, squares = 0.0;
    for (double z : zeta[j]) mean += z / 8.0;
    for (double z : zeta[j]) squares += (z - mean) * (z - mean);
    const double standard_error = std::sqrt(squares / 7.0 / 8.0);
    EXPECT_NEAR(mean, kModes[j].zeta, 3.0 * standard_error) << "mode " << j;
    EXPECT_NEAR(mean, kModes[j].zeta, 0.10 * kModes[j].zeta) << "mode " << j;
  }
}

TEST(Subspace, CovarianceDrivenOnCompleteFreeDecays) {
  // Cov-SSI on five one-minute free decays (2 % noise) that die out within the record: with the
  // 1/N covariance every mode within 0.5 % / 10 %; the unbiased 1/(N − k) estimate lowers each ζ
  // by 1/(ωT) (the e^{k/N} factor), as predicted, to within 20 % of that shift.
  std::vector<Record> passages;
  for (std::uint64_t p = 0; p < 5; ++p) passages.push_back(free_decay(50.0, 60.0, 1, 0.02, 21 + p));
  SubspaceSettings settings;
  settings.method = SubspaceMethod::covariance_decay;
  settings.max_order = 30;
  const SubspaceResult result = identify_poles(passages, 50.0, settings);
  const auto decay = select_modes(result, classify_poles(result, band()), band());
  expect_true_modes(decay, "Cov-SSI free decays");
  settings.method = SubspaceMethod::covariance;
  const SubspaceResult biased = identify_poles(passages, 50.0, settings);
  const auto stationary = select_modes(biased, classify_poles(biased, band()), band());
  ASSERT_EQ(stationary.size(), decay.size());
  const double record_s = 60.0 - 1.0 / 50.0;
  for (std::size_t j = 0; j < decay.size(); ++j) {
    const double predicted = 1.0 / (2.0 * std::numbers::pi * kModes[j].f * record_s);
    EXPECT_NEAR(decay[j].damping_ratio - stationary[j].damping_ratio, predicted, 0.2 * predicted)
        << "mode " << j;
  }
}

TEST(Subspace, RayleighCoefficientsOfIdentifiedModesAreRecovered) {
  // Five modes damped by a Rayleigh law (α = 0.3 1/s, β = 6e-4 s: ζ 0.9-2.4 %), three 30 s free
  // decays with 2 % noise, one channel: ERA, stable modes, Rayleigh fit → α, β within 10 %.
  const double alpha = 0.3, beta = 6e-4;
  std::vector<TrueMode> modes;
  for (double f : {1.1, 2.3, 3.6, 5.2, 8.0})
    modes.push_back({f, rayleigh_damping_ratio(alpha, beta, f), {1.0}});
  std::vector<Record> passages;
  for (std::uint64_t p = 0; p < 3; ++p) passages.push_back(free_decay(50.0, 30.0, 1, 0.02, 31 + p, modes));
  SubspaceSettings settings;
  settings.method = SubspaceMethod::free_decay;
  settings.max_order = 30;
  const SubspaceResult result = identify_poles(passages, 50.0, settings);
  const auto found = select_modes(result, classify_poles(result, band()), band());
  ASSERT_EQ(found.size(), modes.size());
  std::vector<double> f, zeta;
  for (const IdentifiedMode& m : found) {
    f.push_back(m.frequency_hz);
    zeta.push_back(m.damping_ratio);
  }
  const RayleighFit fit = fit_rayleigh(f, zeta);
  EXPECT_NEAR(fit.alpha_per_s, alpha, 0.10 * alpha);
  EXPECT_NEAR(fit.beta_s, beta, 0.10 * beta);
  ASSERT_TRUE(fit.alpha_ci95 && fit.beta_ci95);
}

TEST(Subspace, NoiseOnlyGivesNoStableMode) {
  SubspaceSettings settings;
  settings.max_order = 30;
  Record noise(1, 3000);
  Normal normal(99);
  for (Eigen::Index k = 0; k < noise.size(); ++k) noise.data()[k] = normal();
  const SubspaceResult result = identify_poles({noise}, 50.0, settings);
  EXPECT_TRUE(select_modes(result, classify_poles(result, band()), band()).empty());
}

TEST(Subspace, RejectsRecordsTooShortForTheBlockRows) {
  SubspaceSettings settings;
  settings.block_rows = 60;
  EXPECT_THROW(identify_poles({Record::Zero(1, 100)}, 50.0, settings), std::invalid_argument);
  settings.block_rows = 10;
  settings.max_order = 40;
  EXPECT_THROW(identify_poles({Record::Zero(1, 1000)}, 50.0, settings), std::invalid_argument);
}

TEST(Subspace, ADataMatrixAboveTheMemoryLimitIsRefusedWithItsSizeBeforeItIsBuilt) {
  // Free decay, 2 channels, 1000 samples, i = 50: Hankel 100 × 951; with BDCSVD's copy and the
  // thin U, 8·(2·100·951 + 100·100) = 1 601 600 bytes.
  SubspaceSettings settings;
  settings.method = SubspaceMethod::free_decay;
  settings.block_rows = 50;
  const Record y = Record::Random(2, 1000);
  settings.memory_limit_bytes = 1.6e6;
  try {
    identify_poles({y}, 50.0, settings);
    FAIL() << "not refused";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("(100 × 951, block rows 50) and its SVD need about 1.6 MB, above the memory limit of 1.6 MB"),
              std::string::npos)
        << error.what();
  }
  settings.memory_limit_bytes = 1.61e6;  // just above: built and solved
  EXPECT_NO_THROW(identify_poles({y}, 50.0, settings));
  // Covariance-driven: the Toeplitz matrix is l·i square whatever the record's length.
  settings.method = SubspaceMethod::covariance;
  settings.memory_limit_bytes = 8.0 * 3.0 * 100 * 100 - 1.0;
  EXPECT_THROW(identify_poles({y}, 50.0, settings), std::invalid_argument);
  settings.memory_limit_bytes = 8.0 * 3.0 * 100 * 100;
  EXPECT_NO_THROW(identify_poles({y}, 50.0, settings));
}

TEST(Preprocess, AutomaticWindowStartsAfterTheLastPassage) {
  // Two passages lift the point (Gaussian bumps at 3 s and 5 s), then a small 2 Hz decay.
  const double rate = 200.0;
  std::vector<double> y;
  for (int k = 0; k < 4000; ++k) {
    const double t = k / rate;
    double v =
        0.08 * std::exp(-std::pow((t - 3.0) / 0.3, 2)) + 0.07 * std::exp(-std::pow((t - 5.0) / 0.3, 2));
    if (t > 5.5) v += 0.002 * std::exp(-0.2 * (t - 5.5)) * std::sin(2 * std::numbers::pi * 2.0 * (t - 5.5));
    y.push_back(v);
  }
  PreprocessSettings settings;
  settings.guard_s = 1.0;
  settings.target_rate_hz = 50.0;
  const PreparedSignal s = prepare_signal(y, rate, 0.0, settings);
  EXPECT_EQ(s.sample_rate_hz, 50.0);
  // The median is ≈ 0; the last sample above 30 % of the 0.08 m peak is where the second bump
  // falls below 0.024 m.
  const double last_passage = 5.0 + 0.3 * std::sqrt(std::log(0.07 / 0.024));
  EXPECT_NEAR(s.start_s, last_passage + 1.0, 0.01);
  EXPECT_NEAR(s.end_s, 19.98, 0.03);
}

TEST(Preprocess, FixedWindowIsCutDecimatedAndDetrended) {
  // A 3 Hz sine on a linear drift, sampled at 200 Hz: [8, 18] s at 50 Hz is 501 samples, and
  // detrending leaves the sine (its own least-squares line over whole periods is ≈ 0).
  const double rate = 200.0;
  std::vector<double> y;
  for (int k = 0; k < 4000; ++k) {
    const double t = k / rate;
    y.push_back(0.01 + 0.002 * t + 0.001 * std::sin(2 * std::numbers::pi * 3.0 * t));
  }
  PreprocessSettings settings;
  settings.target_rate_hz = 50.0;
  settings.window_s = std::pair{8.0, 18.0};
  const PreparedSignal s = prepare_signal(y, rate, 0.0, settings);
  EXPECT_NEAR(s.start_s, 8.0, 1e-12);
  ASSERT_EQ(s.values.size(), 501u);
  // Reference: the sine minus its own least-squares line (2 × 2 normal equations in t).
  std::vector<double> t, sine;
  for (std::size_t k = 0; k < s.values.size(); ++k) {
    t.push_back(8.0 + static_cast<double>(k) / 50.0);
    sine.push_back(0.001 * std::sin(2 * std::numbers::pi * 3.0 * t.back()));
  }
  double st = 0, stt = 0, sy = 0, sty = 0;
  const double n = static_cast<double>(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    st += t[k];
    stt += t[k] * t[k];
    sy += sine[k];
    sty += t[k] * sine[k];
  }
  const double slope = (n * sty - st * sy) / (n * stt - st * st), intercept = (sy - slope * st) / n;
  double worst = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k)
    worst = std::max(worst, std::abs(s.values[k] - (sine[k] - intercept - slope * t[k])));
  EXPECT_LT(worst, 1e-6);  // 0.1 % of the sine: the 20 Hz low-pass is flat at 3 Hz
  settings.window_s = std::pair{8.0, 30.0};
  EXPECT_THROW(prepare_signal(y, rate, 0.0, settings), std::invalid_argument);
  settings.window_s = std::pair{8.0, 9.0};
  EXPECT_THROW(prepare_signal(y, rate, 0.0, settings), std::invalid_argument);  // shorter than 2 s
}

}  // namespace
}  // namespace ancat::identification
