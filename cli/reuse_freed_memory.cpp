#include "reuse_freed_memory.hpp"

#include <cstdlib>  // defines __GLIBC__ where glibc is the C library

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace geoskel::cli {

void reuse_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);              // large blocks come from the heap too
  mallopt(M_TRIM_THRESHOLD, 1 << 30);  // and stay mapped when freed (up to 1 GiB free)
#endif
}

}  // namespace geoskel::cli
