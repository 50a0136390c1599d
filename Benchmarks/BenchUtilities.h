// SPDX-License-Identifier: BSD-3-Clause
// Timing helpers shared by the benchmark programs: medians of repeated wall-clock runs.
#ifndef gum_BenchUtilities_h
#define gum_BenchUtilities_h

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace gumbench
{
inline double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Median wall-clock seconds of `repeats` calls of f.
inline double TimeIt(int repeats, const std::function<void()>& f)
{
  std::vector<double> t;
  for (int r = 0; r < std::max(repeats, 1); ++r)
  {
    const auto a = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  return Median(t);
}
} // namespace gumbench

#endif
