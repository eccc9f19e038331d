// bendcap-bench: what one time step costs, part by part, for both solvers, on the figure-2
// spheroid under bending (lambda = 1 and 5), with 1 and 2 OpenMP threads; and how close the 3D
// Stokeslet sums, and a whole 3D evaluation, come to a plain loop over the same number of pairs.
// Medians over repeated velocity evaluations (one explicit-Euler step each); the thread counts
// take turns in rounds (compare_threads), so that the speed-up compares evaluations made seconds
// apart.
//   bendcap-bench            axisym 64, 128, 256 elements; 3D levels 2 and 3
//   bendcap-bench --level4   also 3D level 4
//   bendcap-bench --section 3d|throughput|loads|axisym   one part only
//   bendcap-bench --section level5   the level-5 setup, memory and evaluation (minutes, 3 GB)
//   bendcap-bench --section contention [--busy-core] [--level4]   whole runs, default thread
//                            count against one thread (validation/contention_bench.hpp)
//   bendcap-bench --section lambda [--level4]   whole 3D shear runs, lambda = 5 against 1, per
//                            evaluation (validation/viscosity_ratio_bench.hpp)
//   bendcap-bench --section integrators [--level4]   whole figure-2 runs, rkc against ros2 with and
//                            without sub-steps (validation/integrator_bench.hpp)
//   bendcap-bench --spectrum LEVEL [--operator nodal|spectral] [--part bending|elastic]
//                            the linearised operators about the sphere at one 3D level
//   bendcap-bench --help

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <sys/resource.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "axisym/capsule_model.hpp"
#include "common/heap_tuning.hpp"
#include "common/config.hpp"
#include "common/mode_theory.hpp"
#include "threed/capsule_model.hpp"
#include "threed/linear_stability.hpp"
#include "validation/contention_bench.hpp"
#include "validation/dense_eigenvalues.hpp"
#include "validation/integrator_bench.hpp"
#include "validation/median.hpp"
#include "validation/viscosity_ratio_bench.hpp"

