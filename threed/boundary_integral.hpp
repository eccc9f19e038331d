#pragma once
// The boundary integrals of eq. (2.2) of [Pozrikidis2001] on the six-node curved triangles of
// threed/mesh.hpp, collocated at the nodes, with the kernels of common/stokes_green.hpp
// (d = x - x_i, outward normal):
//   single layer  S_i = int G(x_i, x) . f(x) dS(x),
//   double layer  (A u)_i = PV int u_j(x) T_jik(x, x_i) n_k(x) dS(x)
//                         = int (u(x) - u(x_i)) . K(x) dS(x) - 4 pi u(x_i),   K_ij = T_ijk n_k,
// the second form by the rigid-motion identity PV int T_ijk n_k dS = -4 pi delta_ij for x_i on a
// closed surface (Pozrikidis 1992, section 4). Densities f and u are given at the nodes and vary
// quadratically over each element, with the shape functions of the position.
//
// Quadrature, per target node i and element e, always on the curved element:
//  * e holds node i (singular): polar_triangle_rule centred on the node's local coordinates, in
//    the element's metric there (so that the polar radius is the distance to first order), over
//    the one sub-triangle opposite a vertex node or the two that meet at a mid-edge node. The
//    polar Jacobian rho cancels the 1/r of G; on the smooth element K = O(1/r) as well
//    (d . n = O(r^2)), so the same points integrate the double layer directly;
//  * x_i is within twice the element's size (near-singular): the element is split into four,
//    recursively, until x_i is at least twice each piece's size away; the triangle rule of the
//    constructor on each piece (padded with zero weights to kPieceRuleWidth points). A fixed rule
//    on near elements would leave errors falling only like h (their share of the integral is O(h),
//    integrated to a fixed relative error). Where every piece of depth 1 (or else of depth 2) is
//    far from x_i, x_i sums all the pieces of that depth, shared with the other targets that do;
//    only nearer targets subdivide adaptively;
//  * otherwise (regular): the triangle rule of the constructor on the whole element.
//
// Evaluation (LayerPotentials, built for a state of the nodes and moved with later states while
// they stay close, see LayerPotentials::update): every target sums the regular rule over ALL
// elements in one vectorized loop; each singular or near element then corrects its targets by (its
// accurate points) - (its regular points). The pieces of an element's subdivision are shared by
// all its near targets, so their surface points are computed once per element and application,
// from the placed points the layout keeps (threed/placed_points.hpp); the corrections are summed
// per element and then added in a fixed order (results do not depend on the number of threads).

#include <Eigen/Core>
#include <array>
#include <span>
#include <utility>
#include <vector>

#include "threed/mesh.hpp"
#include "threed/placed_points.hpp"
#include "threed/stokes_sums.hpp"
#include "threed/target_chunks.hpp"
#include "threed/triangle_quadrature.hpp"

namespace bendcap::threed {

class BoundaryIntegral;

/// The quadrature of the boundary integrals for one state of the nodes and a set of target nodes.
/// Holds a pointer to the BoundaryIntegral's mesh: the BoundaryIntegral must outlive it.
class LayerPotentials {
 public:
  /// @param nodes   [3 x n] node positions
  /// @param targets the target (collocation) nodes, indices into the mesh's nodes
  LayerPotentials(const BoundaryIntegral& integral, const Eigen::Matrix3Xd& nodes, std::vector<int> targets);

  int target_count() const { return static_cast<int>(targets_.size()); }

  /// The quadrature for a new state of the nodes [3 x n], same targets, reusing the memory of the
  /// last state (a time loop updates one LayerPotentials instead of building new ones). The layout
  /// of the quadrature (which points each target sums, where they lie in their elements) is built
  /// for a state and kept while it fits the new states: while no distance between two nodes of an
  /// element, and none between an element's nodes and one of its near targets, has changed by more
  /// than kLayoutStrain (relative), and no other target has come nearer to an element than the far
  /// ratio shrunk by kLayoutStrain. The points then only move with their elements (positions,
  /// normals and weights from their local coordinates): the same rules, their near/far decisions
  /// off by at most a few per cent of the distance, so about the accuracy the layout was built for
  /// (measured: within 4e-8 of a new layout after a 3 % stretch, threed/tests). Otherwise a new
  /// layout is built for this state. The quadrature is a function of (layout state, state):
  /// evaluating a state twice leaves the layout as once.
  void update(const Eigen::Matrix3Xd& nodes);
  static constexpr double kLayoutStrain = 0.05;
  /// The state the current layout was built for (a checkpoint saves it: LayerPotentials at it, then
  /// update() to a later state, give the quadrature an uninterrupted run has).
  const Eigen::Matrix3Xd& layout_nodes() const { return layout_nodes_; }
  /// Layouts built since construction (for benchmarks and tests).
  long layouts_built() const { return layouts_built_; }

