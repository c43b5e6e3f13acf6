#pragma once
// Private to src/section: CHOLMOD set up for the section solve (issue 7,
// 20 000 quadratic elements in ≤ 1 s), once per process.
//
// Threads: CHOLMOD's supernodal loops ask OpenMP for 4 threads (compiled
// in), and a threaded OpenBLAS behind its BLAS calls keeps a pool; on two
// shared cores both spin-wait against each other and the rest of the
// machine (3–7 s of CPU for ~1 s of work). Both are made single-threaded.
//
// Memory:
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

/// OpenMP regions on the calling thread, OpenBLAS on one thread, and
/// SuiteSparse's allocator on large pages; once per process (thread-safe;
/// later calls do nothing).
void ConfigureCholmod();

}  // namespace ringsim::section::detail
