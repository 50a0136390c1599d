// SPDX-License-Identifier: BSD-3-Clause
// gumFuzz: seeded fuzzing of the VTK-free core pipeline (issue 14). Each case is a small
// tetrahedral grid, made from a seed or read from a corpus file, run through
//   CleanTetrahedra -> ComputeMeshProperties -> Convexify -> SimplifyByEdgeCollapse ->
//   VisibilitySorter -> ReferenceRenderer
// and checked against each stage's contract: no crash (the sanitizer build turns memory errors
// and undefined behaviour into a failure), no hang (a watchdog bounds each stage), ids in range,
// counts that add up, finite output where the input is finite. A failing case prints the seed (or
// file) that reproduces it:  gumFuzz --seed S --iterations 1  replays seed S alone.
//
//   usage: gumFuzz [--iterations N] [--seed S] [--corpus DIR] [--stage-seconds T] [--verbose]
//          gumFuzz --write-case S FILE   (writes the mesh of seed S as a corpus file)
// The ctest Core.Fuzz runs a few hundred seeds and replays Testing/Data/FuzzCorpus; long runs are
// a separate command (Documentation/robustness.md), e.g. gumFuzz --iterations 100000 --seed 7.
//
// Corpus file format (text, '#' starts a comment line):
//   points N          then N lines "x y z s" (s the point scalar; nan, inf allowed)
//   cells M           then M lines "a b c d" (point ids; any integer, out of range allowed)
#include "gum/Camera.h"
#include "gum/CleanTetrahedra.h"
#include "gum/Convexify.h"
#include "gum/EdgeCollapse.h"
#include "gum/MeshProperties.h"
#include "gum/ReferenceRenderer.h"
#include "gum/SplitMix64.h"
#include "gum/TetMesh.h"
#include "gum/VisibilitySort.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

using namespace gum;

