// The loads along the z = 0 trace (figure 5's quantities) on a sphere inflated against its
// reference: every node of the equator, in polar order, with the law's isotropic tension in both
// directions and no transverse shear (no bending).

#include "common/tests/scratch_files.hpp"
#include "threed/plane_loads.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace bendcap::threed {
namespace {

TEST(PlaneLoads, InflatedSphereHasTheIsotropicTensionAlongAndAcrossTheTrace) {
  ShapeParams shape;
  shape.kind = ShapeKind::sphere;
  const int level = 2;
  const TriangleMesh mesh = capsule_mesh(shape, level);
  const std::vector<int> plane = nodes_on_plane_z0(mesh);
  EXPECT_EQ(plane.size(), 8u << level);  // 4 * 2^level edges on the equator, a vertex and a mid-edge node each

  const MembraneLaw law{MembraneLawKind::pozrikidis2001, 3.0, 1.0, 0.0};
  const Eigen::Matrix3Xd inflated = 1.1 * mesh.nodes;
  const MembraneLoads loads = membrane_loads(mesh, inflated, membrane_reference(mesh, mesh.nodes, 0.0), law,
                                             BendingLaw{BendingLawKind::cartesian, 0.0, 0.0});
  const std::filesystem::path file = testing_support::scratch_dir("plane_loads_test") / "loads.csv";
  write_plane_loads_csv(file, inflated, loads, plane, Eigen::Vector2d::Zero());

  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "theta,x,y,tau_xy,tau_z,q_s");
  const double expected = law.principal_tensions(1.1, 1.1)[0];
  double previous_theta = -1.0;
  int rows = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> v;
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 6u);
    EXPECT_GT(v[0], previous_theta);
    EXPECT_LT(v[0], 360.0);
    previous_theta = v[0];
    // The averaging over elements (5e-4 relative, as in ThreedTensions.InflatedSphere...).
    EXPECT_NEAR(v[3] / expected, 1.0, 5e-4);
    EXPECT_NEAR(v[4] / expected, 1.0, 5e-4);
    EXPECT_EQ(v[5], 0.0);
    ++rows;
  }
  EXPECT_EQ(rows, static_cast<int>(plane.size()));
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace bendcap::threed
