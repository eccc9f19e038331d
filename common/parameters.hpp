#pragma once
// Run parameters shared by both solvers, the physics and the plumbing: one struct per
// configuration section, defaults in-class, one comment per field with meaning and unit. Each
// solver adds its own [discretization] (axisym/parameters.hpp, threed/parameters.hpp). Text
// parsing lives in config.cpp; solvers only ever see these structs. The TOML schema mirrors them
// one to one (section [fluid] <-> FluidParams, key viscosity <-> FluidParams::viscosity, ...).
//
// Units are any consistent system; every default is 1 so that mu = a_eq = 1.

#include <array>
#include <string>
#include <vector>

#include "common/spelling.hpp"

namespace bendcap {

/// Which solver wrote a checkpoint or a summary.
enum class SolverKind { axisym, threed };
inline constexpr Spelling<SolverKind> solver_kinds[] = {BENDCAP_SPELL(SolverKind, axisym), BENDCAP_SPELL(SolverKind, threed)};
constexpr std::span<const Spelling<SolverKind>> spellings(SolverKind) { return solver_kinds; }

struct FluidParams {
  double viscosity = 1.0;        ///< mu, viscosity of the ambient fluid
  double viscosity_ratio = 1.0;  ///< lambda = interior viscosity / mu
};

enum class ShapeKind { sphere, spheroid, biconcave, modes };
inline constexpr Spelling<ShapeKind> shape_kinds[] = {BENDCAP_SPELL(ShapeKind, sphere), BENDCAP_SPELL(ShapeKind, spheroid),
                                               BENDCAP_SPELL(ShapeKind, biconcave), BENDCAP_SPELL(ShapeKind, modes)};
constexpr std::span<const Spelling<ShapeKind>> spellings(ShapeKind) { return shape_kinds; }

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
  std::array<double, 3> rotation = {0.0, 0.0, 0.0};  ///< rotation about x, y, z [degrees] (axisym: none)
};

enum class MembraneLawKind { pozrikidis2001, neo_hookean, skalak, none };
inline constexpr Spelling<MembraneLawKind> membrane_laws[] = {
    BENDCAP_SPELL(MembraneLawKind, pozrikidis2001), BENDCAP_SPELL(MembraneLawKind, neo_hookean),
    BENDCAP_SPELL(MembraneLawKind, skalak), BENDCAP_SPELL(MembraneLawKind, none)};
constexpr std::span<const Spelling<MembraneLawKind>> spellings(MembraneLawKind) { return membrane_laws; }

struct MembraneParams {
  MembraneLawKind law = MembraneLawKind::pozrikidis2001;  ///< eq. (4.5) | neo_hookean | skalak | none
  double elastic_modulus = 0.0;  ///< E_s, surface modulus of elasticity [force/length]
  double skalak_c = 1.0;         ///< C, Skalak area-dilatation parameter (skalak law only)
  double surface_tension = 0.0;  ///< gamma, isotropic tension added to the elastic one [force/length]
};

enum class BendingLawKind { cartesian, zarda, zarda_reduced };
inline constexpr Spelling<BendingLawKind> bending_laws[] = {BENDCAP_SPELL(BendingLawKind, cartesian),
                                                     BENDCAP_SPELL(BendingLawKind, zarda),
                                                     BENDCAP_SPELL(BendingLawKind, zarda_reduced)};
constexpr std::span<const Spelling<BendingLawKind>> spellings(BendingLawKind) { return bending_laws; }
enum class BendingReference { flat, sphere, initial };
inline constexpr Spelling<BendingReference> bending_references[] = {
    BENDCAP_SPELL(BendingReference, flat), BENDCAP_SPELL(BendingReference, sphere),
    BENDCAP_SPELL(BendingReference, initial)};
constexpr std::span<const Spelling<BendingReference>> spellings(BendingReference) { return bending_references; }

struct BendingParams {
  double modulus = 0.0;  ///< kappa_B, bending modulus [force * length]
  BendingReference reference = BendingReference::flat;  ///< flat | sphere (1/a_eq) | initial (axisym)
  BendingLawKind law = BendingLawKind::cartesian;       ///< eq. (4.6) | eq. (4.8) | (4.8) with stretches 1, nu = 0
  double poisson_ratio = 0.0;                           ///< nu in eq. (4.8)
};

enum class FlowKind { quiescent, simple_shear, uniaxial_extension, planar_extension };
inline constexpr Spelling<FlowKind> flow_kinds[] = {BENDCAP_SPELL(FlowKind, quiescent), BENDCAP_SPELL(FlowKind, simple_shear),
                                             BENDCAP_SPELL(FlowKind, uniaxial_extension),
                                             BENDCAP_SPELL(FlowKind, planar_extension)};
constexpr std::span<const Spelling<FlowKind>> spellings(FlowKind) { return flow_kinds; }

struct FlowParams {
  FlowKind kind = FlowKind::quiescent;
  double rate = 1.0;  ///< k, shear or extension rate [1/time]
};

enum class IntegratorKind { euler, rk2, rk4, rkc, ros2 };
inline constexpr Spelling<IntegratorKind> integrators[] = {BENDCAP_SPELL(IntegratorKind, euler), BENDCAP_SPELL(IntegratorKind, rk2),
                                                    BENDCAP_SPELL(IntegratorKind, rk4), BENDCAP_SPELL(IntegratorKind, rkc),
                                                    BENDCAP_SPELL(IntegratorKind, ros2)};
constexpr std::span<const Spelling<IntegratorKind>> spellings(IntegratorKind) { return integrators; }

struct TimeParams {
  IntegratorKind integrator = IntegratorKind::euler;
  double dt = 5e-4;    ///< time step [time]
  double t_end = 0.75; ///< final time [time]
  /// ros2 only: the local error allowed in a sub-step, as a fraction of the state's RMS size (node
  /// positions: of the capsule's size); each step of dt is then taken in sub-steps of the length
  /// that error allows (common/time_integrators.hpp). 0: fixed steps of dt.
  double tolerance = 0.0;
  /// The largest |V(t)/V(0) - 1| tolerated after any step before the run stops as numerically
  /// unstable: the paper's runs kept the volume to 1e-4; a runaway instability passes 5 % within
  /// a few steps, while a stable run at any resolution of the paper stays far below it.
  double volume_change_limit = 0.05;
};

struct OutputParams {
  double every = 0.01;                        ///< timeseries cadence [time]
  std::vector<double> snapshots = {0.25, 0.5, 0.75};  ///< times of shape snapshots [time]
  /// Simulation time between checkpoints DIR/checkpoint.bin [time]; 0: only at the end of the run
  /// and on an interruption (SIGINT/SIGTERM).
  double checkpoint_every = 0.0;
};

/// The resolved configuration of one run that both solvers share; each solver's parameters
/// (axisym::Params, threed::Params) add its discretization.
struct RunParams {
  FluidParams fluid;
  ShapeParams shape;
  MembraneParams membrane;
  BendingParams bending;
  FlowParams flow;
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
