#include "core/memory_policy.hpp"

#include <malloc.h>

#include <climits>

namespace seiche::core {

// Measured reason (bench/RESULTS.md, FEM section): on the project's 2-core VM the first touch of
// a fresh page costs ~15 us (shadow paging), 0.2 us on bare metal. glibc serves blocks above
// 32 MiB (a 40k-DOF stiffness matrix, CHOLMOD's factor) with mmap and unmaps them on free, so
// every reassembly or refactorisation paid again: 52k page faults, half of a 40k-DOF static
// solve (1.06 s cold, 0.55 s with memory kept). Peak RSS is unchanged; the resident size simply
// stays at its peak until the process ends.
void keep_freed_memory_mapped() {
  mallopt(M_MMAP_MAX,
          0);  // large blocks from the heap (glibc falls back to mmap if it cannot grow)
  mallopt(M_TRIM_THRESHOLD, INT_MAX);  // never return the heap top to the kernel
}

}  // namespace seiche::core