namespace {

using bendcap::median;
using clock_type = std::chrono::steady_clock;

/// The figure-2 spheroid under bending alone, in the parameters of either solver.
template <class Params>
Params figure2(double lambda) {
  Params p;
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

/// Repeats `step` at least `minimum` times and for at most `budget_s` seconds (200 at most).
template <class Step>
void repeat(int minimum, double budget_s, Step&& step) {
  const auto budget = clock_type::now() + std::chrono::duration<double>(budget_s);
  for (int k = 0; k < minimum || (k < 200 && clock_type::now() < budget); ++k) step();
}

double ms_since(clock_type::time_point start) {
  return std::chrono::duration<double, std::milli>(clock_type::now() - start).count();
}

/// The wall times [ms] of one velocity evaluation, part by part (axisym: step only).
struct Sample {
  double loads = 0.0, quadrature = 0.0, single_layer = 0.0, solve = 0.0, step = 0.0;
  int iterations = 0;
};

/// The samples at 1 and 2 threads, and the speed-up of each round.
struct ThreadComparison {
  std::vector<Sample> samples[2];
  std::vector<double> speedups;
  /// The median over the samples at 1 (threads = 1) or 2 threads of one part.
  double median_of(int threads, double Sample::*part) const {
    std::vector<double> v;
    for (const Sample& x : samples[threads - 1]) v.push_back(x.*part);
    return median(v);
  }
};

/// Rounds of kBlock evaluations at 1 thread, then kBlock at 2, each block after one evaluation
/// that is not timed (it warms the caches for its thread count), at least min_rounds and until
/// budget_s is spent. The speed-up of a round is the ratio of its two blocks' median steps: this
/// VM's speed drifts by 10-15 % from one minute to the next, and blocks seconds apart see the
/// same machine where whole minute-long series at one thread count, then the other, do not.
template <class Evaluate>
ThreadComparison compare_threads(int min_rounds, double budget_s, Evaluate&& evaluate) {
  constexpr int kBlock = 4;
  ThreadComparison c;
  const auto budget = clock_type::now() + std::chrono::duration<double>(budget_s);
  for (int round = 0; round < min_rounds || (round < 40 && clock_type::now() < budget); ++round) {
    double block_median[2];
    for (int threads : {1, 2}) {
      set_threads(threads);
      evaluate();
      std::vector<double> steps;
      for (int k = 0; k < kBlock; ++k) {
        c.samples[threads - 1].push_back(evaluate());
        steps.push_back(c.samples[threads - 1].back().step);
      }
      block_median[threads - 1] = median(steps);
    }
    c.speedups.push_back(block_median[0] / block_median[1]);
  }
  return c;
}

/// A 3D model's evaluations: with new_layout, every evaluation alternates between the state and the
/// state scaled by 1.1 (all distances changed by 10 %: every evaluation builds a new quadrature
/// layout); otherwise the state moves by 1e-9 of its velocity after each evaluation (the layout is
/// kept and moved).
ThreadComparison threed_step(const bendcap::threed::CapsuleModel& model, int min_rounds, double budget_s,
                             bool new_layout) {
  Eigen::VectorXd state = model.initial_state();
  long evaluation = 0;
  return compare_threads(min_rounds, budget_s, [&] {
    const Eigen::VectorXd evaluated = new_layout && ++evaluation % 2 == 0 ? Eigen::VectorXd(1.1 * state) : state;
    const auto start = clock_type::now();
    const bendcap::threed::CapsuleEvaluation ev = model.evaluate(evaluated);
    Sample x;
    x.step = ms_since(start);
    x.loads = 1e3 * ev.timings.loads;
    x.quadrature = 1e3 * ev.timings.quadrature;
    x.single_layer = 1e3 * ev.timings.single_layer;
    x.solve = 1e3 * ev.timings.solve;
    x.iterations = ev.solve.iterations;
    state += 1e-9 * Eigen::Map<const Eigen::VectorXd>(ev.velocity.data(), ev.velocity.size());
    return x;
  });
}

ThreadComparison axisym_step(const bendcap::axisym::CapsuleModel& model, int min_rounds, double budget_s) {
  Eigen::VectorXd state = model.initial_state();
  return compare_threads(min_rounds, budget_s, [&] {
    const auto start = clock_type::now();
    state += 1e-9 * model.velocity(state);
    Sample x;
    x.step = ms_since(start);
    return x;
  });
}

/// "1.85 (1.71-1.97)": the median speed-up over the rounds and its range.
std::string speedup_text(const std::vector<double>& speedups) {
  char text[64];
  std::snprintf(text, sizeof text, "%.2f (%.2f-%.2f)", median(speedups),
                *std::min_element(speedups.begin(), speedups.end()), *std::max_element(speedups.begin(), speedups.end()));
  return text;
}

/// The plain loop: the Stokeslet summed over targets x sources from contiguous arrays
/// (structure of arrays, one thread), the machine's limit for this kernel.
class PlainLoop {
 public:
  PlainLoop(int targets, int sources) : targets_(targets), x_(sources), y_(sources), z_(sources), fx_(sources),
                                        fy_(sources), fz_(sources), w_(sources), out_(3 * targets) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (int q = 0; q < sources; ++q)
      x_[q] = uniform(random), y_[q] = uniform(random), z_[q] = uniform(random) + 3.0, fx_[q] = uniform(random),
      fy_[q] = uniform(random), fz_[q] = uniform(random), w_[q] = uniform(random);
  }
  long pairs() const { return static_cast<long>(targets_) * static_cast<long>(x_.size()); }
  /// The seconds of one pass over all pairs.
  double seconds() {
    const int sources = static_cast<int>(x_.size());
    const auto start = clock_type::now();
    for (int t = 0; t < targets_; ++t) {
      const double x0 = 0.001 * t, y0 = -0.001 * t, z0 = 0.0;
      double sx = 0.0, sy = 0.0, sz = 0.0;
#pragma omp simd reduction(+ : sx, sy, sz)
      for (int q = 0; q < sources; ++q) {
        const double dx = x_[q] - x0, dy = y_[q] - y0, dz = z_[q] - z0;
        const double inv_r = 1.0 / std::sqrt(dx * dx + dy * dy + dz * dz);
        const double c = (dx * fx_[q] + dy * fy_[q] + dz * fz_[q]) * inv_r * inv_r;
        sx += w_[q] * inv_r * (fx_[q] + dx * c);
        sy += w_[q] * inv_r * (fy_[q] + dy * c);
        sz += w_[q] * inv_r * (fz_[q] + dz * c);
      }
      out_[3 * t] = sx, out_[3 * t + 1] = sy, out_[3 * t + 2] = sz;
    }
    return 1e-3 * ms_since(start);
  }
  /// Two of the sums: printed, so that the compiler cannot drop the loop.
  double checksum() const { return out_[0] + out_[out_.size() - 1]; }

 private:
  int targets_;
  std::vector<double> x_, y_, z_, fx_, fy_, fz_, w_, out_;
};

// One line of the spectrum of the Jacobian J: its largest real part, how many eigenvalues grow
// (real part above 1e-3), the spectral radius, and what the Jacobian and its eigenvalues cost.
void print_spectrum(const std::string& what, const Eigen::MatrixXd& J, double jacobian_s) {
  const auto start = clock_type::now();
  const Eigen::VectorXcd eig = bendcap::dense_eigenvalues(J);
  std::printf("%s: largest Re %+.3e, %ld eigenvalues with Re > 1e-3, spectral radius %.4g (Jacobian %.0f s, eigenvalues %.0f s)\n",
              what.c_str(), eig.real().maxCoeff(), long((eig.real().array() > 1e-3).count()), eig.cwiseAbs().maxCoeff(),
              jacobian_s, 1e-3 * ms_since(start));
  std::fflush(stdout);
}

}  // namespace

