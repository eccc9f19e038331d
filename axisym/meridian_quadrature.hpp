#pragma once
// Quadrature points along the meridian, fixed in the Lagrangian angle theta, with the spectral
// interpolation matrices that carry node values to them. Element e is [theta_e, theta_{e+1}].
//  * gauss: n Gauss-Legendre points on each of `subdivisions` equal parts of every element;
//  * log:   n Gauss points for the weight -ln(t), t the distance in theta from one end of the
//           element divided by its length (the ring kernel's log singularity at a marker).

#include <Eigen/Core>
#include <vector>

#include "axisym/meridian_basis.hpp"

namespace bendcap::axisym {

struct PointSet {
  std::vector<double> theta;   ///< angles of the points, element by element
  std::vector<double> weight;  ///< gauss: int_e g dtheta ~ sum w g;  log: dtheta_e int_0^1 -ln(t) g dt ~ sum w g
  int per_element = 0;         ///< element e owns points [e * per_element, (e+1) * per_element)
  Eigen::MatrixXd even, odd;        ///< node values -> values at the points
  Eigen::MatrixXd even_d1, odd_d1;  ///< node values -> theta-derivatives at the points
  int size() const { return static_cast<int>(theta.size()); }
};

PointSet gauss_points(const MeridianBasis& basis, int points, int subdivisions);

/// Log-weighted points; singular at the start (theta_e) of each element, or at its end.
PointSet log_points(const MeridianBasis& basis, int points, bool singular_at_start);

/// matrix * values for one of a PointSet's interpolation matrices [points x nodes] and node values
/// [nodes]: the values at the points, the rows shared between the OpenMP threads (the matrices
/// of the fine points are large and dense: most of an evaluation's serial work otherwise).
Eigen::VectorXd interpolate(const Eigen::MatrixXd& matrix, const Eigen::VectorXd& values);

/// Positions, normals and the arclength metric at a point set, with a force density carried along.
struct SourcePoints {
  Eigen::VectorXd x, sigma;    ///< positions
  Eigen::VectorXd n_x, n_sigma;  ///< outward unit normal
  Eigen::VectorXd s_t;         ///< ds/dtheta
};

SourcePoints source_points(const PointSet& set, const Eigen::VectorXd& x, const Eigen::VectorXd& sigma);

}  // namespace bendcap::axisym
