// SPDX-License-Identifier: BSD-3-Clause
#include "gumSortGlue.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkMatrix4x4.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>

gum::Camera gumCameraFromVTK(vtkCamera* camera, vtkMatrix4x4* inverseModel)
{
  gum::Camera c;
  if (!camera)
  {
    return c;
  }
  double position[4], focal[4], up[4];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  position[3] = focal[3] = 1.0;
  up[3] = 0.0;
  if (inverseModel)
  {
    inverseModel->MultiplyPoint(position, position);
    inverseModel->MultiplyPoint(focal, focal);
    inverseModel->MultiplyPoint(up, up);
    for (int k = 0; k < 3; ++k)
    {
      if (position[3] != 0.0 && position[3] != 1.0)
      {
        position[k] /= position[3];
      }
      if (focal[3] != 0.0 && focal[3] != 1.0)
      {
        focal[k] /= focal[3];
      }
    }
  }
  c.position = glm::dvec3(position[0], position[1], position[2]);
  c.focalPoint = glm::dvec3(focal[0], focal[1], focal[2]);
  c.viewUp = glm::dvec3(up[0], up[1], up[2]);
  c.parallel = camera->GetParallelProjection() != 0;
  c.viewAngle = camera->GetViewAngle();
  c.parallelScale = camera->GetParallelScale();
  return c;
}

const char* gumSortMethodName(int method)
{
  return gum::SortMethodName(gum::SortMethod(std::clamp(method, 0, 5)));
}

void gumFillSortStatistics(
  gumSortStatistics& out, const gum::VisibilitySortStatistics& s, vtkIdType emitted)
{
  out.NumberOfCycles = vtkIdType(s.cycles);
  out.LargestCycle = vtkIdType(s.largestCycle);
  out.NumberOfCellsInCycles = vtkIdType(s.cellsInCycles);
  out.NumberOfEdgeOnFaces = vtkIdType(s.edgeOnFaces);
  out.NumberOfOcclusionEdges = vtkIdType(s.occlusionEdges);
  out.NumberOfEmittedCells = emitted;
  out.Phase2Time = s.phase2Seconds;
  out.Phase3Time = s.phase3Seconds;
  out.SortTime = s.reused ? 0.0 : s.totalSeconds;
  out.LastSortReused = s.reused;
}

void gumPrintSortStatistics(ostream& os, vtkIndent indent, const gumSortStatistics& s)
{
  os << indent << "NumberOfCycles: " << s.NumberOfCycles << "\n";
  os << indent << "LargestCycle: " << s.LargestCycle << "\n";
  os << indent << "NumberOfCellsInCycles: " << s.NumberOfCellsInCycles << "\n";
  os << indent << "NumberOfEdgeOnFaces: " << s.NumberOfEdgeOnFaces << "\n";
  os << indent << "NumberOfOcclusionEdges: " << s.NumberOfOcclusionEdges << "\n";
  os << indent << "NumberOfEmittedCells: " << s.NumberOfEmittedCells << "\n";
  os << indent << "Phase2Time: " << s.Phase2Time << "\n";
  os << indent << "Phase3Time: " << s.Phase3Time << "\n";
  os << indent << "SortTime: " << s.SortTime << "\n";
  os << indent << "LastSortReused: " << s.LastSortReused << "\n";
}

gumSortSession::gumSortSession() = default;
gumSortSession::~gumSortSession() = default;

