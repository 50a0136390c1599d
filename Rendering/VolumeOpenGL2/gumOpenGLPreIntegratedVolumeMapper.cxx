// SPDX-License-Identifier: BSD-3-Clause
#include "gumOpenGLPreIntegratedVolumeMapper.h"

#include "gumOpenGLBufferTexture.h"
#include "gumOpenGLControlPoints.h"
#include "gumOpenGLRenderTarget.h"
#include "gumOpenGLShaderUtilities.h"
#include "gumOpenGLTableTexture.h"
#include "gumPreIntegratedVolumeFrame.h"

#include "gumAdaptiveTextureLookup.h"
#include "gumLinearPieceIntegralFS.h"
#include "gumPreIntegratedPTCompositeFS.h"
#include "gumPreIntegratedVolumeFS.h"
#include "gumPreIntegratedVolumeVS.h"

#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLError.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkProp3D.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureUnitManager.h>
#include <vtkVolume.h>
#include <vtkWeakPointer.h>
#include <vtk_glew.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <vector>

vtkStandardNewMacro(gumOpenGLPreIntegratedVolumeMapper);

namespace
{
/// The 12 triangles of the box [0, hi]^3, counter-clockwise seen from outside.
std::vector<float> BoxTriangles(const float hi[3])
{
  const int faces[6][4] = { { 0, 4, 6, 2 }, { 1, 3, 7, 5 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 2, 3, 1 }, { 4, 5, 7, 6 } };
  std::vector<float> v;
  for (const auto& f : faces)
  {
    const int tri[6] = { f[0], f[1], f[2], f[0], f[2], f[3] };
    for (int c : tri)
    {
      v.push_back((c & 1) ? hi[0] : 0.0f);
      v.push_back((c & 2) ? hi[1] : 0.0f);
      v.push_back((c & 4) ? hi[2] : 0.0f);
    }
  }
  return v;
}

GLuint Make3DTexture(GLenum internal, int nx, int ny, int nz, GLenum format, GLenum type,
  const void* data, GLenum filter)
{
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_3D, t);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GLint(filter));
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GLint(filter));
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage3D(GL_TEXTURE_3D, 0, GLint(internal), nx, ny, nz, 0, format, type, data);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glBindTexture(GL_TEXTURE_3D, 0);
  return t;
}
/// A 3D texture of float values in the frame's texel format: R32F, or (NativeTextures) R8 / R16
/// normalized holding value - shift (the shader maps a texel back by scale and shift); the
/// native copy exists only during the upload.
GLuint MakeVolumeTexture(const gumPreIntegratedVolumeFrame& F, const int* n,
  const std::vector<float>& values, GLenum filter)
{
  if (F.TexelFormat == 0)
  {
    return Make3DTexture(GL_R32F, n[0], n[1], n[2], GL_RED, GL_FLOAT, values.data(), filter);
  }
  auto native = [&](auto tag) {
    using U = decltype(tag);
    std::vector<U> texels(values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      texels[i] = U(std::lround(double(values[i]) - F.TexelShift));
    }
    return texels;
  };
  if (F.TexelFormat == 1)
  {
    const std::vector<std::uint8_t> t = native(std::uint8_t());
    return Make3DTexture(GL_R8, n[0], n[1], n[2], GL_RED, GL_UNSIGNED_BYTE, t.data(), filter);
  }
  const std::vector<std::uint16_t> t = native(std::uint16_t());
  return Make3DTexture(GL_R16, n[0], n[1], n[2], GL_RED, GL_UNSIGNED_SHORT, t.data(), filter);
}
} // namespace

struct gumOpenGLPreIntegratedVolumeMapper::GLResources
{
  /// weak: a window destroyed before the mapper takes its GL objects with it
  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  bool HasResources = false;
  GLuint Volume = 0;         ///< R32F, FULL
  GLuint AdaptiveIndex = 0;  ///< RGBA32F, ADAPTIVE: origin and scale per block
  GLuint AdaptivePacked = 0; ///< R32F, ADAPTIVE: the packed blocks
  bool UploadedAdaptive = false;
  std::uint64_t AdaptiveVersion = ~std::uint64_t(0);
  GLuint Blocks = 0;     ///< R8UI, the blocks' visibility
  GLuint Integral = 0;   ///< HYBRID: RGBA32F integral functions (K.rgb, T), rows of nodes
  GLuint PointTable = 0; ///< HYBRID: RGBA32F (emission, tau) at the same nodes
  GLuint CellFlags = 0;  ///< HYBRID: R8UI per voxel cell (bit 0 hot, bit 1 a hot cell near)
  std::uint64_t IntegralVersion = ~std::uint64_t(0);
  std::uint64_t CellFlagsVersion = ~std::uint64_t(0);
  GLuint BoxBuffer = 0;
  vtkOpenGLVertexArrayObject* VAO = nullptr;
  gumOpenGLControlPoints ControlPoints;
  gumOpenGLBufferTexture IsoValues; ///< R32F, ascending
  gumOpenGLBufferTexture IsoColors; ///< 2 RGBA32F per isovalue: (up colour, opacity), (down, 0)
  int NumberOfIsoValues = 0;
  gumOpenGLBufferTexture Features; ///< R32F: the transfer function's user nodes, ascending
  std::vector<float> FeaturesUploaded;
  bool HasFeatures = false;
  gumOpenGLTableTexture Table;
  gumOpenGLRenderTarget Scene; ///< depth copy of the scene
  gumOpenGLRenderTarget Image; ///< colour (attachment 0) + Counters (attachment 1)
  GLuint Counters = 0;
  int CountersSize[2] = { 0, 0 };
  vtkOpenGLQuadHelper* Composite = nullptr;
  std::map<int, std::string> FragmentSources;
  std::uint64_t GeometryVersion = ~std::uint64_t(0);
  std::uint64_t BlockVersion = ~std::uint64_t(0);
  std::uint64_t TableVersion = ~std::uint64_t(0);
  bool WarnedBlit = false;

