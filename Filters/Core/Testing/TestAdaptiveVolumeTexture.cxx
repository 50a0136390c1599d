// SPDX-License-Identifier: BSD-3-Clause
// Adaptive volume textures (thesis §5.3): the L∞ bound at every point, L2 per block, every level
// source, continuity across block faces of different levels, the shared empty block, the lookup
// of Eqs. 5.1-5.3 against an independent evaluation, and each check shown to reject a wrong
// texture (published-paper factors, replicated boundary layer dropped, a face made
// inconsistent); bad input and abort.
#include "gum/AdaptiveVolumeTexture.h"
#include "gum/ImageGenerators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{

gum::ImageGrid<float> View(
  const std::vector<float>& v, std::int64_t nx, std::int64_t ny, std::int64_t nz)
{
  gum::ImageGrid<float> g;
  g.geometry.dimensions = { { nx, ny, nz } };
  g.data = v.data();
  g.numberOfTuples = std::int64_t(v.size());
  return g;
}

/// Smooth blobs in the lower half of x, exactly 0 in the upper half (>= half empty space).
std::vector<float> HalfEmptyBlobs(std::int64_t n)
{
  std::vector<float> v(std::size_t(n * n * n), 0.0f);
  for (std::int64_t z = 0; z < n; ++z)
    for (std::int64_t y = 0; y < n; ++y)
      for (std::int64_t x = 0; x < n; ++x)
      {
        const double cx = 0.25 * n, cy = 0.5 * n, cz = 0.45 * n, r = 0.18 * n;
        const double d2 =
          ((x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz)) / (r * r);
        const double d3 = ((x - 0.3 * n) * (x - 0.3 * n) + (y - 0.2 * n) * (y - 0.2 * n) +
                            (z - 0.7 * n) * (z - 0.7 * n)) /
          (0.01 * n * n);
        const double val = std::exp(-d2) + 0.5 * std::exp(-d3) + 0.05 * std::sin(0.4 * y);
        v[std::size_t(x + n * (y + n * z))] = x < n / 2 ? float(std::max(0.0, val)) : 0.0f;
      }
  return v;
}

gum::AdaptiveTexture Build(
  const gum::ImageGrid<float>& g, gum::AdaptiveTextureOptions o, gum::Status* status = nullptr)
{
  gum::AdaptiveTexture t;
  const gum::Status st = gum::BuildAdaptiveTexture(g, o, t);
  if (status)
  {
    *status = st;
  }
  else
  {
    EXPECT_TRUE(st.IsOk()) << st.message;
  }
  return t;
}

/// Whether point (x, y, z) lies in the closed region of an empty block.
bool InEmptyBlock(const gum::AdaptiveTexture& t, std::int64_t x, std::int64_t y, std::int64_t z)
{
  const std::int64_t p[3] = { x, y, z };
  std::int64_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    const std::int64_t b1 = t.blockSize - 1, q = p[a] / b1;
    lo[a] = p[a] % b1 == 0 ? std::max<std::int64_t>(q - 1, 0) : q;
    hi[a] = std::min<std::int64_t>(q, t.indexDimensions[std::size_t(a)] - 1);
  }
  for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
    for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
      for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
        if (t.levels[std::size_t(t.BlockIndex(int(i), int(j), int(k)))] < 0)
        {
          return true;
        }
  return false;
}

/// Largest |lookup - original| outside empty blocks, with the given lookup.
template <typename Lookup>
double MaxError(const gum::AdaptiveTexture& t, const std::vector<float>& v, Lookup&& lookup)
{
  const auto& d = t.inputDimensions;
  double worst = 0.0;
  for (std::int64_t z = 0; z < d[2]; ++z)
    for (std::int64_t y = 0; y < d[1]; ++y)
      for (std::int64_t x = 0; x < d[0]; ++x)
      {
        if (InEmptyBlock(t, x, y, z))
        {
          continue;
        }
        const float r = lookup(t, t.TextureCoordinate(double(x), double(y), double(z)));
        worst =
          std::max(worst, std::abs(double(r) - double(v[std::size_t(x + d[0] * (y + d[1] * z))])));
      }
  return worst;
}

double MaxError(const gum::AdaptiveTexture& t, const std::vector<float>& v)
{
  return MaxError(t, v, [](const gum::AdaptiveTexture& tt, const std::array<float, 3>& s) {
    return gum::AdaptiveLookup(tt, s);
  });
}

