// CHOLMOD's threads and memory for the section solve (see header).
#include "cholmod_setup.hpp"

#ifdef RINGSIM_HAVE_CHOLMOD
#include <dlfcn.h>
#include <malloc.h>
#include <sys/mman.h>

#include <SuiteSparse_config.h>
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <unordered_map>
#endif

namespace ringsim::section::detail {

#ifdef RINGSIM_HAVE_CHOLMOD
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

// The mapped blocks and their mapped lengths: free and realloc must know
// whether a pointer is theirs or malloc's.
std::mutex& Lock() {
  static std::mutex m;
  return m;
}
std::unordered_map<void*, std::size_t>& Mapped() {
  static std::unordered_map<void*, std::size_t> blocks;
  return blocks;
}

void* MapLarge(std::size_t size) {
  const std::size_t length = (size + kHugePage - 1) / kHugePage * kHugePage;
  // Over-map by one huge page to align the block to one.
  void* raw = mmap(nullptr, length + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) return nullptr;
  char* base = static_cast<char*>(raw);
  char* aligned = reinterpret_cast<char*>((reinterpret_cast<std::uintptr_t>(base) + kHugePage - 1) / kHugePage * kHugePage);
  if (aligned > base) munmap(base, static_cast<std::size_t>(aligned - base));
  const std::size_t tail = static_cast<std::size_t>(base + length + kHugePage - (aligned + length));
  if (tail > 0) munmap(aligned + length, tail);
  madvise(aligned, length, MADV_HUGEPAGE);  // advice only: a refusal leaves 4 KB pages
  std::lock_guard<std::mutex> g(Lock());
  Mapped().emplace(aligned, length);
  return aligned;
}

// 0 when `p` is malloc's.
std::size_t MappedLength(void* p) {
  std::lock_guard<std::mutex> g(Lock());
  const auto it = Mapped().find(p);
  return it == Mapped().end() ? 0 : it->second;
}

void Unmap(void* p, std::size_t length) {
  {
    std::lock_guard<std::mutex> g(Lock());
    Mapped().erase(p);
  }
  munmap(p, length);
}

void* Allocate(std::size_t size) { return size >= kHugePage ? MapLarge(size) : std::malloc(size); }

void* AllocateZeroed(std::size_t count, std::size_t size) {
  if (size != 0 && count > static_cast<std::size_t>(-1) / size) return nullptr;
  const std::size_t bytes = count * size;
  return bytes >= kHugePage ? MapLarge(bytes) : std::calloc(count, size);  // fresh mappings read as zero
}

void Free(void* p) {
  if (p == nullptr) return;
  if (const std::size_t length = MappedLength(p)) Unmap(p, length);
  else std::free(p);
}

void* Reallocate(void* p, std::size_t size) {
  if (p == nullptr) return Allocate(size);
  const std::size_t length = MappedLength(p);
  if (length == 0 && size < kHugePage) return std::realloc(p, size);
  if (length != 0 && size <= length) return p;  // shrinking, or growing within the mapping
  void* q = Allocate(size);
  if (q == nullptr) return nullptr;  // SuiteSparse keeps p on failure
  std::memcpy(q, p, std::min(size, length != 0 ? length : malloc_usable_size(p)));
  Free(p);
  return q;
}

}  // namespace

void ConfigureCholmod() {
  static std::once_flag once;
  std::call_once(once, [] {
    // CHOLMOD's supernodal loops ask OpenMP for 4 threads (compiled in),
    // which on two shared cores spin-wait against each other and the rest
    // of the machine: 3–7 s of CPU per 20k-element solve for ~1 s of work.
    // max-active-levels 0 makes every OpenMP region run on the calling
    // thread (ringsim itself uses no OpenMP). Looked up at run time: a
    // CHOLMOD built without OpenMP loads no OpenMP runtime.
    using SetLevels = void (*)(int);
    if (auto* set_levels = reinterpret_cast<SetLevels>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels")))
      set_levels(0);
    // The same for a threaded OpenBLAS behind CHOLMOD's BLAS calls: its
    // pool busy-waits between the supernodes' small products.
    using SetThreads = void (*)(int);
    if (auto* set_threads = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
      set_threads(1);
    SuiteSparse_config.malloc_func = Allocate;
    SuiteSparse_config.calloc_func = AllocateZeroed;
    SuiteSparse_config.realloc_func = Reallocate;
    SuiteSparse_config.free_func = Free;
  });
}
#else
void ConfigureCholmod() {}
#endif

}  // namespace ringsim::section::detail
