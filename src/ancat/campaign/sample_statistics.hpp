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
};

/// Summary of `values` (empty: count 0, all zero).
Summary summarize(std::vector<double> values);

}  // namespace ancat::campaign
