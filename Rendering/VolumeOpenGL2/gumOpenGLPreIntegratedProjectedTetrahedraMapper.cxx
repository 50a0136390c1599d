// SPDX-License-Identifier: BSD-3-Clause
#include "gumOpenGLPreIntegratedProjectedTetrahedraMapper.h"

#include "gumOpenGLBufferTexture.h"
#include "gumOpenGLControlPoints.h"
#include "gumOpenGLRenderTarget.h"
#include "gumOpenGLShaderUtilities.h"
#include "gumOpenGLTableTexture.h"
#include "gumProjectedTetrahedraFrame.h"

#include "gumPreIntegratedPTCompositeFS.h"
#include "gumPreIntegratedPTFS.h"
#include "gumPreIntegratedPTVS.h"
#include "gumIsoCrossingsFS.h"
#include "gumLinearPieceIntegralFS.h"
#include "gumPTTablesFS.h"
#include "gumThesisPTFS.h"
#include "gumThesisPTVS.h"

#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLError.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkWeakPointer.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkPropCollection.h>
#include <vtkProp3D.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureUnitManager.h>
#include <vtkVolume.h>
#include <vtkWeakPointer.h>
#include <vtk_glew.h>

#include "gum/Parallel.h"
#include "gum/SegmentIntegrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(gumOpenGLPreIntegratedProjectedTetrahedraMapper);

namespace
{
/// The 4 faces of a cell's corners 0-3 (face 0 = corners 0 1 2, CCW from outside; corner 3 the
/// fourth), each CCW from outside and rotated so that the last (provoking) vertices are
/// 2, 1, 3, 0: the fragment shader's flat per-face data come from four different corners.
constexpr int SlotPattern[12] = { 0, 1, 2, 0, 3, 1, 2, 1, 3, 2, 3, 0 };

} // namespace

struct gumOpenGLPreIntegratedProjectedTetrahedraMapper::GLResources
{
  /// The window whose context holds the resources: weak, since the mapper may outlive it (a
  /// ParaView representation keeps a mapper it switched away from; issue 14: pvbatch crashed
  /// making a destroyed window current). Bound: resources were made in some context.
  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  bool Bound = false;
  gumOpenGLBufferTexture Order, Corners, Points, Planes, Functions, Gradients;
  /// EXACT: the transfer function's control points (3 texels each, gumLinearPieceIntegral.glsl)
  gumOpenGLControlPoints ControlPoints; ///< count 0: none (no volume)
  /// THESIS_PT, FAST_2D: the knots (s, node index) of the volume table's scalar axis
  /// (gum::PreIntegrationTable::ScalarAxisKnots), one RGBA32F texel each; 0: uniform axis
  gumOpenGLBufferTexture ScalarKnots;
  int NumberOfScalarKnots = 0;
  /// EXACT with the isosurface table: the isovalues ascending (R32F), where the volume stops
  gumOpenGLBufferTexture IsoValues;
  int NumberOfIsoValues = 0;
  /// Crossings found per fragment (FLAT, SMOOTH): the isosurfaces ascending, 3 RGBA32F texels
  /// each (gumVolumeRenderFrame::PackIsosurfaces, gumIsoCrossingsFS.glsl), and their texels
  gumOpenGLBufferTexture Isosurfaces;
  std::vector<float> IsosurfaceTexels;
  GLuint SlotIndices = 0; ///< element buffer: the 4 faces of IndexedSlots slots
  std::int64_t IndexedSlots = 0;
  gumOpenGLTableTexture VolumeTable, IsoTable;
  std::map<int, std::string> FragmentSources; ///< specialised fragment shaders by variant
  gumOpenGLRenderTarget Scene;                ///< depth copy of the scene (texture)
  gumOpenGLRenderTarget Accum;                ///< the volume's float image
  gumOpenGLRenderTarget Cluster; ///< one cell of a cluster, attenuated by the others (Eq. 4.1)
  vtkOpenGLVertexArrayObject* VAO = nullptr;
  vtkOpenGLQuadHelper* Quad = nullptr;
  // THESIS_PT: per-frame vertices (position xyz, s_f, s_b, l)
  GLuint ThesisBuffer = 0;
  vtkOpenGLVertexArrayObject* ThesisVAO = nullptr;
  std::vector<float> ThesisVertices;
  std::uint64_t GeometryVersion = ~std::uint64_t(0);
  std::uint64_t TableVersion = ~std::uint64_t(0);
  std::uint64_t OrderVersion = ~std::uint64_t(0);
  std::uint64_t GradientVersion = ~std::uint64_t(0);
  double LastFullDrawSeconds = 0.0;
  bool WarnedBlit = false;
  bool WarnedCluster = false;

  void Release()
  {
    if (!this->Bound)
    {
      return;
    }
    if (!this->Context)
    {
      this->Forget();
      return;
    }
    this->Context->MakeCurrent();
    this->Order.Release();
    this->Corners.Release();
    if (this->SlotIndices)
    {
      glDeleteBuffers(1, &this->SlotIndices);
      this->SlotIndices = 0;
    }
    this->IndexedSlots = 0;
    this->Points.Release();
    this->Planes.Release();
    this->Functions.Release();
    this->Gradients.Release();
    this->ControlPoints.Release();
    this->ScalarKnots.Release();
    this->IsoValues.Release();
    this->NumberOfScalarKnots = this->NumberOfIsoValues = 0;
    this->Isosurfaces.Release();
    this->IsosurfaceTexels.clear();
    this->VolumeTable.Release();
    this->IsoTable.Release();
    this->Scene.Release();
    this->Accum.Release();
    this->Cluster.Release();
    if (this->ThesisBuffer)
    {
      glDeleteBuffers(1, &this->ThesisBuffer);
      this->ThesisBuffer = 0;
    }
    if (this->VAO)
    {
      this->VAO->ReleaseGraphicsResources();
      this->VAO->Delete();
      this->VAO = nullptr;
    }
    if (this->ThesisVAO)
    {
      this->ThesisVAO->ReleaseGraphicsResources();
      this->ThesisVAO->Delete();
      this->ThesisVAO = nullptr;
    }
    delete this->Quad;
    this->Quad = nullptr;
    this->GeometryVersion = this->TableVersion = this->OrderVersion = ~std::uint64_t(0);
    this->GradientVersion = ~std::uint64_t(0);
    this->Context = nullptr;
    this->Bound = false;
  }

