#include "threed/boundary_integral.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "common/interrupt.hpp"
#include "threed/surface_geometry.hpp"
#include "threed/target_chunks.hpp"

namespace bendcap::threed {
namespace {

// The regular rule integrates an element, or a piece of one, whose distance from the target is at
// least kFarRatio times its size; nearer pieces are split in four, at most kMaxSplits times. On the
// 1:2:3 ellipsoid (levels 2 and 4) the worst absolute error of int K dS over a near element is
// 2e-6 with ratio 2 (~130 points per element), 2e-4 with ratio 1 (~40 points); a polar rule
// centred on the element's node nearest to the target gave 2.5e-3 with ~150 points.
constexpr double kFarRatio = 2.0;
constexpr int kMaxSplits = 8;
// The layout check's sure pass: a target's distances to an element's nodes changed by at most this
// fraction of the nearest (kLayoutStrain less a margin for rounding).
constexpr double kSureStrain = 0.99 * LayerPotentials::kLayoutStrain;
// The pieces [kLevelBegin[l], kLevelBegin[l + 1]) of the complete subdivision tree have depth l + 1.
constexpr int kLevelBegin[3] = {1, 5, 21};

/// A triangle in the (xi, eta) plane: a piece of an element's parameter domain.
using Corners = std::array<Eigen::Vector2d, 3>;

/// A piece of an element's subdivision: its parameter triangle, its corners and centroid on the
/// surface (for the distance test), its children once split and its regular points once needed.
struct Piece {
  Corners uv;
  std::array<Eigen::Vector3d, 4> points;  // the three corners and the centroid on the surface
  double size = 0.0;                      // the longest chord between corners
  int depth = 0;
  int first_child = -1;  // the four children are consecutive in the piece list
  int first_point = -1;  // its points (the piece rule), consecutive in the element's QuadraturePoints
};

Piece make_piece(const Eigen::Matrix<double, 3, 6>& X, const Corners& uv, int depth) {
  Piece piece{uv, {}, 0.0, depth};
  const auto position = [&X](const Eigen::Vector2d& xi) -> Eigen::Vector3d {
    double N[6], N_xi[6], N_eta[6];
    shape_function_values(xi(0), xi(1), N, N_xi, N_eta);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int k = 0; k < 6; ++k) x += N[k] * X.col(k);
    return x;
  };
  for (int k = 0; k < 3; ++k) piece.points[k] = position(uv[k]);
  piece.points[3] = position((uv[0] + uv[1] + uv[2]) / 3.0);
  piece.size = std::max({(piece.points[1] - piece.points[0]).norm(), (piece.points[2] - piece.points[1]).norm(),
                         (piece.points[0] - piece.points[2]).norm()});
  return piece;
}

/// Whether x0 is at least far_ratio times the piece's size away from its corners and centroid.
bool is_far(const Piece& piece, const Eigen::Vector3d& x0, double far_ratio = kFarRatio) {
  const double reach2 = far_ratio * far_ratio * piece.size * piece.size;
  for (const Eigen::Vector3d& p : piece.points)
    if ((p - x0).squaredNorm() < reach2) return false;
  return true;
}

/// The positions of `targets` (node indices) in the state `nodes` [3 x n], structure of arrays
/// (for the vectorized distance scans).
PointField target_positions(const Eigen::Matrix3Xd& nodes, const std::vector<int>& targets) {
  PointField p;
  p.resize(targets.size());
  for (size_t t = 0; t < targets.size(); ++t)
    p.x[t] = nodes(0, targets[t]), p.y[t] = nodes(1, targets[t]), p.z[t] = nodes(2, targets[t]);
  return p;
}

/// The reach of the near test of the element whose whole piece is `whole`: its corners and centroid
/// lie within `reach` of the centroid, so a target farther from the centroid than
/// far_ratio size + reach passes is_far.
double near_reach(const Piece& whole, double far_ratio) {
  double reach = 0.0;
  for (int k = 0; k < 3; ++k) reach = std::max(reach, (whole.points[k] - whole.points[3]).norm());
  return far_ratio * whole.size + reach;
}

/// The targets (indices, in the chunks' order) that are not far from the element whose whole piece
/// is `whole` (is_far with the ratio `far_ratio`), other than its own nodes; own[k] is the target
/// index of its local node k, or -1.
void near_targets(const Piece& whole, const std::array<int, 6>& own, const TargetChunks& targets, double far_ratio,
                  std::vector<int>& out) {
  out.clear();
  targets.for_each_within(whole.points[3], near_reach(whole, far_ratio), [&](int t, const Eigen::Vector3d& x) {
    if (!is_far(whole, x, far_ratio) && std::find(own.begin(), own.end(), t) == own.end()) out.push_back(t);
  });
}

/// Places the points of `rule`, mapped affinely onto the parameter triangle uv, into out from index
/// `first` on: their local coordinates and weights w_uv in the parameter plane (rule weight times
/// the affine map's Jacobian). Their positions, normals and weights on the surface are
/// map_to_surface's work (threed/placed_points.hpp).
void place_rule_points(const TriangleRule& rule, const Corners& uv, PlacedPoints& out, int first) {
  // xi = p0 + (p1 - p0) u + (p2 - p0) v: d xi d eta = |det| du dv.
  const Eigen::Vector2d e1 = uv[1] - uv[0], e2 = uv[2] - uv[0];
  const double jacobian = std::abs(e1(0) * e2(1) - e1(1) * e2(0));
  const double xi0 = uv[0](0), eta0 = uv[0](1), xi_u = e1(0), xi_v = e2(0), eta_u = e1(1), eta_v = e2(1);
  for (int q = 0; q < rule.size(); ++q) {
    const double u = rule.xi[q], v = rule.eta[q];
    out.xi[first + q] = xi0 + u * xi_u + v * xi_v;
    out.eta[first + q] = eta0 + u * eta_u + v * eta_v;
    out.w_uv[first + q] = rule.weights[q] * jacobian;
  }
}

/// Appends the points of `rule` on the parameter triangle uv to out (placed, not yet mapped).
void add_rule_points(const TriangleRule& rule, const Corners& uv, PlacedPoints& out) {
  const int first = out.size();
  out.resize(first + rule.size());
  place_rule_points(rule, uv, out, first);
}

/// The polar rule of element X centred on its local node k, in the metric J^T J = L^T L of the
/// element map there (L: the upper Cholesky factor), with `gauss` points per direction; into
/// `rule` (emptied first).
void element_polar_rule(const Eigen::Matrix<double, 3, 6>& X, int k, const QuadratureRule& gauss, TriangleRule& rule) {
  const Eigen::Vector2d centre(kLocalNodeCoordinates[k][0], kLocalNodeCoordinates[k][1]);
  const SurfacePoint p = surface_point(X, centre(0), centre(1));
  Eigen::Matrix2d metric;
  metric << p.x_xi.squaredNorm(), p.x_xi.dot(p.x_eta), p.x_xi.dot(p.x_eta), p.x_eta.squaredNorm();
  rule.xi.clear(), rule.eta.clear(), rule.weights.clear();
  append_polar_triangle_rule(centre, metric.llt().matrixU(), gauss, rule);
}

const Corners kWholeElement = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, 1.0)};

