// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A parallel loop whose result does not depend on the number of threads: the range is cut
// into blocks of a fixed size whatever the thread count, every block is done by one thread,
// and a body that writes only the entries of its own indices computes each of them in the
// same order as a serial loop would. Plain std::thread, so that the headers need no OpenMP
// or TBB flags from their users.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_PARALLEL_FOR_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_PARALLEL_FOR_H

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// The number of threads a concurrency setting asks for: `requested` if positive, else the
/// hardware's (at least 1).
inline int thread_count(int requested)
{
  if(requested > 0) return requested;
  return (std::max)(1, static_cast<int>(std::thread::hardware_concurrency()));
}

/// Calls `body(begin, end)` on the blocks [k b, min(n, (k + 1) b)) of [0, n), b = `block`,
/// on at most `threads` threads (the calling one among them); returns when all are done.
/// With one thread, or one block, the blocks run in order on the calling thread.
template <class Body>
void parallel_for(int n, int threads, int block, const Body& body)
{
  if(n <= 0) return;
  block = (std::max)(1, block);
  const int blocks = (n + block - 1) / block;
  threads = (std::max)(1, (std::min)(threads, blocks));
  if(threads == 1) {
    for(int k = 0; k < blocks; ++k) body(k * block, (std::min)(n, (k + 1) * block));
    return;
  }
  std::atomic<int> next(0);
  auto worker = [&]() {
    for(int k = next++; k < blocks; k = next++) body(k * block, (std::min)(n, (k + 1) * block));
  };
  std::vector<std::thread> pool;
  pool.reserve(std::size_t(threads - 1));
  for(int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for(std::thread& th : pool) th.join();
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_PARALLEL_FOR_H
