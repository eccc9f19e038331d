#include "threed/surface_laplacian.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <limits>
#include <vector>

#include "threed/surface_geometry.hpp"
#include "threed/triangle_quadrature.hpp"

namespace bendcap::threed {

Eigen::MatrixXd laplace_beltrami(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, const Eigen::MatrixXd& fields) {
  using Matrix36 = Eigen::Matrix<double, 3, 6>;
  using Matrix66 = Eigen::Matrix<double, 6, 6>;
  // Degree 6: exact for M and S on flat elements (degrees 4 and 2); on the curved ones the
  // integrands are smooth and the remaining error is far below the discretisation error.
  static const TriangleRule rule = triangle_rule(6);
  std::vector<Eigen::Triplet<double>> mass, stiffness;
  mass.reserve(36 * mesh.element_count()), stiffness.reserve(36 * mesh.element_count());
  for (int e = 0; e < mesh.element_count(); ++e) {
    const Matrix36 X = element_nodes(mesh, nodes, e);
    Matrix66 Me = Matrix66::Zero(), Se = Matrix66::Zero();
    for (int q = 0; q < rule.size(); ++q) {
      const Matrix36 N = shape_functions(rule.xi[q], rule.eta[q]);
      const SurfacePoint p = surface_point(X, N);
      // grad_s f . grad_s g = [f_xi f_eta] g^{-1} [g_xi g_eta]^T with the metric g of the element map.
      Eigen::Matrix2d metric;
      metric << p.x_xi.squaredNorm(), p.x_xi.dot(p.x_eta), p.x_xi.dot(p.x_eta), p.x_eta.squaredNorm();
      const Eigen::Matrix<double, 2, 6> dN = N.bottomRows<2>();
      const double w = rule.weights[q] * p.h;
      Me.noalias() += w * N.row(0).transpose() * N.row(0);
      Se.noalias() -= w * dN.transpose() * metric.inverse() * dN;
    }
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) {
        mass.emplace_back(mesh.elements[e][a], mesh.elements[e][b], Me(a, b));
        stiffness.emplace_back(mesh.elements[e][a], mesh.elements[e][b], Se(a, b));
      }
  }
  const int n = mesh.node_count();
  Eigen::SparseMatrix<double> M(n, n), S(n, n);
  M.setFromTriplets(mass.begin(), mass.end());
  S.setFromTriplets(stiffness.begin(), stiffness.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> mass_solver(M);
  // M is positive definite whenever every area element is positive; a folded state (which the
  // time loop refuses before it gets here) yields NaN fields, which its checks report.
  if (mass_solver.info() != Eigen::Success)
    return Eigen::MatrixXd::Constant(fields.rows(), fields.cols(), std::numeric_limits<double>::quiet_NaN());
  const Eigen::MatrixXd weak = S * fields.transpose();
  return mass_solver.solve(weak).transpose();
}

}  // namespace bendcap::threed
