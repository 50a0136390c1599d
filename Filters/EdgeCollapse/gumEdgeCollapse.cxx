// SPDX-License-Identifier: BSD-3-Clause
#include "gumEdgeCollapse.h"

#include "gumCellHelpers.h"
#include "gumProgressAdapter.h"
#include "gumStatusAdapter.h"
#include "gumTetMeshAdapter.h"

#include "gum/EdgeCollapse.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTable.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <limits>
#include <vector>

vtkStandardNewMacro(gumEdgeCollapse);

gumEdgeCollapse::gumEdgeCollapse()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

gumEdgeCollapse::~gumEdgeCollapse() = default;

void gumEdgeCollapse::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetReduction: " << this->TargetReduction << "\n";
  os << indent << "TargetNumberOfCells: " << this->TargetNumberOfCells << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "FoldOverAngle: " << this->FoldOverAngle << "\n";
  os << indent << "MinimumRelativeVolume: " << this->MinimumRelativeVolume << "\n";
  os << indent << "MaximumScalarError: " << this->MaximumScalarError << "\n";
  os << indent << "MaximumBoundaryError: " << this->MaximumBoundaryError << "\n";
  os << indent << "ScalarWeight: " << this->ScalarWeight << "\n";
  os << indent << "VertexPlacement: " << this->VertexPlacement << "\n";
  os << indent << "EdgeSelection: " << this->EdgeSelection << "\n";
  os << indent << "CandidatesPerStep: " << this->CandidatesPerStep << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "InsertHullCells: " << this->InsertHullCells << "\n";
  os << indent << "LoopGuard: " << this->LoopGuard << "\n";
  os << indent << "NoNewConnections: " << this->NoNewConnections << "\n";
  os << indent << "NoDisconnections: " << this->NoDisconnections << "\n";
  os << indent << "NoNewFaceConnections: " << this->NoNewFaceConnections << "\n";
  os << indent << "KeepImaginaryCells: " << this->KeepImaginaryCells << "\n";
  os << indent << "NumberOfCollapses: " << this->NumberOfCollapses << "\n";
  os << indent << "NumberOfRealCells: " << this->NumberOfRealCells << "\n";
  os << indent << "MeasuredScalarError: " << this->MeasuredScalarError << "\n";
}

vtkTable* gumEdgeCollapse::GetStepsOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

int gumEdgeCollapse::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

namespace
{
/// The result's points; point data as the weighted average of the merged input points.
void WritePoints(
  const gum::EdgeCollapseResult& result, vtkUnstructuredGrid* input, vtkUnstructuredGrid* output)
{
  const vtkIdType np = result.NumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np);
  for (vtkIdType p = 0; p < np; ++p)
  {
    points->SetPoint(p, &result.points[std::size_t(3 * p)]);
  }
  output->SetPoints(points);
  vtkPointData* inPd = input->GetPointData();
  vtkPointData* outPd = output->GetPointData();
  outPd->InterpolateAllocate(inPd, np);
  vtkNew<vtkIdList> ids;
  std::vector<double> weights;
  for (vtkIdType p = 0; p < np; ++p)
  {
    const gum::Index begin = result.stencilOffsets[std::size_t(p)];
    const gum::Index end = result.stencilOffsets[std::size_t(p + 1)];
    if (end - begin == 1)
    {
      outPd->CopyData(inPd, result.stencilIds[std::size_t(begin)], p);
      continue;
    }
    ids->SetNumberOfIds(end - begin);
    weights.resize(std::size_t(end - begin));
    for (gum::Index e = begin; e < end; ++e)
    {
      ids->SetId(e - begin, result.stencilIds[std::size_t(e)]);
      weights[std::size_t(e - begin)] = result.stencilWeights[std::size_t(e)];
    }
    outPd->InterpolatePoint(inPd, p, ids, weights.data());
  }
}

/// Per-step statistics (second output): step, real cells, cost, boundary error.
void WriteSteps(const gum::EdgeCollapseResult& result, vtkTable* steps)
{
  vtkNew<vtkIdTypeArray> step, real;
  vtkNew<vtkDoubleArray> cost, boundary;
  step->SetName("Step");
  real->SetName("RealCells");
  cost->SetName("Cost");
  boundary->SetName("BoundaryError");
  const vtkIdType ns = vtkIdType(result.steps.size());
  step->SetNumberOfValues(ns);
  real->SetNumberOfValues(ns);
  cost->SetNumberOfValues(ns);
  boundary->SetNumberOfValues(ns);
  for (vtkIdType k = 0; k < ns; ++k)
  {
    step->SetValue(k, k + 1);
    real->SetValue(k, result.steps[std::size_t(k)].realCells);
    cost->SetValue(k, result.steps[std::size_t(k)].cost);
    boundary->SetValue(k, result.steps[std::size_t(k)].boundaryError);
  }
  steps->AddColumn(step);
  steps->AddColumn(real);
  steps->AddColumn(cost);
  steps->AddColumn(boundary);
}
} // namespace

