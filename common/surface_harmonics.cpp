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

Eigen::VectorXd surface_harmonics_at(const Eigen::Vector3d& direction, int max_degree) {
  const double r = direction.norm();
  const double x = direction(0) / r;
  const double phi = std::atan2(direction(2), direction(1));
  Eigen::VectorXd Y((max_degree + 1) * (max_degree + 1));
  for (int m = 0; m <= max_degree; ++m) {
    // P_m^m, then the recurrence in l (Boost's legendre_next) for P_l^m, l = m + 1 .. max_degree.
    double p_previous = 0.0, p = boost::math::legendre_p(m, m, x);
    const double c = std::cos(m * phi), s = std::sin(m * phi);
    for (int l = m; l <= max_degree; ++l) {
      if (l > m) {
        const double next = boost::math::legendre_next(static_cast<unsigned>(l - 1), static_cast<unsigned>(m), x, p,
                                                       p_previous);
        p_previous = p;
        p = next;
      }
      const double v = schmidt_factor(l, m) * p;
      Y(l * l + l + m) = m == 0 ? v : v * c;
      if (m > 0) Y(l * l + l - m) = v * s;
    }
  }
  return Y;
}

}  // namespace bendcap
