// One velocity evaluation of each bendcap solver, built against the installed package, on an
// oblate spheroid under bending: exit 0 when both velocities are finite and not zero.
#include <cmath>
#include <cstdio>

#include "axisym/capsule_model.hpp"
#include "axisym/config.hpp"
#include "threed/capsule_model.hpp"
#include "threed/config.hpp"

int main() {
  using namespace bendcap;
  const char* spheroid = "[shape]\nkind = \"spheroid\"\naxes = [1.0, 2.0, 2.0]\n[bending]\nmodulus = 1.0\n";
  const auto a = parse_config<axisym::Params>(spheroid, "consumer", {"discretization.elements=16"});
  const axisym::CapsuleModel axisym_model(a);
  const Eigen::VectorXd u_axisym = axisym_model.velocity(axisym_model.initial_state());
  const auto t = parse_config<threed::Params>(spheroid, "consumer", {"discretization.level=1"});
  const threed::CapsuleModel threed_model(t);
  const Eigen::VectorXd u_threed = threed_model.velocity(threed_model.initial_state());
  std::printf("consumer: |u| axisym %.6g (%ld unknowns), 3D %.6g (%ld unknowns)\n", u_axisym.norm(),
              static_cast<long>(u_axisym.size()), u_threed.norm(), static_cast<long>(u_threed.size()));
  return std::isfinite(u_axisym.norm()) && std::isfinite(u_threed.norm()) && u_axisym.norm() > 0 && u_threed.norm() > 0
             ? 0
             : 1;
}
