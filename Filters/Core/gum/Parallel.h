// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Parallel.h
 * @brief Minimal std::thread parallel-for used by the core (no VTK, no OpenMP requirement).
 */
#ifndef gum_Parallel_h
#define gum_Parallel_h

#include <algorithm>
#include <cstdint>
#include <thread>
#include <vector>

namespace gum
{

/// Number of worker threads the core uses (hardware concurrency, at least 1).
inline unsigned NumberOfThreads()
{
  unsigned n = std::thread::hardware_concurrency();
  return n ? n : 1u;
}

/**
 * Calls body(begin, end) on contiguous sub-ranges of [0, n) in parallel. Ranges smaller than
 * `grain` run on the calling thread only. body must be safe to run concurrently on disjoint
 * ranges.
 */
template <typename Body>
void ParallelFor(std::int64_t n, Body&& body, std::int64_t grain = 32768)
{
  const std::int64_t threads =
    std::min<std::int64_t>(NumberOfThreads(), std::max<std::int64_t>(1, n / std::max<std::int64_t>(grain, 1)));
  if (threads <= 1)
  {
    if (n > 0)
    {
      body(std::int64_t(0), n);
    }
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  const std::int64_t chunk = (n + threads - 1) / threads;
  for (std::int64_t k = 1; k < threads; ++k)
  {
    const std::int64_t b = k * chunk;
    const std::int64_t e = std::min(n, b + chunk);
    if (b < e)
    {
      pool.emplace_back([&body, b, e]() { body(b, e); });
    }
  }
  body(std::int64_t(0), std::min(n, chunk));
  for (auto& th : pool)
  {
    th.join();
  }
}

} // namespace gum

#endif
