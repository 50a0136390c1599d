// SPDX-License-Identifier: BSD-3-Clause
#include "gumVisibilitySortFilter.h"

#include "gumSortGlue.h"
#include "gumCellHelpers.h"
#include "gumProgressAdapter.h"
#include "gumStatusAdapter.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <vector>

vtkStandardNewMacro(gumVisibilitySortFilter);
vtkCxxSetObjectMacro(gumVisibilitySortFilter, Camera, vtkCamera);
vtkCxxSetObjectMacro(gumVisibilitySortFilter, ScalarOpacity, vtkPiecewiseFunction);

gumVisibilitySortFilter::gumVisibilitySortFilter() : Session(new gumSortSession)
{
  this->SetImaginaryArrayName("Imaginary");
}

gumVisibilitySortFilter::~gumVisibilitySortFilter()
{
  this->SetCamera(nullptr);
  this->SetScalarOpacity(nullptr);
  this->SetImaginaryArrayName(nullptr);
  this->SetScalarArrayName(nullptr);
}

void gumVisibilitySortFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  gumPrintSortProperties(os, indent, this);
  os << indent << "FrontToBack: " << this->FrontToBack << "\n";
  os << indent << "CameraPosition: " << this->CameraPosition[0] << " " << this->CameraPosition[1]
     << " " << this->CameraPosition[2] << "\n";
  os << indent << "CameraFocalPoint: " << this->CameraFocalPoint[0] << " "
     << this->CameraFocalPoint[1] << " " << this->CameraFocalPoint[2] << "\n";
  os << indent << "ParallelProjection: " << this->ParallelProjection << "\n";
  os << indent << "Camera: " << this->Camera << "\n";
  gumPrintSortStatistics(os, indent, this->Statistics);
}

vtkMTimeType gumVisibilitySortFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Camera)
  {
    t = std::max(t, this->Camera->GetMTime());
  }
  if (this->ScalarOpacity)
  {
    t = std::max(t, this->ScalarOpacity->GetMTime());
  }
  return t;
}

namespace
{
void SetFieldDouble(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, value);
  fd->RemoveArray(name);
  fd->AddArray(a);
}
} // namespace

int gumVisibilitySortFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  this->Statistics = gumSortStatistics();
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkWarningMacro("The input has no cells; the output is empty.");
    return 1;
  }
  std::string error;
  if (!gumUpdateSortSession(*this->Session, this, input, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  gum::Camera camera;
  if (this->Camera)
  {
    camera = gumCameraFromVTK(this->Camera, nullptr);
  }
  else
  {
    camera.position =
      glm::dvec3(this->CameraPosition[0], this->CameraPosition[1], this->CameraPosition[2]);
    camera.focalPoint =
      glm::dvec3(this->CameraFocalPoint[0], this->CameraFocalPoint[1], this->CameraFocalPoint[2]);
    camera.viewUp = glm::dvec3(this->CameraViewUp[0], this->CameraViewUp[1], this->CameraViewUp[2]);
    camera.parallel = this->ParallelProjection != 0;
  }
  gum::VisibilitySortOptions options = gumSortOptions(this);
  options.frontToBack = this->FrontToBack;
  gum::VisibilitySorter& sorter = this->Session->Sorter();
  sorter.SetOptions(options);
  gumProgressAdapter progress(this, 0.0, 0.8);
  const gum::Status st = sorter.Sort(camera, &progress);
  const gumOutcome checked = gumCheckStatus(this, st, "Visibility sort");
  if (checked != gumOutcome::Continue)
  {
    return gumRequestDataResult(checked);
  }
  const gum::VisibilitySortResult& result = sorter.Result();
  const gum::VisibilitySortStatistics& s = result.statistics;
  const std::vector<gum::Index>& order = result.order;
  const vtkIdType m = vtkIdType(order.size());

  // the cells in compositing order
  const gum::TetMesh& mesh = this->Session->Mesh();
  std::vector<gum::Index> tets(static_cast<std::size_t>(4 * m));
  for (vtkIdType r = 0; r < m; ++r)
  {
    for (int k = 0; k < 4; ++k)
    {
      tets[std::size_t(4 * r + k)] = mesh.Tets().Vertex(order[r], k);
    }
  }
  output->SetPoints(input->GetPoints());
  output->GetPointData()->PassData(input->GetPointData());
  output->SetCells(VTK_TETRA, gumMakeTetCells(tets));
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyAllocate(inCD, m);
  vtkNew<vtkIdTypeArray> rank;
  rank->SetName("gumSortRank");
  rank->SetNumberOfValues(m);
  vtkNew<vtkIntArray> cluster;
  cluster->SetName("gumClusterId");
  cluster->SetNumberOfValues(m);
  cluster->FillValue(-1);
  vtkNew<vtkIdTypeArray> original;
  original->SetName("gumOriginalCellId");
  original->SetNumberOfValues(m);
  for (vtkIdType r = 0; r < m; ++r)
  {
    outCD->CopyData(inCD, vtkIdType(order[r]), r);
    rank->SetValue(r, r);
    original->SetValue(r, vtkIdType(order[r]));
  }
  for (std::size_t c = 0; c < result.clusters.size(); ++c)
  {
    const gum::SortCluster& range = result.clusters[c];
    for (gum::Index r = range.begin; r < range.begin + range.size; ++r)
    {
      cluster->SetValue(vtkIdType(r), int(c));
    }
  }
  outCD->AddArray(rank);
  outCD->AddArray(cluster);
  outCD->AddArray(original);

  vtkFieldData* fd = output->GetFieldData();
  fd->ShallowCopy(input->GetFieldData());
  vtkNew<vtkStringArray> method;
  method->SetName("gumSortMethod");
  method->InsertNextValue(gum::SortMethodName(s.method));
  fd->RemoveArray("gumSortMethod");
  fd->AddArray(method);
  gumSetFieldValue(fd, "gumNumberOfCycles", s.cycles);
  gumSetFieldValue(fd, "gumLargestCycle", s.largestCycle);
  gumSetFieldValue(fd, "gumNumberOfCellsInCycles", s.cellsInCycles);
  gumSetFieldValue(fd, "gumNumberOfEdgeOnFaces", s.edgeOnFaces);
  gumSetFieldValue(fd, "gumNumberOfOcclusionEdges", s.occlusionEdges);
  gumSetFieldValue(fd, "gumNumberOfEmittedCells", m);
  SetFieldDouble(fd, "gumPhase2Seconds", s.phase2Seconds);
  SetFieldDouble(fd, "gumPhase3Seconds", s.phase3Seconds);
  SetFieldDouble(fd, "gumSortSeconds", s.reused ? 0.0 : s.totalSeconds);

  gumFillSortStatistics(this->Statistics, s, m);
  gumFinishExecution(this, { output }); // an abort asked for at the end empties it
  return 1;
}
