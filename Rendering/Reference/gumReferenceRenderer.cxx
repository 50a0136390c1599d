// SPDX-License-Identifier: BSD-3-Clause
#include "gumReferenceRenderer.h"

#include "gumCellHelpers.h"
#include "gumImageDataAdapter.h"
#include "gumIsosurfaceLightingAdapter.h"
#include "gumProgressAdapter.h"
#include "gumStatusAdapter.h"
#include "gumTetMeshAdapter.h"
#include "gumTransferFunctionAdapter.h"

#include "gum/Camera.h"
#include "gum/ImageReferenceRenderer.h"
#include "gum/ReferenceRenderer.h"
#include "gum/SegmentIntegrator.h"
#include "gum/TransferFunction.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTimerLog.h>
#include <vtkUnstructuredGrid.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cstdint>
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
  std::vector<std::uint8_t> imaginary; ///< flags from ImaginaryArrayName (empty: none)
  bool rendered = false;
  /// The isosurfaces as set (colours: negative = the transfer function's colour).
  struct Iso
  {
    double value = 0.0;
    double color[3] = { -1.0, -1.0, -1.0 };
    double backColor[3] = { -1.0, -1.0, -1.0 };
    double opacity = 1.0;
  };
  std::vector<Iso> isos;
  vtkNew<vtkLightCollection> lights; ///< for shaded isosurfaces (empty: a headlight)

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
  this->SetImaginaryArrayName("Imaginary");
}

void gumReferenceRenderer::AddLight(vtkLight* light)
{
  if (light)
  {
    this->Internal->lights->AddItem(light);
    this->Modified();
  }
}

void gumReferenceRenderer::RemoveAllLights()
{
  if (this->Internal->lights->GetNumberOfItems() > 0)
  {
    this->Internal->lights->RemoveAllItems();
    this->Modified();
  }
}

vtkLightCollection* gumReferenceRenderer::GetLights()
{
  return this->Internal->lights;
}

void gumReferenceRenderer::SetNumberOfIsoValues(int n)
{
  n = std::max(n, 0);
  if (std::size_t(n) != this->Internal->isos.size())
  {
    this->Internal->isos.resize(std::size_t(n));
    this->Modified();
  }
}

int gumReferenceRenderer::GetNumberOfIsoValues()
{
  return int(this->Internal->isos.size());
}

void gumReferenceRenderer::SetIsoValue(int i, double value)
{
  if (i >= 0)
  {
    if (std::size_t(i) >= this->Internal->isos.size())
    {
      this->Internal->isos.resize(std::size_t(i) + 1);
    }
    this->Internal->isos[std::size_t(i)].value = value;
    this->Modified();
  }
}

double gumReferenceRenderer::GetIsoValue(int i)
{
  return i >= 0 && std::size_t(i) < this->Internal->isos.size()
    ? this->Internal->isos[std::size_t(i)].value
    : 0.0;
}

void gumReferenceRenderer::SetIsoColor(int i, double r, double g, double b)
{
  if (i >= 0 && std::size_t(i) < this->Internal->isos.size())
  {
    double* c = this->Internal->isos[std::size_t(i)].color;
    c[0] = r;
    c[1] = g;
    c[2] = b;
    this->Modified();
  }
}

void gumReferenceRenderer::SetIsoBackColor(int i, double r, double g, double b)
{
  if (i >= 0 && std::size_t(i) < this->Internal->isos.size())
  {
    double* c = this->Internal->isos[std::size_t(i)].backColor;
    c[0] = r;
    c[1] = g;
    c[2] = b;
    this->Modified();
  }
}

void gumReferenceRenderer::SetIsoOpacity(int i, double opacity)
{
  if (i >= 0 && std::size_t(i) < this->Internal->isos.size())
  {
    this->Internal->isos[std::size_t(i)].opacity = opacity;
    this->Modified();
  }
}