/// The subdivision of one element for the near-singular targets, its pieces in a list (scratch
/// kept by the caller): the whole element is piece 0, the four children of a piece consecutive.
class SubdivisionTree {
 public:
  SubdivisionTree(const ElementNodes& X, std::vector<Piece>& pieces) : X_(X), pieces_(pieces) {
    pieces_.assign(1, make_piece(X_, kWholeElement, 0));
  }
  /// Splits piece p in four at its edge midpoints.
  void split(int p) {
    const Corners uv = pieces_[p].uv;
    const Eigen::Vector2d m01 = 0.5 * (uv[0] + uv[1]), m12 = 0.5 * (uv[1] + uv[2]), m20 = 0.5 * (uv[2] + uv[0]);
    const int depth = pieces_[p].depth + 1;
    pieces_[p].first_child = static_cast<int>(pieces_.size());
    for (const Corners& child :
         {Corners{uv[0], m01, m20}, Corners{m01, uv[1], m12}, Corners{m20, m12, uv[2]}, Corners{m01, m12, m20}})
      pieces_.push_back(make_piece(X_, child, depth));
  }
  /// Pieces 1-4 at depth 1 and 5-20 at depth 2 (kLevelBegin).
  void complete_to_depth_2() {
    for (int p = 0; p < kLevelBegin[1]; ++p) split(p);
  }
  /// The depth the adaptive subdivision reaches for a target x0 whose element is not far: 1 or 2,
  /// or 3 for deeper (after complete_to_depth_2).
  int shallow_depth(const Eigen::Vector3d& x0) const {
    int depth = 1;
    for (int p = kLevelBegin[0]; p < kLevelBegin[1]; ++p) {
      if (is_far(pieces_[p], x0)) continue;
      depth = 2;
      for (int k = 0; k < 4; ++k)
        if (!is_far(pieces_[pieces_[p].first_child + k], x0)) return 3;
    }
    return depth;
  }

