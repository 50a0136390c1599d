// SPDX-License-Identifier: BSD-3-Clause
#include "gumVisibilitySort.h"

#include "gumSortGlue.h"

#include <vtkCamera.h>
#include <vtkDataSet.h>
#include <vtkIdTypeArray.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkPiecewiseFunction.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(gumVisibilitySort);
vtkCxxSetObjectMacro(gumVisibilitySort, ScalarOpacity, vtkPiecewiseFunction);

struct gumVisibilitySort::Internals
{
  gumSortSession Session;
  std::vector<std::int64_t> Fallback; ///< order for input the core cannot sort
  std::string LastWarning;
  bool UsingFallback = false;
};

gumVisibilitySort::gumVisibilitySort() : Internal(new Internals)
{
  this->SetImaginaryArrayName("Imaginary");
  this->Batch = vtkIdTypeArray::New();
  this->Batch->SetNumberOfComponents(1);
}

gumVisibilitySort::~gumVisibilitySort()
{
  this->SetImaginaryArrayName(nullptr);
  this->SetScalarArrayName(nullptr);
  this->SetScalarOpacity(nullptr);
  this->Batch->Delete();
}

void gumVisibilitySort::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  gumPrintSortProperties(os, indent, this);
  os << indent << "Parallel: " << this->Parallel << "\n";
  gumPrintSortStatistics(os, indent, this->Statistics);
  os << indent << "NumberOfSorts: " << this->NumberOfSorts << "\n";
  os << indent << "NumberOfTraversals: " << this->NumberOfTraversals << "\n";
  os << indent << "NumberOfCellsReturned: " << this->NumberOfCellsReturned << "\n";
  os << indent << "MemoryInBytes: " << this->MemoryInBytes << "\n";
}

const char* gumVisibilitySort::GetMethodAsString()
{
  return gumSortMethodName(this->Method);
}

