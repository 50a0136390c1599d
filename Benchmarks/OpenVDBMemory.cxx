// SPDX-License-Identifier: BSD-3-Clause
// gumOpenVDBMemory: the memory of OpenVDB's tolerance-pruned tree of a volume, the comparison of
// Benchmarks/gumBenchAdaptiveTexture.py (adaptive volume textures, thesis §5.3). Not a gum
// component: built only when OpenVDB is found (Debian's libopenvdb-dev), never by the tests.
//
//   usage: gumOpenVDBMemory RAW NX NY NZ BACKGROUND TOLERANCE
// RAW: NX*NY*NZ float32 values, x fastest. The dense volume is copied into a FloatGrid with
// voxels within TOLERANCE/2 of BACKGROUND left inactive (tools::copyFromDense), then the tree is
// pruned with TOLERANCE/2 (tools::prune: nodes whose values lie within it of their median become
// tiles), so every voxel stays within TOLERANCE. Prints one line:
//   memory_bytes,max_error,rms_error,active_voxels,seconds
#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/Prune.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

int main(int argc, char** argv)
{
  if (argc != 7)
  {
    std::fprintf(stderr, "usage: %s RAW NX NY NZ BACKGROUND TOLERANCE\n", argv[0]);
    return 2;
  }
  const int nx = std::atoi(argv[2]), ny = std::atoi(argv[3]), nz = std::atoi(argv[4]);
  const float background = float(std::atof(argv[5]));
  const float tolerance = float(std::atof(argv[6]));
  std::vector<float> v(std::size_t(nx) * ny * nz);
  std::ifstream in(argv[1], std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(v.data()), std::streamsize(v.size() * sizeof(float))))
  {
    std::fprintf(stderr, "cannot read %zu floats from %s\n", v.size(), argv[1]);
    return 1;
  }
  openvdb::initialize();
  const auto t0 = std::chrono::steady_clock::now();
  const openvdb::CoordBBox box(openvdb::Coord(0, 0, 0), openvdb::Coord(nx - 1, ny - 1, nz - 1));
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(box, v.data());
  openvdb::FloatGrid::Ptr grid = openvdb::FloatGrid::create(background);
  openvdb::tools::copyFromDense(dense, *grid, 0.5f * tolerance);
  openvdb::tools::prune(grid->tree(), 0.5f * tolerance);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  auto acc = grid->getConstAccessor();
  double maxErr = 0.0, sumSq = 0.0;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
      {
        const double d = double(acc.getValue(openvdb::Coord(x, y, z))) -
          double(v[std::size_t(x) + std::size_t(nx) * (std::size_t(y) + std::size_t(ny) * z)]);
        maxErr = std::max(maxErr, std::abs(d));
        sumSq += d * d;
      }
  std::printf("%llu,%.9g,%.9g,%llu,%.6f\n", (unsigned long long)grid->memUsage(), maxErr,
    std::sqrt(sumSq / double(v.size())), (unsigned long long)grid->activeVoxelCount(), seconds);
  return 0;
}