  /// The window died with its context, and the context's objects with it: drop the handles
  /// without a GL call (there is no context to make current). The two vertex-array objects and
  /// the quad helper are left undeleted, since deleting them may call GL: a few hundred bytes
  /// once per destroyed window.
  void Forget()
  {
    this->Order = this->Corners = this->Points = this->Planes = gumOpenGLBufferTexture();
    this->Functions = this->Gradients = this->Isosurfaces = gumOpenGLBufferTexture();
    // (a handle of the dead context kept here was bound in the next one: GL errors, and the
    // knots or isovalues missing from the image)
    this->ScalarKnots = this->IsoValues = gumOpenGLBufferTexture();
    this->NumberOfScalarKnots = this->NumberOfIsoValues = 0;
    this->IsosurfaceTexels.clear();
    this->ControlPoints = gumOpenGLControlPoints();
    this->VolumeTable = this->IsoTable = gumOpenGLTableTexture();
    this->Scene = this->Accum = this->Cluster = gumOpenGLRenderTarget();
    this->SlotIndices = this->ThesisBuffer = 0;
    this->IndexedSlots = 0;
    this->VAO = this->ThesisVAO = nullptr;
    this->Quad = nullptr;
    this->GeometryVersion = this->TableVersion = this->OrderVersion = ~std::uint64_t(0);
    this->GradientVersion = ~std::uint64_t(0);
    this->Bound = false;
  }
};

gumOpenGLPreIntegratedProjectedTetrahedraMapper::gumOpenGLPreIntegratedProjectedTetrahedraMapper()
  : GL(new GLResources)
{
}

gumOpenGLPreIntegratedProjectedTetrahedraMapper::~gumOpenGLPreIntegratedProjectedTetrahedraMapper()
{
  this->GL->Release();
}

void gumOpenGLPreIntegratedProjectedTetrahedraMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->GL->Bound && (!window || !this->GL->Context || window == this->GL->Context))
  {
    this->GL->Release();
    this->CountDeviceMemory();
  }
  this->Superclass::ReleaseGraphicsResources(window);
}

/// One frame of Render: what its steps share. Steps in order: Upload, ChooseLevelOfDetail,
/// CopySceneDepth, BeginImage, ReadyProgram, SetUniforms, PrepareGeometry, DrawClusters,
/// Capture, Composite.
struct gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass
{
  gumOpenGLPreIntegratedProjectedTetrahedraMapper* Self;
  GLResources& G;
  gumProjectedTetrahedraFrame& F;
  vtkRenderer* Ren;
  vtkVolume* Vol;
  vtkOpenGLRenderWindow* RenWin;
  vtkOpenGLState* State;
  int w = 0, h = 0, lx = 0, ly = 0; ///< the viewport
  int W = 1, H = 1, Lod = 1;        ///< the image, at 1/Lod of the viewport
  GLint SourceFramebuffer = 0;
  bool SceneDepth = false;
  bool Thesis = false;
  bool ExactVolume = false;       ///< EXACT integrates across the control points this frame
  bool NonUniformScalars = false; ///< the volume table's scalar axis is remapped (knots)
  double WorldToClip[16];
  double ModelShift[16]; ///< shifted data coordinates -> world
  vtkShaderProgram* Program = nullptr;
  vtkTextureUnitManager* Units = nullptr;
  std::vector<int> Allocated;
  int uCluster = 0;
  /// Throttle: the fence after the previous group of ThrottleCells drawn cells, the cells
  /// drawn since it
  GLsync PendingFence = nullptr;
  std::int64_t CellsSinceFence = 0;

  /// Binds `texture` to a texture unit of its own; returns the unit.
  int Bind(GLenum target, GLuint texture)
  {
    const int u = this->Units->Allocate();
    this->Allocated.push_back(u);
    this->State->vtkglActiveTexture(GLenum(GL_TEXTURE0 + u));
    glBindTexture(target, texture);
    return u;
  }

  void Upload();
  void UploadControlPoints();
  void ChooseLevelOfDetail();
  void CopySceneDepth();
  void BeginImage();
  bool ReadyProgram();
  void SetUniforms();
  void SetIsosurfaceUniforms();
  void PrepareGeometry();
  void PrepareThesisGeometry();
  void PrepareIndexedGeometry();
  void DrawSlots(std::int64_t begin, std::int64_t end);
  void Throttle(std::int64_t drawn);
  void DrawClusters();
  void DrawCluster(std::int64_t begin, std::int64_t size);
  void Capture();
  void Composite();
};

