#include "threed/net_load.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "threed/triangle_quadrature.hpp"

namespace bendcap::threed {

LoadMoments load_moments(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes) {
  // Degree 8: the shape function times x is of degree 4, x_xi x x_eta of degree 2 in each
  // component; only the norm of the latter is not a polynomial.
  static const TriangleRule rule = triangle_rule(8);
  const int n = mesh.node_count();
  LoadMoments m;
  m.weight = Eigen::VectorXd::Zero(n);
  m.first = Eigen::Matrix3Xd::Zero(3, n);
  for (int e = 0; e < mesh.element_count(); ++e) {
    const Eigen::Matrix<double, 3, 6> X = element_nodes(mesh, nodes, e);
    for (int g = 0; g < rule.size(); ++g) {
      double N[6], N_xi[6], N_eta[6];
      shape_function_values(rule.xi[g], rule.eta[g], N, N_xi, N_eta);
      Eigen::Vector3d x = Eigen::Vector3d::Zero(), x_xi = Eigen::Vector3d::Zero(), x_eta = Eigen::Vector3d::Zero();
      for (int k = 0; k < 6; ++k) x += N[k] * X.col(k), x_xi += N_xi[k] * X.col(k), x_eta += N_eta[k] * X.col(k);
      const double dS = rule.weights[g] * x_xi.cross(x_eta).norm();
      for (int k = 0; k < 6; ++k) {
        const int i = mesh.elements[e][k];
        m.weight(i) += N[k] * dS;
        m.first.col(i) += N[k] * dS * x;
      }
    }
  }
  m.centre = m.first.rowwise().sum() / m.weight.sum();
  return m;
}

NetLoad net_load(const LoadMoments& moments, const Eigen::Matrix3Xd& f) {
  NetLoad net;
  for (Eigen::Index i = 0; i < f.cols(); ++i) {
    const Eigen::Vector3d arm = moments.first.col(i) - moments.weight(i) * moments.centre;
    net.force += moments.weight(i) * f.col(i);
    net.torque += arm.cross(f.col(i));
  }
  return net;
}

void restore_net_load(const LoadMoments& moments, const Eigen::Matrix3Xd& nodes, const NetLoad& target,
                      Eigen::Matrix3Xd& f) {
  // The net load is linear in f: the 6 x 6 matrix of the net loads of the six basis fields
  // e_k and e_k x (x - centre), then one solve.
  Eigen::Matrix<double, 6, 6> K;
  for (int k = 0; k < 6; ++k) {
    Eigen::Matrix3Xd basis(3, nodes.cols());
    for (Eigen::Index i = 0; i < nodes.cols(); ++i)
      basis.col(i) = k < 3 ? Eigen::Vector3d::Unit(k) : Eigen::Vector3d(Eigen::Vector3d::Unit(k - 3).cross(nodes.col(i) - moments.centre));
    const NetLoad b = net_load(moments, basis);
    K.col(k) << b.force, b.torque;
  }
  const NetLoad now = net_load(moments, f);
  Eigen::Matrix<double, 6, 1> gap;
  gap << target.force - now.force, target.torque - now.torque;
  const Eigen::Matrix<double, 6, 1> c = K.partialPivLu().solve(gap);
  for (Eigen::Index i = 0; i < nodes.cols(); ++i)
    f.col(i) += c.head<3>() + c.tail<3>().cross(nodes.col(i) - moments.centre);
}

}  // namespace bendcap::threed
