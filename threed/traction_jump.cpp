#include "threed/traction_jump.hpp"

#include "threed/load_smoothing.hpp"
#include "threed/net_load.hpp"

namespace bendcap::threed {

TractionJump::TractionJump(const TriangleMesh& mesh, const Params& params)
    : operator_(params.discretization.bending_operator),
      smoothing_sweeps_(params.discretization.load_smoothing),
      membrane_(MembraneLaw::from_params(params.membrane)),
      bending_(BendingLaw::from_params(params.bending)),
      reference_(membrane_reference(mesh, mesh.nodes,
                                    uniform_reference_curvature(params.bending.reference, params.shape.equivalent_radius))) {
  if (smoothing_sweeps_ > 0) neighbours_ = element_neighbours(mesh);
  if (operator_ == BendingOperator::spectral) {
    const int degree = params.discretization.harmonic_degree > 0 ? params.discretization.harmonic_degree
                                                                 : SpectralMechanics::default_degree(mesh.node_count());
    spectral_.emplace(unit_sphere_mesh(params.discretization.level).nodes, mesh.nodes, degree, reference_.kappa_m);
  }
}

MembraneLoads TractionJump::loads(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes,
                                  SpectralMechanics::Fields fields) const {
  if (spectral_) return spectral_->loads(nodes, membrane_, bending_, fields);
  return membrane_loads(mesh, nodes, reference_, membrane_, bending_, operator_);
}

MembraneLoads TractionJump::traction_jump(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes) const {
  MembraneLoads out = loads(mesh, nodes, SpectralMechanics::Fields::traction);
  if (smoothing_sweeps_ > 0) {
    // The smoothing keeps the net force and torque of the load (threed/net_load.hpp).
    const LoadMoments moments = load_moments(mesh, nodes);
    const NetLoad net = net_load(moments, out.df);
    for (int sweep = 0; sweep < smoothing_sweeps_; ++sweep)
      out.df = smooth_over_neighbours(neighbours_, kLoadSmoothingWeight, out.df);
    restore_net_load(moments, nodes, net, out.df);
  }
  return out;
}

MembraneLoads TractionJump::all_fields(const TriangleMesh& mesh, const Eigen::Matrix3Xd& nodes) const {
  return loads(mesh, nodes, SpectralMechanics::Fields::all);
}

std::optional<StiffnessMultigrid> TractionJump::stiffness_multigrid(double mobility) const {
  if (!spectral_) return std::nullopt;
  return StiffnessMultigrid(*spectral_, membrane_, bending_, mobility);
}

}  // namespace bendcap::threed
