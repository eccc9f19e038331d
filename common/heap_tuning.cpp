#include "common/heap_tuning.hpp"

#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

namespace bendcap {

void keep_freed_memory() {
#if defined(M_MMAP_THRESHOLD) && defined(M_TRIM_THRESHOLD)  // glibc's mallopt
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // the largest glibc accepts on 64-bit (fixed: no adaptation)
  mallopt(M_TRIM_THRESHOLD, 1 << 30);   // never trim the heap top while running
#endif
}

}  // namespace bendcap