namespace
{

struct Case
{
  std::string name; ///< "seed 123" or the corpus file
  std::vector<double> points;
  std::vector<double> scalars;
  std::vector<std::int64_t> tets;
  Index NumberOfPoints() const { return Index(this->scalars.size()); }
  Index NumberOfCells() const { return Index(this->tets.size() / 4); }
};

// ---- watchdog: one stage may not run longer than StageSeconds ----------------------------------
std::atomic<const char*> CurrentStage{ nullptr };
std::atomic<std::int64_t> StageStartMs{ 0 };
double StageSeconds = 20.0;
std::string CurrentCase; // written before the stage starts, read by the watchdog after it hangs

std::int64_t NowMs()
{
  return std::chrono::duration_cast<std::chrono::milliseconds>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

void Watchdog()
{
  for (;;)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const char* stage = CurrentStage.load();
    if (stage && double(NowMs() - StageStartMs.load()) > 1000.0 * StageSeconds)
    {
      std::fprintf(stderr, "FAIL %s: stage %s ran longer than %g s (hang)\n", CurrentCase.c_str(),
        stage, StageSeconds);
      std::fflush(stderr);
      std::_Exit(2);
    }
  }
}

class Stage
{
public:
  explicit Stage(const char* name)
  {
    StageStartMs = NowMs();
    CurrentStage = name;
  }
  ~Stage() { CurrentStage = nullptr; }
};

// ---- the generator -----------------------------------------------------------------------------
struct Random
{
  explicit Random(std::uint64_t seed) : R(seed * 0x9E3779B97F4A7C15ull + 1) {}
  double Uniform() { return double(this->R.Next() >> 11) / 9007199254740992.0; } // [0, 1)
  Index Below(Index n) { return n <= 0 ? 0 : Index(this->R.Next() % std::uint64_t(n)); }
  bool Chance(double p) { return this->Uniform() < p; }
  SplitMix64 R;
};

/// A small structured grid of cubes cut into 5 or 6 tets each, or random points with random
/// connectivity; then damaged: removed, inverted, repeated, out-of-range cells, coplanar points,
/// tiny or huge scales, NaN/Inf scalars.
Case Generate(std::uint64_t seed)
{
  Random rnd(seed);
  Case c;
  c.name = "seed " + std::to_string(seed);
  if (rnd.Chance(0.6))
  {
    const int nx = 1 + int(rnd.Below(3)), ny = 1 + int(rnd.Below(3)), nz = 1 + int(rnd.Below(2));
    const double jitter = rnd.Chance(0.5) ? 0.2 * rnd.Uniform() : 0.0;
    auto id = [&](int i, int j, int k) { return std::int64_t(i + (nx + 1) * (j + (ny + 1) * k)); };
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i)
        {
          c.points.push_back(i + jitter * (rnd.Uniform() - 0.5));
          c.points.push_back(j + jitter * (rnd.Uniform() - 0.5));
          c.points.push_back(k + jitter * (rnd.Uniform() - 0.5));
          c.scalars.push_back(std::sin(1.7 * i + 0.3 * j) + k);
        }
    // six tets around the diagonal (0,0,0)-(1,1,1) of each cube: conforming across cubes
    static const int six[6][4][3] = {
      { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 1, 1, 1 } },
      { { 0, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 1, 1, 1 } },
      { { 0, 0, 0 }, { 0, 1, 0 }, { 0, 1, 1 }, { 1, 1, 1 } },
      { { 0, 0, 0 }, { 0, 1, 1 }, { 0, 0, 1 }, { 1, 1, 1 } },
      { { 0, 0, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 } },
      { { 0, 0, 0 }, { 1, 0, 1 }, { 1, 0, 0 }, { 1, 1, 1 } },
    };
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
          for (const auto& t : six)
            for (const auto& v : t)
              c.tets.push_back(id(i + v[0], j + v[1], k + v[2]));
    // orient positively (the table's orientation is not checked here: the fuzz does not care
    // which way round, only that some meshes are mostly valid)
    if (rnd.Chance(0.8))
      for (Index t = 0; t < c.NumberOfCells(); ++t)
        if (rnd.Chance(0.5))
          std::swap(c.tets[4 * t], c.tets[4 * t + 1]);
  }
  else
  {
    const Index np = 4 + rnd.Below(12);
    for (Index p = 0; p < np; ++p)
    {
      for (int k = 0; k < 3; ++k)
        c.points.push_back(rnd.Uniform());
      c.scalars.push_back(rnd.Uniform());
    }
    const Index nc = 1 + rnd.Below(12);
    for (Index t = 0; t < 4 * nc; ++t)
      c.tets.push_back(rnd.Below(np));
  }
  const Index np = c.NumberOfPoints();
  // damage
  for (Index t = 0; t < c.NumberOfCells(); ++t)
  {
    std::int64_t* v = &c.tets[4 * t];
    if (rnd.Chance(0.03))
      v[rnd.Below(4)] = v[rnd.Below(4)]; // repeated id
    if (rnd.Chance(0.03))
      std::swap(v[0], v[1]); // inverted
    if (rnd.Chance(0.01))
      v[rnd.Below(4)] = rnd.Chance(0.5) ? -1 - rnd.Below(3) : np + rnd.Below(3); // out of range
  }
  if (rnd.Chance(0.2) && c.NumberOfCells() > 1) // remove cells: non-convex, holes, components
  {
    std::vector<std::int64_t> kept;
    for (Index t = 0; t < c.NumberOfCells(); ++t)
      if (!rnd.Chance(0.3))
        kept.insert(kept.end(), c.tets.begin() + 4 * t, c.tets.begin() + 4 * t + 4);
    c.tets = kept;
  }
  if (rnd.Chance(0.1) && c.NumberOfCells() > 0) // duplicate cells
    for (Index t = 0, n = c.NumberOfCells(); t < n; ++t)
      if (rnd.Chance(0.3))
        for (int k = 0; k < 4; ++k)
          c.tets.push_back(c.tets[4 * t + k]);
  if (rnd.Chance(0.05)) // all points coplanar
    for (Index p = 0; p < np; ++p)
      c.points[3 * p + 2] = 0.25;
  else if (rnd.Chance(0.05)) // some points coincide
    for (Index p = 1; p < np; ++p)
      if (rnd.Chance(0.3))
        std::copy_n(&c.points[3 * (p - 1)], 3, &c.points[3 * p]);
  if (rnd.Chance(0.15)) // tiny or huge coordinates
  {
    const double scale = rnd.Chance(0.5) ? 1e-150 : 1e150;
    for (double& x : c.points)
      x *= scale;
  }
  else if (rnd.Chance(0.05))
    for (double& x : c.points)
      x += 1e8;
  if (rnd.Chance(0.15)) // non-finite scalars
    for (double& s : c.scalars)
      if (rnd.Chance(0.3))
        s = rnd.Chance(0.7) ? std::numeric_limits<double>::quiet_NaN()
                            : std::numeric_limits<double>::infinity();
  if (rnd.Chance(0.02)) // a non-finite coordinate
    c.points[rnd.Below(Index(c.points.size()))] = std::numeric_limits<double>::quiet_NaN();
  return c;
}

