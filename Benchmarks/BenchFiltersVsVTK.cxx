// SPDX-License-Identifier: BSD-3-Clause
// gum's preparation filters next to what a VTK user would pick instead, in the same run, on the
// same data. One CSV row per (task, method, cells): median seconds of `repeats` runs and the
// quality figures that make the two comparable:
//   adjacency       gum::TetMesh::BuildAdjacency  vs  vtkUnstructuredGrid::BuildLinks +
//                   GetCellNeighbors for every face (both exact; "boundary_faces" must agree)
//   tetrahedralize  gumTetrahedralize             vs  vtkDataSetTriangleFilter on a curvilinear
//                   grid ("boundary_faces" above the exact count = cracks; "inverted" cells)
//   clean           gumCleanTetrahedra            vs  vtkStaticCleanUnstructuredGrid on a mesh
//                   with every point duplicated ("points" left; "degenerate" cells left)
//   usage: gumBenchFiltersVsVTK [repeats=3] [maxCells=1000000]
#include "BenchUtilities.h"
#include "gumCleanTetrahedra.h"
#include "gumMeshSource.h"
#include "gumTetMeshAdapter.h"
#include "gumTetrahedralize.h"

#include "gum/Predicates.h"
#include "gum/TetMesh.h"

#include <vtkAppendFilter.h>
#include <vtkCellArray.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkStaticCleanUnstructuredGrid.h>
#include <vtkStructuredGrid.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

using gumbench::TimeIt;

namespace
{
/// Boundary faces and inverted cells of a tet grid, by gum's exact tables (the referee).
void Quality(vtkUnstructuredGrid* ug, long long& boundary, long long& inverted, long long& flat,
  long long& nonManifold)
{
  gumTetMeshAdapter adapter;
  std::string error;
  adapter.SetInput(ug, error);
  gum::TetMesh& m = adapter.Mesh();
  m.BuildAdjacency();
  boundary = (long long)m.BoundaryFaces().size();
  nonManifold = (long long)m.NumberOfNonManifoldFaces();
  inverted = flat = 0;
  for (std::int8_t o : m.ComputeOrientations())
  {
    inverted += o < 0;
    flat += o == 0;
  }
}

vtkSmartPointer<vtkStructuredGrid> Curvilinear(int n)
{
  // a quarter annulus shell, n x 2n x n points
  const int nr = n, nt = 2 * n, nz = n;
  auto sg = vtkSmartPointer<vtkStructuredGrid>::New();
  sg->SetDimensions(nr, nt, nz);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nt; ++j)
      for (int i = 0; i < nr; ++i)
      {
        const double r = 1.0 + double(i) / (nr - 1), t = 1.5707963 * j / (nt - 1);
        pts->InsertNextPoint(r * std::cos(t), r * std::sin(t), 0.5 * k / (nz - 1));
      }
  sg->SetPoints(pts);
  return sg;
}
} // namespace