/// Independent evaluation (double, block coordinates, no Eq. 5.1-5.3): the value of block
/// (bx, by, bz)'s texels at the level-0 position p (voxel units, inside or on the block).
double BlockValue(const gum::AdaptiveTexture& t, int bx, int by, int bz, const double p[3])
{
  const std::int64_t id = t.BlockIndex(bx, by, bz);
  const int l = t.levels[std::size_t(id)];
  const int level = l < 0 ? int(std::lround(std::log2(t.blockSize - 1))) : l;
  const int ext = (t.blockSize - 1) >> level;
  const int b[3] = { bx, by, bz };
  int i[3];
  double f[3];
  for (int a = 0; a < 3; ++a)
  {
    const double u = (p[a] - double(b[a]) * (t.blockSize - 1)) / double(1 << level);
    i[a] = std::min(std::max(int(std::floor(u)), 0), ext - 1);
    f[a] = u - i[a];
    i[a] += t.packedOrigins[std::size_t(id)][std::size_t(a)];
  }
  const auto& np = t.packedDimensions;
  double r = 0.0;
  for (int c = 0; c < 8; ++c)
  {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    r += (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]) *
      double(t.packed[std::size_t(
        (i[0] + dx) + np[0] * ((i[1] + dy) + std::int64_t(np[1]) * (i[2] + dz)))]);
  }
  return r;
}

/// Largest jump across interior block faces between blocks of different levels, sampled at
/// off-grid points of the face; `mixed` gets how many such faces there are.
double MaxFaceJump(const gum::AdaptiveTexture& t, int& mixed)
{
  mixed = 0;
  double worst = 0.0;
  const auto& n = t.indexDimensions;
  const int b1 = t.blockSize - 1;
  for (int axis = 0; axis < 3; ++axis)
    for (int bz = 0; bz < n[2]; ++bz)
      for (int by = 0; by < n[1]; ++by)
        for (int bx = 0; bx < n[0]; ++bx)
        {
          int nb[3] = { bx, by, bz };
          nb[axis] += 1;
          if (nb[axis] >= n[std::size_t(axis)])
          {
            continue;
          }
          const int la = t.levels[std::size_t(t.BlockIndex(bx, by, bz))];
          const int lb = t.levels[std::size_t(t.BlockIndex(nb[0], nb[1], nb[2]))];
          if (la == lb)
          {
            continue;
          }
          ++mixed;
          const int b[3] = { bx, by, bz };
          for (int s = 0; s < 7; ++s)
            for (int r = 0; r < 7; ++r)
            {
              double p[3];
              const int u = (axis + 1) % 3, w = (axis + 2) % 3;
              p[axis] = double(nb[axis]) * b1;
              p[u] = (b[u] + (s + 0.37) / 7.0) * b1;
              p[w] = (b[w] + (r + 0.61) / 7.0) * b1;
              worst = std::max(worst,
                std::abs(BlockValue(t, bx, by, bz, p) - BlockValue(t, nb[0], nb[1], nb[2], p)));
            }
        }
  return worst;
}

constexpr std::int64_t Size = 40;

TEST(AdaptiveVolumeTexture, LInfinityBoundAtEveryPoint)
{
  const std::vector<float> v = HalfEmptyBlobs(Size);
  const auto g = View(v, Size, Size, Size);
  for (auto source : { gum::AdaptiveLevelSource::Average, gum::AdaptiveLevelSource::Subsample,
         gum::AdaptiveLevelSource::TopologyGuided })
  {
    gum::AdaptiveTextureOptions o;
    o.blockSize = 9;
    o.errorBound = 0.01; // the data range is about [0, 1.05]
    o.levelSource = source;
    o.emptyRanges = { { { 0.0, 0.0 } } };
    const gum::AdaptiveTexture t = Build(g, o);
    const double e = MaxError(t, v);
    EXPECT_LE(e, o.errorBound) << int(source);
    EXPECT_DOUBLE_EQ(t.maxError, e);
    EXPECT_EQ(t.emptyError, 0.0);
    EXPECT_GT(t.emptyBlocks, 0);
    // coarse levels were used, so the bound was what limited them
    EXPECT_GT(t.blocksPerLevel[1] + t.blocksPerLevel[2] + t.blocksPerLevel[3], 0) << int(source);
    // points of empty blocks reconstruct to the empty value exactly
    std::vector<float> rec;
    std::vector<int> lm;
    gum::ReconstructAdaptiveTexture(t, rec, &lm);
    for (std::int64_t p = 0; p < Size * Size * Size; ++p)
    {
      if (lm[std::size_t(p)] < 0)
      {
        ASSERT_EQ(rec[std::size_t(p)], 0.0f);
      }
    }
  }
}

