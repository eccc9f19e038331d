#pragma once
// bendcap-bench --section contention [--busy-core]: whole solver runs with the default thread
// count (all cores, the thread governor choosing per evaluation: common/thread_governor.hpp)
// against OMP_NUM_THREADS=1, the same binaries, in interleaved rounds; with --busy-core while a
// process of the bench's own keeps one core busy. What a user who starts two cases side by side
// gets (docs/performance.md, "Contention").

#include <filesystem>

namespace bendcap {

/// Runs the comparison for axisym at 32-256 elements and 3D at levels 2 .. last_level, with the
/// solver binaries in bin_dir and the cases under source_dir/data/cases; prints a table.
void contention_bench(const std::filesystem::path& bin_dir, const std::filesystem::path& source_dir, int last_level,
                      bool busy_core);

}  // namespace bendcap
