// SPDX-License-Identifier: BSD-3-Clause
// Adaptive volume textures (thesis §5.3): see AdaptiveVolumeTexture.h for the seven steps.
#include "gum/AdaptiveVolumeTexture.h"

#include "gum/Parallel.h"
#include "gum/TopologyGuidedDownsampling.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <type_traits>

namespace gum
{
namespace
{

/// A float grid (a level of the hierarchy), x fastest.
struct Grid3
{
  std::array<std::int64_t, 3> d{};
  std::vector<float> v;
  float At(std::int64_t i, std::int64_t j, std::int64_t k) const
  {
    return this->v[std::size_t(i + this->d[0] * (j + this->d[1] * k))];
  }
};

/// Maps a sub-range [begin, end] of the overall progress onto a visitor.
class SubProgress : public ProgressVisitor
{
public:
  SubProgress(ProgressVisitor* p, double b, double e) : P(p), B(b), E(e) {}
  bool Progress(double f) override
  {
    return !this->P || this->P->Progress(this->B + (this->E - this->B) * f);
  }

private:
  ProgressVisitor* P;
  double B, E;
};

/// One block's error: largest absolute difference, sum of squares, number of points.
struct BlockError
{
  double maxAbs = 0.0;
  double sumSq = 0.0;
  std::int64_t count = 0;
  double Rms() const { return this->count ? std::sqrt(this->sumSq / double(this->count)) : 0.0; }
};

/// (1, 2, 1) / 4 filter of `fine` onto every second point along `axis` (edges renormalised).
Grid3 FilterAxis(const Grid3& fine, int axis)
{
  Grid3 c;
  c.d = fine.d;
  c.d[std::size_t(axis)] = (fine.d[std::size_t(axis)] - 1) / 2 + 1;
  c.v.resize(std::size_t(c.d[0] * c.d[1] * c.d[2]));
  const std::int64_t nf = fine.d[std::size_t(axis)];
  const std::int64_t stride = axis == 0 ? 1 : axis == 1 ? fine.d[0] : fine.d[0] * fine.d[1];
  ParallelFor(
    c.d[2],
    [&](std::int64_t k0, std::int64_t k1) {
      for (std::int64_t k = k0; k < k1; ++k)
        for (std::int64_t j = 0; j < c.d[1]; ++j)
          for (std::int64_t i = 0; i < c.d[0]; ++i)
          {
            std::array<std::int64_t, 3> f{ { i, j, k } };
            const std::int64_t q = f[std::size_t(axis)] * 2;
            f[std::size_t(axis)] = q;
            const std::int64_t p = f[0] + fine.d[0] * (f[1] + fine.d[1] * f[2]);
            double sum = 2.0 * fine.v[std::size_t(p)], w = 2.0;
            if (q > 0)
            {
              sum += fine.v[std::size_t(p - stride)];
              w += 1.0;
            }
            if (q + 1 < nf)
            {
              sum += fine.v[std::size_t(p + stride)];
              w += 1.0;
            }
            c.v[std::size_t(i + c.d[0] * (j + c.d[1] * k))] = float(sum / w);
          }
    },
    1);
  return c;
}

Grid3 Subsample(const Grid3& fine)
{
  Grid3 c;
  for (int a = 0; a < 3; ++a)
  {
    c.d[std::size_t(a)] = (fine.d[std::size_t(a)] - 1) / 2 + 1;
  }
  c.v.resize(std::size_t(c.d[0] * c.d[1] * c.d[2]));
  for (std::int64_t k = 0; k < c.d[2]; ++k)
    for (std::int64_t j = 0; j < c.d[1]; ++j)
      for (std::int64_t i = 0; i < c.d[0]; ++i)
      {
        c.v[std::size_t(i + c.d[0] * (j + c.d[1] * k))] = fine.At(2 * i, 2 * j, 2 * k);
      }
  return c;
}

template <typename T>
class Builder
{
public:
  Builder(const ImageGrid<T>& in, const AdaptiveTextureOptions& o, AdaptiveTexture& out)
    : In(in), O(o), Out(out)
  {
  }
  Status Run(ProgressVisitor* progress);

private:
  const ImageGrid<T>& In;
  const AdaptiveTextureOptions& O;
  AdaptiveTexture& Out;
  int B = 0, K = 0, Threads = 1;
  std::array<std::int64_t, 3> N{}, P{};
  std::array<int, 3> NB{};
  std::vector<Grid3> Levels;
  std::vector<int> Level;
  std::vector<char> Empty;
  double EmptyValue = 0.0;
  bool Quantize = false; ///< texels rounded to T (8- and 16-bit integer T with nativeTexels)

  std::int64_t NumberOfBlocks() const { return std::int64_t(NB[0]) * NB[1] * NB[2]; }
  std::int64_t Id(std::int64_t bx, std::int64_t by, std::int64_t bz) const
  {
    return bx + NB[0] * (by + std::int64_t(NB[1]) * bz);
  }
  double Orig(std::int64_t x, std::int64_t y, std::int64_t z) const
  {
    return double(this->In.Value(this->In.geometry.Index(x, y, z)));
  }
  bool PointEmpty(double v) const
  {
    for (const auto& r : this->O.emptyRanges)
    {
      if (v >= r[0] && v <= r[1])
      {
        return true;
      }
    }
    return this->O.emptyPredicate && this->O.emptyPredicate(v);
  }
  bool HasEmptyCriterion() const { return !this->O.emptyRanges.empty() || this->O.emptyPredicate; }
  int Side(int level) const { return ((this->B - 1) >> level) + 1; }

