#include "threed/membrane_mechanics.hpp"

#include <Eigen/Dense>
#include <algorithm>

#include "common/quadrature.hpp"
#include "threed/surface_geometry.hpp"
#include "threed/surface_laplacian.hpp"

namespace bendcap::threed {
namespace {

using Matrix36 = Eigen::Matrix<double, 3, 6>;

// Every loop over the nodes takes chunks of this many nodes in turn (schedule(static, kNodeChunk)).
// One partition for all of them: the data a thread writes for its nodes (NodalFrames' slots, the
// node values) are read again by the same thread, in its own cache. Chunks in turn rather than
// halves: the mesh numbers its vertices (five or six elements each) before its mid-edge nodes
// (two), so halving the node range would give one thread twice the work of the other.
constexpr int kNodeChunk = 32;

// Shape functions and their derivatives at the six local nodes (a constant table).
const std::array<Matrix36, 6>& shape_at_nodes() {
  static const std::array<Matrix36, 6> table = [] {
    std::array<Matrix36, 6> t;
    for (int l = 0; l < 6; ++l) t[l] = shape_functions(kLocalNodeCoordinates[l][0], kLocalNodeCoordinates[l][1]);
    return t;
  }();
  return table;
}

// Tangents (x_xi, x_eta) at local node l of an element with node positions X [3 x 6].
std::pair<Eigen::Vector3d, Eigen::Vector3d> tangents(const Matrix36& X, int l) {
  const Matrix36& N = shape_at_nodes()[l];
  return {X * N.row(1).transpose(), X * N.row(2).transpose()};
}

Eigen::Matrix3d projector(const Eigen::Vector3d& n) { return Eigen::Matrix3d::Identity() - n * n.transpose(); }

// Divergence over the first index of a tensor field given through its surface gradient G [3 x 9]
// of the flattened field T (row 3 j + k holds T_jk): (div T)_k = sum_i d_i T_ik.
Eigen::Vector3d divergence(const Eigen::Matrix<double, 3, 9>& G) {
  Eigen::Vector3d div = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) div(k) += G(i, 3 * i + k);
  return div;
}

// A tensor flattened as divergence() reads it: row 3 j + k holds T_jk.
void store_flat(const Eigen::Matrix3d& T, double* out) {
  Eigen::Map<Eigen::Matrix3d> flat(out);
  flat = T.transpose();
}

// Node i's surface gradient of an m-row field f into G [3 x m] (column-major), from the elements
// sharing the node: G(r, c) = d f_c / d x_r, tangential.
void gradient_at_node(const TriangleMesh& mesh, const NodalFrames& frames, const Eigen::Ref<const Eigen::MatrixXd>& field,
                      int i, double* G) {
  const Eigen::Index m = field.rows();
  std::fill(G, G + 3 * m, 0.0);
  const std::vector<std::pair<int, int>>& around = mesh.node_elements[i];
  for (size_t j = 0; j < around.size(); ++j) {
    const auto [e, l] = around[j];
    const std::array<int, 6>& element = mesh.elements[e];
    const Matrix36& N = shape_at_nodes()[l];
    // (3.7) / (5.1): x_xi . G = f_xi, x_eta . G = f_eta, n . G = 0.
    const Eigen::Matrix3d& Minv = frames.inverse[frames.first[i] + j];
    for (Eigen::Index c = 0; c < m; ++c) {
      double f_xi = 0.0, f_eta = 0.0;
      for (int k = 0; k < 6; ++k) {
        const double f = field(c, element[k]);
        f_xi += N(1, k) * f, f_eta += N(2, k) * f;
      }
      for (int r = 0; r < 3; ++r) G[3 * c + r] += Minv(r, 0) * f_xi + Minv(r, 1) * f_eta;
    }
  }
  const double count = static_cast<double>(around.size());
  for (Eigen::Index k = 0; k < 3 * m; ++k) G[k] /= count;
}

// In-plane tensions (4.3) at node i from F^S = [x_xi x_eta 0] [X_xi X_eta n^R]^{-1} at the node
// in each element sharing it, averaged over them.
Eigen::Matrix3d in_plane_tension(const TriangleMesh& mesh, const NodalFrames& frames, const MembraneReference& ref,
                                 const MembraneLaw& membrane, int i) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  const std::vector<std::pair<int, int>>& around = mesh.node_elements[i];
  for (size_t j = 0; j < around.size(); ++j) {
    const auto [e, l] = around[j];
    const Eigen::Matrix3d& frame = frames.element[frames.first[i] + j];
    Eigen::Matrix3d deformed;
    deformed << frame.col(0), frame.col(1), Eigen::Vector3d::Zero();
    const Eigen::Matrix3d F = deformed * ref.inverse_frame[e][l];
    const Eigen::Matrix3d V2 = F * F.transpose();  // (4.2)
    const double I1 = V2.trace();
    // lambda_1^2 lambda_2^2 = second invariant of V^2 (its third eigenvalue is zero).
    const double J2 = 0.5 * (I1 * I1 - (V2 * V2).trace());
    const TensionCoefficients c = membrane.coefficients(std::sqrt(J2), I1);
    // P of the element's own tangent plane, the plane of V^2.
    sum += c.a * projector(frame.col(2)) + c.b * V2;
  }
  return sum / static_cast<double>(around.size());
}

}  // namespace