  void Forget()
  {
    this->Volume = this->Blocks = this->BoxBuffer = this->Counters = 0;
    this->Integral = this->PointTable = this->CellFlags = 0;
    this->IntegralVersion = this->CellFlagsVersion = ~std::uint64_t(0);
    this->AdaptiveIndex = this->AdaptivePacked = 0;
    this->AdaptiveVersion = ~std::uint64_t(0);
    this->ControlPoints = gumOpenGLControlPoints();
    this->IsoValues = gumOpenGLBufferTexture();
    this->IsoColors = gumOpenGLBufferTexture();
    this->NumberOfIsoValues = 0;
    this->Features = gumOpenGLBufferTexture();
    this->FeaturesUploaded.clear();
    this->HasFeatures = false;
    this->Table = gumOpenGLTableTexture();
    this->Scene = gumOpenGLRenderTarget();
    this->Image = gumOpenGLRenderTarget();
    this->CountersSize[0] = this->CountersSize[1] = 0;
    this->VAO = nullptr;
    this->Composite = nullptr;
    this->GeometryVersion = this->BlockVersion = this->TableVersion = ~std::uint64_t(0);
    this->HasResources = false;
  }

  void Release()
  {
    if (!this->Context)
    {
      if (this->HasResources)
      {
        this->Forget(); // the window and its GL objects are gone
      }
      return;
    }
    this->Context->MakeCurrent();
    this->DeleteVolume();
    for (GLuint t : { this->Blocks, this->Integral, this->PointTable, this->CellFlags })
    {
      if (t)
      {
        glDeleteTextures(1, &t);
      }
    }
    if (this->Counters)
    {
      glDeleteTextures(1, &this->Counters);
    }
    if (this->BoxBuffer)
    {
      glDeleteBuffers(1, &this->BoxBuffer);
    }
    this->ControlPoints.Release();
    this->IsoValues.Release();
    this->IsoColors.Release();
    this->Features.Release();
    this->Table.Release();
    this->Scene.Release();
    this->Image.Release();
    if (this->VAO)
    {
      this->VAO->ReleaseGraphicsResources();
      this->VAO->Delete();
    }
    delete this->Composite;
    this->Forget();
    this->Context = nullptr;
  }

  /// Deletes the volume's textures (FULL's and ADAPTIVE's).
  void DeleteVolume()
  {
    for (GLuint* t : { &this->Volume, &this->AdaptiveIndex, &this->AdaptivePacked })
    {
      if (*t)
      {
        glDeleteTextures(1, t);
        *t = 0;
      }
    }
  }

  /// The colour and counter targets of W x H.
  void EnsureTargets(int W, int H)
  {
    this->Image.EnsureColor(W, H, false);
    if (!this->Counters || this->CountersSize[0] != W || this->CountersSize[1] != H)
    {
      if (this->Counters)
      {
        glDeleteTextures(1, &this->Counters);
      }
      this->Counters =
        gumOpenGLRenderTarget::MakeTexture2D(GL_RGBA32F, W, H, GL_RGBA, GL_FLOAT, GL_NEAREST);
      this->CountersSize[0] = W;
      this->CountersSize[1] = H;
    }
  }
};

gumOpenGLPreIntegratedVolumeMapper::gumOpenGLPreIntegratedVolumeMapper() : GL(new GLResources) {}

gumOpenGLPreIntegratedVolumeMapper::~gumOpenGLPreIntegratedVolumeMapper()
{
  this->GL->Release();
}

void gumOpenGLPreIntegratedVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->GL->Context && (!window || window == this->GL->Context))
  {
    this->GL->Release();
  }
  this->Superclass::ReleaseGraphicsResources(window);
}