 private:
  const ElementNodes& X_;
  std::vector<Piece>& pieces_;
};

}  // namespace

BoundaryIntegral::BoundaryIntegral(const TriangleMesh& mesh, int regular_order, int singular_points)
    : mesh_(mesh), regular_rule_(triangle_rule(regular_order)),
      piece_rule_(padded_rule(regular_rule_, kPieceRuleWidth)), singular_points_(singular_points) {
  if (singular_points < 1)
    throw std::invalid_argument("BoundaryIntegral: singular_points must be >= 1 (got " +
                                std::to_string(singular_points) + ")");
  polar_gauss_rule_ = gauss_legendre_unit(singular_points);
}

LayerPotentials BoundaryIntegral::at(const Eigen::Matrix3Xd& nodes) const {
  std::vector<int> all(mesh_.node_count());
  for (int i = 0; i < mesh_.node_count(); ++i) all[i] = i;
  return at(nodes, std::move(all));
}

LayerPotentials BoundaryIntegral::at(const Eigen::Matrix3Xd& nodes, std::vector<int> targets) const {
  return LayerPotentials(*this, nodes, std::move(targets));
}

Eigen::Matrix3Xd BoundaryIntegral::single_layer(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& density) const {
  return at(nodes).single_layer(density);
}

Eigen::Matrix3Xd BoundaryIntegral::double_layer(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& u) const {
  return at(nodes).double_layer(u);
}

Eigen::Matrix3Xd BoundaryIntegral::stresslet_principal_value(const Eigen::Matrix3Xd& nodes) const {
  return at(nodes).stresslet_principal_value();
}

LayerPotentials::LayerPotentials(const BoundaryIntegral& integral, const Eigen::Matrix3Xd& nodes, std::vector<int> targets)
    : mesh_(&integral.mesh()), integral_(&integral), targets_(std::move(targets)),
      target_of_node_(mesh_->node_count(), -1), corrections_(mesh_->element_count()) {
  for (int t = 0; t < target_count(); ++t) target_of_node_[targets_[t]] = t;
  add_rule_points(integral_->regular_rule(), kWholeElement, regular_rule_);
  update(nodes);
}

void LayerPotentials::update(const Eigen::Matrix3Xd& nodes) {
  if (layout_fits(nodes))
    move_layout(nodes);
  else
    build_layout(nodes);
}

void LayerPotentials::build_layout(const Eigen::Matrix3Xd& nodes) {
  nodes_ = layout_nodes_ = nodes;
  const PointField positions = target_positions(nodes, targets_);
  spatial_order_ = TargetChunks::spatial_order(positions);
  const TargetChunks chunks(positions, spatial_order_);
  ++layouts_built_;
  const int E = mesh_->element_count(), Q = integral_->regular_rule().size();
  regular_.resize(static_cast<size_t>(E) * Q);
  const long budget = kMaxPointsPerTarget * target_count();
  std::atomic<long> points{0};  // correction points built; past the budget the other elements are skipped
#pragma omp parallel for schedule(dynamic, 4)
  for (int e = 0; e < E; ++e) {
    if (interrupt_signal() != 0) continue;  // the layout is abandoned below: skip the rest
    map_to_surface(QuadraticElement(element_nodes(*mesh_, nodes_, e)), regular_rule_, 0, Q, regular_, e * Q);
    if (points.load(std::memory_order_relaxed) > budget) {
      corrections_[e] = ElementCorrection{};
      continue;
    }
    build_correction(e, chunks, corrections_[e], budget);
    points.fetch_add(corrections_[e].points.size(), std::memory_order_relaxed);
  }
  if (interrupt_signal() != 0) {
    layout_nodes_.resize(3, 0);  // incomplete: no later update may move it
    stop_if_interrupted();
  }
  within_budget_ = points.load() <= budget;
  slot_count_ = 0;
  for (ElementCorrection& c : corrections_) {
    c.first_slot = slot_count_;
    slot_count_ += static_cast<int>(c.targets.size());
  }
}