// ---- corpus files --------------------------------------------------------------------------------
bool ReadCase(const std::string& path, Case& c, std::string& error)
{
  std::ifstream in(path);
  if (!in)
  {
    error = "cannot open";
    return false;
  }
  c = Case();
  c.name = path;
  std::string line, word;
  Index points = -1, cells = -1;
  auto next = [&](std::istringstream& s) {
    while (std::getline(in, line))
    {
      if (line.empty() || line[0] == '#')
        continue;
      s.clear();
      s.str(line);
      return true;
    }
    return false;
  };
  std::istringstream s;
  auto number = [](const std::string& w) { return std::strtod(w.c_str(), nullptr); };
  while (next(s))
  {
    s >> word;
    if (word == "points")
    {
      s >> points;
      for (Index p = 0; p < points; ++p)
      {
        std::string x, y, z, v;
        if (!next(s) || !(s >> x >> y >> z >> v))
        {
          error = "point " + std::to_string(p) + ": expected x y z s";
          return false;
        }
        c.points.insert(c.points.end(), { number(x), number(y), number(z) });
        c.scalars.push_back(number(v));
      }
    }
    else if (word == "cells")
    {
      s >> cells;
      for (Index t = 0; t < cells; ++t)
      {
        std::int64_t a, b, d, e;
        if (!next(s) || !(s >> a >> b >> d >> e))
        {
          error = "cell " + std::to_string(t) + ": expected 4 ids";
          return false;
        }
        c.tets.insert(c.tets.end(), { a, b, d, e });
      }
    }
    else
    {
      error = "unknown keyword '" + word + "'";
      return false;
    }
  }
  if (points < 0 || cells < 0)
  {
    error = "needs a 'points' and a 'cells' section";
    return false;
  }
  return true;
}

bool WriteCase(const Case& c, const std::string& path)
{
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
    return false;
  std::fprintf(f, "# gumFuzz %s\npoints %lld\n", c.name.c_str(), (long long)c.NumberOfPoints());
  for (Index p = 0; p < c.NumberOfPoints(); ++p)
    std::fprintf(f, "%.17g %.17g %.17g %.17g\n", c.points[3 * p], c.points[3 * p + 1],
      c.points[3 * p + 2], c.scalars[p]);
  std::fprintf(f, "cells %lld\n", (long long)c.NumberOfCells());
  for (Index t = 0; t < c.NumberOfCells(); ++t)
    std::fprintf(f, "%lld %lld %lld %lld\n", (long long)c.tets[4 * t], (long long)c.tets[4 * t + 1],
      (long long)c.tets[4 * t + 2], (long long)c.tets[4 * t + 3]);
  return std::fclose(f) == 0;
}