gumReferenceRenderer::~gumReferenceRenderer()
{
  this->SetCamera(nullptr);
  this->SetVolumeProperty(nullptr);
  this->SetImaginaryArrayName(nullptr);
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
  os << indent << "NumberOfIsoValues: " << this->Internal->isos.size() << "\n";
  os << indent << "IsoSurfacesOnly: " << this->IsoSurfacesOnly << "\n";
  os << indent << "Lights: " << this->Internal->lights->GetNumberOfItems() << "\n";
  os << indent
     << "ImaginaryArrayName: " << (this->ImaginaryArrayName ? this->ImaginaryArrayName : "(none)")
     << "\n";
  os << indent << "PixelOffset: " << this->PixelOffset[0] << ", " << this->PixelOffset[1] << "\n";
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "NumberOfHitRays: " << this->NumberOfHitRays << "\n";
  os << indent << "NumberOfStuckWalks: " << this->NumberOfStuckWalks << "\n";
  os << indent << "RenderTime: " << this->RenderTime << "\n";
  os << indent << "MaxResidual: " << this->MaxResidual << "\n";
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
  vtkLightCollection* lights = this->Internal->lights;
  lights->InitTraversal();
  while (vtkLight* light = lights->GetNextItem())
  {
    t = std::max(t, light->GetMTime());
  }
  return t;
}

int gumReferenceRenderer::FillInputPortInformation(int, vtkInformation* info)
{
  // a tetrahedral vtkUnstructuredGrid or a vtkImageData; RequestData rejects other data sets
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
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

int gumReferenceRenderer::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  if (in && in->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    int whole[6];
    in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), whole, 6);
  }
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

bool gumReferenceRenderer::MakeTransferFunction(vtkDataArray* array, gum::TransferFunction& tf)
{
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
    return false;
  }
  if (!warning.empty())
  {
    vtkWarningMacro("Transfer function: " << warning);
  }
  this->NumberOfAddedControlPoints = report.AddedPoints();
  this->NumberOfControlPoints = report.colorPoints + report.extinctionPoints;
  return true;
}

