// SPDX-License-Identifier: BSD-3-Clause
#include "gumReferenceRenderer.h"

#include "gumCellHelpers.h"
#include "gumProgressAdapter.h"
#include "gumStatusAdapter.h"
#include "gumTetMeshAdapter.h"
#include "gumTransferFunctionAdapter.h"

#include "gum/Camera.h"
#include "gum/ReferenceRenderer.h"
#include "gum/SegmentIntegrator.h"
#include "gum/TransferFunction.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTimerLog.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(gumReferenceRenderer);
vtkCxxSetObjectMacro(gumReferenceRenderer, Camera, vtkCamera);
vtkCxxSetObjectMacro(gumReferenceRenderer, VolumeProperty, vtkVolumeProperty);

/// The prepared mesh of the last execution (kept for GetPixelCells and for re-rendering the
/// same input with another camera or transfer function without rebuilding the walker).
struct gumReferenceRenderer::Internals
{
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  vtkSmartPointer<vtkDataArray> array;
  vtkMTimeType gridTime = 0;
  vtkMTimeType arrayTime = 0;
  gumTetMeshAdapter adapter;
  std::unique_ptr<gum::ReferenceRenderer> renderer;
  gum::Camera camera;
  gum::ReferenceRenderOptions options;
  bool rendered = false;

  bool IsCurrent(vtkUnstructuredGrid* g, vtkDataArray* a) const
  {
    return this->renderer && this->grid == g && this->array == a &&
      this->gridTime == g->GetMTime() && this->arrayTime == a->GetMTime();
  }
};

gumReferenceRenderer::gumReferenceRenderer() : Internal(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

gumReferenceRenderer::~gumReferenceRenderer()
{
  this->SetCamera(nullptr);
  this->SetVolumeProperty(nullptr);
}

void gumReferenceRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "VolumeProperty: " << this->VolumeProperty << "\n";
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "OpacityMapping: "
     << (this->OpacityMapping == LINEAR_ATTENUATION ? "LinearAttenuation" : "Transmittance")
     << "\n";
  os << indent << "PixelOffset: " << this->PixelOffset[0] << ", " << this->PixelOffset[1] << "\n";
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "NumberOfHitRays: " << this->NumberOfHitRays << "\n";
  os << indent << "NumberOfStuckWalks: " << this->NumberOfStuckWalks << "\n";
  os << indent << "RenderTime: " << this->RenderTime << "\n";
  os << indent << "NumberOfControlPoints: " << this->NumberOfControlPoints << "\n";
  os << indent << "NumberOfAddedControlPoints: " << this->NumberOfAddedControlPoints << "\n";
}

vtkMTimeType gumReferenceRenderer::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Camera)
  {
    t = std::max(t, this->Camera->GetMTime());
  }
  if (this->VolumeProperty)
  {
    t = std::max(t, this->VolumeProperty->GetMTime());
  }
  return t;
}

int gumReferenceRenderer::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int gumReferenceRenderer::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int width = std::max(this->Size[0], 1);
  const int height = std::max(this->Size[1], 1);
  const int extent[6] = { 0, width - 1, 0, height - 1, 0, 0 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  info->Set(vtkDataObject::SPACING(), spacing, 3);
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_FLOAT, 4);
  return 1;
}

namespace
{
/// gum::Camera from a vtkCamera (vertical view angle; image size from the filter).
gum::Camera MakeCamera(vtkCamera* c, int width, int height)
{
  gum::Camera g;
  c->GetPosition(&g.position.x);
  c->GetFocalPoint(&g.focalPoint.x);
  c->GetViewUp(&g.viewUp.x);
  g.parallel = c->GetParallelProjection() != 0;
  g.parallelScale = c->GetParallelScale();
  g.viewAngle = c->GetViewAngle();
  g.width = width;
  g.height = height;
  if (c->GetUseHorizontalViewAngle())
  {
    const double pi = 3.14159265358979323846;
    const double half = std::tan(0.5 * g.viewAngle * pi / 180.0);
    g.viewAngle = 2.0 * std::atan(half * double(height) / double(width)) * 180.0 / pi;
  }
  return g;
}
} // namespace