int main(int argc, char** argv)
{
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 3;
  const long long maxCells = argc > 2 ? std::atoll(argv[2]) : 1000000;
  std::printf(
    "task,method,cells,seconds,boundary_faces,nonmanifold_faces,inverted,degenerate,points\n");
  auto row = [](const char* task, const char* method, long long cells, double s, long long b,
               long long nm, long long inv, long long deg, long long pts) {
    std::printf(
      "%s,%s,%lld,%.6f,%lld,%lld,%lld,%lld,%lld\n", task, method, cells, s, b, nm, inv, deg, pts);
    std::fflush(stdout);
  };

  for (long long target : { 10000LL, 100000LL, 1000000LL })
  {
    if (target > maxCells)
      continue;
    // ---- adjacency ------------------------------------------------------------------------
    vtkNew<gumMeshSource> src;
    src->SetMeshType(gumMeshSource::TREFOIL_TUBE);
    src->SetTargetNumberOfCells(target);
    src->Update();
    vtkUnstructuredGrid* ug = src->GetOutput();
    const long long n = ug->GetNumberOfCells();
    long long gumBoundary = 0;
    double s = TimeIt(repeats, [&]() {
      // what gumMeshProperties does: zero-copy views over the grid's arrays, then the table
      gumTetMeshAdapter adapter;
      std::string error;
      adapter.SetInput(ug, error);
      gum::TetMesh& m = adapter.Mesh();
      m.BuildAdjacency();
      gumBoundary = (long long)m.BoundaryFaces().size();
    });
    row("adjacency", "gum", n, s, gumBoundary, 0, 0, 0, ug->GetNumberOfPoints());
    long long vtkBoundary = 0;
    s = TimeIt(repeats, [&]() {
      vtkNew<vtkUnstructuredGrid> copy;
      copy->ShallowCopy(ug);
      copy->BuildLinks();
      vtkNew<vtkIdList> face, nbrs;
      face->SetNumberOfIds(3);
      vtkBoundary = 0;
      for (vtkIdType c = 0; c < n; ++c)
      {
        vtkIdType npts;
        const vtkIdType* cell;
        copy->GetCellPoints(c, npts, cell);
        for (int i = 0; i < 4; ++i)
        {
          for (int k = 0; k < 3; ++k)
            face->SetId(k, cell[gum::TetMesh::FaceVertex[i][k]]);
          copy->GetCellNeighbors(c, face, nbrs);
          vtkBoundary += nbrs->GetNumberOfIds() == 0;
        }
      }
    });
    row("adjacency", "vtk_BuildLinks_GetCellNeighbors", n, s, vtkBoundary, 0, 0, 0,
      ug->GetNumberOfPoints());

    // ---- tetrahedralize a curvilinear grid ------------------------------------------------
    const int g = std::max(4, int(std::cbrt(double(target) / 10.0)) + 1);
    auto sg = Curvilinear(g);
    vtkNew<gumTetrahedralize> gt;
    gt->SetInputData(sg);
    s = TimeIt(repeats, [&]() {
      gt->Modified();
      gt->Update();
    });
    long long b, inv, deg, nm;
    Quality(gt->GetOutput(), b, inv, deg, nm);
    row("tetrahedralize", "gum", gt->GetOutput()->GetNumberOfCells(), s, b, nm, inv, deg,
      gt->GetOutput()->GetNumberOfPoints());
    vtkNew<vtkDataSetTriangleFilter> vt;
    vt->SetInputData(sg);
    s = TimeIt(repeats, [&]() {
      vt->Modified();
      vt->Update();
    });
    Quality(vt->GetOutput(), b, inv, deg, nm);
    row("tetrahedralize", "vtk_DataSetTriangleFilter", vt->GetOutput()->GetNumberOfCells(), s, b,
      nm, inv, deg, vt->GetOutput()->GetNumberOfPoints());

    // ---- clean a mesh whose points are all duplicated -------------------------------------
    vtkNew<vtkAppendFilter> twice;
    twice->AddInputData(ug);
    twice->AddInputData(ug);
    twice->MergePointsOff();
    twice->Update();
    vtkNew<gumCleanTetrahedra> gc;
    gc->SetInputData(twice->GetOutput());
    s = TimeIt(repeats, [&]() {
      gc->Modified();
      gc->Update();
    });
    Quality(gc->GetOutput(), b, inv, deg, nm);
    row("clean", "gum", gc->GetOutput()->GetNumberOfCells(), s, b, nm, inv, deg,
      gc->GetOutput()->GetNumberOfPoints());
    vtkNew<vtkStaticCleanUnstructuredGrid> vc;
    vc->SetInputData(twice->GetOutput());
    vc->SetTolerance(0.0);
    s = TimeIt(repeats, [&]() {
      vc->Modified();
      vc->Update();
    });
    Quality(vc->GetOutput(), b, inv, deg, nm);
    row("clean", "vtk_StaticCleanUnstructuredGrid", vc->GetOutput()->GetNumberOfCells(), s, b, nm,
      inv, deg, vc->GetOutput()->GetNumberOfPoints());
  }
  return 0;
}
