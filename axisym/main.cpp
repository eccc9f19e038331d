// bendcap-axisym: the axisymmetric boundary-element solver (meridional line integrals with ring
// Green's functions) for a capsule with elastic tensions and bending moments.

#include "axisym/capsule_model.hpp"
#include "axisym/config.hpp"
#include "common/solver_main.hpp"

int main(int argc, char** argv) {
  return bendcap::solver_main<bendcap::axisym::Params>(argc, argv, "bendcap-axisym",
                              "Axisymmetric BEM for a capsule with bending stiffness in Stokes flow "
                              "(Pozrikidis, J. Fluid Mech. 440, 2001). Writes timeseries.csv, summary.json, "
                              "config.toml and snapshots/meridian_t*.csv into the output directory.",
                              [](const bendcap::axisym::Params& p) { return bendcap::axisym::CapsuleModel(p); });
}