void gumVisibilitySort::SortFallback()
{
  // cell bounding-box centres by depth along the view direction (vtkCellCenterDepthSort's idea)
  Internals& in = *this->Internal;
  in.UsingFallback = true;
  in.Fallback.clear();
  vtkDataSet* data = this->Input;
  const vtkIdType n = data ? data->GetNumberOfCells() : 0;
  if (n == 0 || !this->Camera)
  {
    return;
  }
  const gum::Camera camera = gumCameraFromVTK(this->Camera, this->InverseModelTransform);
  const glm::dvec3 towardsEye = camera.position - camera.focalPoint;
  std::vector<std::pair<double, std::int64_t>> keyed(static_cast<std::size_t>(n));
  for (vtkIdType c = 0; c < n; ++c)
  {
    double b[6];
    data->GetCellBounds(c, b);
    const glm::dvec3 centre(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
    keyed[c] = { glm::dot(centre, towardsEye), std::int64_t(c) };
  }
  std::sort(keyed.begin(), keyed.end());
  in.Fallback.reserve(keyed.size());
  for (const auto& k : keyed)
  {
    in.Fallback.push_back(k.second);
  }
  if (this->Direction == FRONT_TO_BACK)
  {
    std::reverse(in.Fallback.begin(), in.Fallback.end());
  }
  this->Order = in.Fallback.data();
  this->OrderSize = vtkIdType(in.Fallback.size());
  this->Statistics.NumberOfEmittedCells = this->OrderSize;
}

void gumVisibilitySort::InitTraversal()
{
  Internals& in = *this->Internal;
  ++this->NumberOfTraversals;
  this->Cursor = 0;
  this->NumberOfCellsReturned = 0;
  this->Order = nullptr;
  this->OrderSize = 0;
  this->Statistics.NumberOfEmittedCells = 0;
  in.UsingFallback = false;
  if (!this->Input)
  {
    vtkErrorMacro("No input to sort.");
    return;
  }
  if (!this->Camera)
  {
    vtkErrorMacro("Set a camera before sorting cells.");
    return;
  }
  if (this->Input->GetNumberOfCells() == 0)
  {
    return;
  }
  vtkUnstructuredGrid* grid = vtkUnstructuredGrid::SafeDownCast(this->Input);
  std::string error;
  if (!grid)
  {
    error = std::string("the input is a ") + this->Input->GetClassName() +
      ", not a vtkUnstructuredGrid of tetrahedra";
  }
  if (!grid || !gumUpdateSortSession(in.Session, this, grid, error))
  {
    if (error != in.LastWarning)
    {
      vtkWarningMacro(<< "Cannot sort exactly (" << error
                      << "); cells are ordered by the depth of their bounding-box centres.");
      in.LastWarning = error;
    }
    this->SortFallback();
    return;
  }

  gum::VisibilitySortOptions options = gumSortOptions(this);
  options.parallel = this->Parallel;
  options.frontToBack = this->Direction == FRONT_TO_BACK;
  gum::VisibilitySorter& sorter = in.Session.Sorter();
  sorter.SetOptions(options);
  const gum::Camera camera = gumCameraFromVTK(this->Camera, this->InverseModelTransform);
  const gum::Status st = sorter.Sort(camera);
  if (!st.HasResult())
  {
    if (st.message != in.LastWarning)
    {
      vtkErrorMacro(<< "Visibility sort failed: " << st.message);
      in.LastWarning = st.message;
    }
    this->SortFallback();
    return;
  }
  // warn only where VTK's picture may be wrong (VTK's projected tetra cannot composite the
  // clusters of a cycle); edge-on faces and components ordered by occlusion constraints are
  // exact: statistics, Debug
  const gum::Status picture = sorter.PictureWarnings(false);
  if (picture.code == gum::Status::Code::Warning && picture.message != in.LastWarning)
  {
    vtkWarningMacro(<< picture.message);
    in.LastWarning = picture.message;
  }
  else if (st.code == gum::Status::Code::Warning)
  {
    vtkDebugMacro(<< st.message);
  }
  const gum::VisibilitySortResult& result = sorter.Result();
  const gum::VisibilitySortStatistics& s = result.statistics;
  this->Order = result.order.data();
  this->OrderSize = vtkIdType(result.order.size());
  if (s.reused)
  {
    // the statistics of the sort that computed the order stay, but for these
    this->Statistics.LastSortReused = true;
    this->Statistics.SortTime = 0.0;
    this->Statistics.NumberOfEmittedCells = this->OrderSize;
  }
  else
  {
    gumFillSortStatistics(this->Statistics, s, this->OrderSize);
    ++this->NumberOfSorts;
    this->MemoryInBytes = vtkIdType(s.memoryBytes);
  }
}

vtkIdTypeArray* gumVisibilitySort::GetNextCells()
{
  if (!this->Order || this->Cursor >= this->OrderSize)
  {
    return nullptr;
  }
  const vtkIdType count =
    std::min<vtkIdType>(this->MaxCellsReturned, this->OrderSize - this->Cursor);
  this->Batch->SetNumberOfTuples(count);
  vtkIdType* out = this->Batch->GetPointer(0);
  const std::int64_t* in = this->Order + this->Cursor;
  for (vtkIdType k = 0; k < count; ++k)
  {
    out[k] = vtkIdType(in[k]);
  }
  this->Cursor += count;
  this->NumberOfCellsReturned += count;
  return this->Batch;
}

void gumVisibilitySort::GetSortedCells(vtkIdTypeArray* cells)
{
  if (!cells)
  {
    return;
  }
  cells->SetNumberOfComponents(1);
  cells->SetNumberOfTuples(this->OrderSize);
  for (vtkIdType k = 0; k < this->OrderSize; ++k)
  {
    cells->SetValue(k, vtkIdType(this->Order[k]));
  }
}

void gumVisibilitySort::GetClusters(vtkIdTypeArray* clusters)
{
  if (!clusters)
  {
    return;
  }
  clusters->SetNumberOfComponents(2);
  clusters->SetNumberOfTuples(0);
  if (this->Internal->UsingFallback || !this->Order)
  {
    return;
  }
  for (const gum::SortCluster& c : this->Internal->Session.Sorter().Result().clusters)
  {
    clusters->InsertNextTuple2(double(c.begin), double(c.size));
  }
}
