#pragma once
// The membrane loads along the z = 0 trace (figure 5 of [Pozrikidis2001]): at each node that
// started on the plane z = 0, its polar angle about the trace centroid and, with t the unit
// tangent of the trace (z x n normalised: counterclockwise seen from +z) and e_z the plane's normal,
//   tau_xy = t . tau . t   (the in-plane tension along the trace, eq. 4.3),
//   tau_z  = e_z . tau . e_z (the in-plane tension across the plane),
//   q_s    = q . t          (the transverse shear tension along the trace, eq. 3.10).

#include <Eigen/Core>
#include <filesystem>
#include <vector>

#include "threed/membrane_mechanics.hpp"

namespace bendcap::threed {

/// The nodes of `mesh` (its initial positions) that lie on the plane z = 0.
std::vector<int> nodes_on_plane_z0(const TriangleMesh& mesh);

/// Writes theta (degrees in [0, 360), counterclockwise from +x about `centre`), x, y, tau_xy, tau_z,
/// q_s at `plane_nodes` [indices into nodes/loads], sorted by theta, as CSV with a header.
/// Written atomically; an OutputError when the file cannot be written.
void write_plane_loads_csv(const std::filesystem::path& file, const Eigen::Matrix3Xd& nodes, const MembraneLoads& loads,
                           const std::vector<int>& plane_nodes, const Eigen::Vector2d& centre);

}  // namespace bendcap::threed
