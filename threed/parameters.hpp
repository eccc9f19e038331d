#pragma once
// The 3D solver's parameters: the shared physics and plumbing (common/parameters.hpp), its own
// [discretization] and output.vtk. threed/config.hpp reads and checks them.

#include <string_view>

#include "common/parameters.hpp"

namespace bendcap::threed {

/// How eq. (2.2) is solved each step at lambda != 1.
enum class LinearSolverKind { gmres, successive_substitution };
inline constexpr Spelling<LinearSolverKind> linear_solvers[] = {
    BENDCAP_SPELL(LinearSolverKind, gmres), BENDCAP_SPELL(LinearSolverKind, successive_substitution)};
constexpr std::span<const Spelling<LinearSolverKind>> spellings(LinearSolverKind) { return linear_solvers; }

enum class SymmetryKind { none, z0 };
inline constexpr Spelling<SymmetryKind> symmetries[] = {BENDCAP_SPELL(SymmetryKind, none), BENDCAP_SPELL(SymmetryKind, z0)};
constexpr std::span<const Spelling<SymmetryKind>> spellings(SymmetryKind) { return symmetries; }

enum class NodeMotion { material, normal };
inline constexpr Spelling<NodeMotion> node_motions[] = {BENDCAP_SPELL(NodeMotion, material), BENDCAP_SPELL(NodeMotion, normal)};
constexpr std::span<const Spelling<NodeMotion>> spellings(NodeMotion) { return node_motions; }

enum class BendingOperator { nodal, weak, spectral };
inline constexpr Spelling<BendingOperator> bending_operators[] = {
    BENDCAP_SPELL(BendingOperator, nodal), BENDCAP_SPELL(BendingOperator, weak), BENDCAP_SPELL(BendingOperator, spectral)};
constexpr std::span<const Spelling<BendingOperator>> spellings(BendingOperator) { return bending_operators; }

/// [discretization] of the 3D solver.
struct Discretization {
  int level = 3;  ///< octahedron subdivisions, 8 * 4^level six-node elements
  /// Gauss points per polar direction and angular panel on the singular elements
  /// (threed/boundary_integral.hpp; the regular rule is fixed).
  int quadrature_points = 6;
  /// lambda != 1: restarted GMRES, or the paper's successive substitution (section 5).
  LinearSolverKind linear_solver = LinearSolverKind::gmres;
  /// Reflection symmetry about the plane z = 0 (as the paper used): the velocity is computed at
  /// the nodes with z >= 0 only and mirrored; needs a shape and flow symmetric about z = 0.
  SymmetryKind symmetry = SymmetryKind::none;
  /// How the nodes move. material: with the fluid velocity (the paper; needed whenever elastic
  /// tensions are tracked against material points). normal: with its normal component only, for
  /// membranes without in-plane elasticity (E_s = 0: drops, bending alone), whose loads depend
  /// on the shape alone; the mesh then does not drift tangentially, and the tangential mesh modes
  /// that grow under material motion there (docs/bending_stability.md) cannot arise.
  NodeMotion node_motion = NodeMotion::material;
  /// How the membrane loads are computed from the shape (docs/bending_stability.md).
  /// spectral: every load from a spherical-harmonic series of the surface in material coordinates,
  /// the traction jump in Galerkin form (threed/spectral_mechanics.hpp; no mode above the series'
  /// degree carries a load, none grows). nodal: the paper's node-wise derivatives (mesh modes
  /// grow: figure 2 folds at t ~ 1.2 at level 3). weak: nodal with the last derivative,
  /// kappa_B Delta_s(2 kappa_m), by the cotangent Laplacian of the flat sub-triangles (stable near
  /// the sphere only, first order).
  BendingOperator bending_operator = BendingOperator::spectral;
  /// bending_operator = spectral: the degree L of the series; 0 picks the largest L with
  /// (L + 1)^2 <= nodes / 2 (10, 21, 44 at levels 2, 3, 4).
  int harmonic_degree = 0;
  /// Sweeps of neighbour averaging of the traction jump before the boundary integral
  /// (threed/load_smoothing.hpp): 0 is the paper's scheme; each sweep halves the load's
  /// mesh-scale part, whose growth ends long shear runs with material node motion; afterwards
  /// the load gets back its net force and torque (threed/net_load.hpp). The same
  /// smoothing length at every level takes 4^(level - 3) sweeps (1 at level 3, 4 at level 4).
  int load_smoothing = 0;
};

/// The resolved configuration of a 3D run.
struct Params : RunParams {
  static constexpr SolverKind solver = SolverKind::threed;
  static constexpr std::string_view resolution_key = "discretization.level";
  Discretization discretization;
  bool vtk = true;  ///< [output] vtk: also write .vtu snapshots
};

}  // namespace bendcap::threed
