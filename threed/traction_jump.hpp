#pragma once
// The membrane mechanics of the 3D solver, from the node positions to the traction jump Δf of
// eq. (3.9) that drives the flow: the tensions (4.3)-(4.5), the bending moments (4.6) and the
// transverse shear (3.10) by the configured operator (discretization.bending_operator: the
// spectral series of threed/spectral_mechanics.hpp, or the element-wise schemes of
// threed/membrane_mechanics.hpp), then, with discretization.load_smoothing, the smoothing sweeps
// with the net force and torque restored (threed/load_smoothing.hpp, threed/net_load.hpp).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "threed/parameters.hpp"
#include "threed/membrane_mechanics.hpp"
#include "threed/mesh.hpp"
#include "threed/spectral_mechanics.hpp"
#include "threed/stiffness_multigrid.hpp"

namespace bendcap::threed {

class TractionJump {
 public:
  /// The laws and the stress-free reference of `params` on `mesh` (its nodes at t = 0).
  TractionJump(const TriangleMesh& mesh, const Params& params);

  /// The loads that drive a step: Δf and the normals (the spectral operator fills no other field),
  /// smoothed with load_smoothing.
  MembraneLoads traction_jump(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes) const;
  /// Every field of the mechanics (B, κ_m, m, q, τ, the principal tensions, Δf), unsmoothed: for
  /// the snapshots.
  MembraneLoads all_fields(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes) const;
  /// With bending_operator = spectral, the preconditioner of the implicit step on this mechanics
  /// (threed/stiffness_multigrid.hpp; it refers to this object), for the mobility scale
  /// 2 / ((1 + lambda) mu a); otherwise none.
  std::optional<StiffnessMultigrid> stiffness_multigrid(double mobility) const;

 private:
  MembraneLoads loads(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes, SpectralMechanics::Fields fields) const;

  BendingOperator operator_;
  int smoothing_sweeps_;
  MembraneLaw membrane_;
  BendingLaw bending_;
  MembraneReference reference_;
  std::optional<SpectralMechanics> spectral_;  // with bending_operator = spectral
  std::vector<std::vector<int>> neighbours_;   // with load_smoothing: element_neighbours
};

}  // namespace bendcap::threed