// bendcap-bench --spectrum LEVEL: the linearised operators about the sphere at one level
// (docs/bending_stability.md): bending alone (flat reference, normal modes: n evaluations) and
// the law (4.5) alone (E_s = 1, all 3n node components: 3n evaluations), for the given membrane
// mechanics (default both).
int spectrum(int level, const std::vector<bendcap::threed::BendingOperator>& operators, bool bending_part, bool elastic_part) {
  std::printf("# bendcap-bench %s: linearised operators about the unit sphere, level %d, lambda = 1, one thread\n",
              BENDCAP_VERSION, level);
  set_threads(1);
  for (auto op : operators) {
    bendcap::threed::Params p;
    p.shape.kind = bendcap::ShapeKind::sphere;
    p.membrane.law = bendcap::MembraneLawKind::none;
    p.bending.modulus = 1.0;
    p.discretization.level = level;
    p.discretization.bending_operator = op;
    const std::string name(bendcap::name_of(op));
    const bendcap::threed::CapsuleModel bending(p);
    if (bending_part) {
      const auto start = clock_type::now();
      const Eigen::MatrixXd J = bendcap::threed::normal_jacobian(bending);
      print_spectrum(name + " bending alone [kappa_B/(mu a^3)]", J, 1e-3 * ms_since(start));
      const Eigen::Matrix3Xd normals = bending.mesh().nodes.colwise().normalized();
      for (int l = 2; l <= 4; ++l) {
        const Eigen::VectorXd w = bendcap::threed::zonal_harmonic(normals, l);
        const double rate = -w.dot(J * w) / w.squaredNorm(), lamb = bendcap::lamb_bending_rate(l);
        std::printf("         l = %d zonal mode: rate %.4f, Lamb %.4f (%+.2f %%)\n", l, rate, lamb, 100 * (rate / lamb - 1));
      }
    }
    if (!elastic_part) continue;
    p.membrane.law = bendcap::MembraneLawKind::pozrikidis2001;
    p.membrane.elastic_modulus = 1.0;
    p.bending.modulus = 0.0;
    const auto start = clock_type::now();
    const Eigen::MatrixXd J = bendcap::threed::velocity_jacobian(bendcap::threed::CapsuleModel(p));
    print_spectrum(name + " law (4.5) alone [E_s/(mu a)]", J, 1e-3 * ms_since(start));
  }
  return 0;
}

