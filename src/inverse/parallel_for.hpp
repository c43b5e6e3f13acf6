#pragma once
// Private to src/inverse: runs body(0..n-1) on up to `threads` threads. The
// model evaluations of a fit or a study are independent simulations, so a
// shared atomic counter is all the scheduling they need. `body` must not
// throw (callers capture their own errors per index).
#include <algorithm>
#include <atomic>
#include <functional>
#include <thread>
#include <vector>

namespace ringsim::inverse::detail {

/// 0 → the hardware's thread count (at least 1).
inline int ResolveThreads(int threads) {
  if (threads > 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

inline void ParallelFor(int n, int threads, const std::function<void(int)>& body) {
  const int workers = std::min(n, ResolveThreads(threads));
  if (workers <= 1) {
    for (int i = 0; i < n; ++i) body(i);
    return;
  }
  std::atomic<int> next{0};
  auto work = [&] {
    for (int i = next++; i < n; i = next++) body(i);
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}

}  // namespace ringsim::inverse::detail