  /// Blocks sharing level-0 point p: [lo, hi] per axis.
  void Sharers(const std::array<std::int64_t, 3>& p, std::int64_t lo[3], std::int64_t hi[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      const std::int64_t q = p[std::size_t(a)] / (this->B - 1);
      if (p[std::size_t(a)] % (this->B - 1) == 0)
      {
        lo[a] = std::max<std::int64_t>(q - 1, 0);
        hi[a] = std::min<std::int64_t>(q, this->NB[std::size_t(a)] - 1);
      }
      else
      {
        lo[a] = hi[a] = q;
      }
    }
  }
  bool TouchesEmpty(const std::array<std::int64_t, 3>& p) const
  {
    std::int64_t lo[3], hi[3];
    this->Sharers(p, lo, hi);
    for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
          if (this->Empty[std::size_t(this->Id(x, y, z))])
          {
            return true;
          }
    return false;
  }

  /// Step 5: the value every block sharing level-0 point p stores there — the function of the
  /// coarsest sharer on the face / edge / corner through p (emptyValue next to an empty block).
  double Canonical(const std::array<std::int64_t, 3>& p) const
  {
    std::int64_t lo[3], hi[3];
    this->Sharers(p, lo, hi);
    int L = 0;
    for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
        {
          const std::int64_t id = this->Id(x, y, z);
          if (this->Empty[std::size_t(id)])
          {
            return this->EmptyValue;
          }
          L = std::max(L, this->Level[std::size_t(id)]);
        }
    const std::int64_t step = std::int64_t(1) << L;
    std::int64_t g0[3], rem[3];
    bool onGrid = true;
    for (int a = 0; a < 3; ++a)
    {
      rem[a] = p[std::size_t(a)] % step;
      g0[a] = p[std::size_t(a)] - rem[a];
      onGrid = onGrid && rem[a] == 0;
    }
    if (onGrid)
    {
      return this->Levels[std::size_t(L)].At(p[0] / step, p[1] / step, p[2] / step);
    }
    // multilinear interpolation on the coarsest sharer's grid along the axes p is between
    // grid points; corners on a block face / edge resolve through their own sharers
    double sum = 0.0;
    for (int c = 0; c < 8; ++c)
    {
      double w = 1.0;
      std::array<std::int64_t, 3> q{};
      bool skip = false;
      for (int a = 0; a < 3; ++a)
      {
        const int bit = (c >> a) & 1;
        if (rem[a] == 0)
        {
          skip = skip || bit;
          q[std::size_t(a)] = g0[a];
          continue;
        }
        const double t = double(rem[a]) / double(step);
        w *= bit ? t : 1.0 - t;
        q[std::size_t(a)] = g0[a] + bit * step;
      }
      if (!skip)
      {
        sum += w * this->Canonical(q);
      }
    }
    return sum;
  }

  /// Texels of block id at `level`: constrained (step 5) or straight from the level source.
  void Texels(std::int64_t id, int level, bool constrained, std::vector<float>& tex) const
  {
    const int s = this->Side(level);
    tex.resize(std::size_t(s) * s * s);
    const std::int64_t bx = id % NB[0], by = (id / NB[0]) % NB[1],
                       bz = id / (std::int64_t(NB[0]) * NB[1]);
    const std::array<std::int64_t, 3> o{ { bx * (B - 1), by * (B - 1), bz * (B - 1) } };
    const Grid3& g = this->Levels[std::size_t(level)];
    for (int c = 0; c < s; ++c)
      for (int b = 0; b < s; ++b)
        for (int a = 0; a < s; ++a)
        {
          const std::size_t t = std::size_t(a + s * (b + s * c));
          if (constrained)
          {
            tex[t] = float(this->Canonical({ { o[0] + (std::int64_t(a) << level),
              o[1] + (std::int64_t(b) << level), o[2] + (std::int64_t(c) << level) } }));
          }
          else
          {
            tex[t] = g.At((o[0] >> level) + a, (o[1] >> level) + b, (o[2] >> level) + c);
          }
        }
  }

