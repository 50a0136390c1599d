// SPDX-License-Identifier: BSD-3-Clause
#include "gumPreIntegratedVolumeMapper.h"

#include "gumImageDataAdapter.h"
#include "gumPreIntegratedVolumeFrame.h"
#include "gumTransferFunctionAdapter.h"

#include "gum/ProjectedTetrahedra.h"
#include "gum/VolumeBlocks.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

vtkObjectFactoryNewMacro(gumPreIntegratedVolumeMapper);

namespace
{
/// Component 0 of `scalars` as floats with its finite range and the block grid (thesis §5.1).
bool ConvertVolume(vtkImageData* image, vtkDataArray* scalars, int blockSize,
  gumPreIntegratedVolumeFrame& F, std::string& error)
{
  gumImageDataAdapter adapter;
  if (!adapter.SetInput(image, scalars, 0, error))
  {
    return false;
  }
  gum::Status st = gum::DispatchScalarType(adapter.Type(), [&](auto tag) {
    using T = decltype(tag);
    return gum::ConvertImageToFloat(adapter.View<T>(), F.Voxels, F.NonFinite);
  });
  if (!st.HasResult())
  {
    error = st.message;
    return false;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (float v : F.Voxels)
  {
    if (std::isfinite(v))
    {
      lo = std::min(lo, double(v));
      hi = std::max(hi, double(v));
    }
  }
  if (!(lo <= hi))
  {
    lo = 0.0;
    hi = 1.0;
  }
  F.DataRange[0] = lo;
  F.DataRange[1] = hi;
  const std::array<std::int64_t, 3> dims = { F.Dimensions[0], F.Dimensions[1], F.Dimensions[2] };
  st = gum::BuildVolumeBlocks(F.Voxels.data(), dims, blockSize, F.Blocks);
  if (!st.HasResult())
  {
    error = st.message;
    return false;
  }
  return true;
}

/// Continuous point index (relative to the extent's first point) -> model coordinates.
void IndexToModelMatrix(vtkImageData* image, double out[16])
{
  vtkMatrix4x4* physical = image->GetIndexToPhysicalMatrix();
  const int* extent = image->GetExtent();
  double shift[16] = { 1, 0, 0, double(extent[0]), 0, 1, 0, double(extent[2]), 0, 0, 1,
    double(extent[4]), 0, 0, 0, 1 };
  vtkMatrix4x4::Multiply4x4(&physical->Element[0][0], shift, out);
}
} // namespace

//------------------------------------------------------------------------------------------------
gumPreIntegratedVolumeMapper::gumPreIntegratedVolumeMapper()
  : Frame(new gumPreIntegratedVolumeFrame)
{
}

gumPreIntegratedVolumeMapper::~gumPreIntegratedVolumeMapper()
{
  if (this->CapturedImage)
  {
    this->CapturedImage->Delete();
  }
}

void gumPreIntegratedVolumeMapper::Render(vtkRenderer*, vtkVolume*)
{
  vtkErrorMacro("gumPreIntegratedVolumeMapper has no device implementation here: link or "
                "import gum::RenderingVolumeOpenGL2 (the gum Python package does)");
}

void gumPreIntegratedVolumeMapper::ReleaseGraphicsResources(vtkWindow*) {}

//------------------------------------------------------------------------------------------------
bool gumPreIntegratedVolumeMapper::PrepareFrame(vtkRenderer* ren, vtkVolume* vol)
{
  gumPreIntegratedVolumeFrame& F = *this->Frame;
  this->LastRays = 0;
  this->LastSamples = this->LastBlockSkips = 0.0;
  this->LastTerminatedRays = 0;
  this->LastFrameUsedSceneDepth = false;

  vtkDataSet* input = this->GetInput();
  vtkImageData* image = vtkImageData::SafeDownCast(input);
  if (!input)
  {
    vtkErrorMacro("no input");
    return false;
  }
  if (!image)
  {
    vtkErrorMacro("the input must be a vtkImageData, not " << input->GetClassName());
    return false;
  }
  if (!ren || !vol || !vol->GetProperty())
  {
    vtkErrorMacro("no renderer, volume or volume property");
    return false;
  }
  const int* size = ren->GetSize();
  if (size[0] <= 0 || size[1] <= 0)
  {
    if (F.FirstTime("zero-size"))
    {
      vtkWarningMacro(
        "the viewport has zero size (" << size[0] << " x " << size[1] << "): nothing to draw");
    }
    return false;
  }
  if (image->GetNumberOfPoints() == 0)
  {
    if (F.FirstTime("empty"))
    {
      vtkWarningMacro("the input image is empty: nothing to draw");
    }
    return false;
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    image, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars)
  {
    vtkErrorMacro("the input has no point scalars to render (set them active or select them "
                  "with SelectScalarArray)");
    return false;
  }
  if (cellFlag != 0)
  {
    vtkErrorMacro("cell scalars are not supported (\""
      << (scalars->GetName() ? scalars->GetName() : "")
      << "\"): pre-integration samples a trilinear field of point scalars; convert them with "
         "vtkCellDataToPointData");
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    if (F.FirstTime("thin"))
    {
      vtkWarningMacro("the volume is "
        << dims[0] << " x " << dims[1] << " x " << dims[2]
        << " points: with fewer than two along an axis it has no "
           "thickness for a ray to integrate through; nothing drawn");
    }
    return false;
  }

  // ---- the volume: floats and block grid (only when the data change) ------------------------
  if (image != F.Input || image->GetMTime() != F.InputTime || scalars != F.Scalars ||
    scalars->GetMTime() != F.ScalarsTime || this->BlockSize != F.Blocks.blockSize)
  {
    F.Input = image;
    F.InputTime = image->GetMTime();
    F.Scalars = scalars;
    F.ScalarsTime = scalars->GetMTime();
    F.LastInputError.clear();
    std::copy(dims, dims + 3, F.Dimensions);
    IndexToModelMatrix(image, F.IndexToModel);
    ++F.GeometryVersion;
    F.BlockKey.clear();
    std::string error;
    if (!ConvertVolume(image, scalars, this->BlockSize, F, error))
    {
      F.LastInputError = error;
      F.Voxels.clear();
    }
    ++this->NumberOfBlockGridBuilds;
    this->NumberOfNonFiniteVoxels = vtkIdType(F.NonFinite);
    this->NumberOfBlocks = vtkIdType(F.Blocks.NumberOfBlocks());
  }
  if (!F.LastInputError.empty())
  {
    vtkErrorMacro(<< F.LastInputError);
    return false;
  }
  if (F.NonFinite > 0 && F.FirstTime("nan:" + std::to_string(F.GeometryVersion)))
  {
    vtkWarningMacro(<< F.NonFinite
                    << " voxels are NaN or Inf: the segments of the cells that "
                       "touch them are not integrated (transparent)");
  }

  // ---- camera and step ----------------------------------------------------------------------
  const double origin[3] = { 0.0, 0.0, 0.0 };
  double eye[3], focal[3];
  std::string cameraError;
  if (!F.UpdateCamera(ren->GetActiveCamera(), vol->GetMatrix(), origin, eye, focal, cameraError))
  {
    vtkErrorMacro(<< cameraError);
    return false;
  }
  double finest = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    // world length of one index step along axis a
    double w[3] = { 0, 0, 0 };
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        w[r] += F.ModelToWorld[4 * r + c] * F.IndexToModel[4 * c + a];
      }
    }
    finest = std::min(finest, std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
  }
  if (!(finest > 0.0) || !std::isfinite(finest))
  {
    vtkErrorMacro("the volume's spacing or matrix is degenerate: no step can be chosen");
    return false;
  }
  F.SampleDistance = this->SampleDistanceMode == WORLD
    ? this->SampleDistance
    : (this->SampleDistanceMode == VOXELS ? this->SampleDistance * finest : finest);
  this->LastSampleDistance = F.SampleDistance;

  // ---- transfer function: control points (EXACT) or the 2D table of Delta (FAST_2D) ----------
  gumTransferFunctionTableCache::Key key;
  key.scalarRange[0] = F.DataRange[0];
  key.scalarRange[1] = F.DataRange[1];
  if (!(key.scalarRange[1] > key.scalarRange[0]))
  {
    const double pad = std::max(0.5, 1e-6 * std::abs(key.scalarRange[0]));
    key.scalarRange[0] -= pad;
    key.scalarRange[1] += pad;
  }
  key.conversion.mapping = this->OpacityMapping == LINEAR_ATTENUATION
    ? gumTransferFunctionAdapter::OpacityMapping::LinearAttenuation
    : gumTransferFunctionAdapter::OpacityMapping::Transmittance;
  key.mode = this->Mode;
  key.volumeTable = this->Mode == FAST_2D;
  key.method = gum::PreIntegrationMethod::Exact2D;
  key.scalarResolution = this->TableSize;
  key.lengthResolution = 1;
  key.length = key.volumeTable ? F.SampleDistance : 1.0;
  const gumTransferFunctionTableCache::Result tr = F.Tables.Update(vol->GetProperty(), key);
  if (!tr.ok)
  {
    vtkErrorMacro("cannot use the volume property: " << tr.error);
    return false;
  }
  if (!tr.warning.empty() && F.FirstTime("tf:" + tr.warning))
  {
    vtkWarningMacro(<< tr.warning);
  }
  if (tr.change != gumTransferFunctionTableCache::Change::None)
  {
    ++this->NumberOfTransferFunctionUpdates;
  }
  F.TableRange[0] = key.scalarRange[0];
  F.TableRange[1] = key.scalarRange[1];
  F.VolumeIs2D = key.volumeTable;
  F.TableUpdateIsLocal =
    tr.change == gumTransferFunctionTableCache::Change::Updated && tr.volumeOnly;
  F.UpdatedLow = tr.updatedLow;
  F.UpdatedHigh = tr.updatedHigh;

  // ---- blocks' visibility (when the data or the transfer function change) -------------------
  const double widen = this->Mode == FAST_2D
    ? (key.scalarRange[1] - key.scalarRange[0]) / double(this->TableSize - 1)
    : 0.0;
  std::ostringstream bk;
  bk.precision(17);
  bk << F.GeometryVersion << ' ' << F.Tables.GetVersion() << ' ' << widen;
  if (bk.str() != F.BlockKey)
  {
    std::vector<std::uint8_t> visible;
    std::int64_t transparent = 0;
    gum::Status st = gum::ClassifyVolumeBlocks(
      F.Blocks, gum::ZeroExtinctionIntervals(F.Tables.GetFunction()), widen, visible, &transparent);
    if (!st.HasResult())
    {
      vtkErrorMacro("block classification failed: " << st.message);
      return false;
    }
    this->LastTransparentBlocks = vtkIdType(transparent);
    if (visible != F.BlockVisible)
    {
      F.BlockVisible.swap(visible);
      ++F.BlockVersion;
    }
    F.BlockKey = bk.str();
  }
  return true;
}

void gumPreIntegratedVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == EXACT ? "EXACT" : "FAST_2D") << "\n";
  os << indent << "TextureMode: FULL\n";
  os << indent << "SampleDistanceMode: " << this->SampleDistanceMode << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "OpacityMapping: " << this->OpacityMapping << "\n";
  os << indent << "TableSize: " << this->TableSize << "\n";
  os << indent << "EarlyTerminationOpacity: " << this->EarlyTerminationOpacity << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "BlockSize: " << this->BlockSize << "\n";
  os << indent << "MaximumSamplesPerRay: " << this->MaximumSamplesPerRay << "\n";
  os << indent << "MaximumTextureSize: " << this->MaximumTextureSize << "\n";
  os << indent << "ComputeStatistics: " << this->ComputeStatistics << "\n";
  os << indent << "Renderer: " << this->RendererString << "\n";
}