Eigen::Vector2d principal_tensions(const Eigen::Matrix3d& tau, const Eigen::Vector3d& n) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (tau + tau.transpose()));
  Eigen::Index normal_like = 0;
  (eig.eigenvectors().transpose() * n).cwiseAbs().maxCoeff(&normal_like);
  // The other two eigenvalues, in ascending order (the solver sorts them).
  const Eigen::Index lower = normal_like == 0 ? 1 : 0, upper = normal_like == 2 ? 1 : 2;
  return {eig.eigenvalues()(upper), eig.eigenvalues()(lower)};
}

NodalFrames nodal_frames(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes) {
  const int n = mesh.node_count();
  NodalFrames frames;
  frames.first.resize(n + 1);
  frames.first[0] = 0;
  for (int i = 0; i < n; ++i) frames.first[i + 1] = frames.first[i] + static_cast<int>(mesh.node_elements[i].size());
  frames.element.resize(frames.first[n]);
  frames.inverse.resize(frames.first[n]);
  frames.normals.resize(3, n);
#pragma omp parallel for schedule(static, kNodeChunk)
  for (int i = 0; i < n; ++i) {
    const std::vector<std::pair<int, int>>& around = mesh.node_elements[i];
    Eigen::Matrix3d* element = frames.element.data() + frames.first[i];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (size_t j = 0; j < around.size(); ++j) {
      const auto [x_xi, x_eta] = tangents(element_nodes(mesh, nodes, around[j].first), around[j].second);
      element[j] << x_xi, x_eta, x_xi.cross(x_eta).normalized();
      sum += element[j].col(2);
    }
    const Eigen::Vector3d normal = sum.normalized();
    frames.normals.col(i) = normal;
    for (size_t j = 0; j < around.size(); ++j) {
      Eigen::Matrix3d M;
      M.row(0) = element[j].col(0).transpose();
      M.row(1) = element[j].col(1).transpose();
      M.row(2) = normal.transpose();
      frames.inverse[frames.first[i] + j] = M.inverse();
    }
  }
  return frames;
}