  /// Error of the trilinear reconstruction from `tex` over the block's points (points of empty
  /// blocks excluded); `lookup` measures AdaptiveLookup on the finished texture instead.
  BlockError Error(std::int64_t id, int level, const std::vector<float>* tex) const
  {
    BlockError e;
    const int s = this->Side(level);
    const std::int64_t bx = id % NB[0], by = (id / NB[0]) % NB[1],
                       bz = id / (std::int64_t(NB[0]) * NB[1]);
    const std::int64_t o[3] = { bx * (B - 1), by * (B - 1), bz * (B - 1) };
    const double inv = 1.0 / double(std::int64_t(1) << level);
    const std::int64_t e0 = std::min(o[0] + B - 1, N[0] - 1), e1 = std::min(o[1] + B - 1, N[1] - 1),
                       e2 = std::min(o[2] + B - 1, N[2] - 1);
    for (std::int64_t z = o[2]; z <= e2; ++z)
      for (std::int64_t y = o[1]; y <= e1; ++y)
        for (std::int64_t x = o[0]; x <= e0; ++x)
        {
          const bool boundary = x == o[0] || x == o[0] + B - 1 || y == o[1] || y == o[1] + B - 1 ||
            z == o[2] || z == o[2] + B - 1;
          if (boundary && this->TouchesEmpty({ { x, y, z } }))
          {
            continue;
          }
          double r;
          if (tex)
          {
            const double u[3] = { double(x - o[0]) * inv, double(y - o[1]) * inv,
              double(z - o[2]) * inv };
            int i[3];
            double f[3];
            for (int a = 0; a < 3; ++a)
            {
              i[a] = std::min(int(u[a]), s - 2);
              f[a] = u[a] - i[a];
            }
            auto tx = [&](int da, int db, int dc) {
              return double((*tex)[std::size_t((i[0] + da) + s * ((i[1] + db) + s * (i[2] + dc)))]);
            };
            const double c00 = tx(0, 0, 0) * (1 - f[0]) + tx(1, 0, 0) * f[0];
            const double c10 = tx(0, 1, 0) * (1 - f[0]) + tx(1, 1, 0) * f[0];
            const double c01 = tx(0, 0, 1) * (1 - f[0]) + tx(1, 0, 1) * f[0];
            const double c11 = tx(0, 1, 1) * (1 - f[0]) + tx(1, 1, 1) * f[0];
            const double c0 = c00 * (1 - f[1]) + c10 * f[1];
            const double c1 = c01 * (1 - f[1]) + c11 * f[1];
            r = c0 * (1 - f[2]) + c1 * f[2];
          }
          else
          {
            const auto str = this->Out.TextureCoordinate(double(x), double(y), double(z));
            r = double(AdaptiveLookup(this->Out, str));
          }
          const double d = std::abs(r - this->Orig(x, y, z));
          e.maxAbs = std::max(e.maxAbs, d);
          e.sumSq += d * d;
          ++e.count;
        }
    return e;
  }

  bool Within(const BlockError& e) const
  {
    return this->O.norm == AdaptiveNorm::L2 ? e.Rms() <= this->O.errorBound
                                            : e.maxAbs <= this->O.errorBound;
  }

  /// Step 5's repair: a block over the bound refines its coarsest constraining neighbours, or
  /// itself when none is coarser. Returns the blocks whose level changed.
  std::set<std::int64_t> Refine(const std::vector<std::int64_t>& violators, bool& stuck)
  {
    std::vector<int> next = this->Level;
    std::set<std::int64_t> changed;
    for (std::int64_t id : violators)
    {
      int coarsest = this->Level[std::size_t(id)];
      std::vector<std::int64_t> at;
      this->ForNeighbours(id, [&](std::int64_t n) {
        if (n == id || this->Empty[std::size_t(n)])
        {
          return;
        }
        const int l = this->Level[std::size_t(n)];
        if (l > coarsest)
        {
          coarsest = l;
          at.assign(1, n);
        }
        else if (l == coarsest && l > this->Level[std::size_t(id)])
        {
          at.push_back(n);
        }
      });
      if (at.empty())
      {
        if (this->Level[std::size_t(id)] == 0)
        {
          stuck = true;
          continue;
        }
        at.push_back(id);
        coarsest = this->Level[std::size_t(id)];
      }
      for (std::int64_t n : at)
      {
        next[std::size_t(n)] = std::min(next[std::size_t(n)], coarsest - 1);
        changed.insert(n);
      }
    }
    this->Level = next;
    return changed;
  }

  /// Calls f(n) for block id and its (up to) 26 neighbours.
  template <typename F>
  void ForNeighbours(std::int64_t id, F&& f) const
  {
    const std::int64_t bx = id % NB[0], by = (id / NB[0]) % NB[1],
                       bz = id / (std::int64_t(NB[0]) * NB[1]);
    for (std::int64_t z = std::max<std::int64_t>(bz - 1, 0);
         z <= std::min<std::int64_t>(bz + 1, NB[2] - 1); ++z)
      for (std::int64_t y = std::max<std::int64_t>(by - 1, 0);
           y <= std::min<std::int64_t>(by + 1, NB[1] - 1); ++y)
        for (std::int64_t x = std::max<std::int64_t>(bx - 1, 0);
             x <= std::min<std::int64_t>(bx + 1, NB[0] - 1); ++x)
        {
          f(this->Id(x, y, z));
        }
  }

  /// Changed blocks and their 26 neighbours (non-empty).
  std::vector<std::int64_t> Around(const std::set<std::int64_t>& changed) const
  {
    std::set<std::int64_t> s;
    for (std::int64_t id : changed)
    {
      this->ForNeighbours(id, [&](std::int64_t n) {
        if (!this->Empty[std::size_t(n)])
        {
          s.insert(n);
        }
      });
    }
    return { s.begin(), s.end() };
  }

  /// Blocks over the bound among `blocks` (constrained texels, or the lookup when `lookup`).
  bool Violators(const std::vector<std::int64_t>& blocks, bool lookup, ProgressVisitor* progress,
    std::vector<std::int64_t>& out) const
  {
    std::vector<char> over(blocks.size(), 0);
    std::vector<std::vector<float>> scratch(std::size_t(this->Threads));
    const bool ok = ParallelDynamic(std::int64_t(blocks.size()), this->Threads, progress,
      [&](std::int64_t item, std::int64_t slot) {
        const std::int64_t id = blocks[std::size_t(item)];
        const int l = this->Level[std::size_t(id)];
        std::vector<float>& tex = scratch[std::size_t(slot)];
        if (!lookup)
        {
          this->Texels(id, l, true, tex);
        }
        over[std::size_t(item)] = this->Within(this->Error(id, l, lookup ? nullptr : &tex)) ? 0 : 1;
      });
    out.clear();
    for (std::size_t i = 0; i < blocks.size(); ++i)
    {
      if (over[i])
      {
        out.push_back(blocks[i]);
      }
    }
    return ok;
  }