// ---- the pipeline and its contracts --------------------------------------------------------------
struct Failures
{
  std::vector<std::string> messages;
  void Check(bool ok, const std::string& what)
  {
    if (!ok)
      this->messages.push_back(what);
  }
};

bool AllFinite(const std::vector<double>& v)
{
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

template <typename Id>
bool IdsInRange(const std::vector<Id>& ids, Index n)
{
  return std::all_of(ids.begin(), ids.end(), [n](Id i) { return i >= 0 && Index(i) < n; });
}

/// Emission and absorption from the scalar, defined for any input (NaN treated as 0).
class FuzzShader : public SegmentShader
{
public:
  SegmentRGBA Shade(double sf, double sb, double length) const override
  {
    const double s = 0.5 * (std::isfinite(sf) ? sf : 0.0) + 0.5 * (std::isfinite(sb) ? sb : 0.0);
    const double tau = 1.0 + std::min(1.0, std::fabs(s));
    SegmentRGBA r;
    r.alpha = std::isfinite(length) ? -std::expm1(-tau * length) : 1.0;
    r.color = glm::dvec3(r.alpha, 0.5 * r.alpha, 0.25 * r.alpha);
    return r;
  }
};

Camera FitCamera(const std::vector<double>& points)
{
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (std::size_t p = 0; p + 2 < points.size(); p += 3)
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], points[p + k]);
      hi[k] = std::max(hi[k], points[p + k]);
    }
  Camera camera;
  const glm::dvec3 center = 0.5 * lo + 0.5 * hi;
  const double size = std::max(glm::length(0.5 * hi - 0.5 * lo), 1e-300);
  camera.focalPoint = center;
  camera.position = center + glm::dvec3(0.3, -0.5, 2.0) * (2.0 * size);
  camera.viewUp = glm::dvec3(0.0, 1.0, 0.0);
  camera.parallel = true;
  camera.parallelScale = 1.2 * size;
  camera.width = 12;
  camera.height = 10;
  return camera;
}