MembraneReference membrane_reference(const TriangleMesh& mesh, const Eigen::Matrix3Xd& reference_nodes,
                                     double kappa_m_reference) {
  MembraneReference ref;
  ref.kappa_m = kappa_m_reference;
  ref.inverse_frame.resize(mesh.element_count());
  for (int e = 0; e < mesh.element_count(); ++e) {
    const Matrix36 X = element_nodes(mesh, reference_nodes, e);
    for (int l = 0; l < 6; ++l) {
      const auto [X_xi, X_eta] = tangents(X, l);
      Eigen::Matrix3d frame;
      // n^R of the element itself, so that F^S n^R = 0 (4.1) projects orthogonally onto its plane.
      frame << X_xi, X_eta, X_xi.cross(X_eta).normalized();
      ref.inverse_frame[e][l] = frame.inverse();
    }
  }
  return ref;
}

MembraneLoads membrane_loads(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, const MembraneReference& ref,
                             const MembraneLaw& membrane, const BendingLaw& bending, BendingOperator op) {
  // After the frames three passes over the nodes, each a gather of what the one before stored at
  // the neighbours (the normals' gradient, then the moments', then the tensions'); whatever a node
  // needs of itself alone is done in the pass that has it (one barrier per pass on all threads).
  const int n = mesh.node_count();
  const NodalFrames frames = nodal_frames(mesh, nodes);
  MembraneLoads L;
  L.normals = frames.normals;
  L.B.resize(n), L.m.resize(n), L.kappa_m.resize(n), L.tau.resize(n);
  L.q.resize(3, n), L.df.resize(3, n), L.principal_tensions.resize(2, n);
  Eigen::MatrixXd m_flat(9, n);        // the moments flattened (row 3 j + k: m_jk), for their gradient
  Eigen::MatrixXd tension_flat(9, n);  // tau + q n (nodal operator) or tau (weak), flattened

  // Curvature tensor B = grad n (3.7), averaged, then its symmetric tangential part (section 5);
  // mean curvature (3.6), moments (4.6); in-plane tensions (4.3) and their principal values.
  const Eigen::Ref<const Eigen::MatrixXd> normals(frames.normals);
#pragma omp parallel for schedule(static, kNodeChunk)
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix3d grad_n;
    gradient_at_node(mesh, frames, normals, i, grad_n.data());
    const Eigen::Matrix3d P = projector(L.normals.col(i));
    const Eigen::Matrix3d B = P * grad_n * P;
    L.B[i] = 0.5 * (B + B.transpose());
    L.kappa_m(i) = 0.5 * L.B[i].trace();
    L.m[i] = bending.moment_tensor(L.B[i], P, ref.kappa_m);
    store_flat(L.m[i], m_flat.col(i).data());
    L.tau[i] = in_plane_tension(mesh, frames, ref, membrane, i);
    store_flat(L.tau[i], tension_flat.col(i).data());
    L.principal_tensions.col(i) = principal_tensions(L.tau[i], L.normals.col(i));
  }

  // Transverse shear q = [(P . grad) . m] . P (3.10).
  const double kappa_B = bending.modulus;
  const Eigen::RowVectorXd twice_kappa_m = 2.0 * L.kappa_m.transpose();
  if (op == BendingOperator::nodal) {
    // From J = (P . grad) m (5.1), node-wise; then tau + q n for (3.9).
#pragma omp parallel for schedule(static, kNodeChunk)
    for (int i = 0; i < n; ++i) {
      Eigen::Matrix<double, 3, 9> J;
      gradient_at_node(mesh, frames, m_flat, i, J.data());
      L.q.col(i) = projector(L.normals.col(i)) * divergence(J);
      store_flat(L.tau[i] + L.q.col(i) * L.normals.col(i).transpose(), tension_flat.col(i).data());
    }
  } else {
    // With m = kappa_B (B - kappa_m^R P) (4.6), kappa_m^R uniform, and Codazzi's identity
    // [(P . grad) . B] . P = grad_s tr B: q = kappa_B grad_s (2 kappa_m), one node-wise gradient.
#pragma omp parallel for schedule(static, kNodeChunk)
    for (int i = 0; i < n; ++i) {
      Eigen::Vector3d grad_kappa;
      gradient_at_node(mesh, frames, twice_kappa_m, i, grad_kappa.data());
      L.q.col(i) = kappa_B * projector(L.normals.col(i)) * grad_kappa;
    }
  }

  // Delta f = -(P . grad) . (tau + q n) (3.9).
  if (op == BendingOperator::nodal) {
#pragma omp parallel for schedule(static, kNodeChunk)
    for (int i = 0; i < n; ++i) {
      Eigen::Matrix<double, 3, 9> grad_T;
      gradient_at_node(mesh, frames, tension_flat, i, grad_T.data());
      L.df.col(i) = -divergence(grad_T);
    }
  } else {
    // = -(P . grad) . tau - (div_s q) n - B . q with div_s q = kappa_B Delta_s (2 kappa_m) by the
    // weak Laplace-Beltrami operator, whose symmetry keeps every mode about the sphere from growing.
    const Eigen::MatrixXd laplacian_kappa =
        kappa_B == 0.0 ? Eigen::MatrixXd::Zero(1, n) : laplace_beltrami(mesh, nodes, twice_kappa_m);
#pragma omp parallel for schedule(static, kNodeChunk)
    for (int i = 0; i < n; ++i) {
      Eigen::Matrix<double, 3, 9> grad_tau;
      gradient_at_node(mesh, frames, tension_flat, i, grad_tau.data());
      L.df.col(i) = -divergence(grad_tau) - kappa_B * laplacian_kappa(0, i) * L.normals.col(i) - L.B[i] * L.q.col(i);
    }
  }
  return L;
}

