#include "common/parameters.hpp"

#include <limits>

namespace bendcap {

namespace {
/// numerator / denominator, or +infinity when the denominator vanishes.
double ratio(double numerator, double denominator) {
  return denominator == 0 ? std::numeric_limits<double>::infinity() : numerator / denominator;
}
}  // namespace

DerivedGroups derived_groups(const RunParams& p) {
  const double mu = p.fluid.viscosity;
  const double a = p.shape.equivalent_radius;
  const double es = p.membrane.elastic_modulus;
  const double kappa = p.bending.modulus;
  return DerivedGroups{
      .capillary_G = ratio(mu * p.flow.rate * a, es),
      .kappa_hat = ratio(kappa, a * a * es),
      .lambda = p.fluid.viscosity_ratio,
      .bending_time = ratio(mu * a * a * a, kappa),
  };
}

}  // namespace bendcap
