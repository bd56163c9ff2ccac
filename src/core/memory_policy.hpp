#pragma once
// Process-wide allocator policy, set once at the start of main().

namespace seiche::core {

// Keeps freed heap memory mapped in the process so that later allocations reuse it instead of
// touching fresh pages (glibc: no mmap for large blocks, no trimming of the heap top).
void keep_freed_memory_mapped();

}  // namespace seiche::core
