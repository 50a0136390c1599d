// SPDX-License-Identifier: BSD-3-Clause
#include "gumMeshSource.h"

#include "gumCellHelpers.h"
#include "gumProgressAdapter.h"
#include "gumStatusAdapter.h"

#include "gum/Generators.h"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>

vtkStandardNewMacro(gumMeshSource);

namespace
{
const char* const MeshNames[] = { "SphereDistance", "TrefoilTube", "HeatSink", "ThreeTetCycle" };
}

gumMeshSource::gumMeshSource()
{
  this->SetNumberOfInputPorts(0);
}

gumMeshSource::~gumMeshSource() = default;

void gumMeshSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MeshType: " << MeshNames[this->MeshType] << "\n";
  os << indent << "TargetNumberOfCells: " << this->TargetNumberOfCells << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Jitter: " << this->Jitter << "\n";
}

int gumMeshSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  // abort: the generators take no visitor, so the flag is read between the stages (the adapter
  // also clears a flag left set by an earlier abort)
  gumProgressAdapter progress(this);
  if (!progress.Progress(0.0))
  {
    return gumRequestDataResult(gumOutcome::Empty);
  }
  gum::GeneratorOptions options;
  options.targetCells = this->TargetNumberOfCells;
  options.seed = this->Seed;
  options.jitter = this->Jitter;
  gum::TetMeshData mesh;
  const gum::Status st = gum::GenerateByName(MeshNames[this->MeshType], options, mesh);
  const gumOutcome checked = gumCheckStatus(this, st, "Mesh generation");
  if (checked != gumOutcome::Continue)
  {
    return gumRequestDataResult(checked);
  }
  if (!progress.Progress(0.7))
  {
    return gumRequestDataResult(gumOutcome::Empty);
  }

  const vtkIdType np = mesh.NumberOfPoints();
  const vtkIdType nt = mesh.NumberOfCells();
  vtkNew<vtkDoubleArray> coords;
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(np);
  std::copy(mesh.points.begin(), mesh.points.end(), coords->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coords);

  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName(mesh.scalarName.empty() ? "Scalars" : mesh.scalarName.c_str());
  scalars->SetNumberOfTuples(np);
  std::copy(mesh.scalars.begin(), mesh.scalars.end(), scalars->GetPointer(0));

  if (!progress.Progress(0.9))
  {
    return gumRequestDataResult(gumOutcome::Empty);
  }
  output->SetPoints(points);
  output->SetCells(VTK_TETRA, gumMakeTetCells(mesh.tets));
  output->GetPointData()->SetScalars(scalars);
  gumFinishExecution(this, { output }); // an abort asked for at the end empties it
  return 1;
}
