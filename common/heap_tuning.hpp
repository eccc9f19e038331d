#pragma once
// Allocator settings for the solver and benchmark binaries.

namespace bendcap {

/// Keeps the memory the program frees for reuse instead of handing it back to the system. glibc's
/// malloc otherwise serves each block above its (adaptive) threshold by a fresh mapping and unmaps
/// it when freed, and trims the top of the heap, so the arrays of every velocity evaluation (0.1 to
/// a few MB) come back as new pages, one page fault each. On the project's VM a fault costs ~16 us:
/// a level-4 NodalFrames took 7 ms instead of 0.5 ms, the loads of a level-3 lambda = 5 evaluation
/// 4.5 ms instead of 1.3 ms. Blocks over 32 MB (glibc's largest threshold) are still mapped
/// afresh. Does nothing without glibc's mallopt. Call once, first thing in main().
void keep_freed_memory();

}  // namespace bendcap
