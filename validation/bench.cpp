// bendcap-bench: what one time step costs, part by part, for both solvers, on the figure-2
// spheroid under bending (lambda = 1 and 5), with 1 and 2 OpenMP threads; and how close the 3D
// Stokeslet sums come to a plain loop over the same number of pairs. Medians over repeated
// velocity evaluations (one explicit-Euler step each).
//   bendcap-bench            axisym 64, 128, 256 elements; 3D levels 2 and 3
//   bendcap-bench --level4   also 3D level 4

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "axisym/capsule_model.hpp"
#include "common/heap_tuning.hpp"
#include "threed/capsule_model.hpp"

namespace {

using clock_type = std::chrono::steady_clock;

bendcap::RunParams figure2(double lambda) {
  bendcap::RunParams p;
  p.shape.kind = bendcap::ShapeKind::spheroid;
  p.shape.axes = {1.0, 2.0, 2.0};
  p.membrane.law = bendcap::MembraneLawKind::none;
  p.bending.modulus = 1.0;
  p.fluid.viscosity_ratio = lambda;
  return p;
}

void set_threads(int threads) {
#ifdef _OPENMP
  omp_set_num_threads(threads);
#else
  (void)threads;
#endif
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

/// Repeats `step` at least `minimum` times and for at most `budget_s` seconds (200 at most).
template <class Step>
void repeat(int minimum, double budget_s, Step&& step) {
  const auto budget = clock_type::now() + std::chrono::duration<double>(budget_s);
  for (int k = 0; k < minimum || (k < 200 && clock_type::now() < budget); ++k) step();
}

double ms_since(clock_type::time_point start) {
  return std::chrono::duration<double, std::milli>(clock_type::now() - start).count();
}

struct ThreedFigures {
  double loads, quadrature, single_layer, solve, step;  // median ms
  int iterations;
};

/// With new_layout, every evaluation alternates between the state and the state scaled by 1.1 (all
/// distances changed by 10 %: every evaluation builds a new quadrature layout); otherwise the state
/// moves by 1e-9 of its velocity after each evaluation (the layout is kept and moved).
ThreedFigures threed_step(const bendcap::threed::CapsuleModel& model, int minimum, double budget_s, bool new_layout) {
  Eigen::VectorXd state = model.initial_state();
  std::vector<double> loads, quadrature, single_layer, solve, step;
  int iterations = 0;
  long evaluation = 0;
  repeat(minimum, budget_s, [&] {
    const Eigen::VectorXd evaluated = new_layout && ++evaluation % 2 == 0 ? Eigen::VectorXd(1.1 * state) : state;
    const auto start = clock_type::now();
    const bendcap::threed::CapsuleEvaluation ev = model.evaluate(evaluated);
    step.push_back(ms_since(start));
    loads.push_back(1e3 * ev.timings.loads);
    quadrature.push_back(1e3 * ev.timings.quadrature);
    single_layer.push_back(1e3 * ev.timings.single_layer);
    solve.push_back(1e3 * ev.timings.solve);
    iterations = ev.solve.iterations;
    state += 1e-9 * Eigen::Map<const Eigen::VectorXd>(ev.velocity.data(), ev.velocity.size());
  });
  return {median(loads), median(quadrature), median(single_layer), median(solve), median(step), iterations};
}

double axisym_step(const bendcap::axisym::CapsuleModel& model, int minimum, double budget_s) {
  Eigen::VectorXd state = model.initial_state();
  std::vector<double> step;
  repeat(minimum, budget_s, [&] {
    const auto start = clock_type::now();
    state += 1e-9 * model.velocity(state);
    step.push_back(ms_since(start));
  });
  return median(step);
}

/// Stokeslet pairs per second of a plain loop: targets x sources, structure of arrays, one thread.
double plain_loop_pairs_per_second(int targets, int sources) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> x(sources), y(sources), z(sources), fx(sources), fy(sources), fz(sources), w(sources);
  for (int q = 0; q < sources; ++q)
    x[q] = uniform(random), y[q] = uniform(random), z[q] = uniform(random) + 3.0, fx[q] = uniform(random),
    fy[q] = uniform(random), fz[q] = uniform(random), w[q] = uniform(random);
  std::vector<double> out(3 * targets);
  std::vector<double> seconds;
  repeat(3, 1.0, [&] {
    const auto start = clock_type::now();
    for (int t = 0; t < targets; ++t) {
      const double x0 = 0.001 * t, y0 = -0.001 * t, z0 = 0.0;
      double sx = 0.0, sy = 0.0, sz = 0.0;
#pragma omp simd reduction(+ : sx, sy, sz)
      for (int q = 0; q < sources; ++q) {
        const double dx = x[q] - x0, dy = y[q] - y0, dz = z[q] - z0;
        const double inv_r = 1.0 / std::sqrt(dx * dx + dy * dy + dz * dz);
        const double c = (dx * fx[q] + dy * fy[q] + dz * fz[q]) * inv_r * inv_r;
        sx += w[q] * inv_r * (fx[q] + dx * c);
        sy += w[q] * inv_r * (fy[q] + dy * c);
        sz += w[q] * inv_r * (fz[q] + dz * c);
      }
      out[3 * t] = sx, out[3 * t + 1] = sy, out[3 * t + 2] = sz;
    }
    seconds.push_back(1e-3 * ms_since(start));
  });
  std::printf("  (plain-loop checksum %.3e)\n", out[0] + out[3 * targets - 1]);
  return double(targets) * sources / median(seconds);
}

}  // namespace

