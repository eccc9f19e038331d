#include "common/surface_harmonics.hpp"

#include <boost/math/special_functions/factorials.hpp>
#include <boost/math/special_functions/legendre.hpp>
#include <cmath>
#include <stdexcept>

namespace bendcap {
namespace {

/// c_lm of the header (1 for m = 0) times the (-1)^m that takes off Boost's Condon-Shortley phase.
double schmidt_factor(int l, int m) {
  if (m == 0) return 1.0;
  const double ratio = boost::math::factorial<double>(static_cast<unsigned>(l - m)) /
                       boost::math::factorial<double>(static_cast<unsigned>(l + m));
  return (m % 2 == 0 ? 1.0 : -1.0) * std::sqrt(2.0 * ratio);
}

}  // namespace

double surface_harmonic(int l, int m, double theta, double phi) {
  if (l < 0 || std::abs(m) > l) throw std::invalid_argument("surface_harmonic: needs 0 <= |m| <= l");
  const int am = std::abs(m);
  const double legendre = schmidt_factor(l, am) * boost::math::legendre_p(l, am, std::cos(theta));
  if (m == 0) return legendre;
  return legendre * (m > 0 ? std::cos(am * phi) : std::sin(am * phi));
}

SurfaceHarmonicSet::SurfaceHarmonicSet(int max_degree)
    : max_degree_(max_degree), factor_(static_cast<std::size_t>((max_degree + 1) * (max_degree + 1))) {
  for (int l = 0; l <= max_degree; ++l)
    for (int m = 0; m <= l; ++m) factor_[static_cast<std::size_t>(l * l + l + m)] = schmidt_factor(l, m);
}

void SurfaceHarmonicSet::evaluate(const Eigen::Vector3d& direction, Eigen::Ref<Eigen::VectorXd> Y) const {
  const double x = direction(0) / direction.norm();
  const double phi = std::atan2(direction(2), direction(1));
  for (int m = 0; m <= max_degree_; ++m) {
    // P_m^m, then the recurrence in l for P_l^m, l = m + 1 .. max_degree.
    double p_previous = 0.0, p = boost::math::legendre_p(m, m, x);
    const double c = std::cos(m * phi), s = std::sin(m * phi);
    for (int l = m; l <= max_degree_; ++l) {
      if (l > m) {
        const double next = boost::math::legendre_next(static_cast<unsigned>(l - 1), static_cast<unsigned>(m), x, p,
                                                       p_previous);
        p_previous = p;
        p = next;
      }
      const double v = factor_[static_cast<std::size_t>(l * l + l + m)] * p;
      Y(l * l + l + m) = m == 0 ? v : v * c;
      if (m > 0) Y(l * l + l - m) = v * s;
    }
  }
}

}  // namespace bendcap
