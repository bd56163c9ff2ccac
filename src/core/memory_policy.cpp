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
  // Large blocks come from the heap (glibc still falls back to mmap when the heap cannot grow),
  // and the heap top is never returned to the kernel.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, INT_MAX);
}

}  // namespace seiche::core
