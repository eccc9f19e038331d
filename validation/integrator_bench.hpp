#pragma once
// bendcap-bench --section integrators [--level4]: what a bending relaxation costs with each time
// integrator, as the level and so the stiffness grows: figure 2(a)
// (data/cases/threed/fig2_spheroid.toml, spectral mechanics) to t = 0.75 by rkc and ros2 at the
// case's dt = 0.025 and by ros2 with sub-steps (time.tolerance = 3e-4, dt = 0.25), and to t = 3
// by the two ros2 runs; whole 3D solver runs on one thread, one after another at each level
// (docs/performance.md, "The implicit step").

#include <filesystem>

namespace bendcap {

/// Runs the comparison at 3D levels 2 .. last_level with the solver in bin_dir and the case under
/// source_dir/data/cases; prints evaluations, the time loop's wall time and its ratio to the first
/// run of the same t at that level, and a(t) with its difference from that run's.
void integrator_bench(const std::filesystem::path& bin_dir, const std::filesystem::path& source_dir, int last_level);

}  // namespace bendcap
