// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Parallel.h
 * @brief Minimal std::thread parallel-for used by the core (no VTK, no OpenMP requirement).
 */
#ifndef gum_Parallel_h
#define gum_Parallel_h

#include "gum/Status.h"

#include <algorithm>
#include <atomic>
#include <chrono>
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
  const std::int64_t threads = std::min<std::int64_t>(
    NumberOfThreads(), std::max<std::int64_t>(1, n / std::max<std::int64_t>(grain, 1)));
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

/**
 * Runs body(item, slot) for every item in [0, count) on up to `threads` threads, items handed
 * out one at a time (for work whose items differ in cost); `slot` in [0, threads) names the
 * thread, for per-thread scratch. Progress is reported from the calling thread (slot 0) only:
 * at the start, after each of its items, while it waits for the other threads, and at the
 * end — so a visitor always gets the chance to abort, however the threads are scheduled.
 * @return false when the visitor asked to stop (items not yet started are then skipped).
 */
template <typename Body>
bool ParallelDynamic(
  std::int64_t count, std::int64_t threads, ProgressVisitor* progress, Body&& body)
{
  if (progress && !progress->Progress(0.0))
  {
    return false;
  }
  std::atomic<std::int64_t> next{ 0 };
  std::atomic<std::int64_t> done{ 0 };
  std::atomic<bool> stop{ false };
  const double total = double(std::max<std::int64_t>(count, 1));
  threads = std::max<std::int64_t>(1, std::min(threads, std::max<std::int64_t>(count, 1)));
  ParallelFor(
    threads,
    [&](std::int64_t begin, std::int64_t end) {
      for (std::int64_t slot = begin; slot < end; ++slot)
      {
        const bool caller = slot == 0;
        for (std::int64_t item = next++; item < count && !stop.load(std::memory_order_relaxed);
             item = next++)
        {
          body(item, slot);
          const std::int64_t finished = ++done;
          if (caller && progress && !progress->Progress(double(finished) / total))
          {
            stop = true;
          }
        }
        while (caller && progress && !stop.load() && done.load() < count)
        {
          if (!progress->Progress(double(done.load()) / total))
          {
            stop = true;
          }
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
      }
    },
    1);
  if (!stop.load() && progress && !progress->Progress(1.0))
  {
    stop = true;
  }
  return !stop.load();
}

} // namespace gum

#endif
