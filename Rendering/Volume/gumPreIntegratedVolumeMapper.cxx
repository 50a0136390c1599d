// SPDX-License-Identifier: BSD-3-Clause
#include "gumPreIntegratedVolumeMapper.h"

#include "gumImageDataAdapter.h"
#include "gumIsosurfaceLightingAdapter.h"
#include "gumPreIntegratedVolumeFrame.h"
#include "gumTransferFunctionAdapter.h"

#include "gum/ProjectedTetrahedra.h"
#include "gum/TransferFunction.h"
#include "gum/VolumeBlocks.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkPiecewiseFunction.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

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
  F.ScalarType = adapter.Type();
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

/// The nodes of component 0's opacity and colour functions, ascending and unique (float).
std::vector<float> FeaturePoints(vtkVolumeProperty* property)
{
  std::vector<float> points;
  if (vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0))
  {
    for (int i = 0; i < opacity->GetSize(); ++i)
    {
      double node[4];
      opacity->GetNodeValue(i, node);
      points.push_back(float(node[0]));
    }
  }
  if (property->GetColorChannels(0) == 3)
  {
    if (vtkColorTransferFunction* color = property->GetRGBTransferFunction(0))
    {
      for (int i = 0; i < color->GetSize(); ++i)
      {
        double node[6];
        color->GetNodeValue(i, node);
        points.push_back(float(node[0]));
      }
    }
  }
  else if (vtkPiecewiseFunction* gray = property->GetGrayTransferFunction(0))
  {
    for (int i = 0; i < gray->GetSize(); ++i)
    {
      double node[4];
      gray->GetNodeValue(i, node);
      points.push_back(float(node[0]));
    }
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

/// ExactCells: blocks whose range holds a feature point strictly inside (visible ones) or
/// an isovalue (any block with finite values) become 2: the shader walks their voxel cells.
/// isoOnly: every other block is 0 (transparent). Values in float, as the GPU has them.
void MarkBlocksWithBreakpoints(const gum::VolumeBlockGrid& grid, const std::vector<float>& points,
  const std::vector<gum::Isosurface>& isos, bool isoOnly, std::vector<std::uint8_t>& visible)
{
  std::vector<float> values;
  for (const gum::Isosurface& iso : isos)
  {
    values.push_back(float(iso.value));
  }
  std::sort(values.begin(), values.end());
  for (std::size_t i = 0; i < visible.size(); ++i)
  {
    const float lo = grid.minimum[i], hi = grid.maximum[i];
    const auto iso = std::lower_bound(values.begin(), values.end(), lo);
    if (lo <= hi && iso != values.end() && *iso <= hi)
    {
      visible[i] = 2;
      continue;
    }
    if (isoOnly)
    {
      visible[i] = 0;
      continue;
    }
    if (visible[i] == 1)
    {
      const auto it = std::upper_bound(points.begin(), points.end(), lo);
      if (it != points.end() && *it < hi)
      {
        visible[i] = 2;
      }
    }
  }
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

/// HYBRID's integral functions (thesis Eqs. 2.10-2.12: T(s) = int tau, K(s) = int c~ or
/// int tau c, exact for the piecewise-linear function) at the nodes of the range [lo, hi].
void BuildIntegralTable(const gum::TransferFunction& tf, double lo, double hi,
  std::vector<float>& out, std::vector<float>& points)
{
  const int W = gumPreIntegratedVolumeFrame::IntegralWidth;
  const int R = gumPreIntegratedVolumeFrame::IntegralRows;
  const int n = gumPreIntegratedVolumeFrame::IntegralNodes();
  out.assign(std::size_t(W) * std::size_t(R) * 4, 0.0f);
  points.assign(out.size(), 0.0f);
  for (int r = 0; r < R; ++r)
  {
    for (int x = 0; x < W; ++x)
    {
      const int i = r * (W - 1) + x;
      const double s = lo + (hi - lo) * double(i) / double(n - 1);
      const glm::dvec3 k = tf.EmissionIntegral(s);
      float* texel = &out[4 * (std::size_t(r) * std::size_t(W) + std::size_t(x))];
      texel[0] = float(k.x);
      texel[1] = float(k.y);
      texel[2] = float(k.z);
      texel[3] = float(tf.ExtinctionIntegral(s));
      const glm::dvec3 e = tf.Emission(s);
      float* point = &points[4 * (std::size_t(r) * std::size_t(W) + std::size_t(x))];
      point[0] = float(e.x);
      point[1] = float(e.y);
      point[2] = float(e.z);
      point[3] = float(tf.Extinction(s));
    }
  }
}

/// HYBRID's empty-space skipping: a skipped step's samples both lie in its block, so every
/// scalar its chord (or a hot cell's pieces) looks up lies in the block's range [lo, hi]
/// (trilinear interpolation is a convex combination), widened by `widen` (ADAPTIVE's faces).
/// The shader's filtered fetch at node coordinate u touches nodes floor(u) and floor(u) + 1,
/// so the step adds nothing exactly when every node from floor(u(lo)) to ceil(u(hi)) lies in
/// one zero-extinction interval (there, T and K are constant and tau and the emission zero).
/// A one-node widening of [lo, hi] is that test at its worst; this grid is the test itself:
/// its ranges are those nodes' scalars (rounded outwards to float), with a margin for the
/// float rounding of u inside the range and exactly the end node where u clamps
/// (gumPreIntegratedVolumeFrame::NodeMapping): a background at the data's minimum fetches node
/// 0 alone and is transparent when the transfer function is zero there, however steeply it
/// rises after.
gum::VolumeBlockGrid HybridSkipGrid(const gumPreIntegratedVolumeFrame& F, double widen)
{
  gum::VolumeBlockGrid out = F.SkipGrid();
  const std::array<float, 3> m = F.NodeMapping();
  const double last = double(gumPreIntegratedVolumeFrame::IntegralNodes() - 1);
  const double r0 = F.TableRange[0], r1 = F.TableRange[1];
  const float s0 = float(r0), s1 = float(r1);
  // the float error of u = s x + y inside the range (a few ulps of its terms) and the texture
  // coordinate's, in nodes
  const double margin = 1.0 / 16.0 +
    8.0 *
      std::ldexp(std::max({ std::abs(double(s0) * m[0]), std::abs(double(s1) * m[0]),
                   std::abs(double(m[1])), last }),
        -23);
  auto node = [&](double u) { return r0 + (r1 - r0) * u / last; }; // as BuildIntegralTable
  auto down = [](double v) {
    float f = float(v);
    return double(f) > v ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
  };
  auto up = [](double v) {
    float f = float(v);
    return double(f) < v ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
  };
  for (std::size_t b = 0; b < out.minimum.size(); ++b)
  {
    const float lo = out.minimum[b], hi = out.maximum[b];
    if (!(lo <= hi))
    {
      continue; // no finite value: hidden by the classification as before
    }
    const double a = double(lo) - widen, z = double(hi) + widen;
    auto coordinate = [&](double s, double side) {
      if (s <= double(s0))
      {
        return 0.0; // clamped exactly
      }
      if (s >= double(s1))
      {
        return last;
      }
      return std::min(last, std::max(0.0, (s - r0) * last / (r1 - r0) + side * margin));
    };
    const double i0 = std::floor(coordinate(a, -1.0));
    const double i1 = std::ceil(coordinate(z, 1.0));
    out.minimum[b] = down(node(i0));
    out.maximum[b] = up(node(i1));
  }
  return out;
}

/// HYBRID's cell flags (see gumPreIntegratedVolumeFrame::CellFlags): a cell is hot when a
/// feature point lies strictly inside its corners' range widened by `widen` (all corners
/// finite; float, as the GPU compares); bit 1 dilates bit 0 by `radius` cells per axis.
void BuildCellFlags(const std::vector<float>& v, const int dims[3],
  const std::vector<float>& features, float widen, int radius, std::vector<std::uint8_t>& flags,
  std::int64_t& hot, std::int64_t& nearHot)
{
  const std::int64_t nx = std::max(1, dims[0] - 1), ny = std::max(1, dims[1] - 1),
                     nz = std::max(1, dims[2] - 1);
  const std::int64_t px = dims[0], pxy = std::int64_t(dims[0]) * dims[1];
  flags.assign(std::size_t(nx * ny * nz), 0);
  hot = 0;
  nearHot = 0;
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2 || features.empty())
  {
    return;
  }
  for (std::int64_t z = 0; z < nz; ++z)
  {
    for (std::int64_t y = 0; y < ny; ++y)
    {
      const float* c = &v[std::size_t(z * pxy + y * px)];
      for (std::int64_t x = 0; x < nx; ++x, ++c)
      {
        const float a[8] = { c[0], c[1], c[px], c[px + 1], c[pxy], c[pxy + 1], c[pxy + px],
          c[pxy + px + 1] };
        float lo = a[0], hi = a[0];
        bool finite = true;
        for (float f : a)
        {
          lo = std::min(lo, f);
          hi = std::max(hi, f);
          finite = finite && std::isfinite(f);
        }
        if (!finite)
        {
          continue;
        }
        const auto k = std::upper_bound(features.begin(), features.end(), lo - widen);
        if (k != features.end() && *k < hi + widen)
        {
          flags[std::size_t((z * ny + y) * nx + x)] = 1;
          ++hot;
        }
      }
    }
  }
  // bit 1: the hot cells dilated by `radius` along x, then y, then z (a separable maximum)
  std::vector<std::uint8_t> a(flags), b(flags.size());
  const std::int64_t n[3] = { nx, ny, nz };
  const std::int64_t stride[3] = { 1, nx, nx * ny };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (std::size_t i = 0; i < a.size(); ++i)
    {
      const std::int64_t c = (std::int64_t(i) / stride[axis]) % n[axis];
      std::uint8_t m = 0;
      for (std::int64_t d = std::max<std::int64_t>(0, c - radius);
           d <= std::min<std::int64_t>(n[axis] - 1, c + radius) && !m; ++d)
      {
        m = a[std::size_t(std::int64_t(i) + (d - c) * stride[axis])];
      }
      b[i] = m;
    }
    a.swap(b);
  }
  for (std::size_t i = 0; i < flags.size(); ++i)
  {
    if (a[i])
    {
      flags[i] |= 2;
      ++nearHot;
    }
  }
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

void gumPreIntegratedVolumeMapper::SetNumberOfIsoValues(int n)
{
  if (this->Frame->SetNumberOfIsoValues(n))
  {
    this->Modified();
  }
}

int gumPreIntegratedVolumeMapper::GetNumberOfIsoValues()
{
  return int(this->Frame->IsoValues.size());
}

void gumPreIntegratedVolumeMapper::SetIsoValue(int i, double value)
{
  if (this->Frame->SetIsoValue(i, value))
  {
    this->Modified();
  }
}

double gumPreIntegratedVolumeMapper::GetIsoValue(int i)
{
  return this->Frame->GetIsoValue(i);
}

void gumPreIntegratedVolumeMapper::SetIsoColor(int i, double r, double g, double b)
{
  if (this->Frame->SetIsoColor(this, "SetIsoColor", i, r, g, b, false))
  {
    this->Modified();
  }
}

void gumPreIntegratedVolumeMapper::SetIsoBackColor(int i, double r, double g, double b)
{
  if (this->Frame->SetIsoColor(this, "SetIsoBackColor", i, r, g, b, true))
  {
    this->Modified();
  }
}

void gumPreIntegratedVolumeMapper::SetIsoOpacity(int i, double opacity)
{
  if (this->Frame->SetIsoOpacity(this, i, opacity))
  {
    this->Modified();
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
  }
  if (!F.LastInputError.empty())
  {
    vtkErrorMacro(<< F.LastInputError);
    return false;
  }
  // ---- the texels' format: 8- and 16-bit integers native (NativeTextures) -------------------
  {
    int format = 0;
    double scale = 1.0, shift = 0.0;
    if (this->NativeTextures)
    {
      switch (F.ScalarType)
      {
        case gum::ScalarType::UInt8:
          format = 1, scale = 255.0;
          break;
        case gum::ScalarType::Int8: // stored as value + 128: -128 is kept (SNORM would clamp it)
          format = 1, scale = 255.0, shift = -128.0;
          break;
        case gum::ScalarType::UInt16:
          format = 2, scale = 65535.0;
          break;
        case gum::ScalarType::Int16:
          format = 2, scale = 65535.0, shift = -32768.0;
          break;
        default:
          break;
      }
    }
    if (format != F.TexelFormat || shift != F.TexelShift)
    {
      F.TexelFormat = format;
      F.TexelScale = scale;
      F.TexelShift = shift;
      ++F.GeometryVersion; // uploaded again, the adaptive texture rebuilt
      F.BlockKey.clear();
    }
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
  // HYBRID: a step reaches at most this many cells from its first one along each axis
  const int hybridRadius =
    int(std::max(1.0, std::ceil(F.SampleDistance / std::max(finest, 1e-300) - 1e-9)));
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
  // isosurfaces take the exact cells: FAST_2D renders as EXACT while isovalues are set
  const bool hasIso = !F.IsoValues.empty();
  const int mode = hasIso ? EXACT : this->Mode;
  key.mode = mode;
  key.volumeTable = mode == FAST_2D;
  key.isosurfaces = F.IsoValues;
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
  if (F.NewPropertyWarning(vol->GetProperty(), tr.warning))
  {
    vtkWarningMacro(<< tr.warning);
  }
  if (tr.change != gumTransferFunctionTableCache::Change::None)
  {
    ++this->NumberOfTransferFunctionUpdates;
  }
  F.SortedIsos = F.Tables.GetIsosurfaces();
  std::sort(F.SortedIsos.begin(), F.SortedIsos.end(),
    [](const gum::Isosurface& a, const gum::Isosurface& b) { return a.value < b.value; });
  F.EffectiveMode = mode;
  F.Cells = mode == EXACT && (this->ExactCells || !F.SortedIsos.empty());
  F.IsoSurfacesOnly = this->IsoSurfacesOnly;
  F.IsoLighting = gum::IsosurfaceLighting();
  if (!F.SortedIsos.empty())
  {
    // shaded isosurfaces: the property's Shade, the renderer's lights (thesis §5.1)
    std::string notes;
    gumMakeIsosurfaceLighting(vol->GetProperty(), ren->GetActiveCamera(), ren->GetLights(),
      MaximumIsoLights, F.IsoLighting, notes);
    if (!notes.empty() && F.FirstTime("lights:" + notes))
    {
      vtkWarningMacro("shaded isosurfaces: " << notes);
    }
  }
  std::vector<float> features = FeaturePoints(vol->GetProperty());
  const bool featuresChanged = features != F.FeaturePoints;
  F.FeaturePoints.swap(features);
  F.TableRange[0] = key.scalarRange[0];
  F.TableRange[1] = key.scalarRange[1];
  F.VolumeIs2D = key.volumeTable;
  F.TableUpdateIsLocal =
    tr.change == gumTransferFunctionTableCache::Change::Updated && tr.volumeOnly;
  F.UpdatedLow = tr.updatedLow;
  F.UpdatedHigh = tr.updatedHigh;

  // ---- TextureMode: the adaptive texture (when its inputs change) ---------------------------
  this->FullTextureMemoryBytes = double(F.BytesPerTexel()) * double(F.Voxels.size());
  F.Adaptive = this->TextureMode == ADAPTIVE;
  this->LastTextureFallback = NO_FALLBACK;
  this->TextureFallbackMessage.clear();
  if (F.Adaptive && !this->UpdateAdaptiveTexture())
  {
    return false;
  }
  if (!F.Adaptive && !this->FallBackToAdaptive())
  {
    return false;
  }
  this->LastTextureMode = F.Adaptive ? ADAPTIVE : FULL;
  this->TextureBytesPerVoxel = F.Adaptive ? F.Texture.bytesPerTexel : F.BytesPerTexel();
  this->TextureMemoryBytes = F.Adaptive ? double(F.Texture.packedBytes + F.Texture.indexBytes)
                                        : this->FullTextureMemoryBytes;
  if (F.Adaptive && this->MaximumTextureBytes > 0.0 &&
    this->TextureMemoryBytes > this->MaximumTextureBytes)
  {
    vtkErrorMacro("ADAPTIVE: the packed and index textures ("
      << this->TextureMemoryBytes / 1048576.0 << " MiB) exceed MaximumTextureBytes ("
      << this->MaximumTextureBytes / 1048576.0 << " MiB); nothing drawn");
    return false;
  }
  this->NumberOfBlocks = vtkIdType(F.SkipGrid().NumberOfBlocks());

  // ---- blocks' visibility (when the data or the transfer function change) -------------------
  // ADAPTIVE: the lookup may pick a block's neighbour at a shared face, where the two agree up to
  // float rounding: the ranges are widened by that
  const double widen =
    (mode == FAST_2D ? (key.scalarRange[1] - key.scalarRange[0]) / double(this->TableSize - 1)
                     : 0.0) +
    (F.Adaptive ? 1e-6 * (key.scalarRange[1] - key.scalarRange[0]) : 0.0);
  std::ostringstream bk;
  bk.precision(17);
  const bool cells = F.Cells;
  bk << F.GeometryVersion << ' ' << F.Tables.GetVersion() << ' ' << widen << ' ' << mode << ' '
     << this->HybridSkipByNodes << ' ' << F.TableRange[0] << ' ' << F.TableRange[1] << ' '
     << (F.Adaptive ? F.AdaptiveVersion + 1 : 0) << ' ' << cells << ' ' << F.IsoSurfacesOnly;
  if (bk.str() != F.BlockKey || featuresChanged)
  {
    std::vector<std::uint8_t> visible;
    std::int64_t transparent = 0;
    // HYBRID: the nodes its fetches touch (HybridSkipGrid), ADAPTIVE's widening included
    const bool nodes = mode == HYBRID && this->HybridSkipByNodes;
    gum::Status st = nodes
      ? gum::ClassifyVolumeBlocks(HybridSkipGrid(F, widen),
          gum::ZeroExtinctionIntervals(F.Tables.GetFunction()), 0.0, visible, &transparent)
      : gum::ClassifyVolumeBlocks(F.SkipGrid(),
          gum::ZeroExtinctionIntervals(F.Tables.GetFunction()), widen, visible, &transparent);
    if (!st.HasResult())
    {
      vtkErrorMacro("block classification failed: " << st.message);
      return false;
    }
    this->LastTransparentBlocks = vtkIdType(transparent);
    if (cells)
    {
      MarkBlocksWithBreakpoints(
        F.SkipGrid(), F.FeaturePoints, F.SortedIsos, F.IsoSurfacesOnly, visible);
      transparent = std::count(visible.begin(), visible.end(), std::uint8_t(0));
      this->LastTransparentBlocks = vtkIdType(transparent);
    }
    this->LastExactCellBlocks =
      vtkIdType(std::count(visible.begin(), visible.end(), std::uint8_t(2)));
    if (visible != F.BlockVisible || F.Adaptive != F.BlockVisibleAdaptive)
    {
      F.BlockVisibleAdaptive = F.Adaptive;
      F.BlockVisible.swap(visible);
      ++F.BlockVersion;
    }
    F.BlockKey = bk.str();
  }

  // ---- HYBRID: integral functions (transfer function) and cell flags (data, features, step) --
  this->LastHotCells = 0;
  if (mode == HYBRID)
  {
    if (F.IntegralTableOf != F.Tables.GetVersion())
    {
      BuildIntegralTable(
        F.Tables.GetFunction(), F.TableRange[0], F.TableRange[1], F.IntegralTable, F.PointTable);
      F.IntegralTableOf = F.Tables.GetVersion();
      ++F.IntegralVersion;
    }
    // ADAPTIVE samples its reconstruction, within AdaptiveMaxError of the voxels
    const float hotWiden = F.Adaptive ? float(this->AdaptiveMaxError) : 0.0f;
    std::ostringstream ck;
    ck.precision(9);
    ck << F.GeometryVersion << ' ' << hybridRadius << ' ' << hotWiden;
    for (float f : F.FeaturePoints)
    {
      ck << ' ' << f;
    }
    if (ck.str() != F.CellFlagsKey)
    {
      BuildCellFlags(F.Voxels, F.Dimensions, F.FeaturePoints, hotWiden, hybridRadius, F.CellFlags,
        F.HotCells, F.NearHotCells);
      F.CellFlagsKey = ck.str();
      ++F.CellFlagsVersion;
    }
    this->LastHotCells = vtkIdType(F.HotCells);
  }
  return true;
}

//------------------------------------------------------------------------------------------------
bool gumPreIntegratedVolumeMapper::FallBackToAdaptive()
{
  gumPreIntegratedVolumeFrame& F = *this->Frame;
  const int device = this->DeviceMaximumTextureSize;
  const int limit = this->MaximumTextureSize > 0
    ? (device > 0 ? std::min(device, this->MaximumTextureSize) : this->MaximumTextureSize)
    : device;
  const double refused = this->DeviceTextureBytesLimit; // after an out-of-memory upload
  const double maxBytes = refused > 0.0
    ? (this->MaximumTextureBytes > 0.0 ? std::min(this->MaximumTextureBytes, refused) : refused)
    : this->MaximumTextureBytes;
  auto fits = [&](const int* dims, double bytes) {
    const bool size = limit <= 0 || (dims[0] <= limit && dims[1] <= limit && dims[2] <= limit);
    return size && (maxBytes <= 0.0 || bytes <= maxBytes);
  };
  if (fits(F.Dimensions, this->FullTextureMemoryBytes) || !this->AutomaticAdaptiveFallback)
  {
    F.FallbackKey.clear();
    if (maxBytes > 0.0 && this->FullTextureMemoryBytes > maxBytes)
    {
      vtkErrorMacro("FULL: the volume's texture ("
        << this->FullTextureMemoryBytes / 1048576.0 << " MiB) exceeds MaximumTextureBytes ("
        << maxBytes / 1048576.0 << " MiB); nothing drawn");
      return false;
    }
    return true; // fits, or the device part refuses it with its error
  }
  auto describe = [](const int* d, double bytes) {
    std::ostringstream os;
    os << d[0] << " x " << d[1] << " x " << d[2] << ", " << bytes / 1048576.0 << " MiB";
    return os.str();
  };
  std::ostringstream limits;
  limits << "the limit is " << limit << " per dimension";
  if (maxBytes > 0.0)
  {
    limits << " and " << maxBytes / 1048576.0 << " MiB"
           << (maxBytes == refused ? ": the GPU could not hold FULL's texture" : "");
  }
  std::ostringstream key;
  key.precision(17);
  key << F.GeometryVersion << ' ' << limit << ' ' << maxBytes << ' ' << this->AdaptiveErrorBound
      << ' ' << this->AdaptiveNorm << ' ' << this->AdaptiveBlockSize << ' '
      << this->UseAdaptiveEmptyRange << ' ' << this->AdaptiveEmptyRange[0] << ' '
      << this->AdaptiveEmptyRange[1] << ' ' << this->AdaptiveEmptyFromTransferFunction;
  const std::string full = "the volume (" + describe(F.Dimensions, this->FullTextureMemoryBytes) +
    ") is too large for one 3D texture (" + limits.str() + ")";
  F.Adaptive = true; // the builds below are those of ADAPTIVE
  if (key.str() != F.FallbackKey)
  {
    F.FallbackKey = key.str();
    F.FallbackStep = -1;
    std::string tried;
    for (int step = 1; step <= 2 && F.FallbackStep < 0; ++step)
    {
      if (step == 2 && !(this->AdaptiveErrorBound > 0.0))
      {
        break;
      }
      if (!this->UpdateAdaptiveTexture(step == 1))
      {
        F.FallbackKey.clear();
        F.Adaptive = false;
        return false;
      }
      const double bytes = double(F.Texture.packedBytes + F.Texture.indexBytes);
      const int* packed = F.Texture.packedDimensions.data();
      const int* index = F.Texture.indexDimensions.data();
      const std::string what = "packed " + describe(packed, bytes);
      if (fits(packed, bytes) && fits(index, 0.0))
      {
        F.FallbackStep = step;
        std::ostringstream os;
        if (step == 1)
        {
          os << "FULL: " << full << "; drawn with TextureMode ADAPTIVE at bound 0 (lossless: "
             << "only constant blocks coarsened, FULL's image up to float rounding; " << what
             << ")";
        }
        else
        {
          os << "FULL: " << full << " and so is its lossless adaptive texture (" << tried
             << "); drawn with TextureMode ADAPTIVE at AdaptiveErrorBound "
             << this->AdaptiveErrorBound << " of the range (" << what
             << "): the image may differ from FULL's within that bound";
        }
        F.FallbackText = os.str();
      }
      tried +=
        (tried.empty() ? "" : "; ") + std::string(step == 1 ? "lossless " : "at the bound ") + what;
    }
    if (F.FallbackStep < 0)
    {
      F.FallbackText = full + ", and so is its adaptive texture (" + tried +
        "): raise AdaptiveErrorBound, set adaptive empty ranges, crop or downsample the volume; "
        "nothing drawn";
    }
    if (F.FallbackStep == 1)
    {
      vtkOutputWindow::GetInstance()->DisplayText((F.FallbackText + "\n").c_str());
    }
    else if (F.FallbackStep == 2)
    {
      vtkWarningMacro(<< F.FallbackText);
    }
  }
  else if (F.FallbackStep > 0 && !this->UpdateAdaptiveTexture(F.FallbackStep == 1))
  {
    F.Adaptive = false;
    return false;
  }
  if (F.FallbackStep < 0)
  {
    vtkErrorMacro(<< F.FallbackText);
    F.Adaptive = false;
    return false;
  }
  this->LastTextureFallback = F.FallbackStep;
  this->TextureFallbackMessage = F.FallbackText;
  return true;
}

bool gumPreIntegratedVolumeMapper::UpdateAdaptiveTexture(bool lossless)
{
  gumPreIntegratedVolumeFrame& F = *this->Frame;
  if (!lossless && (!(this->AdaptiveErrorBound >= 0.0) || !std::isfinite(this->AdaptiveErrorBound)))
  {
    vtkErrorMacro("ADAPTIVE: AdaptiveErrorBound must be a finite fraction >= 0 of the scalar "
                  "range (it is "
      << this->AdaptiveErrorBound << "); nothing drawn");
    return false;
  }
  if (!lossless && this->UseAdaptiveEmptyRange &&
    !(this->AdaptiveEmptyRange[0] <= this->AdaptiveEmptyRange[1]))
  {
    vtkErrorMacro("ADAPTIVE: AdaptiveEmptyRange [" << this->AdaptiveEmptyRange[0] << ", "
                                                   << this->AdaptiveEmptyRange[1]
                                                   << "] needs lo <= hi; nothing drawn");
    return false;
  }
  if (F.NonFinite > 0)
  {
    vtkErrorMacro("ADAPTIVE: " << F.NonFinite
                               << " voxels are NaN or Inf, which an adaptive texture cannot "
                                  "bound; use TextureMode FULL (it draws them transparent); "
                                  "nothing drawn");
    return false;
  }
  // the block size: what the volume needs at most (the core refuses larger ones)
  const std::int64_t longest = std::max({ F.Dimensions[0], F.Dimensions[1], F.Dimensions[2] }) - 1;
  std::int64_t pow2 = 2;
  while (pow2 < longest)
  {
    pow2 *= 2;
  }
  int b = this->AdaptiveBlockSize;
  if (b - 1 > pow2 && b - 1 >= 2 && b - 1 <= 128 && ((b - 1) & (b - 2)) == 0)
  {
    b = int(pow2) + 1;
  }
  const double range = F.DataRange[1] - F.DataRange[0];
  gum::AdaptiveTextureOptions o;
  o.blockSize = b;
  o.errorBound = lossless ? 0.0 : this->AdaptiveErrorBound * range;
  o.norm = this->AdaptiveNorm == L2 ? gum::AdaptiveNorm::L2 : gum::AdaptiveNorm::LInfinity;
  // R8 / R16 texels for 8- and 16-bit integers (NativeTextures): texels rounded to the type's
  // integers (faces of blocks at different levels agree up to half a unit, the bound is checked
  // with the rounded texels); R32F texels otherwise: shared faces agree exactly
  o.nativeTexels = F.TexelFormat != 0;
  if (this->UseAdaptiveEmptyRange && !lossless)
  {
    o.emptyRanges.push_back({ { this->AdaptiveEmptyRange[0], this->AdaptiveEmptyRange[1] } });
    o.emptyValue = this->AdaptiveEmptyRange[0];
  }
  if (this->AdaptiveEmptyFromTransferFunction && !lossless)
  {
    const std::vector<std::array<double, 2>> zero =
      gum::ZeroExtinctionIntervals(F.Tables.GetFunction());
    for (const auto& z : zero)
    {
      // finite ends: the intervals may reach +-infinity
      const double lo = std::max(z[0], F.DataRange[0] - 1.0 - std::abs(F.DataRange[0]));
      const double hi = std::min(z[1], F.DataRange[1] + 1.0 + std::abs(F.DataRange[1]));
      if (lo <= hi)
      {
        o.emptyRanges.push_back({ { lo, hi } });
      }
    }
    if (!this->UseAdaptiveEmptyRange && !o.emptyRanges.empty())
    {
      // the empty block's value: transparent, inside the data's range where possible
      const auto& z = o.emptyRanges.front();
      o.emptyValue = std::min(std::max(F.DataRange[0], z[0]), z[1]);
    }
  }
  std::ostringstream key;
  key.precision(17);
  key << F.GeometryVersion << ' ' << b << ' ' << lossless << ' ' << o.errorBound << ' '
      << int(o.norm) << ' ' << o.emptyValue;
  for (const auto& r : o.emptyRanges)
  {
    key << ' ' << r[0] << ' ' << r[1];
  }
  if (key.str() != F.AdaptiveKey)
  {
    F.AdaptiveKey = key.str();
    F.AdaptiveError.clear();
    ++this->NumberOfAdaptiveBuilds;
    ++F.AdaptiveVersion;
    gum::ImageGeometry geometry;
    geometry.dimensions = { F.Dimensions[0], F.Dimensions[1], F.Dimensions[2] };
    F.Texture = gum::AdaptiveTexture();
    // native texels: built from the input's integer type (the float voxels hold its values
    // exactly), so the core rounds the packed texels to it
    auto build = [&](auto tag) {
      using T = decltype(tag);
      std::vector<T> native;
      gum::ImageGrid<T> grid;
      grid.geometry = geometry;
      grid.numberOfTuples = std::int64_t(F.Voxels.size());
      if constexpr (std::is_same<T, float>::value)
      {
        grid.data = F.Voxels.data();
      }
      else
      {
        native.assign(F.Voxels.begin(), F.Voxels.end());
        grid.data = native.data();
      }
      return gum::BuildAdaptiveTexture(grid, o, F.Texture);
    };
    gum::Status st;
    switch (o.nativeTexels ? F.ScalarType : gum::ScalarType::Float32)
    {
      case gum::ScalarType::UInt8:
        st = build(std::uint8_t());
        break;
      case gum::ScalarType::Int8:
        st = build(std::int8_t());
        break;
      case gum::ScalarType::UInt16:
        st = build(std::uint16_t());
        break;
      case gum::ScalarType::Int16:
        st = build(std::int16_t());
        break;
      default:
        st = build(float());
        break;
    }
    if (!st.HasResult())
    {
      F.AdaptiveError = st.message;
      F.Texture = gum::AdaptiveTexture();
    }
    else
    {
      // bound 0 (or tiny): the float lookup's own rounding (about 1e-7 of the range) cannot
      // settle below it; that is float noise, not worth a warning
      if (st.code == gum::Status::Code::Warning &&
        F.Texture.ErrorReached() > o.errorBound + 1e-6 * range)
      {
        vtkWarningMacro("ADAPTIVE: " << st.message);
      }
      // the skip grid: the index grid, each block's range that of its packed texels (the
      // trilinear lookup is a convex combination of them)
      const gum::AdaptiveTexture& T = F.Texture;
      gum::VolumeBlockGrid& G = F.AdaptiveBlocks;
      G.dimensions = geometry.dimensions;
      G.blockSize = b - 1;
      G.blocks = { T.indexDimensions[0], T.indexDimensions[1], T.indexDimensions[2] };
      const std::int64_t nb = G.NumberOfBlocks();
      G.minimum.assign(std::size_t(nb), 0.0f);
      G.maximum.assign(std::size_t(nb), 0.0f);
      const std::int64_t px = T.packedDimensions[0], py = T.packedDimensions[1];
      for (std::int64_t id = 0; id < nb; ++id)
      {
        const int ext = int(T.index[std::size_t(4 * id + 3)] * float(b - 1) + 0.5f);
        const auto& org = T.packedOrigins[std::size_t(id)];
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        for (int z = 0; z <= ext; ++z)
        {
          for (int y = 0; y <= ext; ++y)
          {
            const float* row =
              &T.packed[std::size_t(org[0] + px * ((org[1] + y) + py * std::int64_t(org[2] + z)))];
            for (int x = 0; x <= ext; ++x)
            {
              lo = std::min(lo, row[x]);
              hi = std::max(hi, row[x]);
            }
          }
        }
        G.minimum[std::size_t(id)] = lo;
        G.maximum[std::size_t(id)] = hi;
      }
    }
    this->LastAdaptiveBlockSize = b;
    this->AdaptiveAbsoluteBound = o.errorBound;
    this->AdaptiveErrorReached = F.Texture.ErrorReached();
    this->AdaptiveMaxError = F.Texture.maxError;
    this->AdaptiveEmptyError = F.Texture.emptyError;
    this->AdaptiveEmptyBlocks = vtkIdType(F.Texture.emptyBlocks);
    for (int a = 0; a < 3; ++a)
    {
      this->AdaptivePackedDimensions[a] = F.Texture.packedDimensions[std::size_t(a)];
    }
  }
  if (!F.AdaptiveError.empty())
  {
    vtkErrorMacro("ADAPTIVE: " << F.AdaptiveError << "; nothing drawn");
    return false;
  }
  return true;
}

void gumPreIntegratedVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "Mode: " << (this->Mode == EXACT ? "EXACT" : (this->Mode == FAST_2D ? "FAST_2D" : "HYBRID"))
     << "\n";
  os << indent << "TextureMode: " << (this->TextureMode == ADAPTIVE ? "ADAPTIVE" : "FULL") << "\n";
  os << indent << "AdaptiveErrorBound: " << this->AdaptiveErrorBound << " of the range ("
     << (this->AdaptiveNorm == L2 ? "L2" : "LINF") << ")\n";
  os << indent << "AdaptiveBlockSize: " << this->AdaptiveBlockSize << "\n";
  os << indent << "UseAdaptiveEmptyRange: " << this->UseAdaptiveEmptyRange << " ["
     << this->AdaptiveEmptyRange[0] << ", " << this->AdaptiveEmptyRange[1] << "]\n";
  os << indent << "AdaptiveHardwareFiltering: " << this->AdaptiveHardwareFiltering << "\n";
  os << indent << "AdaptiveEmptyFromTransferFunction: " << this->AdaptiveEmptyFromTransferFunction
     << "\n";
  os << indent << "SampleDistanceMode: " << this->SampleDistanceMode << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance << "\n";
  os << indent << "OpacityMapping: " << this->OpacityMapping << "\n";
  os << indent << "ExactCells: " << this->ExactCells << "\n";
  os << indent << "NumberOfIsoValues: " << this->Frame->IsoValues.size() << "\n";
  os << indent << "IsoSurfacesOnly: " << this->IsoSurfacesOnly << "\n";
  os << indent << "ChordTolerance: " << this->ChordTolerance << "\n";
  os << indent << "TableSize: " << this->TableSize << "\n";
  os << indent << "EarlyTerminationOpacity: " << this->EarlyTerminationOpacity << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "BlockSize: " << this->BlockSize << "\n";
  os << indent << "MaximumSamplesPerRay: " << this->MaximumSamplesPerRay << "\n";
  os << indent << "MaximumTextureSize: " << this->MaximumTextureSize << "\n";
  os << indent << "ComputeStatistics: " << this->ComputeStatistics << "\n";
  os << indent << "Renderer: " << this->RendererString << "\n";
}