//------------------------------------------------------------------------------------------------
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  using Clock = std::chrono::steady_clock;
  if (!this->PrepareFrame(ren, vol))
  {
    this->CapturedImageSize[0] = this->CapturedImageSize[1] = 0;
    return;
  }
  const auto start = Clock::now();
  const gumEndProgressAtExit endProgress(*this->Frame, this); // at 1 however it ends
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!renWin)
  {
    vtkErrorMacro("an OpenGL render window is required");
    return;
  }
  GLResources& G = *this->GL;
  if (G.Context != renWin)
  {
    G.Release();           // in the old window's context (made current there; gone: forgets)
    renWin->MakeCurrent(); // this window's again: the passes below draw in it
  }
  G.Context = renWin;
  G.Bound = true;
  // the host copies of the points, triangles and planes, freed after an upload, come back for
  // an upload to a new context and for THESIS_PT's decomposition of each frame
  if ((this->Mode == THESIS_PT || G.GeometryVersion != this->Frame->GeometryVersion) &&
    !this->RestoreHostGeometry())
  {
    return;
  }
  Pass P{ this, G, *this->Frame, ren, vol, renWin, renWin->GetState() };
  vtkOpenGLState* ostate = P.State;
  vtkOpenGLClearErrorMacro();
  if (this->RendererString.empty())
  {
    this->RendererString = gumOpenGLShaderUtilities::RendererString();
  }
  ren->GetTiledSizeAndOrigin(&P.w, &P.h, &P.lx, &P.ly);
  if (P.w <= 0 || P.h <= 0)
  {
    vtkWarningMacro("the viewport has zero size: nothing to draw");
    return;
  }
  P.Upload();
  this->Frame->ReportProgress(this, PROGRESS_UPLOADED);
  P.ChooseLevelOfDetail();

  // ---- state we change, restored at the end -----------------------------------------------
  vtkOpenGLState::ScopedglEnableDisable sBlend(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable sDepth(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable sCull(ostate, GL_CULL_FACE);
  vtkOpenGLState::ScopedglEnableDisable sScissor(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglBlendFuncSeparate sBlendFunc(ostate);
  vtkOpenGLState::ScopedglViewport sViewport(ostate);
  vtkOpenGLState::ScopedglDepthMask sDepthMask(ostate);
  vtkOpenGLState::ScopedglDepthFunc sDepthFunc(ostate);
  vtkOpenGLState::ScopedglClearColor sClearColor(ostate);
  vtkOpenGLState::ScopedglColorMask sColorMask(ostate);
  ostate->PushFramebufferBindings();
  ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  ostate->vtkglDisable(GL_SCISSOR_TEST);

  P.CopySceneDepth(); // 1. the scene's depth
  P.BeginImage();     // 2. the float image
  if (!P.ReadyProgram())
  {
    vtkErrorMacro("cannot compile the projected-tetrahedra shaders");
    ostate->PopFramebufferBindings();
    return;
  }
  P.SetUniforms();
  P.PrepareGeometry();
  P.DrawClusters(); // 2. and 3., cluster by cluster
  P.Capture();
  P.Composite(); // 4. over the scene

  for (int u : P.Allocated)
  {
    ostate->vtkglActiveTexture(GLenum(GL_TEXTURE0 + u));
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    glBindTexture(GL_TEXTURE_3D, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    P.Units->Free(u);
  }
  ostate->vtkglActiveTexture(GL_TEXTURE0);
  if (this->LODBudget > 0.0 || this->GetDebug())
  {
    glFinish();
  }
  vtkOpenGLCheckErrorMacro("failed after rendering the pre-integrated tetrahedra");
  this->LastDrawTime = std::chrono::duration<double>(Clock::now() - start).count();
  if (!P.Thesis && G.GeometryVersion == this->Frame->GeometryVersion)
  {
    // the GPU holds the points, corners and planes: the host copies go (Upload frees them as
    // it goes; this frees those THESIS_PT kept when the mode changed since)
    this->ReleaseHostGeometry();
  }
  this->CountDeviceMemory();
  if (P.Lod == 1)
  {
    G.LastFullDrawSeconds = this->LastDrawTime;
  }
  vtkDebugMacro(<< "GL_RENDERER " << this->RendererString << ": " << this->LastDrawnCells
                << " cells, " << this->LastCulledCells << " culled, " << this->LastClusters
                << " clusters, sort " << this->LastSortTime << " s, draw " << this->LastDrawTime
                << " s, LOD " << P.Lod);
}

/// DeviceMemory (GetMemoryInBytes' device categories) from what the resources hold now.
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::CountDeviceMemory()
{
  const GLResources& G = *this->GL;
  this->DeviceMemory[0] = vtkIdType(G.ThesisVertices.capacity() * sizeof(float));
  this->DeviceMemory[1] = vtkIdType(G.Points.GetBytes() + G.Corners.GetBytes() +
    G.Planes.GetBytes() + G.Functions.GetBytes() + G.Gradients.GetBytes() + G.Order.GetBytes() +
    (G.SlotIndices ? std::size_t(G.IndexedSlots) * 12 * sizeof(std::uint32_t) : 0) +
    (G.ThesisBuffer ? G.ThesisVertices.size() * sizeof(float) : 0));
  this->DeviceMemory[2] =
    vtkIdType(G.VolumeTable.GetBytes() + G.IsoTable.GetBytes() + G.ControlPoints.GetBytes() +
      G.ScalarKnots.GetBytes() + G.IsoValues.GetBytes() + G.Isosurfaces.GetBytes());
  this->DeviceMemory[3] = vtkIdType(G.Scene.GetBytes() + G.Accum.GetBytes() + G.Cluster.GetBytes());
}

namespace
{
/**
 * `merged` gets the distinct float positions of `points` (4 floats each: xyz, scalar; the
 * scalar of the first point at a position is kept, EXACT and FAST_2D do not read it) and
 * `corners` are renumbered to them: equal bit patterns are one point (an open-addressing hash
 * table of about 1.5 ids per point, freed on return).
 */
void MergePointsByPosition(
  const std::vector<float>& points, std::vector<std::int32_t>& corners, std::vector<float>& merged)
{
  const std::size_t n = points.size() / 4;
  std::size_t capacity = 1;
  while (capacity < n + n / 2 + 1)
  {
    capacity *= 2;
  }
  std::vector<std::int32_t> table(capacity, -1); // merged ids
  std::vector<std::int32_t> first;               // the first original point of each merged id
  const auto bits = [&points](std::size_t p, int k) {
    std::uint32_t b;
    std::memcpy(&b, &points[4 * p + std::size_t(k)], sizeof b);
    return b;
  };
  for (std::int32_t& id : corners)
  {
    const std::size_t p = std::size_t(id);
    std::uint64_t h = bits(p, 0) * 0x9E3779B97F4A7C15ull;
    h ^= (h >> 29) + bits(p, 1) * 0xBF58476D1CE4E5B9ull;
    h ^= (h >> 31) + bits(p, 2) * 0x94D049BB133111EBull;
    h ^= h >> 32;
    std::size_t slot = std::size_t(h) & (capacity - 1);
    for (;;)
    {
      const std::int32_t m = table[slot];
      if (m < 0)
      {
        table[slot] = std::int32_t(first.size());
        id = std::int32_t(first.size());
        first.push_back(std::int32_t(p));
        break;
      }
      const std::size_t q = std::size_t(first[std::size_t(m)]);
      if (bits(q, 0) == bits(p, 0) && bits(q, 1) == bits(p, 1) && bits(q, 2) == bits(p, 2))
      {
        id = m;
        break;
      }
      slot = (slot + 1) & (capacity - 1);
    }
  }
  std::vector<std::int32_t>().swap(table);
  merged.resize(4 * first.size());
  for (std::size_t m = 0; m < first.size(); ++m)
  {
    std::copy_n(points.data() + 4 * std::size_t(first[m]), 4, merged.data() + 4 * m);
  }
}
} // namespace

/// The uploads of what changed: per-cell data, tables (whole or the boxes of a local update),
/// gradient fields, the order.
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::Upload()
{
  if (G.GeometryVersion != F.GeometryVersion)
  {
    gum::ProjectedTetrahedraGeometry& g = F.Geometry;
    // EXACT and FAST_2D need the points, triangles and planes on the GPU only: each host copy
    // goes as soon as it is uploaded (and the planes are reordered in place), so that the
    // first frame's peak never holds a host copy, its GPU copy and a staging copy of the same
    // data at once (test MapperMemory's first frame: 414 -> 302 B/tet above the process before
    // it; Documentation/algorithms/projected-tetrahedra.md, "Memory"). THESIS_PT keeps them
    // for its per-frame decomposition.
    const bool keepHost = Self->Mode == THESIS_PT;
    if (!keepHost)
    {
      // the sort's per-view work tables (behind records, side codes: ~40 B/tet) are not needed
      // until the next sort, which rebuilds them after the host copies below are gone; the
      // cached order stays (test MapperMemory, "Memory" in projected-tetrahedra.md)
      F.Sorter.ReleaseWorkMemory();
    }
    // EXACT and FAST_2D read only the points' positions (the scalars come from the per-cell
    // functions): where the mesh has more points than cells (cells that share no points, as
    // vtkShrinkFilter writes them), the GPU gets the points merged by their float position and
    // the corners renumbered to them (64 -> about 3 B/tet on the GPU; the same coordinates, so
    // the same image). Otherwise the points go up as they are, first.
    const std::size_t numberOfPoints = g.points.size() / 4;
    const bool mergePoints = !keepHost && numberOfPoints > g.triangles.size() / 12;
    if (!mergePoints)
    {
      G.Points.Upload(g.points.data(), g.points.size() * sizeof(float), GL_RGBA32F);
      if (!keepHost)
      {
        std::vector<float>().swap(g.points);
      }
    }
    // each cell as 4 corners (face 0's three, then the fourth) and its planes in the order of
    // the static face pattern of SlotPattern: plane k belongs to the face whose provoking
    // (last) vertex is corner k, so that a vertex shader run per corner serves all its faces
    const std::size_t n = g.triangles.size() / 12;
    std::vector<float> staging(keepHost ? 16 * n : 0);
    float* planes = keepHost ? staging.data() : g.planes.data();
    {
      std::vector<std::int32_t> corners(4 * n);
      gum::ParallelFor(std::int64_t(n), [&](std::int64_t b, std::int64_t e) {
        for (std::int64_t c = b; c < e; ++c)
        {
          const std::int32_t* t = g.triangles.data() + 12 * c;
          std::int32_t v[4] = { t[0], t[1], t[2], t[3] };
          for (int j = 3; j < 6; ++j)
          {
            if (t[j] != t[0] && t[j] != t[1] && t[j] != t[2])
            {
              v[3] = t[j];
            }
          }
          // the cell's own 16 floats: a reorder in place touches no other cell's
          float p[16];
          std::copy_n(g.planes.data() + 16 * c, 16, p);
          for (int f = 0; f < 4; ++f)
          {
            // the corner face f lacks; its plane goes to slot (opposite + 3) % 4
            int opposite = 0;
            for (int k = 0; k < 4; ++k)
            {
              if (v[k] != t[3 * f] && v[k] != t[3 * f + 1] && v[k] != t[3 * f + 2])
              {
                opposite = k;
              }
            }
            std::copy_n(p + 4 * f, 4, planes + 16 * c + 4 * ((opposite + 3) % 4));
          }
          std::copy_n(v, 4, corners.data() + 4 * c);
        }
      });
      if (!keepHost)
      {
        std::vector<std::int32_t>().swap(g.triangles);
      }
      if (mergePoints)
      {
        std::vector<float> merged;
        MergePointsByPosition(g.points, corners, merged);
        std::vector<float>().swap(g.points);
        G.Points.Upload(merged.data(), merged.size() * sizeof(float), GL_RGBA32F);
      }
      G.Corners.Upload(corners.data(), corners.size() * sizeof(std::int32_t), GL_RGBA32I);
    }
    G.Planes.Upload(planes, 16 * n * sizeof(float), GL_RGBA32F);
    std::vector<float>().swap(staging);
    if (!keepHost)
    {
      std::vector<float>().swap(g.planes); // before the functions' GPU copy exists (32 B/tet)
    }
    G.Functions.Upload(g.functions.data(), g.functions.size() * sizeof(float), GL_RGBA32F);
    if (!keepHost)
    {
      // the planes went to the GPU reordered: the host copies are gone for good (a new
      // context or THESIS_PT rebuilds them, RestoreHostGeometry)
      Self->ReleaseHostGeometry();
    }
    G.GeometryVersion = F.GeometryVersion;
    ++Self->NumberOfGeometryUploads;
  }
  if (G.TableVersion != F.Tables.GetVersion())
  {
    if (F.TableUpdateIsLocal && G.TableVersion + 1 == F.Tables.GetVersion() &&
      G.VolumeTable.CanUploadRegion(F.Tables.GetVolumeTable()))
    {
      G.VolumeTable.UploadRegion(F.Tables.GetVolumeTable(), F.UpdatedLow, F.UpdatedHigh);
      Self->LastTableUploadWasPartial = true;
    }
    else
    {
      G.VolumeTable.Upload(F.Tables.GetVolumeTable());
      G.IsoTable.Upload(F.Tables.GetIsosurfaceTable());
      Self->LastTableUploadWasPartial = false;
    }
    this->UploadControlPoints();
    // the scalar axis' knots (a non-uniform axis of the volume table)
    G.NumberOfScalarKnots = 0;
    const gum::PreIntegrationTable& volume = F.Tables.GetVolumeTable();
    if (!volume.IsEmpty() && volume.GetOptions().scalarAxis == gum::ScalarAxis::TransferFunction)
    {
      const std::vector<int> knots = volume.ScalarAxisKnots();
      std::vector<float> texels(4 * knots.size(), 0.0f);
      for (std::size_t k = 0; k < knots.size(); ++k)
      {
        texels[4 * k] = float(volume.ScalarAt(knots[k]));
        texels[4 * k + 1] = float(knots[k]);
      }
      G.ScalarKnots.Upload(texels.data(), texels.size() * sizeof(float), GL_RGBA32F);
      G.NumberOfScalarKnots = int(knots.size());
    }
    G.TableVersion = F.Tables.GetVersion();
  }
  if (F.LightIsos && G.GradientVersion != F.GradientVersion)
  {
    G.Gradients.Upload(F.GradientField.data(), F.GradientField.size() * sizeof(float), GL_RGBA32F);
    G.GradientVersion = F.GradientVersion;
  }
  if (F.PerFragmentIsos)
  {
    std::vector<float> texels = gumVolumeRenderFrame::PackIsosurfaces(F.SortedIsos);
    if (texels != G.IsosurfaceTexels)
    {
      G.Isosurfaces.Upload(texels.data(), texels.size() * sizeof(float), GL_RGBA32F);
      G.IsosurfaceTexels.swap(texels);
    }
  }
  if (G.OrderVersion != F.OrderVersion)
  {
    G.Order.Upload(F.Order.data(), F.Order.size() * sizeof(std::int32_t), GL_R32I);
    G.OrderVersion = F.OrderVersion;
  }
  if (!G.VAO)
  {
    G.VAO = vtkOpenGLVertexArrayObject::New();
  }
}

/// EXACT: the transfer function's control points (gumOpenGLControlPoints; at most
/// MAXIMUM_CONTROL_POINTS, checked by PrepareTables: 3 x 21845 texels fit the GL 3.1 minimum
/// buffer texture); with the isosurface table (TABLE shading, more than 16 isovalues) also the
/// isovalues ascending, where the volume stops.
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::UploadControlPoints()
{
  std::string error;
  G.NumberOfIsoValues = 0;
  if (!F.ExactVolume)
  {
    G.ControlPoints.Release();
  }
  else if (!G.ControlPoints.Upload(F.Tables.GetFunction(), error))
  {
    vtkErrorWithObjectMacro(Self, "EXACT: " << error << "; nothing is drawn");
  }
  std::vector<float> isovalues;
  for (const gum::Isosurface& iso : F.Tables.GetIsosurfaces())
  {
    isovalues.push_back(float(iso.value));
  }
  std::sort(isovalues.begin(), isovalues.end());
  if (F.ExactVolume && !isovalues.empty())
  {
    G.IsoValues.Upload(isovalues.data(), isovalues.size() * sizeof(float), GL_R32F);
    G.NumberOfIsoValues = int(isovalues.size());
  }
}

/// The level of detail: while the camera moves and the last full frame was over the budget,
/// the image is drawn at 1/Lod of the viewport in x and y.
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::ChooseLevelOfDetail()
{
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &this->SourceFramebuffer);
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples); // of the draw framebuffer: the source
  int lod = 1;
  if (Self->LODBudget > 0.0 && F.CameraMoved && samples <= 1 &&
    G.LastFullDrawSeconds * 1000.0 > Self->LODBudget)
  {
    lod = int(std::ceil(std::sqrt(G.LastFullDrawSeconds * 1000.0 / Self->LODBudget)));
    lod = std::max(1, std::min(lod, 8));
  }
  Self->LastLODFactor = this->Lod = lod;
  this->W = std::max(1, (this->w + lod - 1) / lod);
  this->H = std::max(1, (this->h + lod - 1) / lod);
}

/// Step 1: the scene's depth, only where the renderer has visible opaque 3D geometry besides
/// volumes: otherwise the depth buffer holds nothing the volume could be clipped by, and every
/// fragment would pay for it.
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::CopySceneDepth()
{
  const bool opaqueScene = gumOpenGLRenderTarget::HasOpaqueGeometry(this->Ren, this->Vol);
  Self->LastFrameUsedSceneDepth = false;
  this->SceneDepth = false;
  if (opaqueScene)
  {
    this->SceneDepth = G.Scene.CopyDepth(
      this->State, this->SourceFramebuffer, this->lx, this->ly, this->w, this->h, this->W, this->H);
    Self->LastFrameUsedSceneDepth = this->SceneDepth;
    if (!this->SceneDepth && !G.WarnedBlit)
    {
      vtkWarningWithObjectMacro(Self,
        "cannot copy the scene's depth buffer: the volume is not "
        "clipped by opaque geometry");
      G.WarnedBlit = true;
    }
  }
}

/// Step 2's set-up: the float image cleared to transparent black, premultiplied blending back
/// to front (Eq. 2.6), the cluster target where a cluster is small enough for Eq. 4.1.
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::BeginImage()
{
  vtkOpenGLState* ostate = this->State;
  G.Accum.EnsureColor(this->W, this->H, false);
  bool hasSmallCluster = false;
  for (const auto& cluster : F.Clusters)
  {
    hasSmallCluster = hasSmallCluster || cluster[1] <= Self->MaximumClusterSize;
  }
  if (hasSmallCluster)
  {
    G.Cluster.EnsureColor(this->W, this->H, true);
  }
  if (!G.Quad)
  {
    G.Quad = new vtkOpenGLQuadHelper(this->RenWin, nullptr, gumPreIntegratedPTCompositeFS, "");
  }
  ostate->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, G.Accum.GetFramebuffer());
  glFramebufferTexture2D(
    GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, G.Accum.GetColor(), 0);
  ostate->vtkglViewport(0, 0, this->W, this->H);
  ostate->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDepthMask(GL_FALSE);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  ostate->vtkglEnable(GL_CULL_FACE);
  ostate->vtkglCullFace(GL_BACK);

  vtkCamera* cam = this->Ren->GetActiveCamera();
  vtkMatrix4x4* worldToClip =
    cam->GetCompositeProjectionTransformMatrix(this->Ren->GetTiledAspectRatio(), -1.0, 1.0);
  std::copy_n(&worldToClip->Element[0][0], 16, this->WorldToClip);
  const double shift[16] = { 1, 0, 0, F.Geometry.origin.x, 0, 1, 0, F.Geometry.origin.y, 0, 0, 1,
    F.Geometry.origin.z, 0, 0, 0, 1 };
  vtkMatrix4x4::Multiply4x4(F.ModelToWorld, shift, this->ModelShift);
  const double* m = F.ModelToWorld;
  const double det3 = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
    m[2] * (m[4] * m[9] - m[5] * m[8]);
  glFrontFace(det3 < 0.0 ? GL_CW : GL_CCW);
  this->Units = this->RenWin->GetTextureUnitManager();
  this->Thesis = Self->Mode == THESIS_PT;
}

