#pragma once
/// \file
/// Monte Carlo summaries of one statistic over the samples of a campaign.

#include <vector>

namespace ancat::campaign {

/// Summary of n values.
struct Summary {
  int count = 0;                ///< n
  double mean = 0.0;            ///< sample mean
  double variance = 0.0;        ///< sample variance (n − 1)
  double std = 0.0;             ///< sample standard deviation
  double min = 0.0;             ///< smallest
  double q1 = 0.0;              ///< first quartile (linear interpolation, Hyndman & Fan type 7)
  double median = 0.0;          ///< median
  double q3 = 0.0;              ///< third quartile
  double max = 0.0;             ///< largest
  double spread_low = 0.0;      ///< mean − 3·std
  double spread_high = 0.0;     ///< mean + 3·std
  double standard_error = 0.0;  ///< std/√n: the Monte Carlo error of the mean
  /// The Monte Carlo error of the variance: √(m₄/n − s⁴·(n − 3)/(n·(n − 1))), the exact standard
  /// deviation of the sample variance, Var(s²) = μ₄/n − σ⁴(n − 3)/(n(n − 1)) (e.g. Cramér,
  /// Mathematical Methods of Statistics, 1946, §27.4), with the sample's fourth central moment m₄
  /// and s² for μ₄ and σ²; no normality assumed (for normal samples it tends to s²·√(2/(n − 1))).
  /// 0 for n < 4.
  double variance_standard_error = 0.0;
};

/// Summary of `values` (empty: count 0, all zero).
Summary summarize(std::vector<double> values);

}  // namespace ancat::campaign
