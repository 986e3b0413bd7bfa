#pragma once
// Process-wide allocator tuning for steady per-frame work.

namespace lvdot {

// Tells glibc's malloc to keep freed memory instead of returning it to the kernel after
// every frame: each frame allocates and frees a few hundred kilobytes, and on virtual
// machines the page faults of re-obtaining them cost more than the processing itself.
// Called once by the executables (CLI, node, benchmarks). Returns whether the setting
// took (false on other C libraries).
bool keepFreedMemory();

}  // namespace lvdot