  Status BuildLevels(ProgressVisitor* progress);
  void Pack();
  void Statistics();
};

template <typename T>
Status Builder<T>::BuildLevels(ProgressVisitor* progress)
{
  Grid3 pad;
  pad.d = P;
  pad.v.resize(std::size_t(P[0] * P[1] * P[2]));
  ParallelFor(
    P[2],
    [&](std::int64_t k0, std::int64_t k1) {
      for (std::int64_t k = k0; k < k1; ++k)
        for (std::int64_t j = 0; j < P[1]; ++j)
          for (std::int64_t i = 0; i < P[0]; ++i)
          {
            pad.v[std::size_t(i + P[0] * (j + P[1] * k))] = float(
              this->Orig(std::min(i, N[0] - 1), std::min(j, N[1] - 1), std::min(k, N[2] - 1)));
          }
    },
    1);
  this->Levels.clear();
  this->Levels.push_back(std::move(pad));
  if (this->O.levelSource == AdaptiveLevelSource::TopologyGuided)
  {
    const Grid3& g0 = this->Levels[0];
    ImageGrid<float> view;
    view.geometry.dimensions = g0.d;
    view.data = g0.v.data();
    view.numberOfTuples = std::int64_t(g0.v.size());
    DownsamplingOptions d;
    d.method = DownsamplingMethod::Topology;
    d.numberOfLevels = this->K;
    d.numberOfThreads = this->O.numberOfThreads;
    d.memoryLimitBytes = this->O.memoryLimitBytes;
    std::vector<ImageBuffer<float>> levels;
    Status s = Downsample(view, d, levels, nullptr, progress);
    if (!s.HasResult())
    {
      return s;
    }
    for (auto& l : levels)
    {
      Grid3 g;
      g.d = l.geometry.dimensions;
      g.v = std::move(l.values);
      const Grid3& f = this->Levels.back();
      for (int a = 0; a < 3; ++a)
      {
        if (g.d[std::size_t(a)] != (f.d[std::size_t(a)] - 1) / 2 + 1)
        {
          return Status::Error("topology-guided levels do not match the block hierarchy");
        }
      }
      this->Levels.push_back(std::move(g));
    }
    return Status::Ok();
  }
  for (int l = 1; l <= this->K; ++l)
  {
    const Grid3& f = this->Levels.back();
    Grid3 c = this->O.levelSource == AdaptiveLevelSource::Subsample
      ? Subsample(f)
      : FilterAxis(FilterAxis(FilterAxis(f, 0), 1), 2);
    this->Levels.push_back(std::move(c));
    if (progress && !progress->Progress(double(l) / this->K))
    {
      return Status::Aborted();
    }
  }
  return Status::Ok();
}

template <typename T>
void Builder<T>::Pack()
{
  // step 6: sizes, largest first; the shared empty block last (2^3 texels)
  struct Item
  {
    int size;
    std::int64_t id; // block, or -1 for the shared empty block
  };
  std::vector<Item> items;
  bool anyEmpty = false;
  for (std::int64_t id = 0; id < this->NumberOfBlocks(); ++id)
  {
    if (this->Empty[std::size_t(id)])
    {
      anyEmpty = true;
      if (!this->O.shareEmptyBlock)
      {
        items.push_back({ 2, id });
      }
    }
    else
    {
      items.push_back({ this->Side(this->Level[std::size_t(id)]), id });
    }
  }
  if (anyEmpty && this->O.shareEmptyBlock)
  {
    items.push_back({ 2, -1 });
  }
  std::stable_sort(
    items.begin(), items.end(), [](const Item& a, const Item& b) { return a.size > b.size; });
  double volume = 0.0;
  for (const Item& it : items)
  {
    volume += double(it.size) * it.size * it.size;
  }
  const std::int64_t smax = items.empty() ? 2 : items.front().size;
  const std::int64_t side =
    std::max<std::int64_t>(smax, std::int64_t(std::ceil(std::cbrt(volume))));
  struct Box
  {
    std::int64_t x, y, z, w, h, d;
  };
  const std::int64_t inf = std::int64_t(1) << 40;
  std::vector<Box> free{ { 0, 0, 0, side, side, inf } };
  std::vector<std::array<std::int64_t, 3>> origin(items.size());
  std::size_t next = 0;
  while (next < items.size())
  {
    const std::int64_t s = items[next].size;
    std::size_t count = 0;
    while (next + count < items.size() && items[next + count].size == s)
    {
      ++count;
    }
    // grid placements of equal blocks into free boxes, lowest first
    while (count > 0)
    {
      std::size_t best = free.size();
      for (std::size_t b = 0; b < free.size(); ++b)
      {
        const Box& f = free[b];
        if (f.w < s || f.h < s || f.d < s)
        {
          continue;
        }
        if (best == free.size() || f.z < free[best].z ||
          (f.z == free[best].z &&
            double(f.w) * f.h * std::min(f.d, inf / 2) <
              double(free[best].w) * free[best].h * std::min(free[best].d, inf / 2)))
        {
          best = b;
        }
      }
      const Box f = free[best];
      free.erase(free.begin() + std::ptrdiff_t(best));
      const std::int64_t kx = f.w / s, ky = f.h / s, kz = f.d / s;
      const std::int64_t per = kx * ky;
      std::int64_t placed = 0, layers = 1;
      std::vector<Box> rest;
      if (std::int64_t(count) >= per)
      {
        layers = std::min<std::int64_t>(kz, std::int64_t(count) / per);
        placed = layers * per;
        rest.push_back({ f.x + kx * s, f.y, f.z, f.w - kx * s, f.h, layers * s });
        rest.push_back({ f.x, f.y + ky * s, f.z, kx * s, f.h - ky * s, layers * s });
      }
      else
      {
        const std::int64_t rows = std::int64_t(count) / kx, rem = std::int64_t(count) % kx;
        placed = std::int64_t(count);
        const std::int64_t usedRows = rows + (rem > 0 ? 1 : 0);
        rest.push_back({ f.x + kx * s, f.y, f.z, f.w - kx * s, f.h, s });
        if (rem > 0)
        {
          rest.push_back({ f.x + rem * s, f.y + rows * s, f.z, (kx - rem) * s, s, s });
        }
        rest.push_back({ f.x, f.y + usedRows * s, f.z, kx * s, f.h - usedRows * s, s });
      }
      rest.push_back({ f.x, f.y, f.z + layers * s, f.w, f.h, f.d - layers * s });
      for (const Box& r : rest)
      {
        if (r.w > 0 && r.h > 0 && r.d > 0)
        {
          free.push_back(r);
        }
      }
      for (std::int64_t q = 0; q < placed; ++q)
      {
        const std::int64_t qx = q % kx, qy = (q / kx) % ky, qz = q / per;
        origin[next] = { { f.x + qx * s, f.y + qy * s, f.z + qz * s } };
        ++next;
      }
      count -= std::size_t(placed);
    }
  }
  std::array<std::int64_t, 3> dims{ { 1, 1, 1 } };
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      dims[std::size_t(a)] =
        std::max(dims[std::size_t(a)], origin[i][std::size_t(a)] + items[i].size);
    }
  }
  AdaptiveTexture& t = this->Out;
  for (int a = 0; a < 3; ++a)
  {
    t.packedDimensions[std::size_t(a)] = int(dims[std::size_t(a)]);
  }
  t.packed.assign(std::size_t(dims[0] * dims[1] * dims[2]), float(this->EmptyValue));
  t.index.assign(std::size_t(this->NumberOfBlocks()) * 4, 0.0f);
  t.packedOrigins.assign(std::size_t(this->NumberOfBlocks()), { { 0, 0, 0 } });
  t.levels.assign(std::size_t(this->NumberOfBlocks()), -1);
  std::array<std::int64_t, 3> emptyOrigin{ { 0, 0, 0 } };
  std::vector<std::vector<float>> texels(items.size());
  ParallelFor(
    std::int64_t(items.size()),
    [&](std::int64_t b0, std::int64_t b1) {
      for (std::int64_t i = b0; i < b1; ++i)
      {
        const Item& it = items[std::size_t(i)];
        if (it.id >= 0 && !this->Empty[std::size_t(it.id)])
        {
          this->Texels(it.id, this->Level[std::size_t(it.id)], true, texels[std::size_t(i)]);
        }
        else
        {
          texels[std::size_t(i)].assign(8, float(this->EmptyValue));
        }
      }
    },
    1);
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    const Item& it = items[i];
    const std::int64_t s = it.size;
    const auto& o = origin[i];
    for (std::int64_t c = 0; c < s; ++c)
      for (std::int64_t b = 0; b < s; ++b)
        for (std::int64_t a = 0; a < s; ++a)
        {
          t.packed[std::size_t((o[0] + a) + dims[0] * ((o[1] + b) + dims[1] * (o[2] + c)))] =
            texels[i][std::size_t(a + s * (b + s * c))];
        }
    if (it.id < 0)
    {
      emptyOrigin = o;
    }
    else
    {
      const int level = this->Empty[std::size_t(it.id)] ? this->K : this->Level[std::size_t(it.id)];
      float* e = &t.index[std::size_t(it.id) * 4];
      for (int a = 0; a < 3; ++a)
      {
        e[a] = float(o[std::size_t(a)]) / float(dims[std::size_t(a)]);
        t.packedOrigins[std::size_t(it.id)][std::size_t(a)] = int(o[std::size_t(a)]);
      }
      e[3] = std::ldexp(1.0f, -level);
      t.levels[std::size_t(it.id)] = this->Empty[std::size_t(it.id)] ? -1 : level;
    }
  }
  for (std::int64_t id = 0; id < this->NumberOfBlocks(); ++id)
  {
    if (this->Empty[std::size_t(id)] && this->O.shareEmptyBlock)
    {
      float* e = &t.index[std::size_t(id) * 4];
      for (int a = 0; a < 3; ++a)
      {
        e[a] = float(emptyOrigin[std::size_t(a)]) / float(dims[std::size_t(a)]);
        t.packedOrigins[std::size_t(id)][std::size_t(a)] = int(emptyOrigin[std::size_t(a)]);
      }
      e[3] = std::ldexp(1.0f, -this->K);
    }
  }
  if (this->Quantize)
  {
    const double lo = double(std::numeric_limits<T>::lowest()),
                 hi = double(std::numeric_limits<T>::max());
    for (float& x : t.packed)
    {
      x = float(std::min(std::max(std::round(double(x)), lo), hi));
    }
  }
  t.bytesPerTexel = this->Quantize ? int(sizeof(T)) : int(sizeof(float));
  t.packedBytes = std::uint64_t(t.packed.size()) * std::uint64_t(t.bytesPerTexel);
  t.indexBytes = std::uint64_t(this->NumberOfBlocks()) * 4 * sizeof(float);
}

