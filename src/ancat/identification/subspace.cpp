#include "ancat/identification/subspace.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace ancat::identification {

namespace {

/// `bytes` as "12.3 MB" (kB, MB, GB).
std::string size_text(double bytes) {
  if (bytes >= 1e9) return fmt::format("{:.3g} GB", bytes / 1e9);
  if (bytes >= 1e6) return fmt::format("{:.3g} MB", bytes / 1e6);
  return fmt::format("{:.3g} kB", bytes / 1e3);
}

/// Pooled output covariances R_k (l × l), k = 0 … max_lag, over Σ(N_r − k) (unbiased) or Σ N_r.
std::vector<Eigen::MatrixXd> output_covariances(const std::vector<Record>& records, int max_lag,
                                                bool unbiased) {
  const Eigen::Index l = records.front().rows();
  std::vector<Eigen::MatrixXd> r(static_cast<std::size_t>(max_lag) + 1, Eigen::MatrixXd::Zero(l, l));
  for (int k = 0; k <= max_lag; ++k) {
    double count = 0.0;
    for (const Record& y : records) {
      const Eigen::Index n = y.cols() - k;
      if (n <= 0) continue;
      r[static_cast<std::size_t>(k)].noalias() += y.middleCols(k, n) * y.leftCols(n).transpose();
      count += static_cast<double>(unbiased ? n : y.cols());
    }
    r[static_cast<std::size_t>(k)] /= count;
  }
  return r;
}

/// Block Toeplitz T_{1|i}: block (p, q) = R_{i+p−q}, p, q = 0 … i − 1 (0-based: R_{i+p−q}).
Eigen::MatrixXd block_toeplitz(const std::vector<Record>& records, int i, bool unbiased) {
  const std::vector<Eigen::MatrixXd> r = output_covariances(records, 2 * i - 1, unbiased);
  const Eigen::Index l = records.front().rows();
  Eigen::MatrixXd t(l * i, l * i);
  for (int p = 0; p < i; ++p)
    for (int q = 0; q < i; ++q) t.block(l * p, l * q, l, l) = r[static_cast<std::size_t>(i + p - q)];
  return t;
}

/// Block Hankel of the samples, block (p, q) = y_{p+q}, the records' columns side by side.
Eigen::MatrixXd block_hankel(const std::vector<Record>& records, int i) {
  const Eigen::Index l = records.front().rows();
  Eigen::Index columns = 0;
  for (const Record& y : records) columns += y.cols() - i + 1;
  Eigen::MatrixXd h(l * i, columns);
  Eigen::Index offset = 0;
  for (const Record& y : records) {
    const Eigen::Index j = y.cols() - i + 1;
    for (int p = 0; p < i; ++p) h.block(l * p, offset, l, j) = y.middleCols(p, j);
    offset += j;
  }
  return h;
}

}  // namespace

double modal_assurance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  const double ab = std::norm(a.dot(b));
  const double aa = a.squaredNorm(), bb = b.squaredNorm();
  return aa > 0.0 && bb > 0.0 ? ab / (aa * bb) : 0.0;
}