int gumReferenceRenderer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->NumberOfSegments = this->NumberOfHitRays = this->NumberOfStuckWalks = 0;
  this->RenderTime = 0.0;
  this->Internal->rendered = false;
  const int width = std::max(this->Size[0], 1);
  const int height = std::max(this->Size[1], 1);
  output->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("gumRGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(vtkIdType(width) * height);
  rgba->FillValue(0.0f);
  output->GetPointData()->SetScalars(rgba);

  if (!this->Camera)
  {
    vtkErrorMacro("No camera: call SetCamera.");
    return 0;
  }
  if (!this->VolumeProperty)
  {
    vtkErrorMacro("No volume property: call SetVolumeProperty.");
    return 0;
  }
  vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector);
  if (input && input->GetNumberOfCells() > 0 && !array)
  {
    vtkErrorMacro("No point scalars selected (SetInputArrayToProcess).");
    return 0;
  }

  // the mesh: reuse the walker while the grid and its scalars are unchanged
  Internals& in = *this->Internal;
  if (!input || !array || !in.IsCurrent(input, array))
  {
    in.renderer.reset();
    in.grid = nullptr;
    in.array = nullptr;
    const gumOutcome prepared = gumPrepareTetrahedra(this, input, in.adapter);
    if (prepared != gumOutcome::Continue)
    {
      return gumRequestDataResult(prepared); // empty input: transparent image, warning
    }
    if (array->GetNumberOfComponents() != 1)
    {
      vtkErrorMacro("The scalars '" << (array->GetName() ? array->GetName() : "")
                                    << "' must have one component.");
      return 0;
    }
    const gum::ScalarView scalars = in.adapter.Scalars(array);
    // rays cross coincident faces of cells that share no points as in the merged twin; each
    // cell keeps its own scalars (a discontinuous field stays discontinuous)
    in.adapter.Mesh().SetFaceMatching(gum::TetMesh::FaceMatching::ByPosition);
    in.renderer.reset(new gum::ReferenceRenderer(in.adapter.Mesh(), scalars));
    gumProgressAdapter progress(this, 0.0, 0.1);
    const gumOutcome checked =
      gumCheckStatus(this, in.renderer->Prepare(&progress), "Reference renderer preparation");
    if (checked != gumOutcome::Continue)
    {
      in.renderer.reset();
      return gumRequestDataResult(checked);
    }
    in.grid = input;
    in.array = array;
    in.gridTime = input->GetMTime();
    in.arrayTime = array->GetMTime();
  }

  // the transfer function of component 0
  gum::TransferFunction tf;
  std::string error;
  double range[2];
  array->GetRange(range, 0);
  gumTransferFunctionAdapter::Options conversion;
  conversion.mapping = this->OpacityMapping == LINEAR_ATTENUATION
    ? gumTransferFunctionAdapter::OpacityMapping::LinearAttenuation
    : gumTransferFunctionAdapter::OpacityMapping::Transmittance;
  std::string warning;
  gumTransferFunctionAdapter::Report report;
  if (!gumTransferFunctionAdapter::Convert(
        this->VolumeProperty, range, conversion, tf, error, &warning, &report))
  {
    vtkErrorMacro("Invalid transfer function: " << error);
    return 0;
  }
  if (!warning.empty())
  {
    vtkWarningMacro("Transfer function: " << warning);
  }
  this->NumberOfAddedControlPoints = report.AddedPoints();
  this->NumberOfControlPoints = report.colorPoints + report.extinctionPoints;
  const gum::ExactSegmentShader shader(tf);

  in.camera = MakeCamera(this->Camera, width, height);
  gum::ReferenceImage image;
  gumProgressAdapter progress(this, 0.1, 1.0);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  gum::ReferenceRenderOptions options;
  options.pixelOffset[0] = this->PixelOffset[0];
  options.pixelOffset[1] = this->PixelOffset[1];
  const gum::Status st = in.renderer->Render(in.camera, shader, image, options, &progress);
  timer->StopTimer();
  const gumOutcome checked = gumCheckStatus(this, st, "Reference rendering");
  if (checked != gumOutcome::Continue)
  {
    return gumRequestDataResult(checked);
  }
  std::copy(image.rgba.begin(), image.rgba.end(), rgba->GetPointer(0));
  this->RenderTime = timer->GetElapsedTime();
  this->NumberOfSegments = image.statistics.segments;
  this->NumberOfHitRays = image.statistics.hitRays;
  this->NumberOfStuckWalks = image.statistics.walk.stuck + image.statistics.walk.truncated;
  vtkFieldData* fd = output->GetFieldData();
  gumSetFieldValue(fd, "gumNumberOfRays", image.statistics.rays);
  gumSetFieldValue(fd, "gumNumberOfHitRays", image.statistics.hitRays);
  gumSetFieldValue(fd, "gumNumberOfSegments", image.statistics.segments);
  gumSetFieldValue(fd, "gumNumberOfStuckWalks", this->NumberOfStuckWalks);
  in.options = options;
  in.rendered = true;
  return 1;
}

vtkIdType gumReferenceRenderer::GetPixelCells(int i, int j, vtkIdList* cells)
{
  if (cells)
  {
    cells->Reset();
  }
  Internals& in = *this->Internal;
  if (!cells || !in.rendered || !in.grid || !in.IsCurrent(in.grid, in.array) || i < 0 || j < 0 ||
    i >= in.camera.width || j >= in.camera.height)
  {
    return -1;
  }
  std::vector<gum::RaySegment> segments;
  in.renderer->PixelSegments(in.camera, i, j, segments, in.options);
  for (const gum::RaySegment& s : segments)
  {
    cells->InsertNextId(s.cell);
  }
  return vtkIdType(segments.size());
}
