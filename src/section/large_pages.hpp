#pragma once
// Private to src/section: CHOLMOD's memory on transparent huge pages.
//
// A 20 000-element quadratic section factorises into ~100 MB of supernodes
// (issue 7); CHOLMOD allocates and first touches them afresh on every
// solve. With 4 KB pages that is ~50 000 page faults per solve, which on
// this (virtualised) machine cost more than the factorisation's arithmetic.
// Blocks of 2 MB and more are mapped here 2 MB-aligned with
// madvise(MADV_HUGEPAGE), so the kernel backs them with 2 MB pages
// (THP "madvise" mode, the Debian default); smaller blocks, and blocks
// allocated before the switch (other SuiteSparse users such as Ceres),
// stay with malloc.

namespace ringsim::section::detail {

/// Points SuiteSparse's allocator at the large-page one, once per process
/// (thread-safe; later calls do nothing).
void UseLargePagesForCholmod();

}  // namespace ringsim::section::detail