/// The program of this scene kind: one fragment-shader variant per kind, no branch on a
/// uniform, so a software rasteriser does not pay for the lookups a scene does not use (see the
/// shader's header).
bool gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::ReadyProgram()
{
  const bool thesis = this->Thesis;
  // 0: none, 1: flat from the isosurface table, 2: crossings per fragment, lit, 3: unlit
  // (PerFragmentIsos is never set in THESIS_PT)
  const int isoKind =
    F.Tables.GetIsosurfaceTable().IsEmpty() ? 0 : (F.PerFragmentIsos ? (F.LightIsos ? 2 : 3) : 1);
  const int perspective = F.Parallel ? 0 : 1;
  // 3: EXACT (FAST_2D with isovalues) integrates across the control points and the isovalues
  // (gumLinearPieceIntegralFS.glsl): no volume table
  const bool exact = !thesis && F.ExactVolume && G.ControlPoints.GetCount() > 0;
  const int volumeMode = !F.HasVolume ? 0 : (exact ? 3 : (F.VolumeIs2D ? 2 : 1));
  const int associated = exact && G.ControlPoints.IsAssociated() ? 1 : 0;
  this->ExactVolume = exact;
  // the volume table's axes (gum::ScalarAxis, gum::LengthAxis), for the table lookups
  const gum::PreIntegrationTableOptions& to = F.Tables.GetVolumeTable().GetOptions();
  const bool tabulated = volumeMode == 1 || volumeMode == 2;
  const int scalarAxis = tabulated && G.NumberOfScalarKnots >= 2 ? 1 : 0;
  const int lengthAxis = tabulated && !F.Tables.GetVolumeTable().IsEmpty() &&
      to.lengthAxis == gum::LengthAxis::OpticalDepth
    ? 1
    : 0;
  this->NonUniformScalars = scalarAxis == 1;
  const int variant =
    ((((thesis ? 1 : 0) * 2 + perspective) * 4 + volumeMode) * 2 + associated) * 8 + isoKind * 2 +
    (this->SceneDepth ? 1 : 0) + 256 * (scalarAxis + 2 * lengthAxis);
  std::string& fragmentSource = G.FragmentSources[variant]; // texts built once per variant
  if (fragmentSource.empty())
  {
    const std::string shared = std::string(gumPTTablesFS) +
      (exact ? gumLinearPieceIntegralFS : "") + (isoKind >= 2 ? gumIsoCrossingsFS : "");
    fragmentSource =
      gumOpenGLShaderUtilities::Specialize(thesis ? gumThesisPTFS : gumPreIntegratedPTFS,
        { { "GUM_PERSPECTIVE", perspective }, { "GUM_VOLUME_MODE", volumeMode },
          { "GUM_ISO", isoKind }, { "GUM_SCENE_DEPTH", this->SceneDepth ? 1 : 0 },
          { "GUM_ASSOCIATED", associated }, { "GUM_SCALAR_AXIS", scalarAxis },
          { "GUM_LENGTH_AXIS", lengthAxis } },
        shared.c_str());
  }
  this->Program = this->RenWin->GetShaderCache()->ReadyShaderProgram(
    thesis ? gumThesisPTVS : gumPreIntegratedPTVS, fragmentSource.c_str(), "");
  return this->Program != nullptr;
}