bool LayerPotentials::layout_fits(const Eigen::Matrix3Xd& nodes) const {
  if (layout_nodes_.cols() != nodes.cols() || !within_budget_) return false;
  const int E = mesh_->element_count();
  // |d - d0| <= kLayoutStrain d0, in squares.
  const double lower = (1.0 - kLayoutStrain) * (1.0 - kLayoutStrain), upper = (1.0 + kLayoutStrain) * (1.0 + kLayoutStrain);
  const auto kept = [lower, upper](const Eigen::Vector3d& d, const Eigen::Vector3d& d0) {
    const double r2 = d.squaredNorm(), r2_0 = d0.squaredNorm();
    return r2 >= lower * r2_0 && r2 <= upper * r2_0;
  };
  // The chunks of the layout's spatial order, their boxes at this state.
  const TargetChunks chunks(target_positions(nodes, targets_), spatial_order_);
  bool fits = true;
  // Dynamic: the elements' near targets differ in number (with the z = 0 symmetry the elements
  // below the plane have few), so halving the element range unbalances the threads.
#pragma omp parallel for schedule(dynamic, 8) reduction(&& : fits)
  for (int e = 0; e < E; ++e) {
    if (!fits) continue;
    const Eigen::Matrix<double, 3, 6> X = element_nodes(*mesh_, nodes, e), X0 = element_nodes(*mesh_, layout_nodes_, e);
    // The element's shape: the distances between its nodes.
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j) fits = fits && kept(X.col(i) - X.col(j), X0.col(i) - X0.col(j));
    // Its near targets (after the slots of its own nodes): each as far from its nodes as it was; no
    // other one nearer than the far ratio shrunk by the strain allowed. With u the displacements
    // since the layout state, | |d| - |d0| | <= |u_t - u_k| <= |u_t - u_0| + max_k |u_k - u_0|: a
    // target for which that bound is within the strain allowed of its nearest node distance passes
    // for all six nodes (by a margin that rounding cannot cross); the others are checked node by node.
    const ElementCorrection& c = corrections_[e];
    const int singular = static_cast<int>(c.targets.size() - c.node_distance.size());
    const Eigen::Vector3d u0 = X.col(0) - X0.col(0);
    double spread = 0.0;
    for (int k = 1; k < 6; ++k) spread = std::max(spread, (X.col(k) - X0.col(k) - u0).norm());
    for (size_t s = 0; s < c.node_distance.size() && fits; ++s) {
      const int node = targets_[c.targets[singular + s]];
      const Eigen::Vector3d u = nodes.col(node) - layout_nodes_.col(node);
      if ((u - u0).norm() + spread <= kSureStrain * c.node_distance[s]) continue;
      for (int k = 0; k < 6; ++k) fits = fits && kept(nodes.col(node) - X.col(k), layout_nodes_.col(node) - X0.col(k));
    }
    if (!fits) continue;
    // No target outside the element's slots (own nodes and near targets) is near now: each slot's
    // target marked in `listed` while the element is searched.
    thread_local std::vector<char> listed;
    listed.resize(target_count(), 0);
    for (const int t : c.targets) listed[t] = 1;
    const Piece whole = make_piece(X, kWholeElement, 0);
    const double ratio = kFarRatio * (1.0 - kLayoutStrain);
    chunks.for_each_within(whole.points[3], near_reach(whole, ratio), [&](int t, const Eigen::Vector3d& x) {
      if (!listed[t] && !is_far(whole, x, ratio)) fits = false;
    });
    for (const int t : c.targets) listed[t] = 0;
  }
  return fits;
}