/// Uploads what changed since the last frame (volume, box, block visibility, transfer function);
/// false (after an error) when the volume does not fit the GPU.
bool gumOpenGLPreIntegratedVolumeMapper::UploadChanges()
{
  GLResources& G = *this->GL;
  const gumPreIntegratedVolumeFrame& F = *this->Frame;
  const bool adaptive = F.Adaptive;
  if (G.GeometryVersion != F.GeometryVersion || G.UploadedAdaptive != adaptive ||
    (adaptive && G.AdaptiveVersion != F.AdaptiveVersion))
  {
    G.DeleteVolume();
    G.GeometryVersion = ~std::uint64_t(0);
    GLint limit = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &limit);
    const int bound =
      this->MaximumTextureSize > 0 ? std::min<int>(limit, this->MaximumTextureSize) : int(limit);
    const int* n = F.Dimensions;
    // FULL: the volume; ADAPTIVE: the packed and index textures (thesis §5.3)
    const gum::AdaptiveTexture& T = F.Texture;
    const int* tex = adaptive ? T.packedDimensions.data() : n;
    if (tex[0] > bound || tex[1] > bound || tex[2] > bound ||
      (adaptive &&
        (T.indexDimensions[0] > bound || T.indexDimensions[1] > bound ||
          T.indexDimensions[2] > bound)))
    {
      vtkErrorMacro(<< (adaptive ? "ADAPTIVE: the packed texture (" : "the volume (") << tex[0]
                    << " x " << tex[1] << " x " << tex[2] << (adaptive ? " texels" : " points")
                    << ") is too large for one 3D texture: the limit is " << bound
                    << " per dimension (GL_MAX_3D_TEXTURE_SIZE of " << this->RendererString
                    << "); nothing drawn");
      return false;
    }
    while (glGetError() != GL_NO_ERROR)
    {
    }
    if (adaptive)
    {
      G.AdaptiveIndex = Make3DTexture(GL_RGBA32F, T.indexDimensions[0], T.indexDimensions[1],
        T.indexDimensions[2], GL_RGBA, GL_FLOAT, T.index.data(), GL_NEAREST);
      G.AdaptivePacked = MakeVolumeTexture(F, T.packedDimensions.data(), T.packed, GL_LINEAR);
    }
    else
    {
      G.Volume = MakeVolumeTexture(F, n, F.Voxels, GL_LINEAR);
    }
    const bool refused = glGetError() != GL_NO_ERROR ||
      (this->SimulatedGPUMemoryBytes > 0.0 &&
        this->TextureMemoryBytes > this->SimulatedGPUMemoryBytes);
    if (refused && !adaptive && this->AutomaticAdaptiveFallback)
    {
      // FULL's texture did not fit the GPU's memory: below its size from now on, and the frame
      // prepared again (FallBackToAdaptive)
      this->DeviceTextureBytesLimit = this->TextureMemoryBytes * (1.0 - 1e-9);
      G.DeleteVolume();
      this->RetryAfterRefusedUpload = true;
      return false;
    }
    if (refused)
    {
      vtkErrorMacro("the GPU could not hold the volume's textures ("
        << this->TextureMemoryBytes / (1024.0 * 1024.0) << " MiB, "
        << (adaptive ? "ADAPTIVE" : "FULL")
        << "): nothing drawn; set MaximumTextureBytes to what the GPU can hold, and FULL "
           "falls back to an adaptive texture within it (AutomaticAdaptiveFallback)");
      G.DeleteVolume();
      return false;
    }
    G.UploadedAdaptive = adaptive;
    G.AdaptiveVersion = F.AdaptiveVersion;
    const float hi[3] = { float(n[0] - 1), float(n[1] - 1), float(n[2] - 1) };
    const std::vector<float> box = BoxTriangles(hi);
    if (!G.BoxBuffer)
    {
      glGenBuffers(1, &G.BoxBuffer);
    }
    glBindBuffer(GL_ARRAY_BUFFER, G.BoxBuffer);
    glBufferData(
      GL_ARRAY_BUFFER, GLsizeiptr(box.size() * sizeof(float)), box.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    G.GeometryVersion = F.GeometryVersion;
    G.BlockVersion = ~std::uint64_t(0); // the grid's size may have changed
    ++this->NumberOfTextureUploads;
  }
  if (G.BlockVersion != F.BlockVersion)
  {
    if (G.Blocks)
    {
      glDeleteTextures(1, &G.Blocks);
    }
    const auto& b = F.SkipGrid().blocks;
    G.Blocks = Make3DTexture(GL_R8UI, int(b[0]), int(b[1]), int(b[2]), GL_RED_INTEGER,
      GL_UNSIGNED_BYTE, F.BlockVisible.data(), GL_NEAREST);
    G.BlockVersion = F.BlockVersion;
  }
  if (F.EffectiveMode == HYBRID && G.IntegralVersion != F.IntegralVersion)
  {
    for (GLuint* t : { &G.Integral, &G.PointTable })
    {
      if (!*t)
      {
        glGenTextures(1, t);
      }
      glBindTexture(GL_TEXTURE_2D, *t);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, gumPreIntegratedVolumeFrame::IntegralWidth,
        gumPreIntegratedVolumeFrame::IntegralRows, 0, GL_RGBA, GL_FLOAT,
        t == &G.Integral ? F.IntegralTable.data() : F.PointTable.data());
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    G.IntegralVersion = F.IntegralVersion;
  }
  if (F.EffectiveMode == HYBRID && G.CellFlagsVersion != F.CellFlagsVersion)
  {
    if (G.CellFlags)
    {
      glDeleteTextures(1, &G.CellFlags);
    }
    G.CellFlags = Make3DTexture(GL_R8UI, std::max(1, F.Dimensions[0] - 1),
      std::max(1, F.Dimensions[1] - 1), std::max(1, F.Dimensions[2] - 1), GL_RED_INTEGER,
      GL_UNSIGNED_BYTE, F.CellFlags.data(), GL_NEAREST);
    G.CellFlagsVersion = F.CellFlagsVersion;
  }
  if (G.TableVersion != F.Tables.GetVersion())
  {
    if (F.VolumeIs2D)
    {
      G.Table.Upload(F.Tables.GetVolumeTable());
    }
    std::string error;
    if (!G.ControlPoints.Upload(F.Tables.GetFunction(), error))
    {
      vtkErrorMacro("EXACT: " << error << "; nothing drawn");
      return false;
    }
    std::vector<float> values, colors;
    for (const gum::Isosurface& iso : F.SortedIsos)
    {
      values.push_back(float(iso.value));
      colors.insert(colors.end(),
        { float(iso.colorIncreasing.x), float(iso.colorIncreasing.y), float(iso.colorIncreasing.z),
          float(iso.opacity), float(iso.colorDecreasing.x), float(iso.colorDecreasing.y),
          float(iso.colorDecreasing.z), 0.0f });
    }
    values.push_back(0.0f); // never empty
    colors.insert(colors.end(), 8, 0.0f);
    G.IsoValues.Upload(values.data(), values.size() * sizeof(float), GL_R32F);
    G.IsoColors.Upload(colors.data(), colors.size() * sizeof(float), GL_RGBA32F);
    G.NumberOfIsoValues = int(F.SortedIsos.size());
    G.TableVersion = F.Tables.GetVersion();
  }
  if (!G.HasFeatures || G.FeaturesUploaded != F.FeaturePoints)
  {
    std::vector<float> points = F.FeaturePoints;
    points.push_back(0.0f); // never empty
    G.Features.Upload(points.data(), points.size() * sizeof(float), GL_R32F);
    G.FeaturesUploaded = F.FeaturePoints;
    G.HasFeatures = true;
  }
  if (!G.VAO)
  {
    G.VAO = vtkOpenGLVertexArrayObject::New();
  }
  return true;
}