/// Textures (each sampler on its own unit), matrices, camera and table mappings.
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::SetUniforms()
{
  vtkShaderProgram* program = this->Program;
  double mcdc[16], dcmc[16];
  vtkMatrix4x4::Multiply4x4(this->WorldToClip, this->ModelShift, mcdc);
  vtkMatrix4x4::Invert(mcdc, dcmc);
  float mcdcF[16], dcmcF[16];
  gumOpenGLShaderUtilities::TransposeToFloat(mcdc, mcdcF);
  gumOpenGLShaderUtilities::TransposeToFloat(dcmc, dcmcF);
  float linear[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      linear[3 * c + r] = float(F.ModelToWorld[4 * r + c]); // column-major
    }
  }
  const int uOrder = this->Bind(GL_TEXTURE_BUFFER, G.Order.GetTexture());
  const int uCorners = this->Bind(GL_TEXTURE_BUFFER, G.Corners.GetTexture());
  const int uPoints = this->Bind(GL_TEXTURE_BUFFER, G.Points.GetTexture());
  const int uPlanes = this->Bind(GL_TEXTURE_BUFFER, G.Planes.GetTexture());
  const int uFunctions = this->Bind(GL_TEXTURE_BUFFER, G.Functions.GetTexture());
  const int uVolume = this->Bind(GL_TEXTURE_3D, G.VolumeTable.GetTexture());
  const int uIso = this->Bind(GL_TEXTURE_3D, G.IsoTable.GetTexture());
  const int uDepth = this->Bind(GL_TEXTURE_2D, this->SceneDepth ? G.Scene.GetDepth() : 0);
  this->uCluster = this->Bind(GL_TEXTURE_2D, G.Cluster.GetColor());
  const int uGradients = this->Bind(GL_TEXTURE_BUFFER, G.Gradients.GetTexture());
  if (!this->Thesis)
  {
    program->SetUniformi("order", uOrder);
    program->SetUniformi("corners", uCorners);
    program->SetUniformi("points", uPoints);
    program->SetUniformi("planes", uPlanes);
    program->SetUniformi("functions", uFunctions);
    program->SetUniformi("gradients", uGradients);
    if (this->ExactVolume)
    {
      program->SetUniformi(
        "controlPoints", this->Bind(GL_TEXTURE_BUFFER, G.ControlPoints.GetTexture()));
      program->SetUniformi("numberOfControlPoints", G.ControlPoints.GetCount());
      program->SetUniformi("allIsoValues", this->Bind(GL_TEXTURE_BUFFER, G.IsoValues.GetTexture()));
      program->SetUniformi("numberOfAllIsoValues", G.NumberOfIsoValues);
    }
    this->SetIsosurfaceUniforms();
  }
  program->SetUniformi("volumeTable", uVolume);
  if (this->NonUniformScalars)
  {
    program->SetUniformi("scalarKnots", this->Bind(GL_TEXTURE_BUFFER, G.ScalarKnots.GetTexture()));
    program->SetUniformi("numberOfScalarKnots", G.NumberOfScalarKnots);
    program->SetUniformf(
      "tableNodes", float(std::max(1, F.Tables.GetVolumeTable().ScalarResolution())));
  }
  program->SetUniformi("isoTable", uIso);
  program->SetUniformi("sceneDepth", uDepth);
  program->SetUniformMatrix4x4("MCDCMatrix", mcdcF);
  program->SetUniformMatrix4x4("DCMCMatrix", dcmcF);
  program->SetUniformMatrix3x3("modelToWorld", linear);
  const float fragToNDC[4] = { 2.0f / float(this->W), 2.0f / float(this->H), -1.0f, -1.0f };
  program->SetUniform4f("fragToNDC", fragToNDC);
  const float eye[3] = { float(F.Eye[0]), float(F.Eye[1]), float(F.Eye[2]) };
  const float dir[3] = { float(F.Direction[0]), float(F.Direction[1]), float(F.Direction[2]) };
  program->SetUniform3f("eyeMC", eye);
  program->SetUniform3f("directionMC", dir);
  const gum::PreIntegrationTable& volume = F.Tables.GetVolumeTable();
  const int n = std::max(1,
    !volume.IsEmpty() ? volume.ScalarResolution()
                      : F.Tables.GetIsosurfaceTable().ScalarResolution());
  const double smin = Self->TableRange[0], smax = Self->TableRange[1];
  const double su = double(n - 1) / ((smax - smin) * double(n));
  const float s2t[2] = { float(su), float(0.5 / n - smin * su) };
  program->SetUniform2f("scalarToTexture", s2t);
  const int nl = std::max(1, volume.LengthResolution());
  const double lu = double(nl - 1) / (std::max(Self->TableLength, 1e-30) * double(nl));
  const float l2t[2] = { float(lu), float(0.5 / nl) };
  program->SetUniform2f("lengthToTexture", l2t);
  program->SetUniformf("inverseMeanLength", float(1.0 / std::max(Self->TableLength, 1e-30)));
}

