#include "threed/net_load.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <numbers>
#include <vector>

#include "threed/tests/observed_order.hpp"

namespace bendcap::threed {
namespace {

// A uniform pressure on a closed surface exerts no net force and no torque (the integral of n dS
// over it vanishes); the interpolated exact normals give both to the accuracy of the quadratic
// elements. The surface x = r(u) u, r = 1 + eps g(u) over the unit sphere, g = u_x u_y u_z + u_x / 2
// + 0.3 u_y^2 u_z + 0.2 u_x u_z^2, has no symmetry that would zero them by itself; its normal is along r u - eps grad_S g.
TEST(NetLoad, UniformPressureOnAClosedSurfaceHasNoNetForceOrTorque) {
  constexpr double eps = 0.2;
  std::vector<int> levels;
  std::vector<double> force, torque;
  for (int level = 2; level <= 4; ++level) {
    TriangleMesh mesh = unit_sphere_mesh(level);
    Eigen::Matrix3Xd f(3, mesh.node_count());
    for (int i = 0; i < mesh.node_count(); ++i) {
      const Eigen::Vector3d u = mesh.nodes.col(i);
      const double r = 1.0 + eps * (u(0) * u(1) * u(2) + 0.5 * u(0) + 0.3 * u(1) * u(1) * u(2) + 0.2 * u(0) * u(2) * u(2));
      const Eigen::Vector3d grad_g(u(1) * u(2) + 0.5 + 0.2 * u(2) * u(2), u(0) * u(2) + 0.6 * u(1) * u(2),
                                   u(0) * u(1) + 0.3 * u(1) * u(1) + 0.4 * u(0) * u(2));
      const Eigen::Vector3d grad_S_g = grad_g - u.dot(grad_g) * u;
      mesh.nodes.col(i) = r * u;
      f.col(i) = (r * u - eps * grad_S_g).normalized();
    }
    const NetLoad net = net_load(load_moments(mesh, mesh.nodes), f);
    levels.push_back(level);
    force.push_back(net.force.norm());
    torque.push_back(net.torque.norm());
    std::printf("    level %d: |F| %.2e, |T| %.2e (area about 12.6)\n", level, force.back(), torque.back());
  }
  EXPECT_LT(force.back(), 1e-4);
  EXPECT_LT(torque.back(), 1e-4);
  // Measured 1.7e-3, 1.2e-4, 7.3e-6 (force) and 3.0e-5, 2.0e-6, 1.3e-7 (torque): order 3.9.
  EXPECT_GT(observed_order(levels, force), 3.5);
  EXPECT_GT(observed_order(levels, torque), 3.5);
}

// The torque of the rigid-rotation field omega x (x - c) on the unit sphere about its centre is
// omega times the integral of (r^2 I - r r^T) dS = 8 pi / 3 I; its net force is zero.
TEST(NetLoad, TorqueOfARotationFieldOnTheSphereIsEightPiOverThreeOmega) {
  const TriangleMesh mesh = unit_sphere_mesh(3);
  const Eigen::Vector3d omega(0.2, -1.0, 0.7);
  Eigen::Matrix3Xd f(3, mesh.node_count());
  for (int i = 0; i < mesh.node_count(); ++i) f.col(i) = omega.cross(Eigen::Vector3d(mesh.nodes.col(i)));
  const LoadMoments moments = load_moments(mesh, mesh.nodes);
  const NetLoad net = net_load(moments, f);
  EXPECT_LT(moments.centre.norm(), 1e-12);  // the octahedron's symmetry
  EXPECT_LT(net.force.norm(), 1e-12);
  // The level-3 mesh's area is 4 pi to 1e-4 relative; its second moments the same.
  EXPECT_LT((net.torque - 8.0 * std::numbers::pi / 3.0 * omega).norm(), 1e-3 * omega.norm());
}

// restore_net_load gives any field the net load asked for, by adding c + omega x (x - centre) only.
TEST(NetLoad, RestoringGivesTheTargetForceAndTorqueByARigidField) {
  TriangleMesh mesh = unit_sphere_mesh(2);
  mesh.nodes = Eigen::Vector3d(1.5, 1.0, 0.6).asDiagonal() * mesh.nodes;
  const LoadMoments moments = load_moments(mesh, mesh.nodes);
  const Eigen::Matrix3Xd original = Eigen::Matrix3Xd::Random(3, mesh.node_count());
  NetLoad target;
  target.force = Eigen::Vector3d(0.1, -0.2, 0.3);
  target.torque = Eigen::Vector3d(-0.5, 0.4, 0.05);
  Eigen::Matrix3Xd f = original;
  restore_net_load(moments, mesh.nodes, target, f);
  const NetLoad net = net_load(moments, f);
  EXPECT_LT((net.force - target.force).norm(), 1e-12);
  EXPECT_LT((net.torque - target.torque).norm(), 1e-12);
  // The change is c + omega x (x - centre): a least-squares fit of (c, omega) leaves no residual.
  const Eigen::Matrix3Xd change = f - original;
  Eigen::MatrixXd A(3 * mesh.node_count(), 6);
  Eigen::VectorXd b(3 * mesh.node_count());
  for (int i = 0; i < mesh.node_count(); ++i) {
    const Eigen::Vector3d r = mesh.nodes.col(i) - moments.centre;
    A.block<3, 3>(3 * i, 0).setIdentity();
    A.block<3, 3>(3 * i, 3) << 0.0, r(2), -r(1), -r(2), 0.0, r(0), r(1), -r(0), 0.0;  // omega x r = -[r]x omega
    b.segment<3>(3 * i) = change.col(i);
  }
  const Eigen::VectorXd fit = A.colPivHouseholderQr().solve(b);
  EXPECT_LT((A * fit - b).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace bendcap::threed