/// The pixel rays in point-index coordinates, in double (gumPreIntegratedVolumeFS.glsl's
/// rayOrigin / rayDirection uniforms): the near-plane point of fragment (x, y) is affine in x
/// and y, so three of them give it exactly; perspective rays run from the eye to it (the
/// direction is taken as that difference in double, not in float), parallel rays along the
/// view direction (near to far plane).
static void SetRayUniforms(vtkShaderProgram* program, vtkCamera* cam, const double indexToWorld[16],
  const double dcmc[16], int W, int H)
{
  auto unproject = [&](double fx, double fy, double z, double out[3]) {
    const double in[4] = { 2.0 * fx / W - 1.0, 2.0 * fy / H - 1.0, z, 1.0 };
    double r[4];
    vtkMatrix4x4::MultiplyPoint(dcmc, in, r);
    for (int k = 0; k < 3; ++k)
    {
      out[k] = r[k] / r[3];
    }
  };
  double n00[3], n10[3], n01[3], f00[3];
  unproject(0.0, 0.0, -1.0, n00);
  unproject(1.0, 0.0, -1.0, n10);
  unproject(0.0, 1.0, -1.0, n01);
  unproject(0.0, 0.0, 1.0, f00);
  float origin[3], originDx[3], originDy[3], direction[3], directionDx[3], directionDy[3];
  const bool perspective = !cam->GetParallelProjection();
  double eye[3] = { 0.0, 0.0, 0.0 };
  if (perspective)
  {
    double worldToIndex[16];
    vtkMatrix4x4::Invert(indexToWorld, worldToIndex);
    const double* p = cam->GetPosition();
    const double in[4] = { p[0], p[1], p[2], 1.0 };
    double r[4];
    vtkMatrix4x4::MultiplyPoint(worldToIndex, in, r);
    for (int k = 0; k < 3; ++k)
    {
      eye[k] = r[k] / r[3];
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    const double du = n10[k] - n00[k], dv = n01[k] - n00[k];
    origin[k] = float(perspective ? eye[k] : n00[k]);
    originDx[k] = perspective ? 0.0f : float(du);
    originDy[k] = perspective ? 0.0f : float(dv);
    direction[k] = float(perspective ? n00[k] - eye[k] : f00[k] - n00[k]);
    directionDx[k] = perspective ? float(du) : 0.0f;
    directionDy[k] = perspective ? float(dv) : 0.0f;
  }
  program->SetUniform3f("rayOrigin", origin);
  program->SetUniform3f("rayOriginDx", originDx);
  program->SetUniform3f("rayOriginDy", originDy);
  program->SetUniformf("rayFromEye", perspective ? 1.0f : 0.0f);
  program->SetUniform3f("rayDirection", direction);
  program->SetUniform3f("rayDirectionDx", directionDx);
  program->SetUniform3f("rayDirectionDy", directionDy);
}

/// Reads the rays' counters (ComputeStatistics) and the image (CaptureImage) from the image
/// framebuffer bound for reading (attachments 1 and 0).
void gumOpenGLPreIntegratedVolumeMapper::ReadBack(int W, int H)
{
  vtkOpenGLState* ostate = this->GL->Context->GetState();
  ostate->vtkglPixelStorei(GL_PACK_ALIGNMENT, 4);
  if (this->ComputeStatistics)
  {
    std::vector<float> counters(std::size_t(W) * std::size_t(H) * 4);
    ostate->vtkglReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, counters.data());
    double samples = 0.0, skips = 0.0;
    vtkIdType rays = 0, terminated = 0;
    for (std::size_t k = 0; k < counters.size(); k += 4)
    {
      samples += counters[k];
      skips += counters[k + 1];
      terminated += counters[k + 2] > 0.5f ? 1 : 0;
      rays += counters[k + 3] > 0.5f ? 1 : 0;
    }
    this->LastSamples = samples;
    this->LastBlockSkips = skips;
    this->LastRays = rays;
    this->LastTerminatedRays = terminated;
  }
  if (this->CaptureImage)
  {
    gumOpenGLRenderTarget::ReadFloatImage(
      ostate, W, H, this->CapturedImage, this->CapturedImageSize);
  }
}

