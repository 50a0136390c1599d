// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of the core mesh model (thesis D1-D3): time to build the face-neighbour table,
// vertex->cell table, outward normals, exact orientations and linear functions, for generated
// meshes of growing size (and the time to generate them). One CSV row per (mesh, cells, stage): median of `repeats` runs.
//   usage: gumBenchMeshModel [repeats=5] [maxCells=1000000]
#include "BenchUtilities.h"
#include "gum/Generators.h"
#include "gum/TetMesh.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

using gumbench::TimeIt;

int main(int argc, char** argv)
{
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 5;
  const long long maxCells = argc > 2 ? std::atoll(argv[2]) : 1000000;
  // bytes_per_tet: generate = the owned mesh (points, cells, scalars); adjacency..linear_functions =
  // what the stage adds to the derived tables; all_tables = everything the TetMesh holds
  std::printf("mesh,cells,points,stage,seconds,bytes_per_tet\n");
  for (const char* name : { "SphereDistance", "TrefoilTube", "HeatSink" })
  {
    for (long long target : { 10000LL, 100000LL, 1000000LL, 5000000LL })
    {
      if (target > maxCells)
      {
        continue;
      }
      gum::GeneratorOptions options;
      options.targetCells = target;
      gum::TetMeshData data;
      bool generated = true;
      const double generate = TimeIt(repeats, [&]() {
        data = gum::TetMeshData();
        generated = gum::GenerateByName(name, options, data).HasResult();
      });
      if (!generated)
      {
        std::fprintf(stderr, "generation of %s failed\n", name);
        return 1;
      }
      const gum::ScalarView scalars(data.scalars.data(), data.NumberOfPoints());
      auto row = [&](const char* stage, double s, double bytes) {
        std::printf("%s,%lld,%lld,%s,%.6f,%.1f\n", name, (long long)data.NumberOfCells(),
          (long long)data.NumberOfPoints(), stage, s, bytes);
        std::fflush(stdout);
      };
      row("generate", generate,
        double(sizeof(double) * data.points.size() + sizeof(std::int64_t) * data.tets.size() +
          sizeof(double) * data.scalars.size()) /
          double(data.NumberOfCells()));
      // bytes_per_tet: what each stage adds to the tables held by the TetMesh
      gum::TetMesh m = data.View();
      double s = TimeIt(repeats, [&]() {
        m = data.View();
        m.BuildAdjacency();
      });
      std::size_t held = m.MemoryInBytes();
      const double n = double(data.NumberOfCells());
      row("adjacency", s, double(held) / n);
      s = TimeIt(repeats, [&]() { m.BuildVertexCells(); });
      row("vertex_cells", s, double(m.MemoryInBytes() - held) / n);
      held = m.MemoryInBytes();
      s = TimeIt(repeats, [&]() { m.BuildFaceNormals(); });
      row("face_normals", s, double(m.MemoryInBytes() - held) / n);
      held = m.MemoryInBytes();
      s = TimeIt(repeats, [&]() {
        volatile auto o = m.ComputeOrientations();
        (void)o;
      });
      row("orientations_exact", s, 1.0); // a temporary int8 per cell, not held
      s = TimeIt(repeats, [&]() { m.BuildLinearFunctions(scalars); });
      row("linear_functions", s, double(m.MemoryInBytes() - held) / n);
      row("all_tables", 0.0, double(m.MemoryInBytes()) / double(data.NumberOfCells()));
    }
  }
  return 0;
}
