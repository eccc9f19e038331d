#pragma once
// Quadrature points along the meridian, fixed in the Lagrangian angle theta, with the spectral
// interpolation matrices that carry node values to them. Element e is [theta_e, theta_{e+1}].
//  * gauss: n Gauss-Legendre points on each of `subdivisions` equal parts of every element;
//  * log:   n Gauss points for the weight -ln(t), t the distance in theta from one end of the
//           element divided by its length (the ring kernel's log singularity at a marker).

#include <Eigen/Core>
#include <span>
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

/// Positions, normals and the arclength metric at a point set, with a force density carried along.
struct SourcePoints {
  Eigen::VectorXd x, sigma;    ///< positions
  Eigen::VectorXd n_x, n_sigma;  ///< outward unit normal
  Eigen::VectorXd s_t;         ///< ds/dtheta
  Eigen::VectorXd df_x, df_sigma;  ///< the force density at the points, where one was given
};

/// The source points of each of `sets`, with the force density (df_x even, df_sigma odd in theta)
/// at their points where df_x and df_sigma are given. All interpolations run in one OpenMP loop
/// over fixed blocks of rows of each matrix: the bits do not depend on the thread count, and the
/// loop has one barrier for all of them (an evaluation at 64 elements has two dozen; the matrices
/// of the fine points are large and dense).
std::vector<SourcePoints> source_points(std::span<const PointSet* const> sets, const Eigen::VectorXd& x,
                                        const Eigen::VectorXd& sigma, const Eigen::VectorXd* df_x = nullptr,
                                        const Eigen::VectorXd* df_sigma = nullptr);

}  // namespace bendcap::axisym
