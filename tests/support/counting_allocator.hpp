// Counts of every heap allocation of a test executable that links counting_allocator.cpp (the
// allocation tests of estimator, kinematics and sim): it replaces the
// global operator new/delete and, under glibc, interposes malloc, calloc and realloc (Eigen's
// dynamic matrices allocate with malloc, not operator new). Its own file, so the compiler neither
// inlines the replacements into the tests nor elides the allocations it counts.
#pragma once

namespace ow::test {

/// operator new calls so far
long newCount() noexcept;
/// true if malloc is counted (glibc, no AddressSanitizer: it owns malloc)
bool countsMalloc() noexcept;
/// malloc(), calloc() and realloc() calls so far (0 when not counted)
long mallocCount() noexcept;
/// Reads `p` where the compiler cannot see it (keeps an allocation from being elided).
void touch(const void* p) noexcept;

}  // namespace ow::test