  /// Whether the near-singular quadrature of this state stayed within kMaxPointsPerTarget points a
  /// target (~670 on a smooth level-3 mesh). A distorted state (a bad intermediate stage of an
  /// unstable run) can need unbounded subdivision; it is then left unfinished and the integrals
  /// must not be used.
  bool within_budget() const { return within_budget_; }
  static constexpr long kMaxPointsPerTarget = 5000;

  /// S_t = int G(x_t, x) f(x) dS(x) at the targets [3 x T]; density f [3 x n] at all nodes.
  Eigen::Matrix3Xd single_layer(const Eigen::Matrix3Xd& density) const;
  /// (A u)_t at the targets [3 x T]; u [3 x n] at all nodes.
  Eigen::Matrix3Xd double_layer(const Eigen::Matrix3Xd& u) const;
  /// PV int K(x_t, x) dS(x) computed directly by the quadrature [3 x 3T], block t in columns
  /// 3t..3t+2; -4 pi I on a closed smooth surface, up to discretization error.
  Eigen::Matrix3Xd stresslet_principal_value() const;

  /// Kernel evaluations (source point - target pairs) in one application: every target with the
  /// regular points of all elements, plus the corrections (for benchmarks).
  long pair_count() const;

 private:
  /// An element's corrections: its accurate points in groups (point ranges), each summed by a
  /// list of the element's target slots, and the regular rule with negated weights (the subtracted
  /// regular points), which every slot sums once. The groups: the polar points of each singular
  /// target; the whole subdivision levels of depth 1 and 2, each summed by the near targets whose
  /// subdivision would stop at that depth, with the subtracted regular points that lie between the
  /// two levels (depth 1 ends with them, depth 2 starts with them); and those points alone for the
  /// singular targets. The nearer targets (adaptive slots) each sum their own list of leaf pieces
  /// instead, the subtracted regular points the last of them.
  struct ElementCorrection {
    PlacedPoints points;
    std::vector<int> targets;                 ///< slot j -> index into targets_
    std::vector<std::pair<int, int>> groups;  ///< [begin, end) into points
    std::vector<int> first_user;              ///< [groups + 1] CSR offsets into users
    std::vector<int> users;                   ///< slots
    std::vector<int> adaptive_slots;          ///< slots that sum leaf pieces
    std::vector<int> first_leaf;              ///< [adaptive_slots + 1] CSR offsets into leaves
    std::vector<int> leaves;                  ///< their leaf pieces: first point of each block of kPieceRuleWidth
    std::vector<double> node_distance;        ///< per near target (the slots after the singular ones): its
                                              ///< distance to the nearest node of the element at the layout state
    int subtracted_regular = -1;              ///< first of the subtracted regular points (piece rule), or -1
    int first_slot = 0;                       ///< offset of this element's slots in the slot array
    /// Empties it (first_slot kept).
    void clear();
    /// A group of the points [begin, end), summed by `slots`.
    void add_group(int begin, int end, std::span<const int> slots);
  };
  void build_layout(const Eigen::Matrix3Xd& nodes);
  /// Whether the layout fits the state `nodes` (see update).
  bool layout_fits(const Eigen::Matrix3Xd& nodes) const;
  /// Moves the layout to the state `nodes`: the regular points (the correction points are put on
  /// the surface by each application, from their placed points).
  void move_layout(const Eigen::Matrix3Xd& nodes);
  /// own[k]: the target index of element e's local node k, or -1.
  std::array<int, 6> own_targets(int e) const;
  /// Fills c (emptied first) for element e and the current nodes, the targets in `targets`: its
  /// points placed (in their elements, not yet on the surface); stops, unfinished, once it holds
  /// more than max_points points.
  void build_correction(int e, const TargetChunks& targets, ElementCorrection& c, long max_points) const;
  // The parts of build_correction, in the order they fill c:
  /// Singular: each of the element's own nodes that is a target, with its polar points.
  void add_singular_targets(const ElementNodes& X, const std::array<int, 6>& own, ElementCorrection& c) const;
  /// Near-singular: every other target closer than kFarRatio sizes, by subdivision until every
  /// piece it sums is far from it (is_far), the pieces shared between targets. The tree is complete
  /// to depth 2 (pieces 1-4 at depth 1, 5-20 at depth 2, their points consecutive by depth, with the
  /// subtracted regular points between the two depths), and a target whose subdivision would stop
  /// at depth 1 or 2 sums that whole level (finer than it needs where it would have stopped sooner)
  /// and the subtracted regular points as one group of 40 or 136 points with the level's other
  /// targets: long groups that vectorize, where a piece per target does not. The targets nearer
  /// still subdivide adaptively, down to kMaxSplits. False, c unfinished, once c holds more than
  /// max_points points.
  bool add_near_targets(const ElementNodes& X, const std::array<int, 6>& own, const TargetChunks& targets,
                        ElementCorrection& c, long max_points) const;
  /// The group of the subtracted regular points for the `singular` first slots (the others sum
  /// them with their near points), placed now if no near target placed them.
  void subtract_regular_rule_at_singular_targets(ElementCorrection& c, int singular) const;
  /// The subtracted regular points: the piece rule on the whole element, weights negated.
  void add_subtracted_regular_points(ElementCorrection& c) const;

