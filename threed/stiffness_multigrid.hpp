#pragma once
// The preconditioner of the implicit step (common/time_integrators.hpp, ros2): an approximate
// inverse of its stage matrix I - gamma dt J, with J the Jacobian of the node velocities, by a
// V-cycle in the spherical-harmonic degree on the coefficients of the spectral mechanics
// (threed/series_mechanics.hpp). On each level, of degree L_k = L, L/2, L/4, ... down to
// kCoarsestDegree or less,
//   M_k = I - gamma dt S_k K_k,
// where K_k v is the directional derivative of the series of Delta f h (3.9) at the state's series
// truncated to degree L_k (one-sided difference of SeriesMechanics::series, so fresh at every
// state), and S_k the mobility of a sphere of the capsule's radius a between fluids of viscosity
// ratio lambda, isotropic per degree: -2 / ((1 + lambda) mu a (2l + 1)) for l >= 1 and
// -4 / (3 (1 + lambda) mu a) for l = 0 (the single layer of eq. (2.2) on the unit sphere, 8 pi / (2l + 1)
// per degree of a Cartesian component, its value at l = 0 exact; the factor 2 / (1 + lambda) is the
// second-kind equation's for a sphere's high degrees). The stiffness is all in K (bending: rates
// ~ kappa_B l^3 / mu a^3, stretched by the shape's metric); the mobility only has to be about right.
//
// The cycle: nu Chebyshev steps (Saad 2003, Alg. 12.1) on [1 + 0.02 rho_k, 1 + 1.1 rho_k], rho_k
// the largest |eigenvalue| of gamma dt S_k K_k by power iteration, damp the top of each level's
// spectrum; the residual goes down a level by truncation of the series (the L2 projection in
// orthonormal harmonics) and the correction back up by zero padding; the coarsest level is solved
// densely. At the nodes the preconditioner acts on the least-squares series of a vector and leaves
// the part the series does not hold alone (J does not see it: the loads depend on the series only).
// docs/notes/implicit_step_prototype.md has the measurements that chose it.

#include <Eigen/Core>
#include <Eigen/LU>
#include <deque>
#include <vector>

#include "common/bending_laws.hpp"
#include "common/membrane_laws.hpp"
#include "threed/series_mechanics.hpp"
#include "threed/spectral_mechanics.hpp"

namespace bendcap::threed {

class StiffnessMultigrid {
 public:
  /// The coarsest level's degree (at most; 108 unknowns at degree 5), solved densely.
  static constexpr int kCoarsestDegree = 5;
  /// Chebyshev steps a level before and after the coarse correction.
  static constexpr int kSmoothingSteps = 5;
  /// Power iterations for each level's spectral radius, from a fixed start at every prepare().
  static constexpr int kPowerIterations = 10;

  /// The levels of `fine` (kept by reference: it must outlive this), its laws, and the mobility
  /// scale 2 / ((1 + lambda) mu a) of S_k.
  StiffnessMultigrid(const SpectralMechanics& fine, const MembraneLaw& membrane, const BendingLaw& bending,
                     double mobility);

  /// The degrees L_k of the levels, finest first.
  std::vector<int> degrees() const;

  /// Sets up the cycle for the stage matrix I - gamma_dt J at the state `nodes` [3 x n]: each
  /// level's state and load, its spectral radius, the coarsest level's dense factors.
  void prepare(const Eigen::Matrix3Xd& nodes, double gamma_dt);

  /// One V-cycle on series coefficients r [(L + 1)^2 x 3]: an approximation of M_0^{-1} r.
  Eigen::MatrixXd cycle(const Eigen::MatrixXd& r) const;
  /// The preconditioner on a node-major vector of node displacements [3n]: the cycle on its
  /// least-squares series, the rest of it unchanged.
  Eigen::VectorXd apply(const Eigen::VectorXd& r) const;

  /// M_k v for the level k (0 the finest) and series v [(L_k + 1)^2 x 3], after prepare().
  Eigen::MatrixXd stage_product(int k, const Eigen::MatrixXd& v) const;

 private:
  struct Level {
    const SeriesMechanics& mechanics;  // level 0: the fine one; the others in coarse_
    Eigen::VectorXd mobility;  // [(L_k + 1)^2]: S_k per coefficient
    Eigen::MatrixXd state;     // [(L_k + 1)^2 x 3]: the state's series truncated to L_k
    Eigen::MatrixXd load;      // the series of Delta f h at it
    double rho = 0.0;
  };
  Eigen::MatrixXd cycle(int k, const Eigen::MatrixXd& r) const;
  // nu Chebyshev steps for M_k z = r from z, with residual = r - M_k z on entry; on exit both
  // updated (the residual only with keep_residual, which costs the last product).
  void smooth(int k, Eigen::MatrixXd& z, Eigen::MatrixXd& residual, bool keep_residual) const;

  const SpectralMechanics& fine_;
  MembraneLaw membrane_;
  BendingLaw bending_;
  std::deque<SeriesMechanics> coarse_;  // the truncated mechanics of levels 1, 2, ... (stable addresses)
  std::vector<Level> levels_;
  double gamma_dt_ = 0.0;
  Eigen::PartialPivLU<Eigen::MatrixXd> coarsest_;  // of the dense M of the last level
};

}  // namespace bendcap::threed