// One evaluation of the 3D model, part by part, with 1 and 2 threads, at levels 2 .. last_level.
void threed_steps(int last_level) {
  // Rows "moved": the quadrature layout of an earlier state moved with the nodes (what most
  // evaluations of a run do: LayerPotentials::update); "new": a layout built for the state, at
  // lambda = 1 only (the alternating states would spoil the GMRES initial guess at lambda = 5; a new
  // layout there costs the same extra quadrature time as at lambda = 1).
  std::printf("\n## 3D\n%6s %6s %7s %5s %7s %7s %9s %8s %8s %10s %9s  %s\n", "level", "lambda", "threads", "nodes",
              "layout", "loads", "quadrat.", "single", "solve", "iterations", "step",
              "speed-up of 2 threads: median over rounds (range)");
  for (int level = 2; level <= last_level; ++level) {
    for (double lambda : {1.0, 5.0}) {
      bendcap::threed::Params p = figure2<bendcap::threed::Params>(lambda);
      p.discretization.level = level;
      const bendcap::threed::CapsuleModel model(p);
      for (bool new_layout : {false, true}) {
        if (new_layout && lambda != 1.0) continue;
        const ThreadComparison c = threed_step(model, 3, level == 4 ? 20.0 : 8.0, new_layout);
        for (int threads : {1, 2}) {
          std::printf("%6d %6.1f %7d %5d %7s %7.2f %9.2f %8.2f %8.2f %10d %9.2f  %s\n", level, lambda, threads,
                      model.mesh().node_count(), new_layout ? "new" : "moved", c.median_of(threads, &Sample::loads),
                      c.median_of(threads, &Sample::quadrature), c.median_of(threads, &Sample::single_layer),
                      c.median_of(threads, &Sample::solve), c.samples[threads - 1].back().iterations,
                      c.median_of(threads, &Sample::step), threads == 2 ? speedup_text(c.speedups).c_str() : "");
        }
      }
    }
  }

}

// The single layer's Stokeslet throughput, and one whole evaluation at lambda = 1 (moved layout),
// against a plain loop over as many pairs as the quadrature has, the three timed in turn.
void stokeslet_throughput(int last_level) {
  std::printf("\n## 3D Stokeslet throughput, one thread (pairs = source point - target evaluations)\n");
  set_threads(1);
  for (int level = 2; level <= last_level; ++level) {
    bendcap::threed::Params p = figure2<bendcap::threed::Params>(1.0);
    p.discretization.level = level;
    const bendcap::threed::CapsuleModel model(p);
    const Eigen::Matrix3Xd nodes = model.mesh().nodes;
    const bendcap::threed::BoundaryIntegral integral(model.mesh());
    const bendcap::threed::LayerPotentials layers = integral.at(nodes);
    const Eigen::Matrix3Xd density = Eigen::Matrix3Xd::Random(3, nodes.cols());
    const int targets = layers.target_count();
    PlainLoop plain(targets, static_cast<int>(layers.pair_count() / targets));
    // The model's quadrature is that of `layers` (the same rules and state), moved with the state.
    Eigen::VectorXd state = model.initial_state();
    std::vector<double> single_s, plain_s, evaluation_s;
    repeat(3, level == 4 ? 20.0 : 4.0, [&] {
      auto start = clock_type::now();
      const Eigen::Matrix3Xd S = layers.single_layer(density);
      single_s.push_back(1e-3 * ms_since(start));
      plain_s.push_back(plain.seconds());
      start = clock_type::now();
      const bendcap::threed::CapsuleEvaluation ev = model.evaluate(state);
      evaluation_s.push_back(1e-3 * ms_since(start));
      state += 1e-9 * Eigen::Map<const Eigen::VectorXd>(ev.velocity.data(), ev.velocity.size());
    });
    const double plain_rate = double(plain.pairs()) / median(plain_s);
    const double plain_s_for_pairs = double(layers.pair_count()) / plain_rate;
    std::printf("  (plain-loop checksum %.3e)\n", plain.checksum());
    std::printf("level %d: %ld pairs; single layer %.3g pairs/s, plain loop %.3g pairs/s, ratio %.2f\n", level,
                layers.pair_count(), double(layers.pair_count()) / median(single_s), plain_rate,
                plain_s_for_pairs / median(single_s));
    std::printf("         evaluation (lambda = 1, moved layout) %.2f ms = %.2f x the plain loop's %.2f ms for its pairs\n",
                1e3 * median(evaluation_s), median(evaluation_s) / plain_s_for_pairs, 1e3 * plain_s_for_pairs);
  }
}