Eigen::Matrix3Xd element_mean_traction(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, const MembraneLoads& loads) {
  // Edges as (xi, eta)(s) = start + s (end - start), s in [0, 1], counterclockwise seen from outside.
  static constexpr double corners[3][2] = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}};
  static const QuadratureRule rule = gauss_legendre_unit(4);
  static const TriangleRule area_rule = triangle_rule(8);  // for the element area
  Eigen::Matrix3Xd mean(3, mesh.element_count());
  for (int e = 0; e < mesh.element_count(); ++e) {
    const Matrix36 X = element_nodes(mesh, nodes, e);
    Matrix36 Q, Nn;
    std::array<Eigen::Matrix3d, 6> tau;
    for (int l = 0; l < 6; ++l) {
      const int node = mesh.elements[e][l];
      Q.col(l) = loads.q.col(node);
      Nn.col(l) = loads.normals.col(node);
      tau[l] = loads.tau[node];
    }
    Eigen::Vector3d contour = Eigen::Vector3d::Zero();
    for (int edge = 0; edge < 3; ++edge) {
      const double* a = corners[edge];
      const double* b = corners[(edge + 1) % 3];
      for (int g = 0; g < rule.size(); ++g) {
        const double s = rule.nodes[g];
        const Matrix36 N = shape_functions(a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]));
        // dx/ds = x_xi dxi/ds + x_eta deta/ds; b dl = dx x n.
        const Eigen::Vector3d dx = X * (N.row(1).transpose() * (b[0] - a[0]) + N.row(2).transpose() * (b[1] - a[1]));
        const Eigen::Vector3d n = (Nn * N.row(0).transpose()).normalized();
        const Eigen::Vector3d q = Q * N.row(0).transpose();
        Eigen::Matrix3d t = Eigen::Matrix3d::Zero();
        for (int l = 0; l < 6; ++l) t += N(0, l) * tau[l];
        const Eigen::Vector3d b_dl = dx.cross(n);
        contour += rule.weights[g] * (t.transpose() * b_dl + b_dl.dot(q) * n);
      }
    }
    double area = 0.0;
    for (int q = 0; q < area_rule.size(); ++q)
      area += area_rule.weights[q] * surface_point(X, area_rule.xi[q], area_rule.eta[q]).h;
    mean.col(e) = -contour / area;
  }
  return mean;
}

}  // namespace bendcap::threed