/// Isosurfaces crossed per fragment (FLAT, SMOOTH; gumIsoCrossingsFS.glsl): the isosurfaces
/// ascending, lighting, and the normals' matrix to world (the inverse transpose of the volume
/// matrix's linear part).
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::SetIsosurfaceUniforms()
{
  vtkShaderProgram* program = this->Program;
  if (F.PerFragmentIsos)
  {
    program->SetUniformi("isosurfaces", this->Bind(GL_TEXTURE_BUFFER, G.Isosurfaces.GetTexture()));
    program->SetUniformi("numberOfIsosurfaces", int(F.SortedIsos.size()));
  }
  const float lighting[4] = { float(F.Lighting[0]), float(F.Lighting[1]), float(F.Lighting[2]),
    float(F.Lighting[3]) };
  program->SetUniform4f("lighting", lighting);
  float normalMatrix[9];
  gumOpenGLShaderUtilities::NormalMatrix(F.ModelToWorld, normalMatrix);
  program->SetUniformMatrix3x3("normalToWorld", normalMatrix);
}

void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::PrepareGeometry()
{
  if (this->Thesis)
  {
    this->PrepareThesisGeometry();
  }
  else
  {
    this->PrepareIndexedGeometry();
  }
}

/// THESIS_PT: the decomposition is computed on the CPU for this view (slots in order; thesis
/// §3.1, Shirley-Tuchman), 12 vertices per slot, unused ones degenerate.
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::PrepareThesisGeometry()
{
  const gum::ProjectedTetrahedraGeometry& g = F.Geometry;
  const std::int64_t cells = std::int64_t(F.Order.size());
  double wc[16];
  vtkMatrix4x4::Multiply4x4(this->WorldToClip, this->ModelShift, wc);
  G.ThesisVertices.resize(std::size_t(cells) * 12 * 6);
  std::vector<std::uint8_t> count(std::size_t(cells), 0);
  const double lscale = F.LengthScale;
  gum::ParallelFor(cells, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t k = b; k < e; ++k)
    {
      const std::int32_t cell = F.Order[std::size_t(k)];
      std::array<gum::ProjectedVertex, 4> v;
      double clipW[4];
      // face 0's three points, and the one of face 1 not in face 0
      std::int32_t ids4[4] = { g.triangles[12 * cell], g.triangles[12 * cell + 1],
        g.triangles[12 * cell + 2], g.triangles[12 * cell + 3] };
      for (int j = 0; j < 3; ++j)
      {
        const std::int32_t q = g.triangles[12 * cell + 3 + j];
        if (q != ids4[0] && q != ids4[1] && q != ids4[2])
        {
          ids4[3] = q;
        }
      }
      for (int i = 0; i < 4; ++i)
      {
        const float* p = g.points.data() + 4 * ids4[i];
        const double x[4] = { p[0], p[1], p[2], 1.0 };
        double c[4] = { 0, 0, 0, 0 };
        for (int r = 0; r < 4; ++r)
        {
          c[r] = wc[4 * r] * x[0] + wc[4 * r + 1] * x[1] + wc[4 * r + 2] * x[2] + wc[4 * r + 3];
        }
        clipW[i] = c[3];
        v[i].screen = { c[0] / c[3], c[1] / c[3] };
        v[i].world = { x[0], x[1], x[2] };
        v[i].depth = c[2] / c[3];
        v[i].scalar = p[3];
      }
      gum::ShirleyTuchmanDecomposition d = gum::ClassifyProjectedTetrahedron(v);
      float* out = G.ThesisVertices.data() + std::size_t(k) * 72;
      int emitted = 0;
      if (d.profileClass != 0 && clipW[0] > 0 && clipW[1] > 0 && clipW[2] > 0 && clipW[3] > 0)
      {
        for (int t = 0; t < d.silhouetteSize; ++t)
        {
          const int a = d.silhouette[std::size_t(t)];
          const int bIdx = d.silhouette[std::size_t((t + 1) % d.silhouetteSize)];
          const double pts[3][6] = { { d.thickScreen.x, d.thickScreen.y, d.thickDepth, d.thickFront,
                                       d.thickBack, d.thickLength * lscale },
            { v[a].screen.x, v[a].screen.y, v[a].depth, v[a].scalar, v[a].scalar, 0.0 },
            { v[bIdx].screen.x, v[bIdx].screen.y, v[bIdx].depth, v[bIdx].scalar, v[bIdx].scalar,
              0.0 } };
          // wind every triangle counter-clockwise (culling is off for this mode)
          for (int j = 0; j < 3; ++j)
          {
            for (int q = 0; q < 6; ++q)
            {
              out[18 * t + 6 * j + q] = float(pts[j][q]);
            }
          }
          ++emitted;
        }
      }
      count[std::size_t(k)] = std::uint8_t(emitted);
    }
  });
  // compact: triangles of slot k stay at 12 k vertices; unused ones are degenerate
  for (std::int64_t k = 0; k < cells; ++k)
  {
    for (int t = count[std::size_t(k)]; t < 4; ++t)
    {
      std::fill_n(G.ThesisVertices.data() + std::size_t(k) * 72 + 18 * t, 18, 0.0f);
    }
  }
  if (!G.ThesisBuffer)
  {
    glGenBuffers(1, &G.ThesisBuffer);
  }
  if (!G.ThesisVAO)
  {
    G.ThesisVAO = vtkOpenGLVertexArrayObject::New();
  }
  G.ThesisVAO->Bind();
  glBindBuffer(GL_ARRAY_BUFFER, G.ThesisBuffer);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(G.ThesisVertices.size() * sizeof(float)),
    G.ThesisVertices.data(), GL_STREAM_DRAW);
  const GLint aPos = glGetAttribLocation(this->Program->GetHandle(), "vertexNDC");
  const GLint aVal = glGetAttribLocation(this->Program->GetHandle(), "segmentIn");
  if (aPos >= 0)
  {
    glEnableVertexAttribArray(GLuint(aPos));
    glVertexAttribPointer(GLuint(aPos), 3, GL_FLOAT, GL_FALSE, 24, nullptr);
  }
  if (aVal >= 0)
  {
    glEnableVertexAttribArray(GLuint(aVal));
    glVertexAttribPointer(
      GLuint(aVal), 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<const void*>(12));
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  this->State->vtkglDisable(GL_CULL_FACE);
}