// The membrane loads, node-wise against spectral, and their share of an evaluation.
void membrane_loads(int last_level) {
  std::printf("\n## 3D membrane loads, one thread: the paper's node-wise operator against the spectral one\n"
              "%6s %6s %7s %10s %10s %8s %12s %11s\n", "level", "nodes", "degree", "nodal", "spectral", "ratio",
              "spectral/step", "setup [s]");
  set_threads(1);
  for (int level = 2; level <= last_level; ++level) {
    bendcap::threed::Params p = figure2<bendcap::threed::Params>(1.0);
    p.discretization.level = level;
    p.discretization.bending_operator = bendcap::threed::BendingOperator::nodal;
    const bendcap::threed::CapsuleModel nodal(p);
    p.discretization.bending_operator = bendcap::threed::BendingOperator::spectral;
    const auto setup_start = clock_type::now();
    const bendcap::threed::CapsuleModel spectral(p);
    const double setup_s = 1e-3 * ms_since(setup_start);
    const Eigen::VectorXd y = nodal.initial_state();
    // Interleaved: one evaluation of each in turn, so that a drift of the machine's speed touches both.
    std::vector<double> nodal_ms, spectral_ms, step_ms;
    repeat(3, level == 4 ? 20.0 : 6.0, [&] {
      nodal_ms.push_back(1e3 * nodal.evaluate(y).timings.loads);
      const auto start = clock_type::now();
      spectral_ms.push_back(1e3 * spectral.evaluate(y).timings.loads);
      step_ms.push_back(ms_since(start));
    });
    std::printf("%6d %6d %7d %10.2f %10.2f %8.2f %12.2f %11.2f\n", level, nodal.mesh().node_count(),
                bendcap::threed::SpectralMechanics::default_degree(nodal.mesh().node_count()), median(nodal_ms),
                median(spectral_ms), median(spectral_ms) / median(nodal_ms), median(spectral_ms) / median(step_ms),
                setup_s);
  }

}

// Level 5 (16 386 nodes, degree 89): the model's setup, its memory, and one evaluation at lambda = 1
// with 1 and 2 threads, part by part.
void level5_evaluation() {
  bendcap::threed::Params p = figure2<bendcap::threed::Params>(1.0);
  p.discretization.level = 5;
  set_threads(2);
  const auto setup_start = clock_type::now();
  const bendcap::threed::CapsuleModel model(p);
  const double setup_s = 1e-3 * ms_since(setup_start);
  const ThreadComparison c = threed_step(model, 2, 30.0, false);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("\n## 3D level 5, lambda = 1: %d nodes, setup %.1f s on 2 threads, peak memory %.2f GB\n",
              model.mesh().node_count(), setup_s, usage.ru_maxrss / 1048576.0);
  std::printf("%7s %9s %9s %9s %12s  %s\n", "threads", "loads", "quadrat.", "single", "step [ms]", "loads / step");
  for (int threads : {1, 2}) {
    const double loads = c.median_of(threads, &Sample::loads), step = c.median_of(threads, &Sample::step);
    std::printf("%7d %9.1f %9.1f %9.1f %12.1f  %.3f\n", threads, loads, c.median_of(threads, &Sample::quadrature),
                c.median_of(threads, &Sample::single_layer), step, loads / step);
  }
  std::printf("speed-up of 2 threads: %s\n", speedup_text(c.speedups).c_str());
}