  /// out_t = sum over all regular points + sum_e (accurate - regular points of e), for the field
  /// `nodal` [3 x n] interpolated to the points; with subtract_target_value the kernel acts on
  /// (field - field at the target).
  template <KernelKind kind>
  Eigen::Matrix3Xd apply(const Eigen::Matrix3Xd& nodal, bool subtract_target_value) const;

  const TriangleMesh* mesh_;
  const BoundaryIntegral* integral_;
  Eigen::Matrix3Xd nodes_;
  Eigen::Matrix3Xd layout_nodes_;
  long layouts_built_ = 0;
  std::vector<int> targets_;
  std::vector<int> target_of_node_;  // index into targets_, or -1
  std::vector<int> spatial_order_;   // the targets in chunks by bisection at the layout state (TargetChunks)
  PlacedPoints regular_rule_;  // the regular rule on the whole element
  QuadraturePoints regular_;   // on the surface of nodes_, element-major: point q of element e at e * Q + q
  std::vector<ElementCorrection> corrections_;  // their points placed only
  int slot_count_ = 0;
  bool within_budget_ = true;
  // Workspaces of apply(), kept between applications: new memory every time would be new pages,
  // a page fault per 4 kB on first touch, tens of thousands in a lambda = 5 run (common/heap_tuning.hpp).
  // So one LayerPotentials must not be applied from two threads at once.
  mutable PointField at_regular_;   // the field at the regular points
  mutable Eigen::Matrix3Xd slots_;  // the corrections per (element, target) slot
};

/// Points of the rule on a piece of a subdivided element: the regular rule padded with zero weights
/// to a multiple of this width, so that a target sums a list of pieces in whole vector blocks.
constexpr int kPieceRuleWidth = 8;

/// The mesh and the quadrature rules of the boundary integrals; LayerPotentials does the work.
class BoundaryIntegral {
 public:
  /// @param mesh            connectivity (node positions of any state are ignored)
  /// @param regular_order   polynomial degree of the triangle rule on regular elements and pieces
  /// @param singular_points Gauss points per polar direction and angular panel on singular elements
  ///        (discretization.quadrature_points of a run). The default 6 integrates the singular
  ///        elements of the 1:2:3 ellipsoid at level 3 to 4e-7 of the largest single layer (1e-8
  ///        with 8, 3e-6 with 5, against 16 points): far below the discretization error there
  ///        (4e-5 on the sphere identities), at 56 % of the points of 8. The polar points are the
  ///        largest part of the quadrature (~370 per node).
  static constexpr int kDefaultRegularOrder = 5;
  explicit BoundaryIntegral(const TriangleMesh& mesh, int regular_order = kDefaultRegularOrder, int singular_points = 6);

  const TriangleMesh& mesh() const { return mesh_; }
  const TriangleRule& regular_rule() const { return regular_rule_; }
  /// The regular rule padded to a multiple of kPieceRuleWidth points: the rule on subdivision pieces.
  const TriangleRule& piece_rule() const { return piece_rule_; }
  int singular_points() const { return singular_points_; }
  /// The singular_points-point Gauss-Legendre rule on [0, 1] of the polar rules.
  const QuadratureRule& polar_gauss_rule() const { return polar_gauss_rule_; }

  /// The integrals at every node for the state `nodes` [3 x n].
  LayerPotentials at(const Eigen::Matrix3Xd& nodes) const;
  /// The same at the target nodes listed only (reflection symmetry).
  LayerPotentials at(const Eigen::Matrix3Xd& nodes, std::vector<int> targets) const;

  /// Shorthands for one application: LayerPotentials' methods at every node.
  Eigen::Matrix3Xd single_layer(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& density) const;
  Eigen::Matrix3Xd double_layer(const Eigen::Matrix3Xd& nodes, const Eigen::Matrix3Xd& u) const;
  Eigen::Matrix3Xd stresslet_principal_value(const Eigen::Matrix3Xd& nodes) const;

 private:
  TriangleMesh mesh_;
  TriangleRule regular_rule_;
  TriangleRule piece_rule_;
  int singular_points_;
  QuadratureRule polar_gauss_rule_;
};

}  // namespace bendcap::threed