std::array<int, 6> LayerPotentials::own_targets(int e) const {
  std::array<int, 6> own;
  for (int k = 0; k < 6; ++k) own[k] = target_of_node_[mesh_->elements[e][k]];
  return own;
}

void LayerPotentials::move_layout(const Eigen::Matrix3Xd& nodes) {
  nodes_ = nodes;
  const int E = mesh_->element_count(), Q = integral_->regular_rule().size();
#pragma omp parallel for schedule(static)
  for (int e = 0; e < E; ++e)
    map_to_surface(QuadraticElement(element_nodes(*mesh_, nodes_, e)), regular_rule_, 0, Q, regular_, e * Q);
}

void LayerPotentials::build_correction(int e, const TargetChunks& targets, ElementCorrection& c, long max_points) const {
  const ElementNodes X = element_nodes(*mesh_, nodes_, e);
  const std::array<int, 6> own = own_targets(e);
  c.clear();
  add_singular_targets(X, own, c);
  const int singular = static_cast<int>(c.targets.size());
  if (!add_near_targets(X, own, targets, c, max_points)) return;  // over the budget: the state is rejected
  subtract_regular_rule_at_singular_targets(c, singular);
}

void LayerPotentials::ElementCorrection::clear() {
  points.clear();
  targets.clear();
  groups.clear();
  first_user.assign(1, 0);
  users.clear();
  adaptive_slots.clear();
  first_leaf.assign(1, 0);
  leaves.clear();
  node_distance.clear();
  subtracted_regular = -1;
}

void LayerPotentials::ElementCorrection::add_group(int begin, int end, std::span<const int> slots) {
  groups.emplace_back(begin, end);
  users.insert(users.end(), slots.begin(), slots.end());
  first_user.push_back(static_cast<int>(users.size()));
}

void LayerPotentials::add_subtracted_regular_points(ElementCorrection& c) const {
  const TriangleRule& rule = integral_->piece_rule();
  c.subtracted_regular = c.points.size();
  add_rule_points(rule, kWholeElement, c.points);
  for (int q = c.subtracted_regular; q < c.points.size(); ++q) c.points.w_uv[q] = -c.points.w_uv[q];
}

void LayerPotentials::add_singular_targets(const ElementNodes& X, const std::array<int, 6>& own,
                                           ElementCorrection& c) const {
  for (int k = 0; k < 6; ++k) {
    const int t = own[k];
    if (t < 0) continue;
    const int begin = c.points.size();
    thread_local TriangleRule polar;
    element_polar_rule(X, k, integral_->polar_gauss_rule(), polar);
    add_rule_points(polar, kWholeElement, c.points);
    const int slot = static_cast<int>(c.targets.size());
    c.add_group(begin, c.points.size(), {&slot, 1});
    c.targets.push_back(t);
  }
}

