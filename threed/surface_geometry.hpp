#pragma once
// Geometry of the curved six-node elements of threed/mesh.hpp for a given state of the nodes:
// position, tangent vectors, outward unit normal and area element at points (xi, eta) of the
// unit triangle, and the surface area and enclosed volume by quadrature on the curved elements.

#include <Eigen/Core>

#include "threed/mesh.hpp"
#include "threed/triangle_quadrature.hpp"

namespace bendcap::threed {

/// The element map x(xi, eta) and its first derivatives at one point.
struct SurfacePoint {
  Eigen::Vector3d x;       ///< position
  Eigen::Vector3d x_xi;    ///< dx/dxi
  Eigen::Vector3d x_eta;   ///< dx/deta
  Eigen::Vector3d normal;  ///< unit normal (dx/dxi x dx/deta) / h, outward for the meshes here
  double h;                ///< area element |dx/dxi x dx/deta|: dS = h dxi deta
};

/// The point (xi, eta) of the element with node positions X [3 x 6] (local node order of mesh.hpp).
SurfacePoint surface_point(const Eigen::Matrix<double, 3, 6>& X, double xi, double eta);
/// The same from the shape functions N = shape_functions(xi, eta) already at hand.
SurfacePoint surface_point(const Eigen::Matrix<double, 3, 6>& X, const Eigen::Matrix<double, 3, 6>& N);

/// Geometry at the points of a triangle rule on every element, stored element-major:
/// column / entry e * rule.size() + q holds point q of element e.
struct SurfaceSamples {
  Eigen::Matrix3Xd x;       ///< [3 x E Q] positions
  Eigen::Matrix3Xd x_xi;    ///< [3 x E Q] dx/dxi
  Eigen::Matrix3Xd x_eta;   ///< [3 x E Q] dx/deta
  Eigen::Matrix3Xd normal;  ///< [3 x E Q] outward unit normals
  Eigen::VectorXd weight;   ///< [E Q] rule weight times area element: integral ~ sum weight * g
};

/// Samples the elements of `mesh` (connectivity only) with node positions `nodes` [3 x n_nodes].
SurfaceSamples sample_surface(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, const TriangleRule& rule);

/// The triangle rule of the shape diagnostics (area, volume, shape modes): degree 5.
inline constexpr int kDiagnosticsOrder = 5;

/// Area of the curved-element surface, by a triangle rule of degree >= order; or from samples.
double surface_area(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, int order = kDiagnosticsOrder);
double surface_area(const SurfaceSamples& samples);

/// Volume enclosed by the curved-element surface, V = (1/3) int x . n dS (divergence theorem).
/// With quadratic elements x . (x_xi x x_eta) is a polynomial of degree 4, so order >= 4 is exact.
double enclosed_volume(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, int order = kDiagnosticsOrder);
double enclosed_volume(const SurfaceSamples& samples);

}  // namespace bendcap::threed
