// SPDX-License-Identifier: BSD-3-Clause
#include "gumMeshProperties.h"

#include "gumCellHelpers.h"
#include "gumProgressAdapter.h"
#include "gumStatusAdapter.h"
#include "gumTetMeshAdapter.h"

#include "gum/MeshProperties.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(gumMeshProperties);

gumMeshProperties::gumMeshProperties()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

gumMeshProperties::~gumMeshProperties() = default;

void gumMeshProperties::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ComputeGradients: " << this->ComputeGradients << "\n";
  os << indent << "IsConvex: " << this->IsConvex << "\n";
  os << indent << "NumberOfNonConvexEdges: " << this->NumberOfNonConvexEdges << "\n";
  os << indent << "NumberOfBoundaryFaces: " << this->NumberOfBoundaryFaces << "\n";
  os << indent << "NumberOfComponents: " << this->NumberOfComponents << "\n";
  os << indent << "NumberOfFoldedFaces: " << this->NumberOfFoldedFaces << "\n";
}

vtkPolyData* gumMeshProperties::GetBoundaryOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

int gumMeshProperties::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

namespace
{
vtkSmartPointer<vtkDoubleArray> VectorArray(const char* name, const std::vector<glm::dvec3>& v)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(vtkIdType(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    a->SetTuple3(vtkIdType(i), v[i].x, v[i].y, v[i].z);
  }
  return a;
}
} // namespace

int gumMeshProperties::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* boundaryOut = vtkPolyData::GetData(outputVector, 1);
  this->IsConvex = false;
  this->NumberOfNonConvexEdges = this->NumberOfBoundaryFaces = 0;
  this->NumberOfComponents = this->NumberOfFoldedFaces = 0;
  gumTetMeshAdapter adapter;
  const gumOutcome prepared = gumPrepareTetrahedra(this, input, adapter);
  if (prepared != gumOutcome::Continue)
  {
    return gumRequestDataResult(prepared);
  }
  gum::ScalarView scalars;
  if (this->ComputeGradients)
  {
    vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector);
    if (!array)
    {
      vtkWarningMacro("No point scalars selected: gradients are not computed.");
    }
    else
    {
      scalars = adapter.Scalars(array);
    }
  }
  gum::MeshPropertiesOptions options;
  options.gradients = this->ComputeGradients && !scalars.Empty();
  gum::MeshPropertiesResult r;
  gumProgressAdapter progress(this, 0.0, 0.8);
  const gum::Status st = gum::ComputeMeshProperties(adapter.Mesh(), scalars, options, r, &progress);
  const gumOutcome checked = gumCheckStatus(this, st, "Mesh analysis");
  if (checked != gumOutcome::Continue)
  {
    return gumRequestDataResult(checked);
  }

  output->ShallowCopy(input);
  if (!r.vertexGradients.empty())
  {
    output->GetPointData()->AddArray(VectorArray("gumGradient", r.vertexGradients));
    output->GetCellData()->AddArray(VectorArray("gumCellGradient", r.cellGradients));
  }
  const vtkIdType n = input->GetNumberOfCells();
  vtkNew<vtkIdTypeArray> component;
  component->SetName("gumComponent");
  component->SetNumberOfValues(n);
  vtkNew<vtkUnsignedCharArray> boundaryFaces;
  boundaryFaces->SetName("gumBoundaryFaces");
  boundaryFaces->SetNumberOfValues(n);
  for (vtkIdType t = 0; t < n; ++t)
  {
    component->SetValue(t, r.component.empty() ? 0 : r.component[t]);
    boundaryFaces->SetValue(t, r.boundaryFacesPerCell[t]);
  }
  output->GetCellData()->AddArray(component);
  output->GetCellData()->AddArray(boundaryFaces);

  this->IsConvex = r.isConvex;
  this->NumberOfNonConvexEdges = r.NumberOfNonConvexEdges();
  this->NumberOfBoundaryFaces = r.numberOfBoundaryFaces;
  this->NumberOfComponents = r.numberOfComponents;
  this->NumberOfFoldedFaces = r.numberOfFoldedFaces;
  vtkFieldData* fd = output->GetFieldData();
  gumSetFieldValue(fd, "gumIsConvex", r.isConvex ? 1 : 0);
  gumSetFieldValue(fd, "gumNumberOfNonConvexEdges", r.NumberOfNonConvexEdges());
  gumSetFieldValue(fd, "gumNumberOfBoundaryFaces", r.numberOfBoundaryFaces);
  gumSetFieldValue(fd, "gumNumberOfBoundaryEdges", r.numberOfBoundaryEdges);
  gumSetFieldValue(fd, "gumNumberOfBoundarySurfaces", r.numberOfBoundarySurfaces);
  gumSetFieldValue(fd, "gumNumberOfComponents", r.numberOfComponents);
  gumSetFieldValue(fd, "gumNumberOfFoldedFaces", r.numberOfFoldedFaces);
  gumSetFieldValue(fd, "gumNumberOfInvertedCells", r.numberOfInvertedCells);
  gumSetFieldValue(fd, "gumNumberOfDegenerateCells", r.numberOfDegenerateCells);
  gumSetFieldValue(fd, "gumNumberOfNonManifoldFaces", r.numberOfNonManifoldFaces);
  gumSetFieldValue(fd, "gumNumberOfNonManifoldBoundaryEdges", r.numberOfNonManifoldBoundaryEdges);
  this->UpdateProgress(0.9);

  // boundary surface + reflex edges
  const gum::TetMesh& mesh = adapter.Mesh();
  const auto& boundary = mesh.BoundaryFaces();
  vtkNew<vtkCellArray> polys, lines;
  vtkNew<vtkIdTypeArray> cellId;
  cellId->SetName("gumCellId");
  vtkNew<vtkUnsignedCharArray> reflex;
  reflex->SetName("gumNonConvexEdge");
  for (const gum::FaceRef& f : boundary)
  {
    // outward winding: face vertices ordered so the normal points away from the cell
    vtkIdType tri[3] = { mesh.FacePoint(f.cell, f.face, 0), mesh.FacePoint(f.cell, f.face, 1),
      mesh.FacePoint(f.cell, f.face, 2) };
    if (mesh.SignedVolume(f.cell) > 0 ? (f.face % 2 == 0) : (f.face % 2 == 1))
    {
      std::swap(tri[1], tri[2]);
    }
    polys->InsertNextCell(3, tri);
  }
  for (const auto& e : r.nonConvexEdges)
  {
    const vtkIdType ids[2] = { e[0], e[1] };
    lines->InsertNextCell(2, ids);
  }
  // vtkPolyData orders cells as verts, lines, polys: lines first in the cell data
  for (std::size_t k = 0; k < r.nonConvexEdges.size(); ++k)
  {
    cellId->InsertNextValue(-1);
    reflex->InsertNextValue(1);
  }
  for (const gum::FaceRef& f : boundary)
  {
    cellId->InsertNextValue(f.cell);
    reflex->InsertNextValue(0);
  }
  boundaryOut->SetPoints(input->GetPoints());
  boundaryOut->SetLines(lines);
  boundaryOut->SetPolys(polys);
  boundaryOut->GetCellData()->AddArray(cellId);
  boundaryOut->GetCellData()->AddArray(reflex);
  boundaryOut->GetPointData()->PassData(input->GetPointData());
  gumFinishExecution(this, { output, boundaryOut }); // an abort asked for at the end empties it
  return 1;
}