bool LayerPotentials::add_near_targets(const ElementNodes& X, const std::array<int, 6>& own,
                                       const TargetChunks& targets, ElementCorrection& c, long max_points) const {
  const TriangleRule& piece_rule = integral_->piece_rule();
  // Scratch kept between elements and states, one set per thread: no allocation per element.
  thread_local std::vector<Piece> pieces;
  thread_local std::vector<int> stack, near, level_users[2];
  SubdivisionTree tree(X, pieces);
  for (std::vector<int>& users : level_users) users.clear();
  int level_first_point[2] = {-1, -1};
  // A piece's points, from `first` on, as leaves of an adaptive slot: whole blocks of kPieceRuleWidth.
  const auto add_leaf = [&](int first) {
    for (int o = 0; o < piece_rule.size(); o += kPieceRuleWidth) c.leaves.push_back(first + o);
  };
  near_targets(pieces[0], own, targets, kFarRatio, near);
  for (const int t : near) {
    const Eigen::Vector3d x0 = nodes_.col(targets_[t]);
    if (level_first_point[0] < 0) {  // the first near target: the complete tree to depth 2
      tree.complete_to_depth_2();
      for (int level = 0; level < 2; ++level) {
        if (level == 1) add_subtracted_regular_points(c);  // between the two levels
        level_first_point[level] = c.points.size();
        for (int p = kLevelBegin[level]; p < kLevelBegin[level + 1]; ++p) {
          pieces[p].first_point = c.points.size();
          add_rule_points(piece_rule, pieces[p].uv, c.points);
        }
      }
    }
    const int slot = static_cast<int>(c.targets.size());
    c.targets.push_back(t);
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 6; ++k) nearest = std::min(nearest, (x0 - X.col(k)).norm());
    c.node_distance.push_back(nearest);
    if (const int depth = tree.shallow_depth(x0); depth <= 2) {
      level_users[depth - 1].push_back(slot);
      continue;
    }
    // Adaptive: the leaves of the subdivision until every piece is far from x0.
    stack.assign(1, 0);
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      if (pieces[p].depth < kMaxSplits && !is_far(pieces[p], x0)) {
        if (pieces[p].first_child < 0) tree.split(p);
        for (int k = 3; k >= 0; --k) stack.push_back(pieces[p].first_child + k);
        continue;
      }
      if (pieces[p].first_point < 0) {
        pieces[p].first_point = c.points.size();
        add_rule_points(piece_rule, pieces[p].uv, c.points);
        if (c.points.size() > max_points) return false;
      }
      add_leaf(pieces[p].first_point);
    }
    add_leaf(c.subtracted_regular);
    c.adaptive_slots.push_back(slot);
    c.first_leaf.push_back(static_cast<int>(c.leaves.size()));
  }
  // The two whole levels, each one group with the subtracted regular points between them.
  const int regular_end = c.subtracted_regular + piece_rule.size();
  if (!level_users[0].empty()) c.add_group(level_first_point[0], regular_end, level_users[0]);
  if (!level_users[1].empty())
    c.add_group(c.subtracted_regular, level_first_point[1] + (kLevelBegin[2] - kLevelBegin[1]) * piece_rule.size(),
                level_users[1]);
  return true;
}

void LayerPotentials::subtract_regular_rule_at_singular_targets(ElementCorrection& c, int singular) const {
  if (singular == 0) return;
  if (c.subtracted_regular < 0) add_subtracted_regular_points(c);  // no near target placed them
  thread_local std::vector<int> slots;
  slots.resize(singular);
  std::iota(slots.begin(), slots.end(), 0);
  c.add_group(c.subtracted_regular, c.subtracted_regular + integral_->piece_rule().size(), slots);
}

long LayerPotentials::pair_count() const {
  long count = static_cast<long>(target_count()) * regular_.size();
  for (const ElementCorrection& c : corrections_) {
    for (size_t g = 0; g < c.groups.size(); ++g)
      count += static_cast<long>(c.groups[g].second - c.groups[g].first) * (c.first_user[g + 1] - c.first_user[g]);
    count += static_cast<long>(c.leaves.size()) * kPieceRuleWidth;
  }
  return count;
}

