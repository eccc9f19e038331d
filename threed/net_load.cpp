#include "threed/net_load.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "threed/triangle_quadrature.hpp"

namespace bendcap::threed {

LoadMoments load_moments(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes) {
  // Radon's seven-point rule (degree 5): the shape function times x is of degree 4, x_xi x x_eta
  // of degree 2 in each component (its norm is not a polynomial). The restoration keeps the net
  // load these moments define exactly, whatever the rule; the rule sets only how near that is to
  // the integral over the curved surface (the tests: order 4 in h).
  struct Table {
    TriangleRule rule = triangle_rule(5);
    std::vector<std::array<double, 6>> N, N_xi, N_eta;  // per rule point
  };
  static const Table table = [] {
    Table t;
    for (int g = 0; g < t.rule.size(); ++g) {
      std::array<double, 6> N, N_xi, N_eta;
      shape_function_values(t.rule.xi[g], t.rule.eta[g], N.data(), N_xi.data(), N_eta.data());
      t.N.push_back(N), t.N_xi.push_back(N_xi), t.N_eta.push_back(N_eta);
    }
    return t;
  }();
  const int n = mesh.node_count(), E = mesh.element_count();
  // Per element and local node (4 values: weight, first moment), then gathered node by node.
  std::vector<std::array<Eigen::Vector4d, 6>> per_element(static_cast<size_t>(E));
#pragma omp parallel for schedule(static)
  for (int e = 0; e < E; ++e) {
    const Eigen::Matrix<double, 3, 6> X = element_nodes(mesh, nodes, e);
    std::array<Eigen::Vector4d, 6>& out = per_element[static_cast<size_t>(e)];
    out.fill(Eigen::Vector4d::Zero());
    for (int g = 0; g < table.rule.size(); ++g) {
      Eigen::Vector3d x = Eigen::Vector3d::Zero(), x_xi = Eigen::Vector3d::Zero(), x_eta = Eigen::Vector3d::Zero();
      for (int k = 0; k < 6; ++k)
        x += table.N[g][k] * X.col(k), x_xi += table.N_xi[g][k] * X.col(k), x_eta += table.N_eta[g][k] * X.col(k);
      const double dS = table.rule.weights[g] * x_xi.cross(x_eta).norm();
      const Eigen::Vector4d moment(dS, dS * x(0), dS * x(1), dS * x(2));
      for (int k = 0; k < 6; ++k) out[k] += table.N[g][k] * moment;
    }
  }
  LoadMoments m;
  m.weight.resize(n);
  m.first.resize(3, n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    Eigen::Vector4d sum = Eigen::Vector4d::Zero();
    for (const auto& [e, l] : mesh.node_elements[i]) sum += per_element[static_cast<size_t>(e)][l];
    m.weight(i) = sum(0);
    m.first.col(i) = sum.tail<3>();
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