// One evaluation of the axisymmetric model with 1 and 2 threads.
void axisym_steps() {
  std::printf("\n## axisym\n%8s %6s %7s %9s  %s\n", "elements", "lambda", "threads", "step",
              "speed-up of 2 threads: median over rounds (range)");
  for (double lambda : {1.0, 5.0}) {
    for (int elements : {64, 128, 256}) {
      bendcap::axisym::Params p = figure2<bendcap::axisym::Params>(lambda);
      p.discretization.elements = elements;
      const bendcap::axisym::CapsuleModel model(p);
      const ThreadComparison c = axisym_step(model, 5, 4.0);
      for (int threads : {1, 2})
        std::printf("%8d %6.1f %7d %9.3f  %s\n", elements, lambda, threads, c.median_of(threads, &Sample::step),
                    threads == 2 ? speedup_text(c.speedups).c_str() : "");
    }
  }
}

int main(int argc, char** argv) {
  bendcap::keep_freed_memory();  // as the solver binaries do
  CLI::App app{"bendcap-bench: what one velocity evaluation costs, part by part, for both solvers, with 1 and 2 "
               "threads (medians over interleaved rounds); or the linearised operators about the sphere"};
  bool level4 = false;
  int spectrum_level = -1;
  std::string operator_name = "both", part = "both";
  std::string section = "all";
  bool busy_core = false;
  app.add_flag("--level4", level4, "also the 3D level 4 (minutes)");
  app.add_option("--section", section,
                 "only this part: 3d, throughput, loads, axisym, level5, contention, lambda or integrators (these four "
                 "not in all), or all (default)")
      ->check(CLI::IsMember({"all", "3d", "throughput", "loads", "axisym", "level5", "contention", "lambda", "integrators"}));
  app.add_flag("--busy-core", busy_core, "with --section contention: keep one core busy with a process of the bench's own");
  app.add_option("--spectrum", spectrum_level, "print the spectra of the linearised operators at this 3D level instead")
      ->check(CLI::Range(0, 4));
  app.add_option("--operator", operator_name, "with --spectrum: nodal, spectral or both (default)")
      ->check(CLI::IsMember({"nodal", "spectral", "both"}));
  app.add_option("--part", part, "with --spectrum: bending, elastic (law (4.5), 3n evaluations) or both (default)")
      ->check(CLI::IsMember({"bending", "elastic", "both"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help: 0; bad usage: 2, as the solvers
  }
  if (spectrum_level >= 0) {
    std::vector<bendcap::threed::BendingOperator> operators;
    if (operator_name != "spectral") operators.push_back(bendcap::threed::BendingOperator::nodal);
    if (operator_name != "nodal") operators.push_back(bendcap::threed::BendingOperator::spectral);
    return spectrum(spectrum_level, operators, part != "elastic", part != "bending");
  }
  std::printf("# bendcap-bench %s: one velocity evaluation (= one Euler step), figure-2 spheroid, bending only, "
              "full capsule (no symmetry); medians in ms\n",
              BENDCAP_VERSION);
  const int last_level = level4 ? 4 : 3;
  if (section == "all" || section == "3d") threed_steps(last_level);
  if (section == "all" || section == "throughput") stokeslet_throughput(last_level);
  if (section == "all" || section == "loads") membrane_loads(last_level);
  if (section == "all" || section == "axisym") axisym_steps();
  if (section == "level5") level5_evaluation();
  if (section == "contention")
    bendcap::contention_bench(std::filesystem::canonical("/proc/self/exe").parent_path(), BENDCAP_SOURCE_DIR, last_level,
                              busy_core);
  if (section == "lambda")
    bendcap::viscosity_ratio_bench(std::filesystem::canonical("/proc/self/exe").parent_path(), BENDCAP_SOURCE_DIR,
                                   last_level);
  if (section == "integrators")
    bendcap::integrator_bench(std::filesystem::canonical("/proc/self/exe").parent_path(), BENDCAP_SOURCE_DIR,
                              last_level);
  return 0;
}