/// EXACT, FAST_2D: the cells are drawn from the buffer textures; an element buffer of the
/// static face pattern (SlotPattern) for batches of up to 65536 slots.
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::PrepareIndexedGeometry()
{
  const std::int64_t cells = std::int64_t(F.Order.size());
  G.VAO->Bind();
  const std::int64_t batch = std::max<std::int64_t>(1, std::min<std::int64_t>(cells, 1 << 16));
  if (!G.SlotIndices || G.IndexedSlots < batch)
  {
    std::vector<std::uint32_t> indices(std::size_t(12 * batch));
    for (std::int64_t k = 0; k < batch; ++k)
    {
      for (int j = 0; j < 12; ++j)
      {
        indices[std::size_t(12 * k + j)] = std::uint32_t(4 * k + SlotPattern[j]);
      }
    }
    if (!G.SlotIndices)
    {
      glGenBuffers(1, &G.SlotIndices);
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, G.SlotIndices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(std::uint32_t)),
      indices.data(), GL_STATIC_DRAW);
    G.IndexedSlots = batch;
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, G.SlotIndices); // VAO state
  glProvokingVertex(GL_LAST_VERTEX_CONVENTION);         // the default, which the pattern needs
}

/// Cells per group of Throttle (and at most per draw call).
constexpr std::int64_t ThrottleCells = 1 << 15;

