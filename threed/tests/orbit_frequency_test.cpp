#include "threed/orbit_frequency.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace bendcap::threed {
namespace {

constexpr double kPi = std::numbers::pi;

// m material points on the closed curve r = 1 + 0.3 cos 2 theta about `centre`, at the angles theta_i.
Eigen::Matrix2Xd on_curve(const Eigen::VectorXd& theta, const Eigen::Vector2d& centre) {
  Eigen::Matrix2Xd p(2, theta.size());
  for (Eigen::Index i = 0; i < theta.size(); ++i)
    p.col(i) = centre + (1.0 + 0.3 * std::cos(2.0 * theta(i))) * Eigen::Vector2d(std::cos(theta(i)), std::sin(theta(i)));
  return p;
}

// Unevenly spaced starting angles, as on a deformed trace.
Eigen::VectorXd uneven_angles(int m) {
  Eigen::VectorXd theta(m);
  for (int i = 0; i < m; ++i) theta(i) = 2.0 * kPi * i / m + 0.4 * std::sin(2.0 * kPi * i / m) / m;
  return theta;
}

// A rigid rotation at omega: T = 2 pi / omega, so f = 4 pi / (k T) = 2 omega / k, and with a
// uniform rate the trapezoidal rule is exact.
TEST(OrbitFrequency, OfARigidRotationIsTwiceTheAngularVelocityOverTheRate) {
  const Eigen::Vector2d centre(0.3, -0.2);
  const Eigen::VectorXd theta = uneven_angles(40);
  const double omega = -0.7, dt = 0.05, rate = 1.5;
  const Eigen::Matrix2Xd before = on_curve(theta, centre);
  const Eigen::Matrix2Xd after = on_curve((theta.array() + omega * dt).matrix(), centre);
  EXPECT_NEAR(orbit_frequency(before, after, dt, centre, rate), 2.0 * std::abs(omega) / rate, 1e-12);
}

// A non-uniform rotation with a closed form: dtheta/dt = w0 (1 + e cos 2 theta) has
// tan theta = r tan phi, r = sqrt((1 + e) / (1 - e)), with phi turning uniformly at
// Omega = w0 sqrt(1 - e^2) (substitute u = tan theta: du/dt = w0 [(1 + e) + (1 - e) u^2]). So
// T = 2 pi / Omega and f = 2 Omega / k, while the points speed up and slow down by a factor 3.
// The trapezoidal rule over unevenly spaced samples is second order at least (measured: relative
// errors 4.3e-5, 2.7e-7, 1.6e-8 at m = 16, 32, 64).
TEST(OrbitFrequency, OfANonUniformRotationMatchesTheClosedFormAtLeastAtSecondOrder) {
  const double w0 = 0.9, e = 0.5, r = std::sqrt((1.0 + e) / (1.0 - e)), Omega = w0 * std::sqrt(1.0 - e * e);
  const double dt = 1e-4, rate = 1.0;
  const Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  const auto advance = [&](const Eigen::VectorXd& theta) {
    Eigen::VectorXd out(theta.size());
    for (Eigen::Index i = 0; i < theta.size(); ++i) {
      const double phi = std::atan2(std::sin(theta(i)) / r, std::cos(theta(i))) + Omega * dt;
      out(i) = std::atan2(r * std::sin(phi), std::cos(phi));
    }
    return out;
  };
  double previous = 0.0;
  for (int m : {16, 32, 64}) {
    const Eigen::VectorXd theta = uneven_angles(m);
    const double f = orbit_frequency(on_curve(theta, centre), on_curve(advance(theta), centre), dt, centre, rate);
    const double error = std::abs(f / (2.0 * Omega / rate) - 1.0);
    std::printf("    m = %d: relative error %.3e\n", m, error);
    // 64 points, the z = 0 trace of a level-3 mesh: the error must be far below the 1e-3 at
    // which f is reported.
    if (m == 64) {
      EXPECT_LT(error, 1e-3);
    }
    if (previous > 0.0) {
      EXPECT_GT(std::log2(previous / error), 1.8) << "m = " << m;
    }
    previous = error;
  }
}

TEST(OrbitFrequency, IsZeroWhenThePointsDoNotAllTurnTheSameWay) {
  const Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  const Eigen::VectorXd theta = uneven_angles(12);
  const Eigen::Matrix2Xd before = on_curve(theta, centre);
  Eigen::VectorXd turned = (theta.array() + 0.01).matrix();
  turned(5) = theta(5) - 0.01;  // one point turning back
  EXPECT_EQ(orbit_frequency(before, on_curve(turned, centre), 0.1, centre, 1.0), 0.0);
  turned(5) = theta(5);  // one point at rest
  EXPECT_EQ(orbit_frequency(before, on_curve(turned, centre), 0.1, centre, 1.0), 0.0);
  EXPECT_EQ(orbit_frequency(before, before, 0.1, centre, 1.0), 0.0);  // no motion at all
}

}  // namespace
}  // namespace bendcap::threed