template <typename T>
void Builder<T>::Statistics()
{
  AdaptiveTexture& t = this->Out;
  double maxAbs = 0.0, sumSq = 0.0, maxRms = 0.0, emptyErr = 0.0;
  std::int64_t count = 0;
  for (std::int64_t id = 0; id < this->NumberOfBlocks(); ++id)
  {
    if (this->Empty[std::size_t(id)])
    {
      continue;
    }
    const BlockError e = this->Error(id, this->Level[std::size_t(id)], nullptr);
    maxAbs = std::max(maxAbs, e.maxAbs);
    maxRms = std::max(maxRms, e.Rms());
  }
  // global RMS over every point outside empty blocks (each point once)
  for (std::int64_t z = 0; z < N[2]; ++z)
    for (std::int64_t y = 0; y < N[1]; ++y)
      for (std::int64_t x = 0; x < N[0]; ++x)
      {
        const double v = this->Orig(x, y, z);
        if (this->TouchesEmpty({ { x, y, z } }))
        {
          emptyErr = std::max(emptyErr, std::abs(v - this->EmptyValue));
          continue;
        }
        const double d =
          double(AdaptiveLookup(t, t.TextureCoordinate(double(x), double(y), double(z)))) - v;
        sumSq += d * d;
        ++count;
      }
  t.maxError = maxAbs;
  t.maxBlockRms = maxRms;
  t.rmsError = count ? std::sqrt(sumSq / double(count)) : 0.0;
  t.emptyError = emptyErr;
  t.emptyBlocks = 0;
  t.blocksPerLevel.assign(std::size_t(this->K + 1), 0);
  for (std::int64_t id = 0; id < this->NumberOfBlocks(); ++id)
  {
    if (this->Empty[std::size_t(id)])
    {
      ++t.emptyBlocks;
    }
    else
    {
      ++t.blocksPerLevel[std::size_t(this->Level[std::size_t(id)])];
    }
  }
}

