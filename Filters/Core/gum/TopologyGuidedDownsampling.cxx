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

template <typename T>
Status DownsampleOneLevel(const ImageGrid<T>& fine, const DownsamplingOptions& options,
  ImageBuffer<T>& coarse, DownsamplingLevelStatistics& stats, ProgressVisitor* progress,
  std::vector<std::uint8_t>* selection)
{
  const auto& fd = fine.geometry.dimensions;
  coarse.geometry = CoarserGeometry(fine.geometry);
  const auto& cd = coarse.geometry.dimensions;
  coarse.values.assign(std::size_t(coarse.geometry.NumberOfPoints()), T(0));
  if (selection)
  {
    selection->assign(coarse.values.size(), SelectedAverage);
  }
  // where each coarse vertex's value came from (a scratch byte when not recorded)
  std::uint8_t scratch = 0;
  std::uint8_t* const selected = selection ? selection->data() : nullptr;
  const std::ptrdiff_t selectedStep = selection ? 1 : 0;
  const bool topology = options.method == DownsamplingMethod::Topology;
  // the global extrema of this level in the tie-break order (NaN skipped)
  std::int64_t argMax = -1, argMin = -1;
  if (topology && options.keepGlobalExtrema)
  {
    const std::int64_t n = fine.geometry.NumberOfPoints();
    T vMax = T(0), vMin = T(0);
    for (std::int64_t p = 0; p < n; ++p)
    {
      const T v = fine.Value(p);
      if (v != v)
      {
        continue;
      }
      if (argMax < 0 || !(v < vMax))
      {
        argMax = p;
        vMax = v;
      }
      if (argMin < 0 || v < vMin)
      {
        argMin = p;
        vMin = v;
      }
    }
  }
  const VertexClassifier<T> classify(fine, options.neighbourhood);
  // group extent per axis: 2 along axes with more than one point, 1 otherwise
  std::array<std::int64_t, 3> g{};
  for (int a = 0; a < 3; ++a)
  {
    g[a] = fd[a] > 1 ? 2 : 1;
  }
  const std::int64_t rows = cd[1] * cd[2];
  const std::int64_t rowsPerItem =
    std::max<std::int64_t>(1, 8192 / std::max<std::int64_t>(cd[0], 1));
  const std::int64_t items = (rows + rowsPerItem - 1) / rowsPerItem;
  const std::int64_t threads =
    options.numberOfThreads > 0 ? options.numberOfThreads : NumberOfThreads();
  std::vector<DownsamplingLevelStatistics> perThread(
    std::size_t(std::max<std::int64_t>(threads, 1)));
  const std::int64_t nc = fine.numberOfComponents;
  const T* base = fine.data + fine.component;
  // Topology: per coarse row, the (up to 4) fine rows it covers are classified as whole rows
  // (VertexClassifier::ClassifyRow), then every group reads its types from those rows
  const auto topologyItem = [&](std::int64_t item, std::int64_t slot) {
    DownsamplingLevelStatistics& st = perThread[std::size_t(slot)];
    std::vector<CriticalType> rowTypes(std::size_t(4 * fd[0]));
    std::int64_t typeCounts[4] = { 0, 0, 0, 0 };
    const std::int64_t maxI = argMax >= 0 ? argMax % fd[0] : -1;
    const std::int64_t maxJK = argMax >= 0 ? argMax / fd[0] : -1;
    const std::int64_t minI = argMin >= 0 ? argMin % fd[0] : -1;
    const std::int64_t minJK = argMin >= 0 ? argMin / fd[0] : -1;
    T values[8];
    CriticalType types[8];
    const std::int64_t r1 = std::min(rows, (item + 1) * rowsPerItem);
    for (std::int64_t r = item * rowsPerItem; r < r1; ++r)
    {
      const std::int64_t cj = r % cd[1];
      const std::int64_t ck = r / cd[1];
      T* out = coarse.values.data() + r * cd[0];
      std::uint8_t* sel = selected ? selected + r * cd[0] : &scratch;
      const std::int64_t j0 = cj * g[1], j1 = std::min(fd[1], j0 + g[1]);
      const std::int64_t k0 = ck * g[2], k1 = std::min(fd[2], k0 + g[2]);
      // the fine rows of this coarse row in group order (k outer, j inner)
      const T* rowValues[4];
      const CriticalType* rowType[4];
      int m = 0;
      int rowOfMax = -1, rowOfMin = -1;
      for (std::int64_t k = k0; k < k1; ++k)
      {
        for (std::int64_t j = j0; j < j1; ++j)
        {
          const std::int64_t jk = j + fd[1] * k;
          rowValues[m] = base + jk * fd[0] * nc;
          CriticalType* t = rowTypes.data() + m * fd[0];
          classify.ClassifyRow(j, k, t);
          for (std::int64_t i = 0; i < fd[0]; ++i)
          {
            ++typeCounts[int(t[i])];
          }
          rowType[m] = t;
          rowOfMax = jk == maxJK ? m : rowOfMax;
          rowOfMin = jk == minJK ? m : rowOfMin;
          ++m;
        }
      }
      const bool plainRow = m == 4 && rowOfMax < 0 && rowOfMin < 0;
      for (std::int64_t ci = 0; ci < cd[0]; ++ci, sel += selectedStep)
      {
        const std::int64_t i0 = ci * g[0], i1 = std::min(fd[0], i0 + g[0]);
        if (plainRow && i1 - i0 == 2)
        {
          // the common case: a full 2x2x2 group without the global extrema
          for (int row = 0; row < 4; ++row)
          {
            values[2 * row] = rowValues[row][i0 * nc];
            values[2 * row + 1] = rowValues[row][(i0 + 1) * nc];
            types[2 * row] = rowType[row][i0];
            types[2 * row + 1] = rowType[row][i0 + 1];
          }
          std::uint64_t anyCritical;
          static_assert(sizeof(types) == sizeof(anyCritical), "8 one-byte types");
          std::memcpy(&anyCritical, types, sizeof(anyCritical));
          if (!anyCritical) // rule 2 without the search
          {
            out[ci] = FromAverage<T>(GroupAverage(values, 8));
            *sel = SelectedAverage;
            ++st.groupsByRule[2];
            continue;
          }
          int rule = 2;
          const int pick = SelectGroupVertex(values, types, 8, &rule);
          out[ci] = pick < 0 ? FromAverage<T>(GroupAverage(values, 8)) : values[pick];
          *sel = pick < 0 ? SelectedAverage : std::uint8_t(pick);
          ++st.groupsByRule[std::size_t(rule)];
          continue;
        }
        int n = 0, hasMax = -1, hasMin = -1;
        for (int row = 0; row < m; ++row)
        {
          for (std::int64_t i = i0; i < i1; ++i)
          {
            values[n] = rowValues[row][i * nc];
            types[n] = rowType[row][i];
            hasMax = (row == rowOfMax && i == maxI) ? n : hasMax;
            hasMin = (row == rowOfMin && i == minI) ? n : hasMin;
            ++n;
          }
        }
        int rule = 2;
        int pick = SelectGroupVertex(values, types, n, &rule);
        ++st.groupsByRule[std::size_t(rule)];
        if (hasMax >= 0 && hasMin >= 0)
        {
          const double avg = GroupAverage(values, n);
          pick = std::abs(double(values[hasMax]) - avg) >= std::abs(double(values[hasMin]) - avg)
            ? hasMax
            : hasMin;
        }
        else if (hasMax >= 0 || hasMin >= 0)
        {
          pick = std::max(hasMax, hasMin);
        }
        out[ci] = pick < 0 ? FromAverage<T>(GroupAverage(values, n)) : values[pick];
        *sel = pick < 0 ? SelectedAverage : std::uint8_t(pick);
      }
    }
    st.fineCounts.regular += typeCounts[int(CriticalType::Regular)];
    st.fineCounts.minima += typeCounts[int(CriticalType::Minimum)];
    st.fineCounts.maxima += typeCounts[int(CriticalType::Maximum)];
    st.fineCounts.saddles += typeCounts[int(CriticalType::Saddle)];
  };
  const bool done = topology
    ? ParallelDynamic(items, threads, progress, topologyItem)
    : ParallelDynamic(items, threads, progress, [&](std::int64_t item, std::int64_t) {
        // the baselines: the group's first vertex (selection 0) or its average
        const bool subsample = options.method == DownsamplingMethod::Subsample;
        T values[8];
        const std::int64_t r1 = std::min(rows, (item + 1) * rowsPerItem);
        for (std::int64_t r = item * rowsPerItem; r < r1; ++r)
        {
          const std::int64_t cj = r % cd[1];
          const std::int64_t ck = r / cd[1];
          T* out = coarse.values.data() + r * cd[0];
          if (selected)
          {
            std::fill_n(selected + r * cd[0], cd[0], subsample ? std::uint8_t(0) : SelectedAverage);
          }
          const std::int64_t j0 = cj * g[1], j1 = std::min(fd[1], j0 + g[1]);
          const std::int64_t k0 = ck * g[2], k1 = std::min(fd[2], k0 + g[2]);
          for (std::int64_t ci = 0; ci < cd[0]; ++ci)
          {
            const std::int64_t i0 = ci * g[0], i1 = std::min(fd[0], i0 + g[0]);
            if (subsample)
            {
              out[ci] = fine.Value(fine.geometry.Index(i0, j0, k0));
              continue;
            }
            int n = 0;
            for (std::int64_t k = k0; k < k1; ++k)
            {
              for (std::int64_t j = j0; j < j1; ++j)
              {
                for (std::int64_t i = i0; i < i1; ++i)
                {
                  values[n++] = fine.Value(fine.geometry.Index(i, j, k));
                }
              }
            }
            out[ci] = FromAverage<T>(GroupAverage(values, n));
          }
        }
      });
  if (!done)
  {
    coarse.values.clear();
    if (selection)
    {
      selection->clear();
    }
    return Status::Aborted();
  }
  stats = DownsamplingLevelStatistics();
  for (const auto& s : perThread)
  {
    for (std::size_t r = 0; r < s.groupsByRule.size(); ++r)
    {
      stats.groupsByRule[r] += s.groupsByRule[r];
    }
    stats.fineCounts.Add(s.fineCounts);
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
