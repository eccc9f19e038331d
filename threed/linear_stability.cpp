#include "threed/linear_stability.hpp"

namespace bendcap::threed {

Eigen::MatrixXd normal_jacobian(const CapsuleModel& model, double h) {
  const Eigen::VectorXd y0 = model.initial_state();
  const int n = model.mesh().node_count();
  const Eigen::Matrix3Xd normals = CapsuleModel::as_nodes(y0).colwise().normalized();
  const Eigen::VectorXd u0 = model.velocity(y0);
  Eigen::MatrixXd J(n, n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd y = y0;
    y.segment<3>(3 * j) += h * normals.col(j);
    const Eigen::VectorXd du = (model.velocity(y) - u0) / h;
    for (int i = 0; i < n; ++i) J(i, j) = normals.col(i).dot(du.segment<3>(3 * i));
  }
  return J;
}

Eigen::MatrixXd velocity_jacobian(const CapsuleModel& model, double h) {
  const Eigen::VectorXd y0 = model.initial_state(), u0 = model.velocity(y0);
  Eigen::MatrixXd J(y0.size(), y0.size());
  for (Eigen::Index j = 0; j < y0.size(); ++j) {
    Eigen::VectorXd y = y0;
    y(j) += h;
    J.col(j) = (model.velocity(y) - u0) / h;
  }
  return J;
}

Eigen::VectorXd zonal_harmonic(const Eigen::Matrix3Xd& normals, int l) {
  Eigen::VectorXd w(normals.cols());
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    const double z = normals(2, i);
    w(i) = l == 2 ? 3 * z * z - 1 : l == 3 ? 5 * z * z * z - 3 * z : 35 * z * z * z * z - 30 * z * z + 3;
  }
  return w;
}

}  // namespace bendcap::threed
