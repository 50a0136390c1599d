// SPDX-License-Identifier: BSD-3-Clause
// Topology-guided downsampling (thesis §5.2.2); see TopologyGuidedDownsampling.h.
#include "gum/TopologyGuidedDownsampling.h"

#include "gum/Parallel.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

namespace gum
{

namespace
{

/// Maps a sub-range [begin, end] of the overall progress onto a visitor.
class SubProgress : public ProgressVisitor
{
public:
  SubProgress(ProgressVisitor* outer, double begin, double end)
    : Outer(outer), Begin(begin), End(end)
  {
  }
  bool Progress(double f) override
  {
    return !this->Outer || this->Outer->Progress(this->Begin + (this->End - this->Begin) * f);
  }

private:
  ProgressVisitor* Outer;
  double Begin;
  double End;
};

template <typename T>
T FromAverage(double avg)
{
  if (std::is_floating_point<T>::value)
  {
    return T(avg);
  }
  const double r = std::round(avg);
  const double lo = double(std::numeric_limits<T>::lowest());
  const double hi = double(std::numeric_limits<T>::max());
  return T(std::min(hi, std::max(lo, r)));
}

template <typename T>
bool IsNaN(T v)
{
  return v != v;
}

/// Average of the non-NaN values of a group (NaN when there is none).
template <typename T>
double GroupAverage(const T* values, int n)
{
  double sum = 0.0;
  int count = 0;
  for (int a = 0; a < n; ++a)
  {
    if (!IsNaN(values[a]))
    {
      sum += double(values[a]);
      ++count;
    }
  }
  return count ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

/// The sum of a full group's eight values in group order, as GroupAverage adds them.
template <typename T>
double GroupSum8(const T* r0, const T* r1, const T* r2, const T* r3, std::int64_t i)
{
  return double(r0[i]) + double(r0[i + 1]) + double(r1[i]) + double(r1[i + 1]) + double(r2[i]) +
    double(r2[i + 1]) + double(r3[i]) + double(r3[i + 1]);
}

/**
 * The averages of the full 2x2x2 groups along four fine rows (r0..r3 in group order, pairs of
 * columns 2c, 2c + 1, c < n) into out: the same values as FromAverage(GroupAverage(...)) of each
 * group (same summation order; 8- and 16-bit integers summed exactly and rounded half away
 * from zero), in a loop the compiler can vectorise. A group with a NaN is averaged again with
 * the NaNs skipped.
 */
template <typename T>
void AverageFullGroups(
  const T* r0, const T* r1, const T* r2, const T* r3, std::int64_t n, std::int64_t nc, T* out)
{
  if (nc != 1)
  {
    T v[8];
    for (std::int64_t c = 0; c < n; ++c)
    {
      const std::int64_t i = 2 * c * nc;
      const T* rows[4] = { r0, r1, r2, r3 };
      for (int r = 0; r < 4; ++r)
      {
        v[2 * r] = rows[r][i];
        v[2 * r + 1] = rows[r][i + nc];
      }
      out[c] = FromAverage<T>(GroupAverage(v, 8));
    }
    return;
  }
  if constexpr (std::is_integral<T>::value && sizeof(T) <= 2)
  {
    for (std::int64_t c = 0; c < n; ++c)
    {
      const std::int64_t i = 2 * c;
      const int s = int(r0[i]) + int(r0[i + 1]) + int(r1[i]) + int(r1[i + 1]) + int(r2[i]) +
        int(r2[i + 1]) + int(r3[i]) + int(r3[i + 1]);
      out[c] = T(s >= 0 ? (s + 4) >> 3 : -((4 - s) >> 3));
    }
  }
  else
  {
    for (std::int64_t c = 0; c < n; ++c)
    {
      out[c] = FromAverage<T>(GroupSum8(r0, r1, r2, r3, 2 * c) / 8.0);
    }
    if constexpr (std::is_floating_point<T>::value)
    {
      for (std::int64_t c = 0; c < n; ++c)
      {
        if (out[c] != out[c])
        {
          const std::int64_t i = 2 * c;
          const T v[8] = { r0[i], r0[i + 1], r1[i], r1[i + 1], r2[i], r2[i + 1], r3[i], r3[i + 1] };
          out[c] = FromAverage<T>(GroupAverage(v, 8));
        }
      }
    }
  }
}

/// The extremum candidates a thread has seen, in the tie-break order of the classification
/// (value, then index): the largest for the maximum, the smallest for the minimum.
template <typename T>
struct ExtremumCandidates
{
  std::int64_t maxIndex = -1;
  std::int64_t minIndex = -1;
  T maxValue = T(0);
  T minValue = T(0);
  void OfferMax(T v, std::int64_t p)
  {
    if (this->maxIndex < 0 || v > this->maxValue || (v == this->maxValue && p > this->maxIndex))
    {
      this->maxValue = v;
      this->maxIndex = p;
    }
  }
  void OfferMin(T v, std::int64_t p)
  {
    if (this->minIndex < 0 || v < this->minValue || (v == this->minValue && p < this->minIndex))
    {
      this->minValue = v;
      this->minIndex = p;
    }
  }
  void Merge(const ExtremumCandidates& o)
  {
    if (o.maxIndex >= 0)
    {
      this->OfferMax(o.maxValue, o.maxIndex);
    }
    if (o.minIndex >= 0)
    {
      this->OfferMin(o.minValue, o.minIndex);
    }
  }
};

/**
 * Offers the largest and smallest non-NaN values of one fine row (first index `first`) to the
 * candidates: the floating-point types' global-extremum search (a minimum next to a NaN is not
 * classified Minimum, NaN neighbours counting as lower, so the classification cannot find it).
 * One reduction pass the compiler vectorises; the row is searched for the index only when it
 * can win.
 */
template <typename T>
void OfferRowExtrema(const T* v, std::int64_t n, std::int64_t nc, std::int64_t first,
  ExtremumCandidates<T>& candidates)
{
  T hi = -std::numeric_limits<T>::infinity(), lo = std::numeric_limits<T>::infinity();
  for (std::int64_t i = 0; i < n; ++i)
  {
    const T x = v[i * nc];
    hi = x > hi ? x : hi; // NaN never compares greater or smaller
    lo = x < lo ? x : lo;
  }
  if (candidates.maxIndex < 0 || !(hi < candidates.maxValue))
  {
    for (std::int64_t i = n - 1; i >= 0; --i)
    {
      if (v[i * nc] == hi)
      {
        candidates.OfferMax(hi, first + i);
        break;
      }
    }
  }
  if (candidates.minIndex < 0 || !(lo > candidates.minValue))
  {
    for (std::int64_t i = 0; i < n; ++i)
    {
      if (v[i * nc] == lo)
      {
        candidates.OfferMin(lo, first + i);
        break;
      }
    }
  }
}

/// One level's pass (thesis §5.2.2): the fine grid, the coarse buffer, the group layout and the
/// work items (runs of coarse rows).
template <typename T>
struct LevelPass
{
  LevelPass(const ImageGrid<T>& f, const DownsamplingOptions& o, ImageBuffer<T>& c, std::uint8_t* s)
    : fine(f), options(o), coarse(c), selected(s), fd(f.geometry.dimensions),
      cd(c.geometry.dimensions)
  {
    for (int a = 0; a < 3; ++a)
    {
      // group extent per axis: 2 along axes with more than one point, 1 otherwise
      this->g[a] = this->fd[a] > 1 ? 2 : 1;
    }
    this->rows = this->cd[1] * this->cd[2];
    this->rowsPerItem = std::max<std::int64_t>(1, 8192 / std::max<std::int64_t>(this->cd[0], 1));
    this->items = (this->rows + this->rowsPerItem - 1) / this->rowsPerItem;
    this->threads = std::max<std::int64_t>(
      1, o.numberOfThreads > 0 ? o.numberOfThreads : std::int64_t(NumberOfThreads()));
    this->nc = f.numberOfComponents;
    this->base = f.data + f.component;
  }

  /// The fine rows (j + fd1 k) of coarse row r in group order (k outer, j inner); their count.
  int FineRows(std::int64_t r, std::int64_t jk[4]) const
  {
    const std::int64_t cj = r % this->cd[1], ck = r / this->cd[1];
    const std::int64_t j0 = cj * this->g[1], j1 = std::min(this->fd[1], j0 + this->g[1]);
    const std::int64_t k0 = ck * this->g[2], k1 = std::min(this->fd[2], k0 + this->g[2]);
    int m = 0;
    for (std::int64_t k = k0; k < k1; ++k)
    {
      for (std::int64_t j = j0; j < j1; ++j)
      {
        jk[m++] = j + this->fd[1] * k;
      }
    }
    return m;
  }
  const T* FineRow(std::int64_t jk) const { return this->base + jk * this->fd[0] * this->nc; }
  /// The fine points of the group of coarse point c in group order; their number.
  int Group(std::int64_t c, std::int64_t ids[8]) const
  {
    const std::int64_t ci = c % this->cd[0];
    std::int64_t jk[4];
    const int m = this->FineRows(c / this->cd[0], jk);
    const std::int64_t i0 = ci * this->g[0], i1 = std::min(this->fd[0], i0 + this->g[0]);
    int n = 0;
    for (int row = 0; row < m; ++row)
    {
      for (std::int64_t i = i0; i < i1; ++i)
      {
        ids[n++] = i + this->fd[0] * jk[row];
      }
    }
    return n;
  }

  const ImageGrid<T>& fine;
  const DownsamplingOptions& options;
  ImageBuffer<T>& coarse;
  std::uint8_t* selected; ///< the selection (one per coarse point), nullptr when not recorded
  const std::array<std::int64_t, 3>& fd;
  const std::array<std::int64_t, 3>& cd;
  std::array<std::int64_t, 3> g{};
  std::int64_t rows = 0, rowsPerItem = 0, items = 0, threads = 1, nc = 1;
  const T* base = nullptr;
};

/// A worker's scratch and results in the topology pass.
template <typename T>
struct TopologyWorker
{
  explicit TopologyWorker(const LevelPass<T>& pass)
    : types(std::size_t(4 * pass.fd[0])), average(std::size_t(pass.cd[0])),
      selection(std::size_t(pass.cd[0]))
  {
  }
  DownsamplingLevelStatistics stats; ///< fineCounts: the critical types only (see MergeWorkers)
  ExtremumCandidates<T> candidates;
  std::vector<CriticalType> types;     ///< the classified fine rows of one coarse row
  std::vector<T> average;              ///< the full groups' averages of one coarse row
  std::vector<std::uint8_t> selection; ///< the row's selection when none is recorded
};

/// Counts the critical types of n classified points (regular ones are derived from the total).
inline void CountCritical(const CriticalType* t, int n, CriticalPointCounts& counts)
{
  for (int a = 0; a < n; ++a)
  {
    if (t[a] != CriticalType::Regular)
    {
      counts.Add(t[a]);
    }
  }
}

/// Bytes 0..7 of a word: the low bit of each (the types as bit masks, see FullGroupPick).
constexpr std::uint64_t ByteOnes = 0x0101010101010101ull;

/// Number of bytes set to 1 in a word of 0/1 bytes.
inline int CountBytes(std::uint64_t x)
{
  return int((x * ByteOnes) >> 56);
}

/// Position of the lowest byte set in a word of 0/1 bytes (x != 0).
inline int LowestByte(std::uint64_t x)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_ctzll(x) >> 3;
#else
  int a = 0;
  while (!(x & 0xFFu))
  {
    x >>= 8;
    ++a;
  }
  return a;
#endif
}

/**
 * The six rules on a full 2x2x2 group whose eight types are the bytes of `word` (group order;
 * the CriticalType values: bit 0 and bit 1 both set for a saddle, one of them for an extremum):
 * the same decision as SelectGroupVertex, with the counts taken from bit masks. `sum` is the
 * group's sum for the distances to the average: 8- and 16-bit integers compare |8 v - sum|
 * exactly (the same order as |v - sum / 8|), other types use the double average.
 */
template <typename T>
int FullGroupPick(const T* values, std::uint64_t word, int& rule)
{
  const std::uint64_t lo = word & ByteOnes, hi = (word >> 1) & ByteOnes;
  const std::uint64_t saddles = lo & hi, extrema = lo ^ hi;
  const int nExtrema = CountBytes(extrema);
  const int nCritical = nExtrema + CountBytes(saddles);
  if (nCritical == 1) // rule 3
  {
    rule = 3;
    return LowestByte(lo | hi);
  }
  if (nExtrema == 1) // rule 5
  {
    rule = 5;
    return LowestByte(extrema);
  }
  // rule 4 (saddles only) or 6 (two or more extrema): the farthest from the average, the first
  // of equally far ones
  std::uint64_t candidates = nExtrema >= 2 ? extrema : saddles;
  rule = nExtrema >= 2 ? 6 : 4;
  int best = LowestByte(candidates);
  candidates &= candidates - 1;
  if constexpr (std::is_integral<T>::value && sizeof(T) <= 2)
  {
    int sum = 0;
    for (int a = 0; a < 8; ++a)
    {
      sum += int(values[a]);
    }
    int bestDistance = std::abs(8 * int(values[best]) - sum);
    while (candidates)
    {
      const int a = LowestByte(candidates);
      candidates &= candidates - 1;
      const int d = std::abs(8 * int(values[a]) - sum);
      if (d > bestDistance)
      {
        bestDistance = d;
        best = a;
      }
    }
  }
  else
  {
    const double avg = GroupAverage(values, 8);
    double bestDistance = std::abs(double(values[best]) - avg);
    while (candidates)
    {
      const int a = LowestByte(candidates);
      candidates &= candidates - 1;
      const double d = std::abs(double(values[a]) - avg);
      if (d > bestDistance)
      {
        bestDistance = d;
        best = a;
      }
    }
  }
  return best;
}

/// Adds the critical types of a full group's type word to the counts.
inline void CountCritical(std::uint64_t word, CriticalPointCounts& counts)
{
  const std::uint64_t lo = word & ByteOnes, hi = (word >> 1) & ByteOnes;
  counts.saddles += CountBytes(lo & hi);
  counts.minima += CountBytes(lo & ~hi);
  counts.maxima += CountBytes(hi & ~lo);
}

/**
 * The topology pass over coarse row r: classifies its (up to 4) fine rows as whole rows
 * (VertexClassifier::ClassifyRow, thesis §5.2.1), then decides every group by the six rules. A
 * full 2x2x2 group whose eight points are regular (most of them) takes the precomputed average;
 * the others go through SelectGroupVertex. Integer types offer the classified extrema as
 * global-extremum candidates; floating types offer every row's extreme values.
 */
template <typename T>
void TopologyRow(const LevelPass<T>& pass, const VertexClassifier<T>& classify, std::int64_t r,
  TopologyWorker<T>& w)
{
  const auto& fd = pass.fd;
  const std::int64_t nc = pass.nc;
  std::int64_t jk[4];
  const int m = pass.FineRows(r, jk);
  const T* rowValues[4];
  const CriticalType* rowType[4];
  for (int row = 0; row < m; ++row)
  {
    CriticalType* t = w.types.data() + row * fd[0];
    classify.ClassifyRow(jk[row] % fd[1], jk[row] / fd[1], t);
    rowType[row] = t;
    rowValues[row] = pass.FineRow(jk[row]);
    if constexpr (std::is_floating_point<T>::value)
    {
      if (pass.options.keepGlobalExtrema)
      {
        OfferRowExtrema(rowValues[row], fd[0], nc, jk[row] * fd[0], w.candidates);
      }
    }
  }
  T* out = pass.coarse.values.data() + r * pass.cd[0];
  std::uint8_t* sel = pass.selected ? pass.selected + r * pass.cd[0] : w.selection.data();
  // full groups: pairs of columns of four rows
  const std::int64_t full = m == 4 ? fd[0] / 2 : 0;
  if (full > 0)
  {
    AverageFullGroups(
      rowValues[0], rowValues[1], rowValues[2], rowValues[3], full, nc, w.average.data());
  }
  T values[8];
  CriticalType types[8];
  std::int64_t averaged = 0;
  const auto* t0 = reinterpret_cast<const std::uint8_t*>(rowType[0]);
  const auto* t1 = reinterpret_cast<const std::uint8_t*>(m == 4 ? rowType[1] : rowType[0]);
  const auto* t2 = reinterpret_cast<const std::uint8_t*>(m == 4 ? rowType[2] : rowType[0]);
  const auto* t3 = reinterpret_cast<const std::uint8_t*>(m == 4 ? rowType[3] : rowType[0]);
  for (std::int64_t ci = 0; ci < full; ++ci)
  {
    const std::int64_t i0 = 2 * ci;
    std::uint16_t pair[4];
    std::memcpy(&pair[0], t0 + i0, 2);
    std::memcpy(&pair[1], t1 + i0, 2);
    std::memcpy(&pair[2], t2 + i0, 2);
    std::memcpy(&pair[3], t3 + i0, 2);
    const std::uint64_t word = std::uint64_t(pair[0]) | (std::uint64_t(pair[1]) << 16) |
      (std::uint64_t(pair[2]) << 32) | (std::uint64_t(pair[3]) << 48);
    if (!word) // rule 2 without the search
    {
      out[ci] = w.average[std::size_t(ci)];
      sel[ci] = SelectedAverage;
      ++averaged;
      continue;
    }
    for (int row = 0; row < 4; ++row)
    {
      values[2 * row] = rowValues[row][i0 * nc];
      values[2 * row + 1] = rowValues[row][(i0 + 1) * nc];
    }
    int rule = 2;
    const int pick = FullGroupPick(values, word, rule);
    out[ci] = values[pick];
    sel[ci] = std::uint8_t(pick);
    ++w.stats.groupsByRule[std::size_t(rule)];
    CountCritical(word, w.stats.fineCounts);
    if constexpr (!std::is_floating_point<T>::value)
    {
      // the extrema are global-extremum candidates
      const std::uint64_t lo = word & ByteOnes, hi = (word >> 1) & ByteOnes;
      for (std::uint64_t e = lo ^ hi; e; e &= e - 1)
      {
        const int a = LowestByte(e);
        const std::int64_t p = i0 + (a & 1) + fd[0] * jk[a >> 1];
        if ((hi >> (8 * a)) & 1u)
        {
          w.candidates.OfferMax(values[a], p);
        }
        else
        {
          w.candidates.OfferMin(values[a], p);
        }
      }
    }
  }
  w.stats.groupsByRule[2] += averaged;
  // the other groups (smaller boundary groups, 2D and 1D grids)
  for (std::int64_t ci = full; ci < pass.cd[0]; ++ci)
  {
    const std::int64_t i0 = ci * pass.g[0], i1 = std::min(fd[0], i0 + pass.g[0]);
    int n = 0;
    for (int row = 0; row < m; ++row)
    {
      for (std::int64_t i = i0; i < i1; ++i)
      {
        values[n] = rowValues[row][i * nc];
        types[n] = rowType[row][i];
        if constexpr (!std::is_floating_point<T>::value)
        {
          if (types[n] == CriticalType::Maximum)
          {
            w.candidates.OfferMax(values[n], i + fd[0] * jk[row]);
          }
          else if (types[n] == CriticalType::Minimum)
          {
            w.candidates.OfferMin(values[n], i + fd[0] * jk[row]);
          }
        }
        ++n;
      }
    }
    int rule = 2;
    const int pick = SelectGroupVertex(values, types, n, &rule);
    out[ci] = pick < 0 ? FromAverage<T>(GroupAverage(values, n)) : values[pick];
    sel[ci] = pick < 0 ? SelectedAverage : std::uint8_t(pick);
    ++w.stats.groupsByRule[std::size_t(rule)];
    CountCritical(types, n, w.stats.fineCounts);
  }
}

/// The baselines over coarse row r: the group's first point (selection 0) or its average.
template <typename T>
void BaselineRow(const LevelPass<T>& pass, std::int64_t r)
{
  const auto& fd = pass.fd;
  const std::int64_t nc = pass.nc;
  const bool subsample = pass.options.method == DownsamplingMethod::Subsample;
  T* out = pass.coarse.values.data() + r * pass.cd[0];
  if (pass.selected)
  {
    std::fill_n(
      pass.selected + r * pass.cd[0], pass.cd[0], subsample ? std::uint8_t(0) : SelectedAverage);
  }
  std::int64_t jk[4];
  const int m = pass.FineRows(r, jk);
  const T* rowValues[4];
  for (int row = 0; row < m; ++row)
  {
    rowValues[row] = pass.FineRow(jk[row]);
  }
  if (subsample)
  {
    for (std::int64_t ci = 0; ci < pass.cd[0]; ++ci)
    {
      out[ci] = rowValues[0][ci * pass.g[0] * nc];
    }
    return;
  }
  const std::int64_t full = m == 4 ? fd[0] / 2 : 0;
  if (full > 0)
  {
    AverageFullGroups(rowValues[0], rowValues[1], rowValues[2], rowValues[3], full, nc, out);
  }
  T values[8];
  for (std::int64_t ci = full; ci < pass.cd[0]; ++ci)
  {
    const std::int64_t i0 = ci * pass.g[0], i1 = std::min(fd[0], i0 + pass.g[0]);
    int n = 0;
    for (int row = 0; row < m; ++row)
    {
      for (std::int64_t i = i0; i < i1; ++i)
      {
        values[n++ & 7] = rowValues[row][i * nc]; // n < 8: m <= 4 rows of <= 2 points
      }
    }
    out[ci] = FromAverage<T>(GroupAverage(values, n));
  }
}

/**
 * KeepGlobalExtrema (see the header): the groups of the level's global maximum and minimum
 * select them, both kept when in different groups, otherwise the one farther from the average.
 * Runs after the pass, on the one or two groups concerned.
 */
template <typename T>
void SelectGlobalExtrema(const LevelPass<T>& pass, std::int64_t argMax, std::int64_t argMin)
{
  for (const std::int64_t p : { argMax, argMin })
  {
    if (p < 0)
    {
      continue;
    }
    const std::int64_t i = p % pass.fd[0], j = (p / pass.fd[0]) % pass.fd[1],
                       k = p / (pass.fd[0] * pass.fd[1]);
    const std::int64_t c =
      i / pass.g[0] + pass.cd[0] * (j / pass.g[1] + pass.cd[1] * (k / pass.g[2]));
    std::int64_t ids[8];
    T values[8];
    const int n = pass.Group(c, ids);
    int hasMax = -1, hasMin = -1;
    for (int a = 0; a < n; ++a)
    {
      values[a] = pass.fine.Value(ids[a]);
      hasMax = ids[a] == argMax ? a : hasMax;
      hasMin = ids[a] == argMin ? a : hasMin;
    }
    int pick = std::max(hasMax, hasMin);
    if (hasMax >= 0 && hasMin >= 0)
    {
      const double avg = GroupAverage(values, n);
      pick = std::abs(double(values[hasMax]) - avg) >= std::abs(double(values[hasMin]) - avg)
        ? hasMax
        : hasMin;
    }
    pass.coarse.values[std::size_t(c)] = values[pick];
    if (pass.selected)
    {
      pass.selected[c] = std::uint8_t(pick);
    }
  }
}

/// The level's statistics from the workers' (regular points: the fine points not critical).
template <typename T>
DownsamplingLevelStatistics MergeWorkers(
  const std::vector<TopologyWorker<T>>& workers, std::int64_t finePoints)
{
  DownsamplingLevelStatistics stats;
  for (const auto& w : workers)
  {
    for (std::size_t r = 0; r < w.stats.groupsByRule.size(); ++r)
    {
      stats.groupsByRule[r] += w.stats.groupsByRule[r];
    }
    stats.fineCounts.Add(w.stats.fineCounts);
  }
  const auto& c = stats.fineCounts;
  stats.fineCounts.regular = finePoints - c.minima - c.maxima - c.saddles;
  return stats;
}

template <typename T>
Status DownsampleOneLevel(const ImageGrid<T>& fine, const DownsamplingOptions& options,
  ImageBuffer<T>& coarse, DownsamplingLevelStatistics& stats, ProgressVisitor* progress,
  std::vector<std::uint8_t>* selection)
{
  coarse.geometry = CoarserGeometry(fine.geometry);
  coarse.values.assign(std::size_t(coarse.geometry.NumberOfPoints()), T(0));
  if (selection)
  {
    selection->assign(coarse.values.size(), SelectedAverage);
  }
  const LevelPass<T> pass(fine, options, coarse, selection ? selection->data() : nullptr);
  stats = DownsamplingLevelStatistics();
  bool done = true;
  if (options.method == DownsamplingMethod::Topology)
  {
    const VertexClassifier<T> classify(fine, options.neighbourhood);
    std::vector<TopologyWorker<T>> workers(std::size_t(pass.threads), TopologyWorker<T>(pass));
    done = ParallelDynamic(
      pass.items, pass.threads, progress, [&](std::int64_t item, std::int64_t slot) {
        const std::int64_t r1 = std::min(pass.rows, (item + 1) * pass.rowsPerItem);
        for (std::int64_t r = item * pass.rowsPerItem; r < r1; ++r)
        {
          TopologyRow(pass, classify, r, workers[std::size_t(slot)]);
        }
      });
    if (done)
    {
      stats = MergeWorkers(workers, fine.geometry.NumberOfPoints());
      if (options.keepGlobalExtrema)
      {
        ExtremumCandidates<T> all;
        for (const auto& w : workers)
        {
          all.Merge(w.candidates);
        }
        SelectGlobalExtrema(pass, all.maxIndex, all.minIndex);
      }
    }
  }
  else
  {
    done =
      ParallelDynamic(pass.items, pass.threads, progress, [&](std::int64_t item, std::int64_t) {
        const std::int64_t r1 = std::min(pass.rows, (item + 1) * pass.rowsPerItem);
        for (std::int64_t r = item * pass.rowsPerItem; r < r1; ++r)
        {
          BaselineRow(pass, r);
        }
      });
  }
  if (!done)
  {
    coarse.values.clear();
    if (selection)
    {
      selection->clear();
    }
    return Status::Aborted();
  }
  return Status::Ok();
}

template <typename T>
Status DownsampleTyped(const ImageGrid<T>& input, const DownsamplingOptions& options,
  std::vector<ImageBuffer<T>>& levels, std::vector<DownsamplingLevelStatistics>* statistics,
  ProgressVisitor* progress, std::vector<std::vector<std::uint8_t>>* selections)
{
  levels.clear();
  if (statistics)
  {
    statistics->clear();
  }
  if (selections)
  {
    selections->clear();
  }
  Status st = input.Validate();
  if (!st.HasResult())
  {
    return st;
  }
  if (options.targetSize <= 0 && options.numberOfLevels < 1)
  {
    return Status::Error("the number of levels must be at least 1 (got " +
      std::to_string(options.numberOfLevels) + ")");
  }
  const int count = NumberOfLevelsFor(input.geometry, options);
  if (count == 0)
  {
    // nothing to downsample: one copy of the input
    ImageBuffer<T> copy;
    copy.geometry = input.geometry;
    const std::int64_t n = input.geometry.NumberOfPoints();
    copy.values.resize(std::size_t(n));
    for (std::int64_t p = 0; p < n; ++p)
    {
      copy.values[std::size_t(p)] = input.Value(p);
    }
    levels.push_back(std::move(copy));
    if (statistics)
    {
      statistics->emplace_back();
    }
    if (selections)
    {
      selections->emplace_back();
    }
    st.AddWarning(
      "nothing to downsample: the image has one point per axis or is at the target size");
    return st;
  }
  // memory of all levels, checked before allocating anything
  std::uint64_t bytes = 0;
  std::vector<double> work; // fine points per level, for progress weights
  ImageGeometry geometry = input.geometry;
  for (int l = 0; l < count; ++l)
  {
    work.push_back(double(geometry.NumberOfPoints()));
    geometry = CoarserGeometry(geometry);
    bytes += std::uint64_t(geometry.NumberOfPoints()) *
      (sizeof(T) + options.carriedBytesPerPoint + (selections ? 1 : 0));
  }
  if (bytes > options.memoryLimitBytes)
  {
    return Status::Error("the downsampled levels would need " + std::to_string(bytes >> 20) +
      " MiB, more than the limit of " + std::to_string(options.memoryLimitBytes >> 20) + " MiB");
  }
  double total = 0.0;
  for (double w : work)
  {
    total += w;
  }
  double begin = 0.0;
  levels.reserve(std::size_t(count));
  for (int l = 0; l < count; ++l)
  {
    const double end = begin + work[std::size_t(l)] / total;
    SubProgress sub(progress, begin, end);
    ImageBuffer<T> coarse;
    DownsamplingLevelStatistics stats;
    std::vector<std::uint8_t> selection;
    std::vector<std::uint8_t>* sel = selections ? &selection : nullptr;
    Status s = l == 0
      ? DownsampleOneLevel(input, options, coarse, stats, progress ? &sub : nullptr, sel)
      : DownsampleOneLevel(
          levels.back().View(), options, coarse, stats, progress ? &sub : nullptr, sel);
    if (!s.HasResult())
    {
      levels.clear();
      if (statistics)
      {
        statistics->clear();
      }
      if (selections)
      {
        selections->clear();
      }
      return s;
    }
    levels.push_back(std::move(coarse));
    if (statistics)
    {
      statistics->push_back(stats);
    }
    if (selections)
    {
      selections->push_back(std::move(selection));
    }
    begin = end;
  }
  return st;
}

} // namespace

template <typename T>
int SelectGroupVertex(const T* values, const CriticalType* types, int n, int* rule)
{
  int extrema = 0, saddles = 0, lastCritical = -1, lastExtremum = -1;
  for (int a = 0; a < n; ++a)
  {
    if (types[a] == CriticalType::Saddle)
    {
      ++saddles;
      lastCritical = a;
    }
    else if (types[a] != CriticalType::Regular)
    {
      ++extrema;
      lastCritical = a;
      lastExtremum = a;
    }
  }
  const int critical = extrema + saddles;
  auto decide = [rule](int r) {
    if (rule)
    {
      *rule = r;
    }
  };
  if (critical == 0) // rule 2
  {
    decide(2);
    return -1;
  }
  if (critical == 1) // rule 3
  {
    decide(3);
    return lastCritical;
  }
  if (extrema == 1) // rule 5 (saddles and exactly one extremum)
  {
    decide(5);
    return lastExtremum;
  }
  // rule 4 (saddles only) or 6 (two or more extrema): the farthest from the average
  const bool wantExtremum = extrema >= 2;
  decide(wantExtremum ? 6 : 4);
  const double avg = GroupAverage(values, n);
  int best = -1;
  double bestDistance = -1.0;
  for (int a = 0; a < n; ++a)
  {
    const bool candidate = wantExtremum
      ? (types[a] == CriticalType::Minimum || types[a] == CriticalType::Maximum)
      : types[a] == CriticalType::Saddle;
    if (!candidate)
    {
      continue;
    }
    const double distance = std::abs(double(values[a]) - avg);
    if (distance > bestDistance)
    {
      bestDistance = distance;
      best = a;
    }
  }
  return best;
}

template <typename T>
T SelectGroupValue(const T* values, const CriticalType* types, int n, int* rule)
{
  const int pick = SelectGroupVertex(values, types, n, rule);
  return pick < 0 ? FromAverage<T>(GroupAverage(values, n)) : values[pick];
}

template <typename T>
T GroupAverageAs(const T* values, int n)
{
  return FromAverage<T>(GroupAverage(values, n));
}

template <typename T>
void CarryPointArray(const ImageGeometry& fine, const T* fineTuples, int components,
  const std::uint8_t* selection, T* coarseTuples)
{
  const auto& fd = fine.dimensions;
  const ImageGeometry coarse = CoarserGeometry(fine);
  const auto& cd = coarse.dimensions;
  std::array<std::int64_t, 3> g{};
  for (int a = 0; a < 3; ++a)
  {
    g[a] = fd[a] > 1 ? 2 : 1;
  }
  const std::int64_t nc = components;
  ParallelFor(
    cd[1] * cd[2],
    [&](std::int64_t r0, std::int64_t r1) {
      T values[8];
      std::int64_t ids[8];
      for (std::int64_t r = r0; r < r1; ++r)
      {
        const std::int64_t cj = r % cd[1], ck = r / cd[1];
        const std::int64_t j0 = cj * g[1], j1 = std::min(fd[1], j0 + g[1]);
        const std::int64_t k0 = ck * g[2], k1 = std::min(fd[2], k0 + g[2]);
        for (std::int64_t ci = 0; ci < cd[0]; ++ci)
        {
          const std::int64_t c = ci + cd[0] * r;
          const std::int64_t i0 = ci * g[0], i1 = std::min(fd[0], i0 + g[0]);
          // the group's fine vertices in group order (x fastest, then y, then z)
          int n = 0;
          for (std::int64_t k = k0; k < k1; ++k)
          {
            for (std::int64_t j = j0; j < j1; ++j)
            {
              for (std::int64_t i = i0; i < i1; ++i)
              {
                ids[n++] = fine.Index(i, j, k);
              }
            }
          }
          T* out = coarseTuples + c * nc;
          const std::uint8_t s = selection[c];
          if (s != SelectedAverage)
          {
            const T* in = fineTuples + ids[std::min<int>(s, n - 1)] * nc;
            std::copy(in, in + nc, out);
            continue;
          }
          for (std::int64_t comp = 0; comp < nc; ++comp)
          {
            for (int a = 0; a < n; ++a)
            {
              values[a] = fineTuples[ids[a] * nc + comp];
            }
            out[comp] = GroupAverageAs(values, n);
          }
        }
      }
    },
    64);
}

ImageGeometry CoarserGeometry(const ImageGeometry& fine)
{
  ImageGeometry c = fine;
  for (int a = 0; a < 3; ++a)
  {
    if (fine.dimensions[a] > 1)
    {
      c.dimensions[a] = (fine.dimensions[a] + 1) / 2;
      c.origin[a] = fine.origin[a] + 0.5 * fine.spacing[a];
      c.spacing[a] = 2.0 * fine.spacing[a];
    }
  }
  return c;
}

int NumberOfLevelsFor(const ImageGeometry& geometry, const DownsamplingOptions& options)
{
  ImageGeometry g = geometry;
  int levels = 0;
  const int wanted = options.targetSize > 0 ? 30 : options.numberOfLevels;
  while (levels < wanted && g.Dimensionality() > 0)
  {
    if (options.targetSize > 0)
    {
      const auto& d = g.dimensions;
      if (std::max(d[0], std::max(d[1], d[2])) <= options.targetSize)
      {
        break;
      }
    }
    g = CoarserGeometry(g);
    ++levels;
  }
  return levels;
}

template <typename T>
Status Downsample(const ImageGrid<T>& input, const DownsamplingOptions& options,
  std::vector<ImageBuffer<T>>& levels, std::vector<DownsamplingLevelStatistics>* statistics,
  ProgressVisitor* progress, std::vector<std::vector<std::uint8_t>>* selections)
{
  return DownsampleTyped(input, options, levels, statistics, progress, selections);
}

#define GUM_INSTANTIATE(T)                                                                         \
  template T SelectGroupValue<T>(const T*, const CriticalType*, int, int*);                        \
  template Status Downsample<T>(const ImageGrid<T>&, const DownsamplingOptions&,                   \
    std::vector<ImageBuffer<T>>&, std::vector<DownsamplingLevelStatistics>*, ProgressVisitor*,     \
    std::vector<std::vector<std::uint8_t>>*);                                                      \
  template int SelectGroupVertex<T>(const T*, const CriticalType*, int, int*);                     \
  template T GroupAverageAs<T>(const T*, int);                                                     \
  template void CarryPointArray<T>(const ImageGeometry&, const T*, int, const std::uint8_t*, T*);
GUM_INSTANTIATE(std::int8_t)
GUM_INSTANTIATE(std::uint8_t)
GUM_INSTANTIATE(std::int16_t)
GUM_INSTANTIATE(std::uint16_t)
GUM_INSTANTIATE(std::int32_t)
GUM_INSTANTIATE(std::uint32_t)
GUM_INSTANTIATE(std::int64_t)
GUM_INSTANTIATE(std::uint64_t)
GUM_INSTANTIATE(float)
GUM_INSTANTIATE(double)
#undef GUM_INSTANTIATE

} // namespace gum
