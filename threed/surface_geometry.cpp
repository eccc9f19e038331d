#include "threed/surface_geometry.hpp"

#include <Eigen/Geometry>

namespace bendcap::threed {

SurfacePoint surface_point(const Eigen::Matrix<double, 3, 6>& X, double xi, double eta) {
  return surface_point(X, shape_functions(xi, eta));
}

SurfacePoint surface_point(const Eigen::Matrix<double, 3, 6>& X, const Eigen::Matrix<double, 3, 6>& N) {
  SurfacePoint p;
  p.x = X * N.row(0).transpose();
  p.x_xi = X * N.row(1).transpose();
  p.x_eta = X * N.row(2).transpose();
  const Eigen::Vector3d area_normal = p.x_xi.cross(p.x_eta);
  p.h = area_normal.norm();
  p.normal = area_normal / p.h;
  return p;
}

SurfaceSamples sample_surface(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, const TriangleRule& rule) {
  const int Q = rule.size();
  const Eigen::Index count = static_cast<Eigen::Index>(mesh.element_count()) * Q;
  SurfaceSamples s{Eigen::Matrix3Xd(3, count), Eigen::Matrix3Xd(3, count), Eigen::Matrix3Xd(3, count),
                   Eigen::Matrix3Xd(3, count), Eigen::VectorXd(count)};
  for (int e = 0; e < mesh.element_count(); ++e) {
    const Eigen::Matrix<double, 3, 6> X = element_nodes(mesh, nodes, e);
    for (int q = 0; q < Q; ++q) {
      const SurfacePoint p = surface_point(X, rule.xi[q], rule.eta[q]);
      const Eigen::Index c = static_cast<Eigen::Index>(e) * Q + q;
      s.x.col(c) = p.x;
      s.x_xi.col(c) = p.x_xi;
      s.x_eta.col(c) = p.x_eta;
      s.normal.col(c) = p.normal;
      s.weight(c) = rule.weights[q] * p.h;
    }
  }
  return s;
}

double surface_area(const SurfaceSamples& s) { return s.weight.sum(); }

double surface_area(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, int order) {
  return surface_area(sample_surface(mesh, nodes, triangle_rule(order)));
}

double enclosed_volume(const SurfaceSamples& s) {
  return (s.x.cwiseProduct(s.normal).colwise().sum() * s.weight)(0) / 3.0;
}

double enclosed_volume(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, int order) {
  return enclosed_volume(sample_surface(mesh, nodes, triangle_rule(order)));
}

}  // namespace bendcap::threed