SubspaceResult identify_poles(const std::vector<Record>& records, double sample_rate_hz,
                              const SubspaceSettings& settings) {
  if (records.empty()) throw std::invalid_argument("no records to identify from");
  const Eigen::Index l = records.front().rows();
  for (const Record& y : records)
    if (y.rows() != l || l < 1) throw std::invalid_argument("records must have the same channels");
  if (!(sample_rate_hz > 0.0)) throw std::invalid_argument("sample rate must be > 0");
  if (settings.min_order < 1 || settings.order_step < 1 || settings.max_order < settings.min_order)
    throw std::invalid_argument("orders must satisfy 1 <= min_order <= max_order, order_step >= 1");
  int i = settings.block_rows;
  if (i <= 0)
    i = std::max(static_cast<int>(std::ceil(sample_rate_hz / (2.0 * settings.min_frequency_hz))),
                 static_cast<int>((settings.max_order + l - 1) / l) + 1);
  if (settings.max_order > l * (i - 1))
    throw std::invalid_argument("max_order " + std::to_string(settings.max_order) +
                                " exceeds l·(i − 1) = " + std::to_string(l * (i - 1)) + ": raise block_rows");
  for (const Record& y : records)
    if (y.cols() < 2 * i)
      throw std::invalid_argument("a record of " + std::to_string(y.cols()) +
                                  " samples is shorter than 2·i = " + std::to_string(2 * i) +
                                  " (block rows " + std::to_string(i) + ")");

  // The data matrix (l·i rows; Hankel: the records' columns, Toeplitz: l·i), BDCSVD's working copy
  // of it and the thin U: refused before they are built when above the bound.
  const double rows = static_cast<double>(l) * i;
  double columns = rows;
  if (settings.method == SubspaceMethod::free_decay) {
    columns = 0.0;
    for (const Record& y : records) columns += static_cast<double>(y.cols() - i + 1);
  }
  const double bytes = 8.0 * (2.0 * rows * columns + rows * std::min(rows, columns));
  if (bytes > settings.memory_limit_bytes)
    throw std::invalid_argument(fmt::format(
        "the data matrix ({:.0f} × {:.0f}, block rows {}) and its SVD need about {}, above the memory limit of "
        "{}: lower block_rows, rate_Hz or the window",
        rows, columns, i, size_text(bytes), size_text(settings.memory_limit_bytes)));
  const Eigen::MatrixXd data =
      settings.method == SubspaceMethod::free_decay
          ? block_hankel(records, i)
          : block_toeplitz(records, i, settings.method == SubspaceMethod::covariance);
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(data, Eigen::ComputeThinU);
  const Eigen::VectorXd s = svd.singularValues();
  const Eigen::MatrixXd& u = svd.matrixU();

  SubspaceResult result;
  result.block_rows = i;
  result.channels = static_cast<int>(l);
  result.sample_rate_hz = sample_rate_hz;
  result.singular_values.assign(s.data(), s.data() + s.size());
  for (int n = settings.min_order; n <= settings.max_order; n += settings.order_step) {
    if (n > s.size() || !(s(n - 1) > 0.0)) break;
    const Eigen::MatrixXd o = u.leftCols(n) * s.head(n).cwiseSqrt().asDiagonal();
    const Eigen::MatrixXd above = o.topRows(l * (i - 1)), below = o.bottomRows(l * (i - 1));
    const Eigen::MatrixXd a = above.colPivHouseholderQr().solve(below);
    const Eigen::MatrixXd c = o.topRows(l);
    const Eigen::EigenSolver<Eigen::MatrixXd> eigen(a);
    if (eigen.info() != Eigen::Success) continue;
    std::vector<Pole> poles;
    for (Eigen::Index k = 0; k < n; ++k) {
      const std::complex<double> mu = eigen.eigenvalues()(k);
      if (!(mu.imag() > 0.0)) continue;  // one of each conjugate pair; real poles are not modes
      const std::complex<double> lambda = std::log(mu) * sample_rate_hz;
      Pole pole;
      pole.order = n;
      pole.frequency_hz = std::abs(lambda) / (2.0 * std::numbers::pi);
      pole.damping_ratio = -lambda.real() / std::abs(lambda);
      pole.shape = c * eigen.eigenvectors().col(k);
      Eigen::Index largest = 0;
      pole.shape.cwiseAbs().maxCoeff(&largest);
      if (std::abs(pole.shape(largest)) > 0.0) pole.shape /= pole.shape(largest);
      poles.push_back(std::move(pole));
    }
    std::sort(poles.begin(), poles.end(),
              [](const Pole& x, const Pole& y) { return x.frequency_hz < y.frequency_hz; });
    result.poles.insert(result.poles.end(), poles.begin(), poles.end());
  }
  return result;
}

}  // namespace ancat::identification