TEST(AdaptiveVolumeTexture, MemoryAndSharedEmptyBlock)
{
  const std::vector<float> v = HalfEmptyBlobs(Size);
  const auto g = View(v, Size, Size, Size);
  gum::AdaptiveTextureOptions o;
  o.blockSize = 9;
  o.errorBound = 0.01;
  o.emptyRanges = { { { 0.0, 0.0 } } };
  const gum::AdaptiveTexture shared = Build(g, o);
  o.shareEmptyBlock = false;
  const gum::AdaptiveTexture own = Build(g, o);
  EXPECT_LT(shared.packedBytes, own.packedBytes);
  EXPECT_EQ(shared.indexBytes, own.indexBytes);
  EXPECT_LT(shared.MemoryRatio(), 1.0);
  EXPECT_EQ(shared.fullBytes, std::uint64_t(Size * Size * Size) * 4);
  // every empty block references the same packed texels
  std::array<int, 3> first{ { -1, -1, -1 } };
  int emptyCount = 0;
  for (std::size_t b = 0; b < shared.levels.size(); ++b)
  {
    if (shared.levels[b] < 0)
    {
      if (emptyCount++ == 0)
      {
        first = shared.packedOrigins[b];
      }
      EXPECT_EQ(shared.packedOrigins[b], first);
    }
  }
  EXPECT_GT(emptyCount, 1);
  // without an empty range nothing is empty and the memory grows
  o.shareEmptyBlock = true;
  o.emptyRanges.clear();
  const gum::AdaptiveTexture none = Build(g, o);
  EXPECT_EQ(none.emptyBlocks, 0);
  EXPECT_GT(none.packedBytes, shared.packedBytes);
  EXPECT_LE(MaxError(none, v), o.errorBound);
}