template <typename T>
Status Builder<T>::Run(ProgressVisitor* progress)
{
  Status st = this->In.Validate();
  if (!st.HasResult())
  {
    return st;
  }
  const auto& dims = this->In.geometry.dimensions;
  for (int a = 0; a < 3; ++a)
  {
    if (dims[std::size_t(a)] < 2)
    {
      return Status::Error("an adaptive volume texture needs at least 2 points along every axis "
                           "(the volume is " +
        std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) +
        "; a 1-voxel-thick volume has no trilinear cells)");
    }
  }
  this->B = this->O.blockSize;
  const int b1 = this->B - 1;
  if (b1 < 2 || b1 > 128 || (b1 & (b1 - 1)) != 0)
  {
    return Status::Error("block size " + std::to_string(this->B) +
      " is not 2^k + 1 in [3, 129] (points per block edge, replicated face included: 3, 5, 9, "
      "17, 33, 65 or 129)");
  }
  const std::int64_t longest = std::max({ dims[0], dims[1], dims[2] }) - 1;
  std::int64_t pow2 = 2;
  while (pow2 < longest)
  {
    pow2 *= 2;
  }
  if (b1 > pow2)
  {
    return Status::Error("block size " + std::to_string(this->B) +
      " is larger than the volume needs (" + std::to_string(longest + 1) +
      " points along its longest axis: at most " + std::to_string(pow2 + 1) + ")");
  }
  if (!(this->O.errorBound >= 0.0) || !std::isfinite(this->O.errorBound))
  {
    return Status::Error("the error bound must be a finite number >= 0");
  }
  for (const auto& r : this->O.emptyRanges)
  {
    if (!(r[0] <= r[1]))
    {
      return Status::Error("an empty range [lo, hi] needs lo <= hi");
    }
  }
  // NaN / infinite values
  const std::int64_t n = this->In.geometry.NumberOfPoints();
  std::int64_t bad = 0, firstBad = -1;
  for (std::int64_t p = 0; p < n; ++p)
  {
    if (!std::isfinite(double(this->In.Value(p))))
    {
      if (firstBad < 0)
      {
        firstBad = p;
      }
      ++bad;
    }
  }
  if (bad)
  {
    return Status::Error(std::to_string(bad) + " of " + std::to_string(n) +
      " values are NaN or infinite (the first at point " + std::to_string(firstBad) +
      "); replace them before building an adaptive texture");
  }
  while ((1 << this->K) < b1)
  {
    ++this->K;
  }
  this->N = dims;
  double padded = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    this->NB[std::size_t(a)] = int((dims[std::size_t(a)] - 1 + b1 - 1) / b1);
    this->P[std::size_t(a)] = std::int64_t(this->NB[std::size_t(a)]) * b1 + 1;
    padded *= double(this->P[std::size_t(a)]);
  }
  if (padded * 4.0 * 2.5 > double(this->O.memoryLimitBytes))
  {
    return Status::Error("the adaptive texture of a " + std::to_string(dims[0]) + "x" +
      std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + " volume needs about " +
      std::to_string(std::uint64_t(padded * 10.0) >> 20) + " MiB, over the memory limit");
  }
  this->Quantize = this->O.nativeTexels && std::is_integral<T>::value && sizeof(T) <= 2;
  this->Threads = this->O.numberOfThreads > 0 ? this->O.numberOfThreads : int(NumberOfThreads());
  this->EmptyValue = !std::isnan(this->O.emptyValue)
    ? this->O.emptyValue
    : (this->O.emptyRanges.empty() ? 0.0 : this->O.emptyRanges.front()[0]);
  if (this->Quantize)
  {
    this->EmptyValue =
      std::min(std::max(std::round(this->EmptyValue), double(std::numeric_limits<T>::lowest())),
        double(std::numeric_limits<T>::max()));
  }

  AdaptiveTexture& t = this->Out;
  t = AdaptiveTexture();
  t.blockSize = this->B;
  t.inputDimensions = dims;
  t.indexDimensions = this->NB;
  t.emptyValue = this->EmptyValue;
  t.errorBound = this->O.errorBound;
  t.norm = this->O.norm;
  t.fullBytes = std::uint64_t(n) * sizeof(T);

  // step 1: levels
  {
    SubProgress sp(progress, 0.0, 0.15);
    st = this->BuildLevels(&sp);
    if (!st.HasResult())
    {
      t = AdaptiveTexture();
      return st;
    }
  }
  // step 2 + 3: blocks, empty ones, unconstrained level choice
  const std::int64_t nb = this->NumberOfBlocks();
  this->Level.assign(std::size_t(nb), 0);
  this->Empty.assign(std::size_t(nb), 0);
  std::vector<std::vector<float>> scratch(std::size_t(this->Threads));
  {
    SubProgress sp(progress, 0.15, 0.6);
    const bool criterion = this->HasEmptyCriterion();
    if (criterion)
    {
      ParallelFor(
        nb,
        [&](std::int64_t b0, std::int64_t b1end) {
          for (std::int64_t id = b0; id < b1end; ++id)
          {
            const std::int64_t bx = id % NB[0], by = (id / NB[0]) % NB[1],
                               bz = id / (std::int64_t(NB[0]) * NB[1]);
            bool empty = true;
            for (std::int64_t z = bz * b1; empty && z <= std::min(bz * b1 + b1, N[2] - 1); ++z)
              for (std::int64_t y = by * b1; empty && y <= std::min(by * b1 + b1, N[1] - 1); ++y)
                for (std::int64_t x = bx * b1; empty && x <= std::min(bx * b1 + b1, N[0] - 1); ++x)
                {
                  empty = this->PointEmpty(this->Orig(x, y, z));
                }
            this->Empty[std::size_t(id)] = empty ? 1 : 0;
          }
        },
        1);
    }
    // the coarsest level within the bound, measured without the constraints of step 5
    const bool ok =
      ParallelDynamic(nb, this->Threads, &sp, [&](std::int64_t id, std::int64_t slot) {
        if (this->Empty[std::size_t(id)])
        {
          return;
        }
        std::vector<float>& tex = scratch[std::size_t(slot)];
        for (int l = this->K; l >= 1; --l)
        {
          this->Texels(id, l, false, tex);
          if (this->Within(this->Error(id, l, &tex)))
          {
            this->Level[std::size_t(id)] = l;
            return;
          }
        }
        this->Level[std::size_t(id)] = 0;
      });
    if (!ok)
    {
      t = AdaptiveTexture();
      return Status::Aborted();
    }
  }
  // step 5 (consistent faces, re-measured and repaired), steps 6 + 7, then the lookup check
  std::vector<std::int64_t> dirty;
  for (std::int64_t id = 0; id < nb; ++id)
  {
    if (!this->Empty[std::size_t(id)])
    {
      dirty.push_back(id);
    }
  }
  bool stuck = false;
  const int maxRounds = 8;
  bool settled = false;
  for (int round = 0; round < maxRounds && !settled; ++round)
  {
    std::vector<std::int64_t> over;
    while (!dirty.empty())
    {
      ++t.refinementPasses;
      SubProgress sp(progress, 0.6, 0.8);
      if (!this->Violators(dirty, false, &sp, over))
      {
        t = AdaptiveTexture();
        return Status::Aborted();
      }
      if (over.empty())
      {
        break;
      }
      dirty = this->Around(this->Refine(over, stuck));
    }
    this->Pack();
    ++t.verificationRounds;
    std::vector<std::int64_t> all;
    for (std::int64_t id = 0; id < nb; ++id)
    {
      if (!this->Empty[std::size_t(id)])
      {
        all.push_back(id);
      }
    }
    SubProgress sp(progress, 0.8, 0.95);
    if (!this->Violators(all, true, &sp, over))
    {
      t = AdaptiveTexture();
      return Status::Aborted();
    }
    settled = over.empty();
    if (!settled)
    {
      dirty = this->Around(this->Refine(over, stuck));
    }
  }
  this->Statistics();
  if (progress && !progress->Progress(1.0))
  {
    t = AdaptiveTexture();
    return Status::Aborted();
  }
  if (!settled || stuck)
  {
    return Status::Warn("the lookup's error did not settle below the bound (reached " +
      std::to_string(t.ErrorReached()) + ")");
  }
  return Status::Ok();
}

} // namespace