int gumReferenceRenderer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* object = vtkDataObject::GetData(inputVector[0]);
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::SafeDownCast(object);
  vtkImageData* imageInput = vtkImageData::SafeDownCast(object);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->NumberOfSegments = this->NumberOfHitRays = this->NumberOfStuckWalks = 0;
  this->RenderTime = 0.0;
  this->MaxResidual = 0.0;
  this->Internal->rendered = false;
  const int width = std::max(this->Size[0], 1);
  const int height = std::max(this->Size[1], 1);
  output->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  output->SetSpacing(1.0, 1.0, 1.0);
  output->SetOrigin(0.0, 0.0, 0.0);
  // too large an image is an error before anything is allocated, and so is a failed allocation
  const gum::Status size = gum::CheckReferenceImageSize(width, height);
  if (!size.HasResult())
  {
    output->SetExtent(0, -1, 0, -1, 0, -1);
    vtkErrorMacro("Size " << width << " x " << height << ": " << size.message);
    return 0;
  }
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("gumRGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(vtkIdType(width) * height);
  if (rgba->GetNumberOfTuples() != vtkIdType(width) * height)
  {
    output->SetExtent(0, -1, 0, -1, 0, -1);
    vtkErrorMacro("Not enough memory for an image of " << width << " x " << height << " pixels.");
    return 0;
  }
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
  if (object && !input && !imageInput)
  {
    vtkErrorMacro("Cannot render a " << object->GetClassName()
                                     << ": the input must be a vtkUnstructuredGrid of tetrahedra "
                                        "or a vtkImageData.");
    return 0;
  }
  if (imageInput)
  {
    return this->RenderImage(imageInput, output);
  }
  if (!this->Internal->isos.empty() || this->IsoSurfacesOnly)
  {
    vtkWarningMacro("Isosurfaces are rendered for image data only; ignored for the "
                    "tetrahedral input.");
  }
  if (!(this->Camera->GetDistance() > 1e-20))
  {
    // issue 14: a scene scaled by 1e-25 rendered wrongly without a message
    vtkErrorMacro("The camera's focal point is "
      << this->Camera->GetDistance()
      << " from its position, vtkCamera's smallest distance (1e-20; below it vtkCamera moves "
         "the focal point, which turns the view): a scene this small is not supported; scale "
         "it up.");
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

  // imaginary cells (convexified meshes): walked through, not integrated
  in.imaginary.clear();
  vtkDataArray* flags = (this->ImaginaryArrayName && *this->ImaginaryArrayName)
    ? input->GetCellData()->GetArray(this->ImaginaryArrayName)
    : nullptr;
  if (flags && flags->GetNumberOfTuples() == input->GetNumberOfCells())
  {
    in.imaginary.resize(std::size_t(input->GetNumberOfCells()));
    for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
    {
      in.imaginary[std::size_t(c)] = flags->GetComponent(c, 0) != 0.0 ? 1 : 0;
    }
  }
  in.renderer->SetSkippedCells(in.imaginary.empty() ? nullptr : in.imaginary.data());

  // the transfer function of component 0
  gum::TransferFunction tf;
  if (!this->MakeTransferFunction(array, tf))
  {
    return 0;
  }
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

int gumReferenceRenderer::RenderImage(vtkImageData* input, vtkImageData* output)
{
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string error;
  vtkDataArray* array =
    gumImageDataAdapter::SelectArray(input, this->GetInputArrayToProcess(0, input, association),
      association, this->GetInputArrayInformation(0), error);
  gumImageDataAdapter adapter;
  if (!array || !adapter.SetInput(input, array, 0, error))
  {
    vtkErrorMacro("Image data: " << error);
    return 0;
  }
  gum::TransferFunction tf;
  if (!this->MakeTransferFunction(array, tf))
  {
    return 0;
  }
  const int width = std::max(this->Size[0], 1);
  const int height = std::max(this->Size[1], 1);
  gum::Camera camera = MakeCamera(this->Camera, width, height);

  // shaded isosurfaces: the lights in world coordinates (moved into the image's frame below)
  gum::ImageReferenceOptions options;
  if (!this->Internal->isos.empty())
  {
    std::string notes;
    gumMakeIsosurfaceLighting(
      this->VolumeProperty, this->Camera, this->Internal->lights, 64, options.lighting, notes);
    if (!notes.empty())
    {
      vtkWarningMacro("Shaded isosurfaces: " << notes);
    }
  }

  // a direction matrix D (world = origin + D (index * spacing)): a rotation is applied by taking
  // the camera into the image's own frame, x' = D^T (x - origin); anything else is refused
  vtkMatrix3x3* direction = input->GetDirectionMatrix();
  gum::ImageGeometry geometry = adapter.Geometry();
  if (direction && !direction->IsIdentity())
  {
    double d[3][3];
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        d[r][c] = direction->GetElement(r, c);
      }
    }
    bool rotation = vtkMatrix3x3::Determinant(&d[0][0]) > 0.0;
    for (int a = 0; a < 3 && rotation; ++a)
    {
      for (int b = 0; b < 3; ++b)
      {
        const double dot = d[0][a] * d[0][b] + d[1][a] * d[1][b] + d[2][a] * d[2][b];
        rotation = rotation && std::abs(dot - (a == b ? 1.0 : 0.0)) <= 1e-9;
      }
    }
    if (!rotation)
    {
      vtkErrorMacro("Image data: the direction matrix is not a rotation (a reflection, scaling "
                    "or shear); only rotations are supported.");
      return 0;
    }
    double origin[3];
    input->GetOrigin(origin);
    auto toFrame = [&](glm::dvec3 x, bool point) {
      const glm::dvec3 v = point ? x - glm::dvec3(origin[0], origin[1], origin[2]) : x;
      return glm::dvec3(d[0][0] * v.x + d[1][0] * v.y + d[2][0] * v.z,
        d[0][1] * v.x + d[1][1] * v.y + d[2][1] * v.z,
        d[0][2] * v.x + d[1][2] * v.y + d[2][2] * v.z);
    };
    camera.position = toFrame(camera.position, true);
    camera.focalPoint = toFrame(camera.focalPoint, true);
    camera.viewUp = toFrame(camera.viewUp, false);
    for (gum::ShadingLight& light : options.lighting.lights)
    {
      light.direction = toFrame(light.direction, false);
    }
    int extent[6];
    input->GetExtent(extent);
    const double* spacing = input->GetSpacing();
    for (int a = 0; a < 3; ++a)
    {
      geometry.origin[a] = extent[2 * a] * spacing[a];
    }
  }

  options.pixelOffset[0] = this->PixelOffset[0];
  options.pixelOffset[1] = this->PixelOffset[1];
  options.isosurfacesOnly = this->IsoSurfacesOnly;
  vtkColorTransferFunction* ctf = this->VolumeProperty->GetRGBTransferFunction(0);
  for (const Internals::Iso& iso : this->Internal->isos)
  {
    gum::Isosurface g;
    g.value = iso.value;
    g.opacity = iso.opacity;
    double fallback[3] = { 1.0, 1.0, 1.0 };
    if (ctf && (iso.color[0] < 0.0 || iso.backColor[0] < 0.0))
    {
      ctf->GetColor(iso.value, fallback);
    }
    const double* front = iso.color[0] < 0.0 ? fallback : iso.color;
    const double* back = iso.backColor[0] < 0.0 ? fallback : iso.backColor;
    g.colorIncreasing = glm::dvec3(front[0], front[1], front[2]);
    g.colorDecreasing = glm::dvec3(back[0], back[1], back[2]);
    options.isosurfaces.push_back(g);
  }
  std::stable_sort(options.isosurfaces.begin(), options.isosurfaces.end(),
    [](const gum::Isosurface& a, const gum::Isosurface& b) { return a.value < b.value; });
  gum::ImageReferenceImage result;
  gumProgressAdapter progress(this, 0.0, 1.0);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  const gum::Status st = gum::DispatchScalarType(adapter.Type(), [&](auto tag) {
    using T = decltype(tag);
    gum::ImageGrid<T> view = adapter.View<T>();
    view.geometry = geometry;
    const gum::ImageReferenceRenderer renderer(view);
    return renderer.Render(camera, tf, result, options, &progress);
  });
  timer->StopTimer();
  const gumOutcome checked = gumCheckStatus(this, st, "Reference rendering of image data");
  if (checked != gumOutcome::Continue)
  {
    return gumRequestDataResult(checked);
  }
  vtkFloatArray* rgba = vtkFloatArray::SafeDownCast(output->GetPointData()->GetScalars());
  std::copy(result.rgba.begin(), result.rgba.end(), rgba->GetPointer(0));
  const gum::ImageRenderStatistics& stats = result.statistics;
  this->RenderTime = timer->GetElapsedTime();
  this->NumberOfSegments = stats.sum.cellSegments;
  this->NumberOfHitRays = stats.hitRays;
  this->MaxResidual = stats.maxResidual;
  vtkFieldData* fd = output->GetFieldData();
  gumSetFieldValue(fd, "gumNumberOfRays", stats.rays);
  gumSetFieldValue(fd, "gumNumberOfHitRays", stats.hitRays);
  gumSetFieldValue(fd, "gumNumberOfSegments", stats.sum.cellSegments);
  gumSetFieldValue(fd, "gumNumberOfStuckWalks", 0);
  gumSetFieldValue(fd, "gumNumberOfNaNSegments", stats.sum.nanSegments);
  gumSetFieldValue(fd, "gumNumberOfIsoCrossings", stats.sum.isoCrossings);
  vtkNew<vtkDoubleArray> residual;
  residual->SetName("gumMaxResidual");
  residual->InsertNextValue(stats.maxResidual);
  fd->AddArray(residual);
  return 1;
}
