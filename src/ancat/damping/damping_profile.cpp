#include "ancat/damping/damping_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace ancat::damping {

std::string to_string(Wire wire) {
  switch (wire) {
    case Wire::contact:
      return "contact";
    case Wire::messenger:
      return "messenger";
    case Wire::stitch:
      return "stitch";
  }
  return "unknown";
}

MeanDeviation mean_deviation(const std::vector<double>& values) {
  MeanDeviation out;
  const auto n = static_cast<double>(values.size());
  out.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  if (values.size() > 1) {
    double squares = 0.0;
    for (double v : values) squares += (v - out.mean) * (v - out.mean);
    out.deviation = std::sqrt(squares / (n - 1.0));
  }
  return out;
}

WireProfile WireProfile::constant(double alpha, double beta) {
  WireProfile profile;
  profile.constant_ = {alpha, beta};
  return profile;
}

WireProfile WireProfile::fitted(std::vector<double> eta, std::vector<double> alpha, std::vector<double> beta,
                                std::optional<double> smoothing) {
  if (eta.size() == 1) return constant(alpha[0], beta[0]);
  std::vector<std::size_t> order(eta.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return eta[a] < eta[b]; });
  std::vector<double> x, a, b;
  for (std::size_t i : order) {
    x.push_back(eta[i]);
    a.push_back(alpha[i]);
    b.push_back(beta[i]);
  }
  std::vector<double> w(x.size(), 1.0);
  if (x.front() == 0.0 && x.back() < 1.0) {  // the support value holds at the next support too
    x.push_back(1.0);
    a.push_back(a.front());
    b.push_back(b.front());
    // Pinned at both supports, so that the profile is continuous from span to span.
    w.front() = 1e8;
    w.push_back(1e8);
  }
  WireProfile profile;
  profile.alpha_.emplace(x, a, w, smoothing);
  profile.beta_.emplace(x, b, w, smoothing);
  return profile;
}

assembly::NodeDamping WireProfile::at(double eta) const {
  if (!alpha_) return constant_;
  return {std::max(0.0, (*alpha_)(eta)), std::max(0.0, (*beta_)(eta))};
}

const WireProfile& DampingProfile::of(Wire wire) const {
  return wire == Wire::contact ? contact : wire == Wire::messenger ? messenger : stitch;
}

DampingProfile fit_profile(const std::vector<PointCoefficients>& points, std::optional<double> smoothing) {
  DampingProfile profile;
  for (Wire wire : {Wire::contact, Wire::messenger, Wire::stitch}) {
    std::vector<double> eta, alpha, beta;
    for (const PointCoefficients& p : points)
      if (p.wire == wire) {
        if (std::find(eta.begin(), eta.end(), p.eta) != eta.end())
          throw std::invalid_argument(to_string(wire) +
                                      " wire: two measurement points at eta = " + std::to_string(p.eta));
        eta.push_back(p.eta);
        alpha.push_back(p.alpha);
        beta.push_back(p.beta);
      }
    if (eta.empty()) continue;
    WireProfile fitted = wire == Wire::stitch
                             ? WireProfile::constant(mean_deviation(alpha).mean, mean_deviation(beta).mean)
                             : WireProfile::fitted(eta, alpha, beta, smoothing);
    (wire == Wire::contact     ? profile.contact
     : wire == Wire::messenger ? profile.messenger
                               : profile.stitch) = std::move(fitted);
  }
  return profile;
}

std::vector<PointCoefficients> point_means(const DampingMeasurements& measurements) {
  std::vector<PointCoefficients> out;
  for (const MeasurementPoint& p : measurements.points)
    out.push_back({p.wire, p.eta, mean_deviation(p.alpha).mean, mean_deviation(p.beta).mean});
  return out;
}

}  // namespace ancat::damping