template <KernelKind kind>
Eigen::Matrix3Xd LayerPotentials::apply(const Eigen::Matrix3Xd& nodal, bool subtract_target_value) const {
  const int T = target_count(), E = mesh_->element_count(), Q = integral_->regular_rule().size();
  const auto target_value = [&](int t) -> Eigen::Vector3d {
    return subtract_target_value ? Eigen::Vector3d(nodal.col(targets_[t])) : Eigen::Vector3d::Zero();
  };
  PointField& at_regular = at_regular_;
  at_regular.resize(regular_.size());
#pragma omp parallel for schedule(static)
  for (int e = 0; e < E; ++e) interpolate(QuadraticElement(element_nodes(*mesh_, nodal, e)), regular_rule_, 0, Q, at_regular, e * Q);
  Eigen::Matrix3Xd out(3, T);
#pragma omp parallel for schedule(static)
  for (int t = 0; t < T; ++t) {
    if (interrupt_signal() != 0) continue;  // level 5: seconds of sums; abandoned below
    out.col(t) = sum_over_points<kind>(regular_, at_regular, 0, regular_.size(), nodes_.col(targets_[t]), target_value(t));
  }
  stop_if_interrupted();
  // Corrections per (element, target) slot, then added in element order: thread-count independent.
  Eigen::Matrix3Xd& slots = slots_;
  slots.resize(3, slot_count_);
#pragma omp parallel
  {
    // Per thread, kept between applications as at_regular_ and slots_ are: the element's points on
    // the surface and the field there, computed from its placed points as it sums them.
    thread_local QuadraturePoints points;
    thread_local PointField at_points;
    thread_local TargetBlock block;
#pragma omp for schedule(dynamic, 4)
    for (int e = 0; e < E; ++e) {
      const ElementCorrection& c = corrections_[e];
      const int J = static_cast<int>(c.targets.size());
      if (J == 0) continue;
      const int n = c.points.size();
      points.resize(n);
      at_points.resize(n);
      map_to_surface(QuadraticElement(element_nodes(*mesh_, nodes_, e)), c.points, 0, n, points, 0);
      interpolate(QuadraticElement(element_nodes(*mesh_, nodal, e)), c.points, 0, n, at_points, 0);
      auto sums = slots.middleCols(c.first_slot, J);
      sums.setZero();
      for (size_t g = 0; g < c.groups.size(); ++g) {
        const auto [begin, end] = c.groups[g];
        const int u0 = c.first_user[g], u1 = c.first_user[g + 1];
        if (u1 - u0 <= end - begin) {  // few targets, many points: vectorize over the points
          for (int u = u0; u < u1; ++u) {
            const int t = c.targets[c.users[u]];
            sums.col(c.users[u]) += sum_over_points<kind>(points, at_points, begin, end, nodes_.col(targets_[t]), target_value(t));
          }
          continue;
        }
        block.resize(u1 - u0);  // many targets: vectorize over them, kTargetLanes at a time
        for (int u = u0; u < u1; ++u) block.set(u - u0, nodes_.col(targets_[c.targets[c.users[u]]]), target_value(c.targets[c.users[u]]));
        sum_to_targets<kind>(points, at_points, begin, end, block);
        for (int u = u0; u < u1; ++u) sums.col(c.users[u]) += block.sum(u - u0);
      }
      for (size_t a = 0; a < c.adaptive_slots.size(); ++a) {
        const int j = c.adaptive_slots[a], t = c.targets[j];
        sums.col(j) += sum_over_blocks<kind, kPieceRuleWidth>(points, at_points, c.leaves.data() + c.first_leaf[a],
                                                              c.first_leaf[a + 1] - c.first_leaf[a],
                                                              nodes_.col(targets_[t]), target_value(t));
      }
    }
  }
  for (const ElementCorrection& c : corrections_)
    for (size_t j = 0; j < c.targets.size(); ++j) out.col(c.targets[j]) += slots.col(c.first_slot + static_cast<int>(j));
  return out;
}

Eigen::Matrix3Xd LayerPotentials::single_layer(const Eigen::Matrix3Xd& density) const {
  return apply<KernelKind::stokeslet>(density, false);
}

Eigen::Matrix3Xd LayerPotentials::double_layer(const Eigen::Matrix3Xd& u) const {
  Eigen::Matrix3Xd Au = apply<KernelKind::stresslet>(u, true);
  // int (u - u(x_i)) . K dS - 4 pi u(x_i): the rigid-motion identity, eq. (2.2).
  for (int t = 0; t < target_count(); ++t) Au.col(t) -= 4.0 * std::numbers::pi * u.col(targets_[t]);
  return Au;
}

Eigen::Matrix3Xd LayerPotentials::stresslet_principal_value() const {
  Eigen::Matrix3Xd pv(3, 3 * target_count());
  for (int j = 0; j < 3; ++j) {
    // PV int K e_j dS: the double-layer sum of the constant field e_j without the subtraction.
    const Eigen::Matrix3Xd column =
        apply<KernelKind::stresslet>(Eigen::Vector3d::Unit(j).replicate(1, mesh_->node_count()), false);
    for (int t = 0; t < target_count(); ++t) pv.col(3 * t + j) = column.col(t);
  }
  return pv;
}

}  // namespace bendcap::threed
