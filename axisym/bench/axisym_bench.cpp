// bendcap-bench-axisym: cost of one explicit-Euler time step (one velocity evaluation: geometry,
// tensions, moments, traction jump, boundary integrals, and for lambda != 1 the dense solve) of
// the axisymmetric solver, for 32..256 elements at lambda = 1 and 5, on the figure-2 spheroid.
// Prints the median over repeated steps.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "axisym/capsule_model.hpp"

int main() {
  using bendcap::RunParams;
  std::printf("# bendcap axisym: one Euler step (one velocity evaluation), figure-2 spheroid, bending only\n");
  std::printf("%10s %8s %14s %8s\n", "elements", "lambda", "median_ms", "repeats");
  for (double lambda : {1.0, 5.0}) {
    for (int elements : {32, 64, 128, 256}) {
      RunParams p;
      p.shape.kind = bendcap::ShapeKind::spheroid;
      p.shape.axes = {1.0, 2.0, 2.0};
      p.membrane.law = bendcap::MembraneLawKind::none;
      p.bending.modulus = 1.0;
      p.fluid.viscosity_ratio = lambda;
      p.discretization.elements = elements;
      const bendcap::axisym::CapsuleModel model(p);
      Eigen::VectorXd state = model.initial_state();
      std::vector<double> ms;
      const auto budget = std::chrono::steady_clock::now() + std::chrono::seconds(3);
      while (ms.size() < 5 || (ms.size() < 200 && std::chrono::steady_clock::now() < budget)) {
        const auto t0 = std::chrono::steady_clock::now();
        state += 1e-9 * model.velocity(state);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      }
      std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
      std::printf("%10d %8.1f %14.3f %8zu\n", elements, lambda, ms[ms.size() / 2], ms.size());
    }
  }
  return 0;
}
