// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CompilerHints.h
 * @brief Hints to the compiler and the processor that change speed, never results: forced
 * inlining of hot helpers and cache-line prefetches.
 */
#ifndef gum_CompilerHints_h
#define gum_CompilerHints_h

/// Force inlining of a hot helper (write `GUM_ALWAYS_INLINE inline` on a free function).
#if defined(__GNUC__) || defined(__clang__)
#define GUM_ALWAYS_INLINE __attribute__((always_inline))
#else
#define GUM_ALWAYS_INLINE
#endif

namespace gum
{

/// A hint to fetch the cache line at p (no effect on results).
inline void Prefetch(const void* p)
{
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

} // namespace gum

#endif