std::array<float, 3> AdaptiveTexture::TextureCoordinate(double x, double y, double z) const
{
  const double b1 = double(this->blockSize - 1);
  return { { float(x / (this->indexDimensions[0] * b1)), float(y / (this->indexDimensions[1] * b1)),
    float(z / (this->indexDimensions[2] * b1)) } };
}

float detail::AdaptiveLookupWithFactors(
  const AdaptiveTexture& texture, const std::array<float, 3>& str, const std::array<float, 3>& k)
{
  // mirrors gumAdaptiveTextureLookup.glsl line by line (float arithmetic, GLSL's mix and clamp)
  const auto mix = [](float x, float y, float a) { return x * (1.0f - a) + y * a; };
  const auto& ni = texture.indexDimensions;
  const auto& np = texture.packedDimensions;
  // Eq. 5.1: the index cell and its origin (s_o, t_o, r_o)
  int cell[3];
  float so[3];
  for (int a = 0; a < 3; ++a)
  {
    const float n = float(ni[std::size_t(a)]);
    cell[a] =
      std::min(std::max(int(std::floor(str[std::size_t(a)] * n)), 0), ni[std::size_t(a)] - 1);
    so[a] = float(cell[a]) / n;
  }
  const float* e = &texture.index[std::size_t(texture.BlockIndex(cell[0], cell[1], cell[2])) * 4];
  const float m = e[3];
  // Eqs. 5.2, 5.3: packed coordinates, + half a texel (texel centres)
  float sp[3];
  for (int a = 0; a < 3; ++a)
  {
    const float npa = float(np[std::size_t(a)]);
    sp[a] = e[a] + (str[std::size_t(a)] - so[a]) * m * k[std::size_t(a)] + 0.5f / npa;
  }
  // trilinear interpolation from eight texel fetches, the texel kept inside the block
  const int ext = int(m * float(texture.blockSize - 1) + 0.5f);
  int i[3];
  float f[3];
  for (int a = 0; a < 3; ++a)
  {
    const float npa = float(np[std::size_t(a)]);
    const float u = sp[a] * npa - 0.5f;
    const int i0 = int(std::floor(e[a] * npa + 0.5f));
    i[a] = std::min(std::max(int(std::floor(u)), i0), i0 + ext - 1);
    f[a] = std::min(std::max(u - float(i[a]), 0.0f), 1.0f);
  }
  const auto T = [&](int dx, int dy, int dz) {
    return texture.packed[std::size_t(
      (i[0] + dx) + std::int64_t(np[0]) * ((i[1] + dy) + std::int64_t(np[1]) * (i[2] + dz)))];
  };
  const float c00 = mix(T(0, 0, 0), T(1, 0, 0), f[0]);
  const float c10 = mix(T(0, 1, 0), T(1, 1, 0), f[0]);
  const float c01 = mix(T(0, 0, 1), T(1, 0, 1), f[0]);
  const float c11 = mix(T(0, 1, 1), T(1, 1, 1), f[0]);
  const float c0 = mix(c00, c10, f[1]);
  const float c1 = mix(c01, c11, f[1]);
  return mix(c0, c1, f[2]);
}