int gumEdgeCollapse::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkTable* steps = vtkTable::GetData(outputVector, 1);
  this->NumberOfCollapses = this->NumberOfRealCells = 0;
  this->MeasuredScalarError = -1.0;
  const gumOutcome whole = gumRequireWholeMesh(this, input, "Edge-collapse simplification");
  if (whole != gumOutcome::Continue)
  {
    return gumRequestDataResult(whole);
  }
  gumTetMeshAdapter adapter;
  const gumOutcome prepared = gumPrepareTetrahedra(this, input, adapter);
  if (prepared != gumOutcome::Continue)
  {
    return gumRequestDataResult(prepared);
  }
  // imaginary flags (any numeric "Imaginary" cell array; none: all real)
  const vtkIdType n = input->GetNumberOfCells();
  std::vector<std::uint8_t> imaginary(std::size_t(n), 0);
  if (vtkDataArray* flags = input->GetCellData()->GetArray("Imaginary"))
  {
    for (vtkIdType t = 0; t < n; ++t)
    {
      imaginary[std::size_t(t)] = flags->GetComponent(t, 0) != 0.0 ? 1 : 0;
    }
  }
  gum::ScalarView scalars;
  if (vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector))
  {
    scalars = adapter.Scalars(array);
  }

  gum::EdgeCollapseOptions options;
  options.targetFraction = 1.0 - this->TargetReduction;
  options.targetCells = this->TargetNumberOfCells < 0 ? -1 : gum::Index(this->TargetNumberOfCells);
  options.featureAngleDegrees = this->FeatureAngle;
  options.foldOverAngleDegrees = this->FoldOverAngle;
  options.minRelativeVolume = this->MinimumRelativeVolume;
  const double unbounded = std::numeric_limits<double>::infinity();
  options.maxScalarError = this->MaximumScalarError < 0.0 ? unbounded : this->MaximumScalarError;
  options.maxBoundaryError =
    this->MaximumBoundaryError < 0.0 ? unbounded : this->MaximumBoundaryError;
  options.scalarWeight = this->ScalarWeight;
  const gum::VertexPlacement placements[4] = { gum::VertexPlacement::Midpoint,
    gum::VertexPlacement::Endpoint, gum::VertexPlacement::Best, gum::VertexPlacement::Optimal };
  options.placement = placements[this->VertexPlacement];
  options.selection = this->EdgeSelection == MULTIPLE_CHOICE ? gum::EdgeSelection::MultipleChoice
                                                             : gum::EdgeSelection::Greedy;
  options.candidatesPerStep = this->CandidatesPerStep;
  options.seed = std::uint64_t(this->RandomSeed);
  options.insertHullCells = this->InsertHullCells;
  options.loopGuard = this->LoopGuard;
  options.topologyTests = (this->NoNewConnections ? gum::NoNewConnections : 0u) |
    (this->NoDisconnections ? gum::NoDisconnections : 0u) |
    (this->NoNewFaceConnections ? gum::NoNewFaceConnections : 0u);
  gum::EdgeCollapseResult result;
  gumProgressAdapter progress(this, 0.0, 0.9);
  const gum::Status st = gum::SimplifyByEdgeCollapse(adapter.Mesh(), imaginary.data(), scalars,
    options, this->KeepImaginaryCells, result, &progress);
  const gumOutcome checked = gumCheckStatus(this, st, "Edge-collapse simplification");
  if (checked != gumOutcome::Continue)
  {
    return gumRequestDataResult(checked);
  }

  WritePoints(result, input, output);
  this->UpdateProgress(0.95);

  // cells and their flags
  const vtkIdType nc = result.NumberOfCells();
  std::vector<gum::Index> tets(result.tets.begin(), result.tets.end());
  output->SetCells(VTK_TETRA, gumMakeTetCells(tets));
  vtkNew<vtkUnsignedCharArray> flags;
  flags->SetName("Imaginary");
  flags->SetNumberOfValues(nc);
  for (vtkIdType t = 0; t < nc; ++t)
  {
    flags->SetValue(t, result.imaginary[std::size_t(t)]);
  }
  output->GetCellData()->AddArray(flags);

  vtkFieldData* fd = output->GetFieldData();
  fd->PassData(input->GetFieldData());
  gumSetFieldValue(fd, "gumNumberOfCollapses", result.collapses);
  gumSetFieldValue(fd, "gumNumberOfRealCells", result.NumberOfRealCells());
  gumSetFieldValue(fd, "gumNumberOfInsertedHullCells", result.hullCellsInserted);
  gumSetFieldValue(fd, "gumRejectedInversion", result.rejectedInversion);
  gumSetFieldValue(fd, "gumRejectedLoopGuard", result.rejectedLoopGuard);
  gumSetFieldValue(fd, "gumRejectedTopology", result.rejectedTopology);
  gumSetFieldValue(fd, "gumRejectedErrorBound", result.rejectedError);
  gumSetFieldValue(fd, "gumRejectedFeature", result.rejectedFeature);
  gumSetFieldValue(fd, "gumRejectedFoldOver", result.rejectedFoldOver);
  gumSetFieldValue(fd, "gumRejectedSliver", result.rejectedSliver);
  gumSetFieldValue(fd, "gumNumberOfFeatureEdges", result.featureEdges);
  gumSetFieldValue(fd, "gumNumberOfMultipleChoiceCollapses", result.multipleChoiceCollapses);
  if (!result.boundaryDefects.empty())
  {
    vtkWarningMacro("the real boundary is not a 2-manifold (" << result.boundaryDefects
                                                              << "); those places are kept");
  }
  vtkNew<vtkDoubleArray> measured;
  measured->SetName("gumMaximumScalarError");
  measured->SetNumberOfTuples(1);
  measured->SetValue(0, result.maxScalarError);
  fd->RemoveArray("gumMaximumScalarError");
  fd->AddArray(measured);

  WriteSteps(result, steps);

  this->NumberOfCollapses = result.collapses;
  this->NumberOfRealCells = result.NumberOfRealCells();
  this->MeasuredScalarError = result.maxScalarError;
  gumFinishExecution(this, { output, steps }); // an abort asked for at the end empties it
  return 1;
}
