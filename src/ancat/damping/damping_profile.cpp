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
                                std::optional<double> smoothing, std::vector<double> alpha_weights,
                                std::vector<double> beta_weights, bool pin_supports) {
  if (eta.size() == 1) return constant(alpha[0], beta[0]);
  if (alpha_weights.empty()) alpha_weights.assign(eta.size(), 1.0);
  if (beta_weights.empty()) beta_weights.assign(eta.size(), 1.0);
  std::vector<std::size_t> order(eta.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return eta[a] < eta[b]; });
  std::vector<double> x, a, b, wa, wb;
  for (std::size_t i : order) {
    x.push_back(eta[i]);
    a.push_back(alpha[i]);
    b.push_back(beta[i]);
    wa.push_back(alpha_weights[i]);
    wb.push_back(beta_weights[i]);
  }
  if (x.front() == 0.0 && x.back() < 1.0) {  // the support value holds at the next support too
    x.push_back(1.0);
    a.push_back(a.front());
    b.push_back(b.front());
    for (std::vector<double>* w : {&wa, &wb}) {
      if (pin_supports) {  // pinned at both supports, so that the profile is continuous from span to span
        w->front() = 1e8;
        w->push_back(1e8);
      } else {
        w->push_back(w->front());
      }
    }
  }
  WireProfile profile;
  profile.alpha_.emplace(x, a, wa, smoothing);
  profile.beta_.emplace(x, b, wb, smoothing);
  return profile;
}

assembly::NodeDamping WireProfile::at(double eta) const {
  if (!alpha_) return constant_;
  return {std::max(0.0, (*alpha_)(eta)), std::max(0.0, (*beta_)(eta))};
}

const WireProfile& DampingProfile::of(Wire wire) const {
  return wire == Wire::contact ? contact : wire == Wire::messenger ? messenger : stitch;
}

DampingProfile fit_profile(const std::vector<PointCoefficients>& points, std::optional<double> smoothing,
                           bool pin_supports) {
  DampingProfile profile;
  for (Wire wire : {Wire::contact, Wire::messenger, Wire::stitch}) {
    std::vector<double> eta, alpha, beta, alpha_weights, beta_weights;
    for (const PointCoefficients& p : points)
      if (p.wire == wire) {
        if (std::find(eta.begin(), eta.end(), p.eta) != eta.end())
          throw std::invalid_argument(to_string(wire) +
                                      " wire: two measurement points at eta = " + std::to_string(p.eta));
        eta.push_back(p.eta);
        alpha.push_back(p.alpha);
        beta.push_back(p.beta);
        alpha_weights.push_back(p.alpha_weight);
        beta_weights.push_back(p.beta_weight);
      }
    if (eta.empty()) continue;
    WireProfile fitted = wire == Wire::stitch
                             ? WireProfile::constant(mean_deviation(alpha).mean, mean_deviation(beta).mean)
                             : WireProfile::fitted(eta, alpha, beta, smoothing, alpha_weights, beta_weights,
                                                   pin_supports);
    (wire == Wire::contact     ? profile.contact
     : wire == Wire::messenger ? profile.messenger
                               : profile.stitch) = std::move(fitted);
  }
  return profile;
}

std::vector<std::pair<double, double>> spline_weights(const DampingMeasurements& measurements,
                                                      SplineWeights choice) {
  std::vector<std::pair<double, double>> out;
  for (const MeasurementPoint& p : measurements.points) {
    if (choice == SplineWeights::stated) {
      out.emplace_back(p.weight, p.weight);
      continue;
    }
    const double sa = p.alpha_moments().deviation, sb = p.beta_moments().deviation;
    if (!(sa > 0.0 && sb > 0.0))
      throw std::invalid_argument("point " + p.name + " of the " + to_string(p.wire) +
                                  " wire has a zero standard deviation: no inverse-variance weight");
    out.emplace_back(1.0 / (sa * sa), 1.0 / (sb * sb));
  }
  if (choice == SplineWeights::inverse_variance)
    for (Wire wire : {Wire::contact, Wire::messenger, Wire::stitch}) {
      double sum_a = 0.0, sum_b = 0.0, count = 0.0;
      for (std::size_t i = 0; i < out.size(); ++i)
        if (measurements.points[i].wire == wire) {
          sum_a += out[i].first;
          sum_b += out[i].second;
          count += 1.0;
        }
      for (std::size_t i = 0; i < out.size(); ++i)
        if (measurements.points[i].wire == wire) {
          out[i].first *= count / sum_a;
          out[i].second *= count / sum_b;
        }
    }
  return out;
}

std::vector<PointCoefficients> point_means(const DampingMeasurements& measurements, SplineWeights weights) {
  const std::vector<std::pair<double, double>> w = spline_weights(measurements, weights);
  std::vector<PointCoefficients> out;
  for (std::size_t i = 0; i < measurements.points.size(); ++i) {
    const MeasurementPoint& p = measurements.points[i];
    out.push_back({p.wire, p.eta, p.alpha_moments().mean, p.beta_moments().mean, w[i].first, w[i].second});
  }
  return out;
}

}  // namespace ancat::damping