/// Runs one case; returns the contract violations (empty: passed).
std::vector<std::string> RunCase(const Case& in, bool verbose)
{
  Failures f;
  CurrentCase = in.name;
  const Index np = in.NumberOfPoints(), nc = in.NumberOfCells();
  TetMesh input(PointView(in.points.data(), np), TetView(in.tets.data(), nc));

  // clean
  CleanResult clean;
  Status st;
  {
    Stage s("CleanTetrahedra");
    st = CleanTetrahedra(input, CleanOptions(), clean);
  }
  const bool idsOk = IdsInRange(in.tets, np);
  const bool coordsOk = AllFinite(in.points);
  f.Check(st.HasResult() == (idsOk && coordsOk),
    "CleanTetrahedra: status '" + st.message + "' but ids in range " + std::to_string(idsOk) +
      ", coordinates finite " + std::to_string(coordsOk));
  if (verbose)
    std::printf("  %s: %lld points %lld cells, clean: %s %s\n", in.name.c_str(), (long long)np,
      (long long)nc, st.HasResult() ? "ok" : "error", st.message.c_str());
  if (!st.HasResult())
  {
    f.Check(clean.NumberOfCells() == 0, "CleanTetrahedra: cells output with an error");
    return f.messages;
  }
  const Index cp = Index(clean.pointMap.size()), cc = clean.NumberOfCells();
  f.Check(IdsInRange(clean.pointMap, np), "CleanTetrahedra: pointMap out of range");
  f.Check(IdsInRange(clean.tets, cp), "CleanTetrahedra: output ids out of range");
  f.Check(IdsInRange(clean.cellMap, nc) && Index(clean.cellMap.size()) == cc,
    "CleanTetrahedra: cellMap wrong size or out of range");
  f.Check(cc + clean.collapsedCells + clean.degenerateCells + clean.invertedCells +
        clean.duplicateCells ==
      nc,
    "CleanTetrahedra: kept + removed cells != input cells");
  std::vector<double> points(3 * cp), scalars(cp);
  for (Index p = 0; p < cp; ++p)
  {
    std::copy_n(&in.points[3 * clean.pointMap[p]], 3, &points[3 * p]);
    scalars[p] = in.scalars[clean.pointMap[p]];
  }
  TetMesh mesh(PointView(points.data(), cp), TetView(clean.tets.data(), cc));
  const ScalarView scalarView(scalars.data(), cp);
  // properties
  MeshPropertiesResult props;
  {
    Stage s("ComputeMeshProperties");
    st = ComputeMeshProperties(mesh, scalarView, MeshPropertiesOptions(), props);
  }
  f.Check(st.HasResult(), "ComputeMeshProperties on a cleaned mesh: " + st.message);
  if (st.HasResult())
  {
    f.Check(props.numberOfInvertedCells == 0 && props.numberOfDegenerateCells == 0,
      "ComputeMeshProperties: inverted or degenerate cells left after cleaning");
    f.Check(
      Index(props.component.size()) == cc && IdsInRange(props.component, props.numberOfComponents),
      "ComputeMeshProperties: component ids out of range");
    f.Check(props.numberOfComponents <= cc && (cc == 0 || props.numberOfComponents >= 1),
      "ComputeMeshProperties: component count");
    f.Check(Index(props.cellGradients.size()) == cc, "ComputeMeshProperties: gradient count");
    f.Check(props.numberOfNonFiniteCells <= cc, "ComputeMeshProperties: non-finite count");
    for (Index t = 0; t < Index(props.cellGradients.size()); ++t)
    {
      bool finite = true;
      for (int k = 0; k < 4; ++k)
        finite = finite && std::isfinite(scalars[clean.tets[4 * t + k]]);
      const glm::dvec3& g = props.cellGradients[t];
      if (finite)
        f.Check(!std::isnan(g.x) && !std::isnan(g.y) && !std::isnan(g.z),
          "ComputeMeshProperties: NaN gradient of cell " + std::to_string(t) +
            " with finite scalars");
    }
  }

  // convexify
  ConvexifyOptions co;
  co.timeLimitSeconds = 0.5 * StageSeconds;
  co.memoryLimitMiB = 1024.0;
  ConvexifyResult cr;
  {
    Stage s("Convexify");
    st = Convexify(mesh, co, cr);
  }
  if (verbose)
    std::printf("    convexify: %s %s\n", st.HasResult() ? "ok" : "error", st.message.c_str());
  ConvexifiedMesh convex;
  if (!st.HasResult())
  {
    f.Check(cr.NumberOfImaginaryCells() == 0, "Convexify: imaginary cells with an error");
    f.Check(!st.message.empty(), "Convexify: error without a message");
  }
  else
  {
    const Index total = cp + cr.NumberOfNewPoints();
    f.Check(cr.numberOfInputPoints == cp && cr.numberOfRealCells == cc,
      "Convexify: input counts changed");
    f.Check(IdsInRange(cr.imaginaryTets, total), "Convexify: imaginary ids out of range");
    f.Check(AllFinite(cr.newPoints) || !AllFinite(points), "Convexify: non-finite new point");
    f.Check(!(cr.realVolume < 0.0) && !(cr.imaginaryVolume < 0.0), "Convexify: negative volume");
    if (cr.validated && std::isfinite(cr.hullVolume) && cr.hullVolume > 0.0)
      f.Check(std::fabs(cr.realVolume + cr.imaginaryVolume - cr.hullVolume) <= 1e-6 * cr.hullVolume,
        "Convexify: real + imaginary volume != hull volume");
    AssembleConvexified(mesh, scalarView, cr, convex);
    f.Check(Index(convex.imaginary.size()) == convex.NumberOfCells() &&
        Index(convex.scalars.size()) == convex.NumberOfPoints(),
      "AssembleConvexified: array sizes");
  }

  // edge collapse (on the convexified mesh)
  EdgeCollapseResult ec;
  bool simplified = false;
  if (convex.NumberOfCells() > 0)
  {
    TetMesh cm = convex.View();
    EdgeCollapseOptions eo;
    eo.targetFraction = 0.5;
    {
      Stage s("SimplifyByEdgeCollapse");
      st = SimplifyByEdgeCollapse(cm, convex.imaginary.data(),
        ScalarView(convex.scalars.data(), convex.NumberOfPoints()), eo, true, ec);
    }
    if (verbose)
      std::printf(
        "    edge collapse: %s %s\n", st.HasResult() ? "ok" : "error", st.message.c_str());
    simplified = st.HasResult();
    if (st.HasResult())
    {
      f.Check(IdsInRange(ec.tets, ec.NumberOfPoints()), "EdgeCollapse: ids out of range");
      f.Check(Index(ec.imaginary.size()) == ec.NumberOfCells(), "EdgeCollapse: imaginary size");
      f.Check(Index(ec.scalars.size()) == ec.NumberOfPoints(), "EdgeCollapse: scalars size");
      f.Check(AllFinite(ec.points) || !AllFinite(convex.points), "EdgeCollapse: non-finite point");
      f.Check(ec.NumberOfRealCells() <= cc, "EdgeCollapse: more real cells than the input");
      f.Check(ec.collapses == Index(ec.steps.size()), "EdgeCollapse: steps != collapses");
    }
    else
      f.Check(ec.NumberOfCells() == 0, "EdgeCollapse: cells output with an error");
  }

  // sort (the simplified mesh if any, else the convexified one, else the cleaned one)
  const std::vector<double>& sp = simplified ? ec.points
    : convex.NumberOfCells()                 ? convex.points
                                             : points;
  std::vector<std::int64_t> stets = simplified ? ec.tets
    : convex.NumberOfCells()                   ? convex.tets
                             : std::vector<std::int64_t>(clean.tets.begin(), clean.tets.end());
  std::vector<std::uint8_t> simag = simplified ? ec.imaginary
    : convex.NumberOfCells()                   ? convex.imaginary
                                               : std::vector<std::uint8_t>(cc, 0);
  TetMesh sortMesh(
    PointView(sp.data(), Index(sp.size() / 3)), TetView(stets.data(), Index(stets.size() / 4)));
  const Camera camera = FitCamera(sp);
  {
    VisibilitySorter sorter;
    sorter.SetMesh(&sortMesh);
    VisibilitySortCells cells;
    cells.imaginary = simag.data();
    sorter.SetCells(cells);
    VisibilitySortOptions so;
    so.parallel = false;
    sorter.SetOptions(so);
    {
      Stage s("VisibilitySorter");
      st = sorter.Sort(camera);
    }
    if (st.HasResult())
    {
      const std::vector<Index>& order = sorter.Result().order;
      const Index n = sortMesh.NumberOfCells();
      const Index real = Index(std::count(simag.begin(), simag.end(), 0));
      f.Check(IdsInRange(order, n), "VisibilitySorter: cell id out of range");
      std::vector<char> seen(std::size_t(n), 0);
      bool once = true, onlyReal = true;
      for (Index t : order)
        if (t >= 0 && t < n)
        {
          once = once && !seen[t];
          seen[t] = 1;
          onlyReal = onlyReal && !simag[t];
        }
      f.Check(once, "VisibilitySorter: a cell emitted twice");
      f.Check(onlyReal, "VisibilitySorter: an imaginary cell emitted");
      f.Check(Index(order.size()) == real,
        "VisibilitySorter: " + std::to_string(order.size()) + " cells emitted of " +
          std::to_string(real) + " real cells");
    }
    else
      f.Check(!st.message.empty(), "VisibilitySorter: error without a message");
  }

  // reference renderer (the cleaned mesh: the renderer draws every cell it is given)
  {
    ReferenceRenderer renderer(mesh, scalarView);
    ReferenceImage image;
    {
      Stage s("ReferenceRenderer");
      st = renderer.Prepare();
      if (st.HasResult())
        st = renderer.Render(FitCamera(points), FuzzShader(), image);
    }
    if (st.HasResult())
    {
      f.Check(image.rgba.size() == std::size_t(4 * image.width * image.height) &&
          image.width == 12 && image.height == 10,
        "ReferenceRenderer: image size");
      bool ok = true;
      for (std::size_t k = 0; k < image.rgba.size(); ++k)
        ok = ok && std::isfinite(image.rgba[k]) && image.rgba[k] >= -1e-6f &&
          (k % 4 != 3 || image.rgba[k] <= 1.0f + 1e-6f);
      f.Check(ok, "ReferenceRenderer: a pixel not finite or alpha outside [0, 1]");
    }
    else
      f.Check(!st.message.empty(), "ReferenceRenderer: error without a message");
  }
  return f.messages;
}