/// Draws the slots [begin, end) of the order.
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::DrawSlots(
  std::int64_t begin, std::int64_t end)
{
  if (end <= begin)
  {
    return;
  }
  if (this->Thesis)
  {
    glDrawArrays(GL_TRIANGLES, GLint(12 * begin), GLsizei(12 * (end - begin)));
    return;
  }
  // indexed: 4 vertex shader runs per cell instead of 12, in batches of IndexedSlots (and of
  // at most ThrottleCells, so that Throttle can bound what is in flight)
  const std::int64_t step = std::min(G.IndexedSlots, ThrottleCells);
  for (std::int64_t b = begin; b < end; b += step)
  {
    const std::int64_t count = std::min(end - b, step);
    glDrawElementsBaseVertex(
      GL_TRIANGLES, GLsizei(12 * count), GL_UNSIGNED_INT, nullptr, GLint(4 * b));
    this->Throttle(count);
  }
}

/// Bounds the work queued ahead of the rasteriser: after every ThrottleCells drawn cells a
/// fence, and a wait for the one before it, so that at most two groups are in flight. Mesa
/// llvmpipe bins a frame's triangles into scenes that its rasteriser threads work off behind
/// the draw calls; unthrottled, the queued scenes of 512² frames raised the peak at 1 M tets
/// from 315 to 991 B/tet above the mesh (none of it the mapper's own memory). A GPU is far
/// ahead of a wait two groups back, so it hardly ever waits.
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::Throttle(std::int64_t drawn)
{
  this->CellsSinceFence += drawn;
  if (this->CellsSinceFence < ThrottleCells)
  {
    return;
  }
  this->CellsSinceFence = 0;
  GLsync fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  if (this->PendingFence)
  {
    GLenum r = GL_TIMEOUT_EXPIRED;
    for (int tries = 0; tries < 600 && r == GL_TIMEOUT_EXPIRED; ++tries) // 1 s each
    {
      r = glClientWaitSync(this->PendingFence, GL_SYNC_FLUSH_COMMANDS_BIT, 1000000000ull);
    }
    glDeleteSync(this->PendingFence);
  }
  this->PendingFence = fence;
}

/// Steps 2 and 3: the order back to front, each cyclic cluster composited with Eq. 4.1
/// (thesis §4.4); clusters larger than MaximumClusterSize in the sort's order.
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::DrawClusters()
{
  const std::int64_t cells = std::int64_t(F.Order.size());
  std::int64_t done = 0;
  for (const auto& cluster : F.Clusters)
  {
    const std::int64_t begin = cluster[0], size = cluster[1];
    if (size > Self->MaximumClusterSize)
    {
      if (!G.WarnedCluster)
      {
        vtkWarningWithObjectMacro(Self,
          "a visibility cycle of " << size << " cells is larger than " << Self->MaximumClusterSize
                                   << " (MaximumClusterSize): drawn in the sort's order");
        G.WarnedCluster = true;
      }
      continue;
    }
    this->DrawSlots(done, begin);
    this->DrawCluster(begin, size);
    done = begin + size;
  }
  this->DrawSlots(done, cells);
  if (this->PendingFence)
  {
    glDeleteSync(this->PendingFence); // (no wait: the frame's end is the driver's to order)
    this->PendingFence = nullptr;
  }
  if (this->Thesis)
  {
    G.ThesisVAO->Release();
  }
  else
  {
    G.VAO->Release();
  }
  glFrontFace(GL_CCW);
}

/// Eq. 4.1 for the cluster [begin, begin + size) of the order.
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::DrawCluster(
  std::int64_t begin, std::int64_t size)
{
  vtkOpenGLState* ostate = this->State;
  // Eq. 4.1, first term: attenuate what is behind by every cell of the cluster
  ostate->vtkglBlendFuncSeparate(GL_ZERO, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
  this->DrawSlots(begin, begin + size);
  // second term: each cell, attenuated by the cells in front of it, added
  for (std::int64_t i = 0; i < size; ++i)
  {
    ostate->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, G.Cluster.GetFramebuffer());
    glFramebufferTexture2D(
      GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, G.Cluster.GetColor(), 0);
    glFramebufferRenderbuffer(
      GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, G.Cluster.GetDepth());
    ostate->vtkglDepthMask(GL_TRUE);
    ostate->vtkglClearDepth(1.0);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ostate->vtkglEnable(GL_DEPTH_TEST);
    ostate->vtkglDepthFunc(GL_LESS);
    ostate->vtkglDisable(GL_BLEND);
    this->DrawSlots(begin + i, begin + i + 1);
    ostate->vtkglDepthMask(GL_FALSE);
    ostate->vtkglEnable(GL_BLEND);
    ostate->vtkglBlendFuncSeparate(
      GL_ZERO, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
    this->DrawSlots(begin, begin + i);
    this->DrawSlots(begin + i + 1, begin + size);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    // add into the image
    ostate->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, G.Accum.GetFramebuffer());
    ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
    this->RenWin->GetShaderCache()->ReadyShaderProgram(G.Quad->Program);
    G.Quad->Program->SetUniformi("image", this->uCluster);
    ostate->vtkglDisable(GL_CULL_FACE);
    G.Quad->Render();
    this->RenWin->GetShaderCache()->ReadyShaderProgram(this->Program);
    if (this->Thesis)
    {
      G.ThesisVAO->Bind(); // the decomposition's triangles: culling stays off
    }
    else
    {
      ostate->vtkglEnable(GL_CULL_FACE);
      G.VAO->Bind();
    }
  }
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

/// The float image into CapturedImage (CaptureImage on; tests).
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::Capture()
{
  if (!Self->CaptureImage)
  {
    return;
  }
  this->State->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, G.Accum.GetFramebuffer());
  gumOpenGLRenderTarget::ReadFloatImage(
    this->State, this->W, this->H, Self->CapturedImage, Self->CapturedImageSize);
}

/// Step 4: the float image blended over the renderer's viewport.
void gumOpenGLPreIntegratedProjectedTetrahedraMapper::Pass::Composite()
{
  vtkOpenGLState* ostate = this->State;
  ostate->PopFramebufferBindings();
  ostate->vtkglViewport(this->lx, this->ly, this->w, this->h);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_CULL_FACE);
  this->RenWin->GetShaderCache()->ReadyShaderProgram(G.Quad->Program);
  const int uImage = this->Bind(GL_TEXTURE_2D, G.Accum.GetColor());
  G.Quad->Program->SetUniformi("image", uImage);
  G.Quad->Render();
}

void gumOpenGLPreIntegratedProjectedTetrahedraMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumClusterSize: " << this->MaximumClusterSize << "\n";
}
