// bendcap-bench: the cost of one explicit-Euler time step (one velocity evaluation: geometry,
// tensions, moments, traction jump, boundary integrals and, for lambda != 1, the solve) of both
// solvers on the figure-2 spheroid under bending, at lambda = 1 and 5. Prints the median over
// repeated steps; OMP_NUM_THREADS sets the threads.
//   axisym: 32, 64, 128, 256 elements;  3D: levels 2, 3 (level 4 with --level4).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include "axisym/capsule_model.hpp"
#include "threed/capsule_model.hpp"

namespace {

bendcap::RunParams figure2(double lambda) {
  bendcap::RunParams p;
  p.shape.kind = bendcap::ShapeKind::spheroid;
  p.shape.axes = {1.0, 2.0, 2.0};
  p.membrane.law = bendcap::MembraneLawKind::none;
  p.bending.modulus = 1.0;
  p.fluid.viscosity_ratio = lambda;
  return p;
}

// Median wall time [ms] of one Euler step, over at least `minimum` steps and up to `budget_s` seconds.
template <class Model>
double median_step_ms(const Model& model, int minimum, double budget_s) {
  Eigen::VectorXd state = model.initial_state();
  std::vector<double> ms;
  const auto budget = std::chrono::steady_clock::now() + std::chrono::duration<double>(budget_s);
  while (ms.size() < static_cast<size_t>(minimum) || (ms.size() < 200 && std::chrono::steady_clock::now() < budget)) {
    const auto t0 = std::chrono::steady_clock::now();
    state += 1e-9 * model.velocity(state);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  return ms[ms.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const bool level4 = argc > 1 && std::strcmp(argv[1], "--level4") == 0;
  std::printf("# bendcap: one Euler step (one velocity evaluation), figure-2 spheroid, bending only\n");
  std::printf("%8s %12s %8s %14s\n", "solver", "resolution", "lambda", "median_ms");
  for (double lambda : {1.0, 5.0}) {
    for (int elements : {32, 64, 128, 256}) {
      bendcap::RunParams p = figure2(lambda);
      p.discretization.elements = elements;
      std::printf("%8s %12d %8.1f %14.3f\n", "axisym", elements, lambda,
                  median_step_ms(bendcap::axisym::CapsuleModel(p), 5, 3.0));
    }
    for (int level = 2; level <= (level4 ? 4 : 3); ++level) {
      bendcap::RunParams p = figure2(lambda);
      p.discretization.level = level;
      std::printf("%8s %10s%2d %8.1f %14.3f\n", "3d", "level ", level, lambda,
                  median_step_ms(bendcap::threed::CapsuleModel(p), 3, 5.0));
    }
  }
  return 0;
}
