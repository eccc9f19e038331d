// bendcap-3d: the three-dimensional boundary-element solver on six-node curved triangles for a
// capsule with elastic tensions and bending moments (section 5 of Pozrikidis 2001).

#include "common/solver_main.hpp"
#include "threed/capsule_model.hpp"
#include "threed/config.hpp"

int main(int argc, char** argv) {
  return bendcap::solver_main<bendcap::threed::Params>(argc, argv, "bendcap-3d",
                              "3D BEM on six-node curved triangles for a capsule with bending stiffness in Stokes "
                              "flow (Pozrikidis, J. Fluid Mech. 440, 2001). Writes timeseries.csv, summary.json, "
                              "config.toml, snapshots/trace_z0_t*.csv and snapshots/capsule_t*.vtu.",
                              [](const bendcap::threed::Params& p) { return bendcap::threed::CapsuleModel(p); });
}
