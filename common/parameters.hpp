#pragma once
// Run parameters shared by both solvers: one struct per configuration section, defaults
// in-class, one comment per field with meaning and unit. Text parsing lives in config.cpp;
// solvers only ever see these structs. The TOML schema mirrors them one to one
// (section [fluid] <-> FluidParams, key viscosity <-> FluidParams::viscosity, ...).
//
// Units are any consistent system; every default is 1 so that mu = a_eq = 1.

#include <array>
#include <string>
#include <vector>

namespace bendcap {

/// Which solver a configuration is checked for: some keys only make sense in one of them.
enum class SolverKind { axisym, threed };

struct FluidParams {
  double viscosity = 1.0;        ///< mu, viscosity of the ambient fluid
  double viscosity_ratio = 1.0;  ///< lambda = interior viscosity / mu
};

enum class ShapeKind { sphere, spheroid, biconcave, modes };

/// One surface harmonic of a `modes` shape: r = R [1 + sum amplitude Y_lm(theta, phi)], with Y_lm
/// the real harmonic of common/surface_harmonics.hpp (polar axis x; Y_l0 = P_l(cos theta)).
struct ShapeMode {
  int degree = 2;          ///< l >= 1
  int order = 0;           ///< m, |m| <= l; m < 0 takes sin(|m| phi)
  double amplitude = 0.0;  ///< epsilon_lm, dimensionless
  bool operator==(const ShapeMode&) const = default;
};

struct ShapeParams {
  ShapeKind kind = ShapeKind::spheroid;
  std::array<double, 3> axes = {1.0, 2.0, 2.0};      ///< semi-axis ratios along x, y, z (spheroid)
  std::vector<ShapeMode> modes;                      ///< kind = modes: the harmonics added to a sphere
  double equivalent_radius = 1.0;                    ///< a_eq: radius of the sphere of equal volume
  std::array<double, 3> rotation = {0.0, 0.0, 0.0};  ///< 3D only: rotation about x, y, z [degrees]
};

enum class MembraneLawKind { pozrikidis2001, neo_hookean, skalak, none };

struct MembraneParams {
  MembraneLawKind law = MembraneLawKind::pozrikidis2001;  ///< eq. (4.5) | neo_hookean | skalak | none
  double elastic_modulus = 0.0;  ///< E_s, surface modulus of elasticity [force/length]
  double skalak_c = 1.0;         ///< C, Skalak area-dilatation parameter (skalak law only)
  double surface_tension = 0.0;  ///< gamma, isotropic tension added to the elastic one [force/length]
};

enum class BendingLawKind { cartesian, zarda, zarda_reduced };
enum class BendingReference { flat, sphere, initial };

struct BendingParams {
  double modulus = 0.0;  ///< kappa_B, bending modulus [force * length]
  BendingReference reference = BendingReference::flat;  ///< flat | sphere (1/a_eq) | initial (axisym)
  BendingLawKind law = BendingLawKind::cartesian;       ///< eq. (4.6) | eq. (4.8) | (4.8) with stretches 1, nu = 0
  double poisson_ratio = 0.0;                           ///< nu in eq. (4.8)
};

enum class FlowKind { quiescent, simple_shear, uniaxial_extension, planar_extension };

struct FlowParams {
  FlowKind kind = FlowKind::quiescent;
  double rate = 1.0;  ///< k, shear or extension rate [1/time]
};

enum class LinearSolverKind { gmres, successive_substitution };
enum class SymmetryKind { none, z0 };
enum class NodeMotion { material, normal };
enum class BendingOperator { nodal, weak, spectral };
enum class EllipticIntegrals { agm, gsl };

struct DiscretizationParams {
  int level = 3;              ///< 3D: octahedron subdivisions, 8 * 4^level six-node elements
  int elements = 64;          ///< axisym: meridian elements (marker intervals) from pole to pole
  /// axisym: Gauss points per element. 3D: Gauss points per polar direction and angular panel on
  /// the singular elements (threed/boundary_integral.hpp; the regular rule is fixed).
  int quadrature_points = 6;
  double filter = 36.0;       ///< axisym: exponential filter strength alpha (0 disables)
  /// axisym: how the ring kernels evaluate K(k) and E(k) (axisym/ring_kernels.hpp): agm, the
  /// arithmetic-geometric mean (fast, vectorised); gsl, GSL's Carlson forms (the reference the
  /// quick suite holds agm to).
  EllipticIntegrals elliptic_integrals = EllipticIntegrals::agm;
  /// 3D, lambda != 1: how eq. (2.2) is solved each step: restarted GMRES, or the paper's
  /// successive substitution (section 5). Axisym always solves its small dense system by LU.
  LinearSolverKind linear_solver = LinearSolverKind::gmres;
  /// 3D: reflection symmetry about the plane z = 0 (as the paper used): the velocity is computed
  /// at the nodes with z >= 0 only and mirrored; needs a shape and flow symmetric about z = 0.
  SymmetryKind symmetry = SymmetryKind::none;
  /// 3D: how the nodes move. material: with the fluid velocity (the paper; needed whenever elastic
  /// tensions are tracked against material points). normal: with its normal component only, for
  /// membranes without in-plane elasticity (E_s = 0: drops, bending alone), whose loads depend
  /// on the shape alone; the mesh then does not drift tangentially, and the tangential mesh modes
  /// that grow under material motion there (docs/bending_stability.md) cannot arise.
  NodeMotion node_motion = NodeMotion::material;
  /// 3D: how the membrane loads are computed from the shape (docs/bending_stability.md).
  /// spectral: every load from a spherical-harmonic series of the surface in material coordinates,
  /// the traction jump in Galerkin form (threed/spectral_mechanics.hpp; no mode above the series'
  /// degree carries a load, none grows). nodal: the paper's node-wise derivatives (mesh modes
  /// grow: figure 2 folds at t ~ 1.2 at level 3). weak: nodal with the last derivative,
  /// kappa_B Delta_s(2 kappa_m), by the cotangent Laplacian of the flat sub-triangles (stable near
  /// the sphere only, first order).
  BendingOperator bending_operator = BendingOperator::spectral;
  /// 3D, bending_operator = spectral: the degree L of the series; 0 picks the largest L with
  /// (L + 1)^2 <= nodes / 2 (10, 21, 44 at levels 2, 3, 4).
  int harmonic_degree = 0;
  /// 3D: sweeps of neighbour averaging of the traction jump before the boundary integral
  /// (threed/load_smoothing.hpp): 0 is the paper's scheme; each sweep halves the load's
  /// mesh-scale part, whose growth ends long shear runs with material node motion; afterwards
  /// the load gets back its net force and torque (threed/net_load.hpp). The same
  /// smoothing length at every level takes 4^(level - 3) sweeps (1 at level 3, 4 at level 4).
  int load_smoothing = 0;
};

enum class IntegratorKind { euler, rk2, rk4, rkc };

struct TimeParams {
  IntegratorKind integrator = IntegratorKind::euler;
  double dt = 5e-4;    ///< time step [time]
  double t_end = 0.75; ///< final time [time]
  /// The largest |V(t)/V(0) - 1| tolerated after any step before the run stops as numerically
  /// unstable: the paper's runs kept the volume to 1e-4; a runaway instability passes 5 % within
  /// a few steps, while a stable run at any resolution of the paper stays far below it.
  double volume_change_limit = 0.05;
};

struct OutputParams {
  double every = 0.01;                        ///< timeseries cadence [time]
  std::vector<double> snapshots = {0.25, 0.5, 0.75};  ///< times of shape snapshots [time]
  bool vtk = true;                            ///< 3D: also write .vtu snapshots
  /// Simulation time between checkpoints DIR/checkpoint.bin [time]; 0: only at the end of the run
  /// and on an interruption (SIGINT/SIGTERM).
  double checkpoint_every = 0.0;
};

/// The full resolved configuration of one run.
struct RunParams {
  FluidParams fluid;
  ShapeParams shape;
  MembraneParams membrane;
  BendingParams bending;
  FlowParams flow;
  DiscretizationParams discretization;
  TimeParams time;
  OutputParams output;
};

/// The paper's dimensionless groups (section 6), derived from the dimensional inputs.
/// A group whose denominator vanishes (E_s = 0) is reported as infinity.
struct DerivedGroups {
  double capillary_G;    ///< G = mu k a_eq / E_s
  double kappa_hat;      ///< kappa_hat = kappa_B / (a_eq^2 E_s)
  double lambda;         ///< viscosity ratio
  double bending_time;   ///< mu a_eq^3 / kappa_B, the time unit of figure 2
};

DerivedGroups derived_groups(const RunParams& p);

}  // namespace bendcap
