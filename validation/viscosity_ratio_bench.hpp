#pragma once
// bendcap-bench --section lambda [--level4]: what the solve of eq. (2.2) at lambda = 5 costs in a
// run, against lambda = 1: the figure-6 shear run (G = 0.05, kappa_hat = 0.01, spectral
// mechanics, z = 0 symmetry, rkc dt = 0.02), whole 3D solver runs on one thread, the two viscosity
// ratios taking turns in each round (the ratio is taken within a round, so the machine's drift
// between rounds does not enter it). A run's evaluations follow rkc's stages, so the GMRES initial guess meets
// the state changes of a real run (docs/performance.md, "Viscosity ratio").

#include <filesystem>

namespace bendcap {

/// Runs the comparison at 3D levels 2 .. last_level with the solver in bin_dir and the case under
/// source_dir/data/cases; prints a table of evaluations, milliseconds per evaluation and the ratio.
void viscosity_ratio_bench(const std::filesystem::path& bin_dir, const std::filesystem::path& source_dir, int last_level);

}  // namespace bendcap