TEST(AdaptiveVolumeTexture, ContinuousAcrossBlockFaces)
{
  gum::ImageBuffer<float> img;
  ASSERT_TRUE(gum::GenerateImage(gum::ImageKind::NoisyBlobs, { { 48, 44, 40 } }, 3, img).IsOk());
  const auto g = img.View();
  float lo = img.values[0], hi = img.values[0];
  for (float x : img.values)
  {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  gum::AdaptiveTextureOptions o;
  o.blockSize = 9;
  o.errorBound = 0.05 * (hi - lo);
  gum::AdaptiveTexture t = Build(g, o);
  int mixed = 0;
  const double jump = MaxFaceJump(t, mixed);
  EXPECT_GT(mixed, 10); // faces between blocks of different levels exist
  const double tol = 1e-5 * (hi - lo);
  EXPECT_LE(jump, tol);
  EXPECT_LE(MaxError(t, img.values), o.errorBound);
  // the check rejects an inconsistent face: move one off-grid texel on a fine block's face
  for (std::size_t b = 0; b < t.levels.size(); ++b)
  {
    const int bx = int(b % std::size_t(t.indexDimensions[0]));
    if (t.levels[b] == 0 && bx + 1 < t.indexDimensions[0] && t.levels[b + 1] > 0)
    {
      const auto& o0 = t.packedOrigins[b];
      const auto& np = t.packedDimensions;
      t.packed[std::size_t((o0[0] + 8) +
        np[0] * ((o0[1] + 3) + std::int64_t(np[1]) * (o0[2] + 3)))] += 0.1f * (hi - lo);
      break;
    }
  }
  EXPECT_GT(MaxFaceJump(t, mixed), 100 * tol);
}

TEST(AdaptiveVolumeTexture, LookupMatchesIndependentEvaluation)
{
  const std::vector<float> v = HalfEmptyBlobs(Size);
  const auto g = View(v, Size, Size, Size);
  gum::AdaptiveTextureOptions o;
  o.blockSize = 17;
  o.errorBound = 0.01;
  o.emptyRanges = { { { 0.0, 0.0 } } };
  const gum::AdaptiveTexture t = Build(g, o);
  std::vector<float> rec;
  gum::ReconstructAdaptiveTexture(t, rec);
  double worst = 0.0;
  for (std::int64_t z = 0; z < Size; ++z)
    for (std::int64_t y = 0; y < Size; ++y)
      for (std::int64_t x = 0; x < Size; ++x)
      {
        const double p[3] = { double(x), double(y), double(z) };
        const int b1 = t.blockSize - 1;
        const int bx = std::min(int(x) / b1, t.indexDimensions[0] - 1);
        const int by = std::min(int(y) / b1, t.indexDimensions[1] - 1);
        const int bz = std::min(int(z) / b1, t.indexDimensions[2] - 1);
        const double ref = BlockValue(t, bx, by, bz, p);
        const float r = rec[std::size_t(x + Size * (y + Size * z))];
        worst = std::max(worst, std::abs(double(r) - ref));
        ASSERT_EQ(r, gum::AdaptiveLookup(t, t.TextureCoordinate(p[0], p[1], p[2])));
      }
  EXPECT_LE(worst, 1e-5);
  // the published paper's reciprocal factors n'_s / (n_s (b_s - 1)) fail the bound
  std::array<float, 3> wrong;
  for (int a = 0; a < 3; ++a)
  {
    wrong[std::size_t(a)] = float(t.packedDimensions[std::size_t(a)]) /
      (float(t.indexDimensions[std::size_t(a)]) * float(t.blockSize - 1));
  }
  const double e =
    MaxError(t, v, [&](const gum::AdaptiveTexture& tt, const std::array<float, 3>& s) {
      return gum::detail::AdaptiveLookupWithFactors(tt, s, wrong);
    });
  EXPECT_GT(e, 10 * o.errorBound);
}

TEST(AdaptiveVolumeTexture, ReplicatedBoundaryIsNeeded)
{
  const std::vector<float> v = HalfEmptyBlobs(Size);
  const auto g = View(v, Size, Size, Size);
  gum::AdaptiveTextureOptions o;
  o.blockSize = 9;
  o.errorBound = 0.01;
  o.emptyRanges = { { { 0.0, 0.0 } } };
  gum::AdaptiveTexture t = Build(g, o);
  ASSERT_LE(MaxError(t, v), o.errorBound);
  // without the replicated layer a block ends one texel early and the lookup clamps to its
  // last stored texel: copy that texel over the replicated layer (x) of every non-empty block
  const auto& np = t.packedDimensions;
  for (std::size_t b = 0; b < t.levels.size(); ++b)
  {
    if (t.levels[b] < 0)
    {
      continue;
    }
    const int s = ((t.blockSize - 1) >> t.levels[b]) + 1;
    const auto& o0 = t.packedOrigins[b];
    for (int c = 0; c < s; ++c)
      for (int r = 0; r < s; ++r)
      {
        const std::size_t row =
          std::size_t(o0[0] + np[0] * ((o0[1] + r) + std::int64_t(np[1]) * (o0[2] + c)));
        t.packed[row + std::size_t(s - 1)] = t.packed[row + std::size_t(s - 2)];
      }
  }
  EXPECT_GT(MaxError(t, v), o.errorBound);
}

TEST(AdaptiveVolumeTexture, L2BoundPerBlock)
{
  gum::ImageBuffer<float> img;
  ASSERT_TRUE(gum::GenerateImage(gum::ImageKind::VesselTree, { { 40, 40, 40 } }, 5, img).IsOk());
  const auto range = std::minmax_element(img.values.begin(), img.values.end());
  gum::AdaptiveTextureOptions o;
  o.blockSize = 9;
  o.errorBound = 0.05 * double(*range.second - *range.first);
  o.norm = gum::AdaptiveNorm::L2;
  const gum::AdaptiveTexture t = Build(img.View(), o);
  EXPECT_LE(t.maxBlockRms, o.errorBound);
  EXPECT_DOUBLE_EQ(t.ErrorReached(), t.maxBlockRms);
  // L2 allows single points over the bound, so it is cheaper than L∞ at the same number
  o.norm = gum::AdaptiveNorm::LInfinity;
  const gum::AdaptiveTexture inf = Build(img.View(), o);
  EXPECT_LT(t.packedBytes, inf.packedBytes);
  EXPECT_GT(t.maxError, o.errorBound);
  EXPECT_LE(inf.maxError, o.errorBound);
}

TEST(AdaptiveVolumeTexture, PredicateEmptinessAndIntegerInput)
{
  gum::ImageBuffer<float> img;
  ASSERT_TRUE(gum::GenerateImage(gum::ImageKind::ThreeMaterial, { { 33, 33, 33 } }, 2, img).IsOk());
  gum::ImageBuffer<std::uint8_t> q;
  gum::QuantizeImage(img, q);
  gum::AdaptiveTextureOptions o;
  o.blockSize = 5;
  o.errorBound = 3.0;
  o.emptyPredicate = [](double x) { return x < 40.0; }; // "transparent below 40"
  o.emptyValue = 0.0;
  gum::AdaptiveTexture t;
  ASSERT_TRUE(gum::BuildAdaptiveTexture(q.View(), o, t).IsOk());
  EXPECT_GT(t.emptyBlocks, 0);
  EXPECT_LT(t.emptyError, 40.0);
  EXPECT_EQ(t.fullBytes, std::uint64_t(33 * 33 * 33));
  std::vector<float> values(q.values.begin(), q.values.end());
  EXPECT_LE(MaxError(t, values), o.errorBound);
  // native 8-bit texels: integers, 1 byte each, faces agree up to half a unit
  EXPECT_EQ(t.bytesPerTexel, 1);
  EXPECT_EQ(t.packedBytes, t.packed.size());
  for (float x : t.packed)
  {
    ASSERT_EQ(x, std::round(x));
  }
  int mixed = 0;
  EXPECT_LE(MaxFaceJump(t, mixed), 0.5 + 1e-4);
  EXPECT_GT(mixed, 0);
  o.nativeTexels = false;
  gum::AdaptiveTexture f;
  ASSERT_TRUE(gum::BuildAdaptiveTexture(q.View(), o, f).IsOk());
  EXPECT_EQ(f.bytesPerTexel, 4);
  EXPECT_LE(MaxFaceJump(f, mixed), 1e-4);
  EXPECT_LE(MaxError(f, values), o.errorBound);
}

TEST(AdaptiveVolumeTexture, BadInput)
{
  std::vector<float> v(std::size_t(20 * 20 * 20), 1.0f);
  gum::AdaptiveTextureOptions o;
  gum::Status st;
  o.blockSize = 9;
  Build(View(v, 20, 20, 1), o, &st); // 1 voxel thick
  EXPECT_EQ(st.code, gum::Status::Code::Error);
  EXPECT_NE(st.message.find("at least 2 points"), std::string::npos) << st.message;
  for (int b : { 2, 8, 16, 257, 0, -3 })
  {
    o.blockSize = b;
    gum::AdaptiveTexture t = Build(View(v, 20, 20, 20), o, &st);
    EXPECT_EQ(st.code, gum::Status::Code::Error) << b;
    EXPECT_NE(st.message.find("2^k + 1"), std::string::npos) << st.message;
    EXPECT_TRUE(t.packed.empty());
  }
  o.blockSize = 65; // 20 points need at most 33
  Build(View(v, 20, 20, 20), o, &st);
  EXPECT_EQ(st.code, gum::Status::Code::Error);
  EXPECT_NE(st.message.find("larger than the volume"), std::string::npos) << st.message;
  o.blockSize = 9;
  o.errorBound = -1.0;
  Build(View(v, 20, 20, 20), o, &st);
  EXPECT_EQ(st.code, gum::Status::Code::Error);
  o.errorBound = 0.0;
  v[1234] = std::numeric_limits<float>::quiet_NaN();
  Build(View(v, 20, 20, 20), o, &st);
  EXPECT_EQ(st.code, gum::Status::Code::Error);
  EXPECT_NE(st.message.find("NaN"), std::string::npos) << st.message;
  v[1234] = 1.0f;
  Build(View(v, 0, 20, 20), o, &st);
  EXPECT_EQ(st.code, gum::Status::Code::Error);
  // the smallest volume works and is exact at bound 0
  std::vector<float> tiny = { 0, 1, 2, 3, 4, 5, 6, 7 };
  o.blockSize = 3;
  gum::AdaptiveTexture t = Build(View(tiny, 2, 2, 2), o, &st);
  EXPECT_TRUE(st.IsOk()) << st.message;
  EXPECT_EQ(MaxError(t, tiny), 0.0);
}

class StopAt : public gum::ProgressVisitor
{
public:
  explicit StopAt(double f) : F(f) {}
  bool Progress(double f) override { return f < this->F; }
  double F;
};

TEST(AdaptiveVolumeTexture, Abort)
{
  const std::vector<float> v = HalfEmptyBlobs(24);
  for (double f : { 0.0, 0.3, 0.7, 0.9 })
  {
    StopAt stop(f);
    gum::AdaptiveTextureOptions o;
    o.blockSize = 5;
    gum::AdaptiveTexture t;
    const gum::Status st = gum::BuildAdaptiveTexture(View(v, 24, 24, 24), o, t, &stop);
    EXPECT_EQ(st.code, gum::Status::Code::Aborted) << f;
    EXPECT_TRUE(t.packed.empty());
  }
}

} // namespace
