#pragma once
// Allocator settings for the solver and benchmark binaries.

namespace bendcap {

/// Keeps the memory the program frees for reuse instead of handing it back to the system. glibc's
/// malloc otherwise serves each block above its (adaptive) threshold by a fresh mapping and unmaps
/// it when freed, and trims the top of the heap, so the arrays of every velocity evaluation (0.1 to
/// a few MB) come back as new pages, one page fault each: on a virtual machine, where a fault is
/// slow, that can cost several times the work done on the arrays. Blocks over 32 MB (glibc's
/// largest threshold) are still mapped afresh. Does nothing without glibc's mallopt. Call once, first thing in main().
void keep_freed_memory();

}  // namespace bendcap
