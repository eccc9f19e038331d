#pragma once
// The z = 0 trace of the 3D capsule: the closed contour in which the curved (six-node) surface
// mesh meets the plane z = 0, and the deformation measures of section 6 of [Pozrikidis2001]
// computed from it: D_xy = (A - B)/(A + B), where A and B are the maximum and minimum size of the
// contour in the (x, y)-plane, and the inclination angle theta_xy from the x-axis up to the
// location of A (figure 4 of [Pozrikidis2001]).

#include <Eigen/Core>
#include <filesystem>
#include <vector>

#include "threed/mesh.hpp"

namespace bendcap::threed {

/// The z = 0 trace of the curved mesh, as one closed polygon in the (x, y)-plane, ordered
/// counterclockwise (seen from +z), the first point not repeated at the end.
///
/// Each element is split into subdivisions^2 flat sub-triangles in (xi, eta) (8 -> 64 = 4^3);
/// a sub-edge whose end nodes lie on opposite sides of z = 0 (z >= 0 counts as above) holds one
/// trace point, found on the curved element itself (the root of the quadratic z along the
/// sub-edge), so every point lies on the quadratic surface's z = 0 curve; the polygon's edges
/// are chords of it, about L / subdivisions long for elements of size L. Points are chained by
/// connectivity (each sub-triangle that straddles the plane contributes one oriented segment),
/// so the contour need not be star-shaped. Coincident points (the plane passing through nodes)
/// are merged.
///
/// Returns an empty vector when the mesh does not meet z = 0. When the section has several
/// closed loops, returns the one enclosing the largest area. If the mesh is oriented inward
/// the polygon is still returned counterclockwise. Throws std::invalid_argument when
/// subdivisions < 1, or the mesh is not a closed, consistently oriented surface where it crosses
/// z = 0 (an open trace).
std::vector<Eigen::Vector2d> z0_trace(const TriangleMesh& mesh, int subdivisions = 8);

/// The same for the mesh's connectivity with other node positions `nodes` [3 x n_nodes]
/// (a deformed capsule); throws std::invalid_argument unless nodes.cols() == mesh.node_count().
std::vector<Eigen::Vector2d> z0_trace(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes,
                                      int subdivisions = 8);

/// The deformation measures of a closed trace, section 6 of [Pozrikidis2001].
struct TraceMeasures {
  double A = 0.0;         ///< maximum distance from the trace centroid to the trace (length)
  double B = 0.0;         ///< minimum distance from the trace centroid to the trace (length)
  double D_xy = 0.0;      ///< Taylor deformation parameter (A - B)/(A + B), dimensionless
  double theta_xy = 0.0;  ///< angle from the x-axis to the direction of A, degrees in (-90, 90]
};

/// The area centroid of the closed polygon `trace` (the capsule's centre in the plane); the mean
/// of the points when the enclosed area vanishes.
Eigen::Vector2d trace_centroid(const std::vector<Eigen::Vector2d>& trace);

/// A, B, D_xy, theta_xy of a closed polygon (as z0_trace returns: counterclockwise, points on
/// the curve). The distance r from the centroid is a function of the polar angle phi about it;
/// its discrete maximum and minimum over the points are refined by the parabola through the
/// point and its two neighbours, r(phi) = r0 + b (phi - phi0) + a (phi - phi0)^2, so A and B
/// are accurate to O(h^3) for point spacing h, not O(h^2) (where the three points do not bracket
/// the extremum in angle, the discrete value is kept). theta_xy is the polar angle of the
/// refined maximum reduced modulo 180 degrees (the long axis has two ends); it is ill-defined
/// as D_xy -> 0. Throws std::invalid_argument when the trace has fewer than 3 points.
TraceMeasures trace_measures(const std::vector<Eigen::Vector2d>& trace);

/// Writes the trace as a CSV table with columns x,y (one row per point, in order; the first
/// point is not repeated), atomically via common/output.hpp write_csv.
void write_trace_csv(const std::filesystem::path& path, const std::vector<Eigen::Vector2d>& trace);

}  // namespace bendcap::threed