int main(int argc, char** argv) {
  bendcap::keep_freed_memory();  // as the solver binaries do
  const bool level4 = argc > 1 && std::strcmp(argv[1], "--level4") == 0;
  std::printf("# bendcap-bench %s: one velocity evaluation (= one Euler step), figure-2 spheroid, bending only, "
              "full capsule (no symmetry); medians in ms\n",
              BENDCAP_VERSION);
  // Rows "moved": the quadrature layout of an earlier state moved with the nodes (what most
  // evaluations of a run do: LayerPotentials::update); "new": a layout built for the state, at
  // lambda = 1 only (the alternating states would spoil the GMRES initial guess at lambda = 5; a new
  // layout there costs the same extra quadrature time as at lambda = 1).
  std::printf("\n## 3D\n%6s %6s %7s %5s %7s %7s %9s %8s %8s %10s %9s %8s\n", "level", "lambda", "threads", "nodes",
              "layout", "loads", "quadrat.", "single", "solve", "iterations", "step", "speedup");
  for (int level = 2; level <= (level4 ? 4 : 3); ++level) {
    for (double lambda : {1.0, 5.0}) {
      bendcap::RunParams p = figure2(lambda);
      p.discretization.level = level;
      const bendcap::threed::CapsuleModel model(p);
      for (bool new_layout : {false, true}) {
        if (new_layout && lambda != 1.0) continue;
        double one_thread = 0.0;
        for (int threads : {1, 2}) {
          set_threads(threads);
          const ThreedFigures f = threed_step(model, 3, level == 4 ? 10.0 : 4.0, new_layout);
          if (threads == 1) one_thread = f.step;
          std::printf("%6d %6.1f %7d %5d %7s %7.2f %9.2f %8.2f %8.2f %10d %9.2f %8.2f\n", level, lambda, threads,
                      model.mesh().node_count(), new_layout ? "new" : "moved", f.loads, f.quadrature, f.single_layer,
                      f.solve, f.iterations, f.step, one_thread / f.step);
        }
      }
    }
  }

  std::printf("\n## 3D Stokeslet throughput, one thread (pairs = source point - target evaluations)\n");
  set_threads(1);
  for (int level = 2; level <= (level4 ? 4 : 3); ++level) {
    bendcap::RunParams p = figure2(1.0);
    p.discretization.level = level;
    const bendcap::threed::CapsuleModel model(p);
    const Eigen::Matrix3Xd nodes = model.mesh().nodes;
    const bendcap::threed::BoundaryIntegral integral(model.mesh());
    const bendcap::threed::LayerPotentials layers = integral.at(nodes);
    const Eigen::Matrix3Xd density = Eigen::Matrix3Xd::Random(3, nodes.cols());
    std::vector<double> seconds;
    repeat(3, 2.0, [&] {
      const auto start = clock_type::now();
      const Eigen::Matrix3Xd S = layers.single_layer(density);
      seconds.push_back(1e-3 * ms_since(start));
    });
    const double production = double(layers.pair_count()) / median(seconds);
    const int targets = layers.target_count();
    const double plain = plain_loop_pairs_per_second(targets, static_cast<int>(layers.pair_count() / targets));
    std::printf("level %d: %ld pairs; single layer %.3g pairs/s, plain loop %.3g pairs/s, ratio %.2f\n", level,
                layers.pair_count(), production, plain, production / plain);
  }

  std::printf("\n## axisym\n%8s %6s %7s %9s %8s\n", "elements", "lambda", "threads", "step", "speedup");
  for (double lambda : {1.0, 5.0}) {
    for (int elements : {64, 128, 256}) {
      bendcap::RunParams p = figure2(lambda);
      p.discretization.elements = elements;
      const bendcap::axisym::CapsuleModel model(p);
      double one_thread = 0.0;
      for (int threads : {1, 2}) {
        set_threads(threads);
        const double step = axisym_step(model, 5, 2.0);
        if (threads == 1) one_thread = step;
        std::printf("%8d %6.1f %7d %9.3f %8.2f\n", elements, lambda, threads, step, one_thread / step);
      }
    }
  }
  return 0;
}