bool Report(const Case& c, const std::vector<std::string>& failures)
{
  for (const std::string& m : failures)
    std::fprintf(stderr, "FAIL %s: %s\n", c.name.c_str(), m.c_str());
  return failures.empty();
}

} // namespace

int main(int argc, char** argv)
{
  std::int64_t iterations = 300;
  std::uint64_t seed = 1;
  std::string corpus;
  bool verbose = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc)
      {
        std::fprintf(stderr, "gumFuzz: %s needs a value\n", a.c_str());
        std::exit(64);
      }
      return argv[++i];
    };
    if (a == "--iterations")
      iterations = std::strtoll(value(), nullptr, 10);
    else if (a == "--seed")
      seed = std::strtoull(value(), nullptr, 10);
    else if (a == "--corpus")
      corpus = value();
    else if (a == "--stage-seconds")
      StageSeconds = std::strtod(value(), nullptr);
    else if (a == "--verbose")
      verbose = true;
    else if (a == "--write-case" && i + 2 < argc)
    {
      const std::uint64_t s = std::strtoull(argv[i + 1], nullptr, 10);
      const bool ok = WriteCase(Generate(s), argv[i + 2]);
      return ok ? 0 : 1;
    }
    else
    {
      std::fprintf(stderr,
        "usage: gumFuzz [--iterations N] [--seed S] [--corpus DIR] [--stage-seconds T] "
        "[--verbose]\n       gumFuzz --write-case SEED FILE\n");
      return 64;
    }
  }
  std::thread(Watchdog).detach();
  const auto start = std::chrono::steady_clock::now();
  int failed = 0, cases = 0;
  if (!corpus.empty())
  {
    std::vector<std::string> files;
    if (DIR* d = opendir(corpus.c_str()))
    {
      while (dirent* e = readdir(d))
      {
        const std::string n = e->d_name;
        if (n.size() > 4 && n.compare(n.size() - 4, 4, ".txt") == 0)
          files.push_back(corpus + "/" + n);
      }
      closedir(d);
    }
    std::sort(files.begin(), files.end());
    if (files.empty())
    {
      std::fprintf(stderr, "FAIL corpus %s: no .txt files\n", corpus.c_str());
      ++failed;
    }
    for (const std::string& file : files)
    {
      Case c;
      std::string error;
      ++cases;
      if (!ReadCase(file, c, error))
      {
        std::fprintf(stderr, "FAIL %s: unreadable corpus file: %s\n", file.c_str(), error.c_str());
        ++failed;
        continue;
      }
      failed += Report(c, RunCase(c, verbose)) ? 0 : 1;
    }
  }
  for (std::int64_t k = 0; k < iterations; ++k)
  {
    const Case c = Generate(seed + std::uint64_t(k));
    ++cases;
    failed += Report(c, RunCase(c, verbose)) ? 0 : 1;
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("gumFuzz: %d cases (%lld seeds from %llu%s%s), %d failed, %.1f s\n", cases,
    (long long)iterations, (unsigned long long)seed, corpus.empty() ? "" : ", corpus ",
    corpus.c_str(), failed, seconds);
  return failed ? 1 : 0;
}