bool gumSortSession::Update(vtkUnstructuredGrid* grid, const char* imaginaryArray,
  vtkPiecewiseFunction* opacity, const char* scalars, std::string& error)
{
  if (!grid)
  {
    error = "no input";
    return false;
  }
  vtkMTimeType gridTime = grid->GetMTime();
  if (grid->GetPoints())
  {
    gridTime = std::max(gridTime, grid->GetPoints()->GetMTime());
    gridTime = std::max(gridTime, grid->GetPoints()->GetData()->GetMTime());
  }
  if (grid->GetCells())
  {
    gridTime = std::max(gridTime, grid->GetCells()->GetMTime());
  }
  if (grid == this->FailedGrid && gridTime == this->FailedTime)
  {
    error = this->FailedError; // unchanged bad input: not checked again every frame
    return false;
  }
  if (grid != this->Grid || gridTime != this->GridTime)
  {
    // the views are rebuilt, so the sorter's phase I (the mesh's adjacency) is too
    this->Grid = nullptr;
    this->TheSorter.SetMesh(nullptr);
    if (!this->Adapter.SetInput(grid, error))
    {
      this->FailedGrid = grid;
      this->FailedTime = gridTime;
      this->FailedError = error;
      return false;
    }
    // cells without shared points sort as their merged twin (issue 15)
    this->Adapter.Mesh().SetFaceMatching(gum::TetMesh::FaceMatching::ByPosition);
    this->FailedGrid = nullptr;
    this->Grid = grid;
    this->GridTime = gridTime;
    ++this->MeshVersion;
    this->TheSorter.SetMesh(&this->Adapter.Mesh(), this->MeshVersion);
    this->FlagsKey.clear();
  }

  // flags: imaginary cells and invisible cells; rebuilt when an array or the function changed
  const vtkIdType n = grid->GetNumberOfCells();
  vtkDataArray* imaginary =
    imaginaryArray && *imaginaryArray ? grid->GetCellData()->GetArray(imaginaryArray) : nullptr;
  vtkDataArray* values = nullptr;
  if (opacity)
  {
    values = scalars && *scalars ? grid->GetPointData()->GetArray(scalars)
                                 : grid->GetPointData()->GetScalars();
  }
  if (opacity && scalars && *scalars && !values)
  {
    // issue 14: a misspelt name silently culled nothing
    error = std::string("ScalarArrayName '") + scalars +
      "' names no point array of the input (the ScalarOpacity culling needs it)";
    return false;
  }
  vtkMTimeType flagsTime = this->GridTime;
  if (imaginary)
  {
    flagsTime = std::max(flagsTime, imaginary->GetMTime());
  }
  if (opacity)
  {
    flagsTime = std::max(flagsTime, opacity->GetMTime());
  }
  if (values)
  {
    flagsTime = std::max(flagsTime, values->GetMTime());
  }
  std::string key = std::string(imaginary ? "i" : "-") + (values ? "v" : "-") +
    std::to_string(reinterpret_cast<std::uintptr_t>(imaginary)) + ":" +
    std::to_string(reinterpret_cast<std::uintptr_t>(values)) + ":" +
    std::to_string(reinterpret_cast<std::uintptr_t>(opacity));
  if (key != this->FlagsKey || flagsTime != this->FlagsTime)
  {
    this->FlagsKey = key;
    this->FlagsTime = flagsTime;
    ++this->FlagsVersion;
    this->Imaginary.clear();
    this->Visible.clear();
    this->Invisible = 0;
    this->ImaginaryCount = 0;
    if (imaginary && imaginary->GetNumberOfTuples() == n)
    {
      this->Imaginary.resize(std::size_t(n));
      for (vtkIdType c = 0; c < n; ++c)
      {
        this->Imaginary[c] = imaginary->GetComponent(c, 0) != 0.0;
        this->ImaginaryCount += this->Imaginary[c];
      }
    }
    if (opacity && values && values->GetNumberOfTuples() == grid->GetNumberOfPoints())
    {
      std::vector<double> nodes;
      const int size = opacity->GetSize();
      for (int k = 0; k < size; ++k)
      {
        double node[4];
        opacity->GetNodeValue(k, node);
        nodes.push_back(node[0]);
        nodes.push_back(node[1]);
      }
      gum::Index hidden = 0;
      const gum::Status st = gum::ComputeVisibleCells(
        this->Adapter.Mesh(), this->Adapter.Scalars(values), nodes, this->Visible, &hidden);
      if (!st.HasResult())
      {
        this->Visible.clear();
      }
      this->Invisible = vtkIdType(hidden);
    }
    gum::VisibilitySortCells cells;
    cells.imaginary = this->Imaginary.empty() ? nullptr : this->Imaginary.data();
    cells.visible = this->Visible.empty() ? nullptr : this->Visible.data();
    cells.version = this->FlagsVersion;
    this->TheSorter.SetCells(cells);
  }
  return true;
}