float AdaptiveLookup(const AdaptiveTexture& texture, const std::array<float, 3>& str)
{
  // the constant factors n_s (b_s - 1) / n'_s of Eqs. 5.2 and 5.3 (thesis §5.3.1)
  const float b1 = float(texture.blockSize - 1);
  const std::array<float, 3> k{ { float(texture.indexDimensions[0]) * b1 /
      float(texture.packedDimensions[0]),
    float(texture.indexDimensions[1]) * b1 / float(texture.packedDimensions[1]),
    float(texture.indexDimensions[2]) * b1 / float(texture.packedDimensions[2]) } };
  return detail::AdaptiveLookupWithFactors(texture, str, k);
}

void ReconstructAdaptiveTexture(
  const AdaptiveTexture& texture, std::vector<float>& values, std::vector<int>* levelMap)
{
  const auto& d = texture.inputDimensions;
  values.assign(std::size_t(d[0] * d[1] * d[2]), 0.0f);
  if (levelMap)
  {
    levelMap->assign(values.size(), -1);
  }
  if (texture.index.empty())
  {
    return;
  }
  ParallelFor(
    d[2],
    [&](std::int64_t k0, std::int64_t k1) {
      for (std::int64_t z = k0; z < k1; ++z)
        for (std::int64_t y = 0; y < d[1]; ++y)
          for (std::int64_t x = 0; x < d[0]; ++x)
          {
            const std::size_t p = std::size_t(x + d[0] * (y + d[1] * z));
            const auto str = texture.TextureCoordinate(double(x), double(y), double(z));
            values[p] = AdaptiveLookup(texture, str);
            if (levelMap)
            {
              int cell[3];
              for (int a = 0; a < 3; ++a)
              {
                const float n = float(texture.indexDimensions[std::size_t(a)]);
                cell[a] = std::min(std::max(int(std::floor(str[std::size_t(a)] * n)), 0),
                  texture.indexDimensions[std::size_t(a)] - 1);
              }
              (*levelMap)[p] =
                texture.levels[std::size_t(texture.BlockIndex(cell[0], cell[1], cell[2]))];
            }
          }
    },
    1);
}

template <typename T>
Status BuildAdaptiveTexture(const ImageGrid<T>& input, const AdaptiveTextureOptions& options,
  AdaptiveTexture& texture, ProgressVisitor* progress)
{
  Builder<T> b(input, options, texture);
  return b.Run(progress);
}

#define GUM_INSTANTIATE(T)                                                                         \
  template Status BuildAdaptiveTexture<T>(                                                         \
    const ImageGrid<T>&, const AdaptiveTextureOptions&, AdaptiveTexture&, ProgressVisitor*);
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