//------------------------------------------------------------------------------------------------
void gumOpenGLPreIntegratedVolumeMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  using Clock = std::chrono::steady_clock;
  this->CapturedImageSize[0] = this->CapturedImageSize[1] = 0;
  if (this->DeviceMaximumTextureSize <= 0 &&
    vtkOpenGLRenderWindow::SafeDownCast(ren ? ren->GetRenderWindow() : nullptr))
  {
    GLint limit = 0; // the context is current while the renderer renders
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &limit);
    this->DeviceMaximumTextureSize = int(limit);
  }
  if (!this->PrepareFrame(ren, vol))
  {
    return;
  }
  const auto start = Clock::now();
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!renWin)
  {
    vtkErrorMacro("an OpenGL render window is required");
    return;
  }
  GLResources& G = *this->GL;
  gumPreIntegratedVolumeFrame& F = *this->Frame;
  if (G.Context != renWin)
  {
    G.Release();
  }
  G.Context = renWin;
  G.HasResources = true;
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLClearErrorMacro();
  if (this->RendererString.empty())
  {
    this->RendererString = gumOpenGLShaderUtilities::RendererString();
  }
  int w = 0, h = 0, lx = 0, ly = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &lx, &ly);
  if (w <= 0 || h <= 0)
  {
    return;
  }
  this->RetryAfterRefusedUpload = false;
  if (!this->UploadChanges())
  {
    // FULL refused by the GPU: once more, with the adaptive fallback under the refused size
    if (!this->RetryAfterRefusedUpload || !this->PrepareFrame(ren, vol) || !this->UploadChanges())
    {
      return;
    }
  }
  const bool exact = F.EffectiveMode == EXACT;
  const bool hybrid = F.EffectiveMode == HYBRID;
  const bool iso = G.NumberOfIsoValues > 0;
  const bool isoOnly = F.IsoSurfacesOnly;
  const bool shade = iso && F.IsoLighting.enabled; // shaded isosurfaces (thesis §5.1)
  // the control points: EXACT's pairs, and the exact cells (EXACT, HYBRID)
  const bool points = exact || F.Cells;
  if ((points && G.ControlPoints.GetCount() == 0) || (isoOnly && !iso))
  {
    return; // a function without points, or only isosurfaces and none set: nothing to draw
  }

  // ---- the program of this scene kind -------------------------------------------------------
  GLint source = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &source);
  const bool opaqueScene = gumOpenGLRenderTarget::HasOpaqueGeometry(ren, vol);

  // ---- state we change, restored at the end -------------------------------------------------
  vtkOpenGLState::ScopedglEnableDisable sBlend(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable sDepth(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable sCull(ostate, GL_CULL_FACE);
  vtkOpenGLState::ScopedglEnableDisable sScissor(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglBlendFuncSeparate sBlendFunc(ostate);
  vtkOpenGLState::ScopedglViewport sViewport(ostate);
  vtkOpenGLState::ScopedglDepthMask sDepthMask(ostate);
  vtkOpenGLState::ScopedglClearColor sClearColor(ostate);
  vtkOpenGLState::ScopedglColorMask sColorMask(ostate);
  ostate->PushFramebufferBindings();
  ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  ostate->vtkglDisable(GL_SCISSOR_TEST);

  // ---- 1. the scene's depth -----------------------------------------------------------------
  const int W = w, H = h;
  bool sceneDepth = false;
  if (opaqueScene)
  {
    sceneDepth = G.Scene.CopyDepth(ostate, source, lx, ly, w, h, W, H);
    if (!sceneDepth && !G.WarnedBlit)
    {
      vtkWarningMacro("cannot copy the scene's depth buffer: the volume is not clipped by "
                      "opaque geometry");
      G.WarnedBlit = true;
    }
  }
  this->LastFrameUsedSceneDepth = sceneDepth;

  const bool skip = this->EmptySpaceSkipping;
  const bool adaptive = F.Adaptive;
  // 0 FULL, 1 ADAPTIVE by eight texel fetches, 2 ADAPTIVE by the hardware's filter
  const int adaptiveLookup = adaptive ? (this->AdaptiveHardwareFiltering ? 2 : 1) : 0;
  const bool cells = F.Cells;
  const int variant =
    ((((((exact ? 0 : (hybrid ? 2 : 1)) * 2 + (sceneDepth ? 1 : 0)) * 2 + (skip ? 1 : 0)) * 3 +
        adaptiveLookup) *
         2 +
       (cells ? 1 : 0)) *
        2 +
      (G.ControlPoints.IsAssociated() ? 1 : 0)) *
      3 +
    (iso ? (isoOnly ? 2 : 1) : 0);
  const int shadedVariant = variant * 2 + (shade ? 1 : 0);
  std::string& fragmentSource = G.FragmentSources[shadedVariant];
  if (fragmentSource.empty())
  {
    // ADAPTIVE: the lookup of thesis §5.3 (its first line, //VTK::System::Dec, left out)
    std::string shared = points ? gumLinearPieceIntegralFS : "";
    if (adaptive)
    {
      const std::string lookup(gumAdaptiveTextureLookup);
      shared += lookup.substr(lookup.find('\n') + 1);
    }
    fragmentSource = gumOpenGLShaderUtilities::Specialize(gumPreIntegratedVolumeFS,
      { { "GUM_MODE", exact ? 0 : (hybrid ? 2 : 1) }, { "GUM_SCENE_DEPTH", sceneDepth ? 1 : 0 },
        { "GUM_SKIP", skip ? 1 : 0 }, { "GUM_ASSOCIATED", G.ControlPoints.IsAssociated() ? 1 : 0 },
        { "GUM_ADAPTIVE", adaptiveLookup }, { "GUM_CELLS", cells ? 1 : 0 },
        { "GUM_ISO", iso ? 1 : 0 }, { "GUM_ISO_ONLY", isoOnly ? 1 : 0 }, { "GUM_MAX_PIECES", 16 },
        { "GUM_SHADE", shade ? 1 : 0 },
        { "GUM_INTEGRAL_WIDTH", gumPreIntegratedVolumeFrame::IntegralWidth },
        { "GUM_INTEGRAL_ROWS", gumPreIntegratedVolumeFrame::IntegralRows } },
      shared.c_str());
  }
  vtkShaderProgram* program = renWin->GetShaderCache()->ReadyShaderProgram(
    gumPreIntegratedVolumeVS, fragmentSource.c_str(), "");
  if (!G.Composite)
  {
    G.Composite = new vtkOpenGLQuadHelper(renWin, nullptr, gumPreIntegratedPTCompositeFS, "");
  }
  if (!program || !G.Composite->Program)
  {
    vtkErrorMacro("cannot compile the pre-integrated volume shaders");
    ostate->PopFramebufferBindings();
    return;
  }
  renWin->GetShaderCache()->ReadyShaderProgram(program);

  // ---- 2. the rays ----------------------------------------------------------------------------
  G.EnsureTargets(W, H);
  ostate->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, G.Image.GetFramebuffer());
  glFramebufferTexture2D(
    GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, G.Image.GetColor(), 0);
  glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, G.Counters, 0);
  const GLenum two[2] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1 };
  glDrawBuffers(2, two);
  ostate->vtkglViewport(0, 0, W, H);
  const float zero[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
  glClearBufferfv(GL_COLOR, 0, zero);
  glClearBufferfv(GL_COLOR, 1, zero);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDepthMask(GL_FALSE);
  ostate->vtkglEnable(GL_CULL_FACE);
  ostate->vtkglCullFace(GL_FRONT);

  // matrices: point index -> world -> clip, and back
  vtkCamera* cam = ren->GetActiveCamera();
  vtkMatrix4x4* worldToClip =
    cam->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1.0, 1.0);
  double indexToWorld[16], mcdc[16], dcmc[16];
  vtkMatrix4x4::Multiply4x4(F.ModelToWorld, F.IndexToModel, indexToWorld);
  vtkMatrix4x4::Multiply4x4(&worldToClip->Element[0][0], indexToWorld, mcdc);
  vtkMatrix4x4::Invert(mcdc, dcmc);
  float mcdcF[16], dcmcF[16], linear[9];
  gumOpenGLShaderUtilities::TransposeToFloat(mcdc, mcdcF);
  gumOpenGLShaderUtilities::TransposeToFloat(dcmc, dcmcF);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      linear[3 * c + r] = float(indexToWorld[4 * r + c]); // column-major
    }
  }
  const double* m = indexToWorld;
  const double det3 = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
    m[2] * (m[4] * m[9] - m[5] * m[8]);
  glFrontFace(det3 < 0.0 ? GL_CW : GL_CCW);
  const bool clamp = glIsEnabled(GL_DEPTH_CLAMP) == GL_TRUE;
  glEnable(GL_DEPTH_CLAMP); // back faces beyond the far plane still cast their rays

  vtkTextureUnitManager* units = renWin->GetTextureUnitManager();
  std::vector<int> allocated;
  auto bind = [&](GLenum target, GLuint texture) {
    const int u = units->Allocate();
    allocated.push_back(u);
    ostate->vtkglActiveTexture(GLenum(GL_TEXTURE0 + u));
    glBindTexture(target, texture);
    return u;
  };
  program->SetUniformi("volume", bind(GL_TEXTURE_3D, G.Volume));
  if (adaptive)
  {
    program->SetUniformi("gumAdaptiveIndex", bind(GL_TEXTURE_3D, G.AdaptiveIndex));
    program->SetUniformi("gumAdaptivePacked", bind(GL_TEXTURE_3D, G.AdaptivePacked));
  }
  program->SetUniformi("blocks", bind(GL_TEXTURE_3D, G.Blocks));
  program->SetUniformi("sceneDepth", bind(GL_TEXTURE_2D, sceneDepth ? G.Scene.GetDepth() : 0));
  program->SetUniformi("volumeTable", bind(GL_TEXTURE_3D, G.Table.GetTexture()));
  if (points)
  {
    program->SetUniformi("controlPoints", bind(GL_TEXTURE_BUFFER, G.ControlPoints.GetTexture()));
    program->SetUniformi("numberOfControlPoints", G.ControlPoints.GetCount());
    program->SetUniformf("chordTolerance", float(this->ChordTolerance));
    program->SetUniformi("numberOfIsoValues", G.NumberOfIsoValues);
    program->SetUniformi("isoValues", bind(GL_TEXTURE_BUFFER, G.IsoValues.GetTexture()));
    program->SetUniformi("isoColors", bind(GL_TEXTURE_BUFFER, G.IsoColors.GetTexture()));
    program->SetUniformi("featurePoints", bind(GL_TEXTURE_BUFFER, G.Features.GetTexture()));
    program->SetUniformi("numberOfFeaturePoints", int(G.FeaturesUploaded.size()));
  }
  if (hybrid)
  {
    program->SetUniformi("integralTable", bind(GL_TEXTURE_2D, G.Integral));
    program->SetUniformi("pointTable", bind(GL_TEXTURE_2D, G.PointTable));
    program->SetUniformi("cellFlags", bind(GL_TEXTURE_3D, G.CellFlags));
    program->SetUniformi("featurePoints", bind(GL_TEXTURE_BUFFER, G.Features.GetTexture()));
    const int features = int(G.FeaturesUploaded.size());
    program->SetUniformi("numberOfFeaturePoints", features);
    int steps = 0;
    while ((1 << steps) < features + 1)
    {
      ++steps;
    }
    program->SetUniformi("featureSearchSteps", steps);
    program->SetUniformf("chordTolerance", float(this->ChordTolerance));
    // node coordinate u = s * x + y, the range's ends clamped exactly; the scalar width of one
    // node
    const std::array<float, 3> mapping = F.NodeMapping();
    const float toNode[3] = { mapping[0], mapping[1], mapping[2] };
    program->SetUniform3f("scalarToNode", toNode);
  }
  SetRayUniforms(program, cam, indexToWorld, dcmc, W, H);
  program->SetUniformMatrix4x4("MCDCMatrix", mcdcF);
  program->SetUniformMatrix4x4("DCMCMatrix", dcmcF);
  program->SetUniformMatrix3x3("indexToWorld", linear);
  if (shade)
  {
    // gradients: index -> world by the inverse transpose of the linear part (in double)
    float normal[9];
    gumOpenGLShaderUtilities::NormalMatrix(indexToWorld, normal);
    program->SetUniformMatrix3x3("normalToWorld", normal);
    const gum::IsosurfaceLighting& L = F.IsoLighting;
    const float coefficients[4] = { float(L.ambient), float(L.diffuse), float(L.specular),
      float(L.specularPower) };
    program->SetUniform4f("lighting", coefficients);
    const int count = std::min<int>(int(L.lights.size()), MaximumIsoLights);
    program->SetUniformi("numberOfLights", count);
    float directions[3 * MaximumIsoLights] = {}, diffuse[3 * MaximumIsoLights] = {},
                         specular[3 * MaximumIsoLights] = {};
    for (int k = 0; k < count; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        directions[3 * k + c] = float(L.lights[std::size_t(k)].direction[c]);
        diffuse[3 * k + c] = float(L.lights[std::size_t(k)].diffuse[c]);
        specular[3 * k + c] = float(L.lights[std::size_t(k)].specular[c]);
      }
    }
    program->SetUniform3fv("lightDirections", MaximumIsoLights, directions);
    program->SetUniform3fv("lightDiffuse", MaximumIsoLights, diffuse);
    program->SetUniform3fv("lightSpecular", MaximumIsoLights, specular);
  }
  const float fragToNDC[4] = { 2.0f / float(W), 2.0f / float(H), -1.0f, -1.0f };
  program->SetUniform4f("fragToNDC", fragToNDC);
  const float dims[3] = { float(F.Dimensions[0]), float(F.Dimensions[1]), float(F.Dimensions[2]) };
  program->SetUniform3f("dimensions", dims);
  const gum::VolumeBlockGrid& skipGrid = F.SkipGrid();
  const float blockCounts[3] = { float(skipGrid.blocks[0]), float(skipGrid.blocks[1]),
    float(skipGrid.blocks[2]) };
  program->SetUniform3f("blockCounts", blockCounts);
  program->SetUniformf("blockSize", float(skipGrid.blockSize));
  if (adaptive)
  {
    // point index p -> texture coordinate s = p / (n_s (b - 1)) of Eqs. 5.1-5.3 (thesis §5.3)
    const gum::AdaptiveTexture& T = F.Texture;
    const float b1 = float(T.blockSize - 1);
    const float toTexture[3] = { 1.0f / (float(T.indexDimensions[0]) * b1),
      1.0f / (float(T.indexDimensions[1]) * b1), 1.0f / (float(T.indexDimensions[2]) * b1) };
    program->SetUniform3f("adaptiveToTexture", toTexture);
    const GLuint handle = GLuint(program->GetHandle());
    glUniform3i(glGetUniformLocation(handle, "gumAdaptiveIndexSize"), T.indexDimensions[0],
      T.indexDimensions[1], T.indexDimensions[2]);
    glUniform3i(glGetUniformLocation(handle, "gumAdaptivePackedSize"), T.packedDimensions[0],
      T.packedDimensions[1], T.packedDimensions[2]);
    program->SetUniformi("gumAdaptiveBlockSize", T.blockSize);
    // R32F texels hold the values; R8 / R16: value = texel x scale + shift (NativeTextures)
    program->SetUniformf("gumAdaptiveTexelScale", float(F.TexelScale));
    program->SetUniformf("gumAdaptiveTexelShift", float(F.TexelShift));
  }
  else
  {
    program->SetUniformf("volumeScale", float(F.TexelScale));
    program->SetUniformf("volumeShift", float(F.TexelShift));
    program->SetUniformi("volumeIntegral", F.TexelFormat != 0 ? 1 : 0);
  }
  program->SetUniformf("sampleDistance", float(F.SampleDistance));
  program->SetUniformf("terminationOpacity", float(this->EarlyTerminationOpacity));
  program->SetUniformi("maximumSamples", this->MaximumSamplesPerRay);
  const int n = std::max(1, F.Tables.GetVolumeTable().ScalarResolution());
  const double smin = F.TableRange[0], smax = F.TableRange[1];
  const double su = double(n - 1) / ((smax - smin) * double(n));
  const float s2t[2] = { float(su), float(0.5 / n - smin * su) };
  program->SetUniform2f("scalarToTexture", s2t);

  G.VAO->Bind();
  glBindBuffer(GL_ARRAY_BUFFER, G.BoxBuffer);
  const GLint aPos = glGetAttribLocation(program->GetHandle(), "vertexMC");
  if (aPos >= 0)
  {
    glEnableVertexAttribArray(GLuint(aPos));
    glVertexAttribPointer(GLuint(aPos), 3, GL_FLOAT, GL_FALSE, 12, nullptr);
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDrawArrays(GL_TRIANGLES, 0, 36);
  G.VAO->Release();
  if (!clamp)
  {
    glDisable(GL_DEPTH_CLAMP);
  }
  glFrontFace(GL_CCW);

  // ---- 3. statistics and capture ------------------------------------------------------------
  ostate->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, G.Image.GetFramebuffer());
  this->ReadBack(W, H);

  // ---- 4. over the scene --------------------------------------------------------------------
  ostate->PopFramebufferBindings();
  ostate->vtkglViewport(lx, ly, w, h);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_CULL_FACE);
  renWin->GetShaderCache()->ReadyShaderProgram(G.Composite->Program);
  G.Composite->Program->SetUniformi("image", bind(GL_TEXTURE_2D, G.Image.GetColor()));
  G.Composite->Render();

  for (int u : allocated)
  {
    ostate->vtkglActiveTexture(GLenum(GL_TEXTURE0 + u));
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glBindTexture(GL_TEXTURE_3D, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    units->Free(u);
  }
  ostate->vtkglActiveTexture(GL_TEXTURE0);
  glFinish();
  vtkOpenGLCheckErrorMacro("failed after ray casting the volume");
  this->LastDrawTime = std::chrono::duration<double>(Clock::now() - start).count();
  vtkDebugMacro(<< "GL_RENDERER " << this->RendererString << ": " << this->LastRays << " rays, "
                << this->LastSamples << " samples, " << this->LastBlockSkips
                << " block skips, draw " << this->LastDrawTime << " s");
}

void gumOpenGLPreIntegratedVolumeMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
