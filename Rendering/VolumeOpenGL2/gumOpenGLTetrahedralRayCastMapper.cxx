// SPDX-License-Identifier: BSD-3-Clause
#include "gumOpenGLTetrahedralRayCastMapper.h"
#include "gumOpenGLBufferTexture.h"
#include "gumOpenGLControlPoints.h"
#include "gumOpenGLRenderTarget.h"
#include "gumOpenGLShaderUtilities.h"
#include "gumOpenGLTableTexture.h"

#include "gumTetrahedralRayCastFrame.h"

#include "gumIsoCrossingsFS.h"
#include "gumLinearPieceIntegralFS.h"
#include "gumPTTablesFS.h"
#include "gumPreIntegratedPTCompositeFS.h"
#include "gumRayCastCommonFS.h"
#include "gumRayCastEntryFS.h"
#include "gumRayCastEntryVS.h"
#include "gumRayCastWalkFS.h"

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
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureUnitManager.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkWeakPointer.h>
#include <vtk_glew.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(gumOpenGLTetrahedralRayCastMapper);

namespace
{
/// The shared GLSL (table lookups, the integration across the control points when `exact`, the
/// pixel's ray) inserted after the first line of `source` (VTK's `//VTK::System::Dec`, which
/// becomes the `#version` line). GUM_VOLUME_MODE 3: EXACT, 1: the 3D table; GUM_ISO 1: the
/// flat isosurfaces crossed (gumIsoCrossingsFS.glsl), 2: lit.
std::string WithCommon(const char* source, bool exact = false, bool associated = false, int iso = 0)
{
  const std::string shared = std::string(gumPTTablesFS) + (exact ? gumLinearPieceIntegralFS : "") +
    gumRayCastCommonFS + (iso ? gumIsoCrossingsFS : "");
  return gumOpenGLShaderUtilities::Specialize(source,
    { { "GUM_VOLUME_MODE", exact ? 3 : 1 }, { "GUM_ASSOCIATED", associated ? 1 : 0 },
      { "GUM_ISO", iso } },
    shared.c_str());
}

/// The uniforms every pass shares: shifted data coordinates <-> clip, the model's linear part,
/// the pixel's ray, and the table's texture coordinates.
struct FrameUniforms
{
  float MCDC[16], DCMC[16], Linear[9], FragToNDC[4];
  // the pixel's ray, affine in the fragment coordinates (x, y), set up in double:
  // origin = Origin + x OriginDx + y OriginDy, direction = Direction + x DirectionDx + ...
  float Origin[3], OriginDx[3], OriginDy[3], Direction[3], DirectionDx[3], DirectionDy[3];
  float ScalarToTexture[2], LengthToTexture[2];
};

/// What a walk pass needs besides the uniforms and textures.
struct WalkSettings
{
  int MaxEntries, MaxSteps, PauseSteps, StartCell;
  float Termination;
  bool SceneDepth, Jump;
};

/// The texture units the passes read.
struct TextureUnits
{
  int Planes, Neighbors, Functions, State, Table, ControlPoints, SceneDepth, Entry, RayState, Image,
    Isosurfaces, Resume, Gradients;
};

FrameUniforms MakeUniforms(vtkRenderer* ren, const gumRayCastFrame& F, int W, int H)
{
  // matrices: shifted data coordinates -> clip, and back
  FrameUniforms u;
  vtkCamera* cam = ren->GetActiveCamera();
  vtkMatrix4x4* worldToClip =
    cam->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1.0, 1.0);
  const glm::dvec3& origin = F.Geometry.origin;
  double shift[16] = { 1, 0, 0, origin.x, 0, 1, 0, origin.y, 0, 0, 1, origin.z, 0, 0, 0, 1 };
  double modelShift[16], mcdc[16], dcmc[16];
  vtkMatrix4x4::Multiply4x4(F.ModelToWorld, shift, modelShift);
  vtkMatrix4x4::Multiply4x4(&worldToClip->Element[0][0], modelShift, mcdc);
  vtkMatrix4x4::Invert(mcdc, dcmc);
  gumOpenGLShaderUtilities::TransposeToFloat(mcdc, u.MCDC);
  gumOpenGLShaderUtilities::TransposeToFloat(dcmc, u.DCMC);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      u.Linear[3 * c + r] = float(F.ModelToWorld[4 * r + c]); // column-major
    }
  }
  const float fragToNDC[4] = { 2.0f / float(W), 2.0f / float(H), -1.0f, -1.0f };
  std::copy_n(fragToNDC, 4, u.FragToNDC);
  const int n = std::max(F.Tables.GetVolumeTable().ScalarResolution(), 2); // TABLE only
  const double smin = F.TableRange[0], smax = F.TableRange[1];
  const double su = double(n - 1) / ((smax - smin) * double(n));
  u.ScalarToTexture[0] = float(su);
  u.ScalarToTexture[1] = float(0.5 / n - smin * su);
  const int nl = std::max(F.Tables.GetVolumeTable().LengthResolution(), 2);
  const double lu = double(nl - 1) / (std::max(F.TableLength, 1e-30) * double(nl));
  u.LengthToTexture[0] = float(lu);
  u.LengthToTexture[1] = float(0.5 / nl);
  // The pixel's ray in double (thesis §3.3 casts from the eye through the pixel): the near-plane
  // point of fragment (x, y) is affine in x and y (the projection's w does not depend on them),
  // so three points unprojected in double give it exactly. Perspective rays run from the eye
  // along (near point - eye), that difference taken in double: in float the near point carries
  // an absolute error of about eps |eye|, which relative to the eye-to-near distance is
  // eps |eye| / near (far/near 1e6: RMS 0.60/255, 1e7: 5.6/255 on the sphere-distance cube).
  // Orthographic rays start on the near plane and run along the view direction.
  auto unproject = [&](double fx, double fy, double out[3]) {
    const double in[4] = { 2.0 * fx / W - 1.0, 2.0 * fy / H - 1.0, -1.0, 1.0 };
    double r[4];
    vtkMatrix4x4::MultiplyPoint(dcmc, in, r);
    for (int k = 0; k < 3; ++k)
    {
      out[k] = r[k] / r[3];
    }
  };
  double n00[3], n10[3], n01[3];
  unproject(0.0, 0.0, n00);
  unproject(1.0, 0.0, n10);
  unproject(0.0, 1.0, n01);
  const bool perspective = !F.Parallel;
  for (int k = 0; k < 3; ++k)
  {
    const double du = n10[k] - n00[k], dv = n01[k] - n00[k];
    u.Origin[k] = float(perspective ? F.Eye[k] : n00[k]);
    u.OriginDx[k] = perspective ? 0.0f : float(du);
    u.OriginDy[k] = perspective ? 0.0f : float(dv);
    u.Direction[k] = float(perspective ? n00[k] - F.Eye[k] : F.Direction[k]);
    u.DirectionDx[k] = perspective ? float(du) : 0.0f;
    u.DirectionDy[k] = perspective ? float(dv) : 0.0f;
  }
  return u;
}

void SetCommonUniforms(vtkShaderProgram* p, const FrameUniforms& u, const TextureUnits& t)
{
  p->SetUniformMatrix4x4("DCMCMatrix", const_cast<float*>(u.DCMC));
  p->SetUniform4f("fragToNDC", u.FragToNDC);
  p->SetUniform3f("rayOrigin", u.Origin);
  p->SetUniform3f("rayOriginDx", u.OriginDx);
  p->SetUniform3f("rayOriginDy", u.OriginDy);
  p->SetUniform3f("rayDirection", u.Direction);
  p->SetUniform3f("rayDirectionDx", u.DirectionDx);
  p->SetUniform3f("rayDirectionDy", u.DirectionDy);
  p->SetUniformi("planes", t.Planes);
  p->SetUniformi("neighbors", t.Neighbors);
  p->SetUniformi("functions", t.Functions);
  p->SetUniformi("cellState", t.State);
  p->SetUniformi("rayState", t.RayState);
  p->SetUniformi("volumeTable", t.Table);
  p->SetUniform2f("scalarToTexture", u.ScalarToTexture);
  p->SetUniform2f("lengthToTexture", u.LengthToTexture);
}
} // namespace

struct gumOpenGLTetrahedralRayCastMapper::GLResources
{
  /// weak: a window destroyed before the mapper takes its GL objects with it
  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  bool HasResources = false;
  gumOpenGLBufferTexture Planes, Neighbors, Functions, State;
  GLuint BoundaryBuffer = 0;
  GLsizei BoundaryVertices = 0;
  GLuint JumpBuffer = 0; ///< JumpTransparentCells: the faces of the region walked
  GLsizei JumpVertices = 0;
  std::uint64_t JumpBoundaryVersion = ~std::uint64_t(0);
  GLuint NearBuffer = 0; ///< the near plane's cut (first entry pass only)
  GLsizei NearVertices = 0;
  std::uint64_t NearCutVersion = ~std::uint64_t(0);
  vtkOpenGLVertexArrayObject* VAO = nullptr;
  gumOpenGLTableTexture VolumeTable;
  gumOpenGLControlPoints ControlPoints; ///< EXACT
  gumOpenGLBufferTexture Isosurfaces;   ///< 3 RGBA32F texels per isovalue (GUM_ISO 1)
  int NumberOfIsosurfaces = 0;
  gumOpenGLBufferTexture Gradients; ///< SMOOTH: 3 RGBA32F texels per cell
  std::uint64_t GradientVersion = ~std::uint64_t(0);
  float Lighting[4] = { 0, 1, 0, 1 };
  float NormalToWorld[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  gumOpenGLRenderTarget Scene; ///< depth copy of the scene (opaque geometry)
  GLuint Query = 0;
  // targets of W x H: entry (+ depth), image and ray state (two of each, ping-pong)
  int Width = 0, Height = 0;
  GLuint EntryFramebuffer = 0, WalkFramebuffer = 0;
  GLuint EntryColor = 0, EntryDepth = 0;
  GLuint Image[2] = { 0, 0 }, RayState[2] = { 0, 0 }, Resume[2] = { 0, 0 };
  /// progressive refinement: the last frame left paused rays (or may have) in targets
  /// `Current` after `Peels` peels, for the scene `SceneKey`; a still frame goes on from there
  bool Incomplete = false;
  int Current = 0, Peels = 0;
  std::string SceneKey;
  double SecondsPerStep = 0.0; ///< of the last full or partial frame (LODBudget)
  double RaysMeasured = 0.0;
  vtkOpenGLQuadHelper* Walk = nullptr;
  vtkOpenGLQuadHelper* Composite = nullptr;
  std::string EntrySource, WalkSource;
  int WalkVariant = -1; ///< the walk program's: (exact + associated) + 3 iso, -1 none
  std::uint64_t GeometryVersion = ~std::uint64_t(0);
  std::uint64_t TableVersion = ~std::uint64_t(0);
  std::uint64_t StateVersion = ~std::uint64_t(0);

  void ReleaseTargets()
  {
    if (this->EntryFramebuffer)
    {
      glDeleteFramebuffers(1, &this->EntryFramebuffer);
      glDeleteFramebuffers(1, &this->WalkFramebuffer);
      glDeleteTextures(1, &this->EntryColor);
      glDeleteRenderbuffers(1, &this->EntryDepth);
      glDeleteTextures(2, this->Image);
      glDeleteTextures(2, this->RayState);
      glDeleteTextures(2, this->Resume);
    }
    this->EntryFramebuffer = this->WalkFramebuffer = this->EntryColor = this->EntryDepth = 0;
    this->Image[0] = this->Image[1] = this->RayState[0] = this->RayState[1] = 0;
    this->Resume[0] = this->Resume[1] = 0;
    this->Incomplete = false;
    this->SceneKey.clear();
    this->Width = this->Height = 0;
  }

  void EnsureTargets(int w, int h)
  {
    if (this->EntryFramebuffer && this->Width == w && this->Height == h)
    {
      return;
    }
    this->ReleaseTargets();
    glGenFramebuffers(1, &this->EntryFramebuffer);
    glGenFramebuffers(1, &this->WalkFramebuffer);
    this->EntryColor =
      gumOpenGLRenderTarget::MakeTexture2D(GL_RGBA32F, w, h, GL_RGBA, GL_FLOAT, GL_NEAREST);
    glGenRenderbuffers(1, &this->EntryDepth);
    glBindRenderbuffer(GL_RENDERBUFFER, this->EntryDepth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    for (int k = 0; k < 2; ++k)
    {
      this->Image[k] =
        gumOpenGLRenderTarget::MakeTexture2D(GL_RGBA32F, w, h, GL_RGBA, GL_FLOAT, GL_NEAREST);
      this->RayState[k] =
        gumOpenGLRenderTarget::MakeTexture2D(GL_RGBA32F, w, h, GL_RGBA, GL_FLOAT, GL_NEAREST);
      this->Resume[k] =
        gumOpenGLRenderTarget::MakeTexture2D(GL_RGBA32F, w, h, GL_RGBA, GL_FLOAT, GL_NEAREST);
    }
    this->Width = w;
    this->Height = h;
  }

  /// Binds the walk framebuffer to the targets `k` (image, ray state, resume).
  void BindWalkTargets(vtkOpenGLState* ostate, GLenum target, int k)
  {
    ostate->vtkglBindFramebuffer(target, this->WalkFramebuffer);
    glFramebufferTexture2D(target, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, this->Image[k], 0);
    glFramebufferTexture2D(target, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, this->RayState[k], 0);
    glFramebufferTexture2D(target, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, this->Resume[k], 0);
  }

  /// One walk pass from targets `current` into the others (returned). `resume`: only the
  /// paused rays walk, from their resume texels.
  int WalkPass(vtkOpenGLRenderWindow* renWin, const FrameUniforms& u, const TextureUnits& t,
    const WalkSettings& w, int current, bool firstPeel, bool resume)
  {
    vtkOpenGLState* ostate = renWin->GetState();
    const GLenum three[3] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2 };
    const int next = 1 - current;
    this->BindWalkTargets(ostate, GL_DRAW_FRAMEBUFFER, next);
    glDrawBuffers(3, three);
    renWin->GetShaderCache()->ReadyShaderProgram(this->Walk->Program);
    vtkShaderProgram* walk = this->Walk->Program;
    SetCommonUniforms(walk, u, t);
    walk->SetUniformi("entry", t.Entry);
    walk->SetUniformi("imageIn", t.Image);
    walk->SetUniformi("resumeIn", t.Resume);
    walk->SetUniformMatrix3x3("modelToWorld", const_cast<float*>(u.Linear));
    walk->SetUniformi("maximumSteps", w.MaxSteps);
    walk->SetUniformi("pauseSteps", w.PauseSteps);
    walk->SetUniformi("resume", resume ? 1 : 0);
    walk->SetUniformi("startCell", w.StartCell);
    walk->SetUniformi("firstPeel", firstPeel ? 1 : 0);
    walk->SetUniformi("useSceneDepth", w.SceneDepth ? 1 : 0);
    walk->SetUniformi("sceneDepth", t.SceneDepth);
    walk->SetUniformi("controlPoints", t.ControlPoints);
    walk->SetUniformi("numberOfControlPoints", this->ControlPoints.GetCount());
    walk->SetUniformi("isosurfaces", t.Isosurfaces);
    walk->SetUniformi("numberOfIsosurfaces", this->NumberOfIsosurfaces);
    walk->SetUniformf("terminationOpacity", w.Termination);
    walk->SetUniformi("jumpTransparent", w.Jump ? 1 : 0);
    walk->SetUniformi("gradients", t.Gradients);
    walk->SetUniform4f("lighting", this->Lighting);
    walk->SetUniformMatrix3x3("normalToWorld", this->NormalToWorld);
    ostate->vtkglActiveTexture(GLenum(GL_TEXTURE0 + t.RayState));
    glBindTexture(GL_TEXTURE_2D, this->RayState[current]);
    ostate->vtkglActiveTexture(GLenum(GL_TEXTURE0 + t.Image));
    glBindTexture(GL_TEXTURE_2D, this->Image[current]);
    ostate->vtkglActiveTexture(GLenum(GL_TEXTURE0 + t.Resume));
    glBindTexture(GL_TEXTURE_2D, this->Resume[current]);
    this->Walk->Render();
    return next;
  }

  /// The peels (entry pass, walk pass) from targets `current` after `peels` peels, until no
  /// ray enters again or `maxEntries`; the number in `peels`, the index of the final targets
  /// returned.
  int CastPeels(vtkOpenGLRenderWindow* renWin, vtkShaderProgram* entry, const FrameUniforms& u,
    const TextureUnits& t, const WalkSettings& w, int current, int& peels)
  {
    vtkOpenGLState* ostate = renWin->GetState();
    const GLenum two[2] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1 };
    ostate->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, this->EntryFramebuffer);
    glFramebufferTexture2D(
      GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, this->EntryColor, 0);
    glFramebufferRenderbuffer(
      GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, this->EntryDepth);
    glDrawBuffers(1, two);
    const bool complete = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    for (; complete && peels < w.MaxEntries; ++peels)
    {
      // entry: nearest entering boundary face behind the last exit
      ostate->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, this->EntryFramebuffer);
      const float noEntry[4] = { 0.0f, 0.0f, 0.0f, -1.0f };
      glClearBufferfv(GL_COLOR, 0, noEntry);
      ostate->vtkglDepthMask(GL_TRUE); // before the clear: a masked depth buffer is not cleared
      const float farDepth = 1.0f;
      glClearBufferfv(GL_DEPTH, 0, &farDepth);
      ostate->vtkglEnable(GL_DEPTH_TEST);
      ostate->vtkglDepthFunc(GL_LESS);
      renWin->GetShaderCache()->ReadyShaderProgram(entry);
      SetCommonUniforms(entry, u, t);
      entry->SetUniformMatrix4x4("MCDCMatrix", const_cast<float*>(u.MCDC));
      ostate->vtkglActiveTexture(GLenum(GL_TEXTURE0 + t.RayState));
      glBindTexture(GL_TEXTURE_2D, this->RayState[current]);
      this->VAO->Bind();
      const GLint aPos = glGetAttribLocation(entry->GetHandle(), "vertexMC");
      const GLint aFace = glGetAttribLocation(entry->GetHandle(), "faceIn");
      const auto draw = [&](GLuint buffer, GLsizei vertices) {
        glBindBuffer(GL_ARRAY_BUFFER, buffer);
        if (aPos >= 0)
        {
          glEnableVertexAttribArray(GLuint(aPos));
          glVertexAttribPointer(GLuint(aPos), 3, GL_FLOAT, GL_FALSE, 16, nullptr);
        }
        if (aFace >= 0)
        {
          glEnableVertexAttribArray(GLuint(aFace));
          glVertexAttribIPointer(GLuint(aFace), 1, GL_INT, 16, reinterpret_cast<const void*>(12));
        }
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glDrawArrays(GL_TRIANGLES, 0, vertices);
      };
      glBeginQuery(GL_SAMPLES_PASSED, this->Query);
      if (w.Jump)
      {
        draw(this->JumpBuffer, this->JumpVertices);
      }
      else
      {
        draw(this->BoundaryBuffer, this->BoundaryVertices);
      }
      if (peels == 0 && this->NearVertices > 0)
      {
        // the near plane's cut: rays whose near-plane point is inside the mesh start there
        // (at window depth 0, in front of every boundary face)
        draw(this->NearBuffer, this->NearVertices);
      }
      glEndQuery(GL_SAMPLES_PASSED);
      this->VAO->Release();
      GLuint passed = 0;
      glGetQueryObjectuiv(this->Query, GL_QUERY_RESULT, &passed);
      ostate->vtkglDisable(GL_DEPTH_TEST);
      ostate->vtkglDepthMask(GL_FALSE);
      if (passed == 0 && !(peels == 0 && w.StartCell >= 0))
      {
        break; // no ray enters again (a camera inside the mesh walks the first pass anyway)
      }
      // walk: every ray with an entry, from its entry cell to its exit from the mesh
      current = this->WalkPass(renWin, u, t, w, current, peels == 0, false);
    }
    return current;
  }

  void Release()
  {
    if (!this->Context)
    {
      if (this->HasResources)
      {
        // the window (and its context) is gone: its GL objects went with it; forget ours
        // without GL calls (the quad helpers' programs belonged to its shader cache)
        this->Planes = this->Neighbors = this->Functions = this->State = gumOpenGLBufferTexture();
        this->VolumeTable = gumOpenGLTableTexture();
        this->ControlPoints = gumOpenGLControlPoints();
        this->Isosurfaces = this->Gradients = gumOpenGLBufferTexture();
        this->GradientVersion = ~std::uint64_t(0);
        this->NumberOfIsosurfaces = 0;
        this->Scene = gumOpenGLRenderTarget();
        this->BoundaryBuffer = this->NearBuffer = this->JumpBuffer = this->Query = 0;
        this->JumpVertices = 0;
        this->JumpBoundaryVersion = ~std::uint64_t(0);
        this->NearVertices = 0;
        this->NearCutVersion = ~std::uint64_t(0);
        this->EntryFramebuffer = this->WalkFramebuffer = this->EntryColor = this->EntryDepth = 0;
        this->Image[0] = this->Image[1] = this->RayState[0] = this->RayState[1] = 0;
        this->Resume[0] = this->Resume[1] = 0;
        this->Incomplete = false;
        this->Width = this->Height = 0;
        this->VAO = nullptr;
        this->Walk = this->Composite = nullptr;
        this->WalkVariant = -1;
        this->GeometryVersion = this->TableVersion = this->StateVersion = ~std::uint64_t(0);
        this->HasResources = false;
      }
      return;
    }
    this->Context->MakeCurrent();
    this->Planes.Release();
    this->Neighbors.Release();
    this->Functions.Release();
    this->State.Release();
    if (this->BoundaryBuffer)
    {
      glDeleteBuffers(1, &this->BoundaryBuffer);
      this->BoundaryBuffer = 0;
    }
    if (this->NearBuffer)
    {
      glDeleteBuffers(1, &this->NearBuffer);
      this->NearBuffer = 0;
    }
    if (this->JumpBuffer)
    {
      glDeleteBuffers(1, &this->JumpBuffer);
      this->JumpBuffer = 0;
    }
    this->JumpVertices = 0;
    this->JumpBoundaryVersion = ~std::uint64_t(0);
    this->NearVertices = 0;
    this->NearCutVersion = ~std::uint64_t(0);
    this->VolumeTable.Release();
    this->ControlPoints.Release();
    this->Isosurfaces.Release();
    this->Gradients.Release();
    this->GradientVersion = ~std::uint64_t(0);
    this->NumberOfIsosurfaces = 0;
    this->Scene.Release();
    if (this->Query)
    {
      glDeleteQueries(1, &this->Query);
      this->Query = 0;
    }
    this->ReleaseTargets();
    if (this->VAO)
    {
      this->VAO->ReleaseGraphicsResources();
      this->VAO->Delete();
      this->VAO = nullptr;
    }
    delete this->Walk;
    delete this->Composite;
    this->Walk = this->Composite = nullptr;
    this->WalkVariant = -1;
    this->GeometryVersion = this->TableVersion = this->StateVersion = ~std::uint64_t(0);
    this->Context = nullptr;
    this->HasResources = false;
  }
};

gumOpenGLTetrahedralRayCastMapper::gumOpenGLTetrahedralRayCastMapper() : GL(new GLResources) {}

gumOpenGLTetrahedralRayCastMapper::~gumOpenGLTetrahedralRayCastMapper()
{
  this->GL->Release();
}

void gumOpenGLTetrahedralRayCastMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->GL->Context && (!window || window == this->GL->Context))
  {
    this->GL->Release();
  }
  this->Superclass::ReleaseGraphicsResources(window);
}

/// Uploads what changed since the last frame (geometry, cell state, table); false (after an
/// error) when the mesh does not fit the GPU.
bool gumOpenGLTetrahedralRayCastMapper::UploadChanges()
{
  GLResources& G = *this->GL;
  const gumRayCastFrame& F = *this->Frame;
  // ---- uploads of what changed --------------------------------------------------------------
  const std::int64_t cells = std::int64_t(F.State.size());
  if (G.GeometryVersion != F.GeometryVersion)
  {
    GLint limit = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &limit);
    std::int64_t texels = std::int64_t(limit);
    if (this->MaximumBufferTexels > 0)
    {
      texels = std::min<std::int64_t>(texels, std::int64_t(this->MaximumBufferTexels));
    }
    if (4 * cells > texels)
    {
      vtkErrorMacro("the mesh is too large for the GPU's buffer textures: "
        << cells << " cells need " << 4 * cells << " texels of face planes, the limit is " << texels
        << " (GL_MAX_TEXTURE_BUFFER_SIZE of " << this->RendererString << "); nothing drawn");
      return false;
    }
    G.Planes.Upload(F.Planes.data(), F.Planes.size() * sizeof(float), GL_RGBA32F);
    G.Neighbors.Upload(F.Neighbors.data(), F.Neighbors.size() * sizeof(std::int32_t), GL_RGBA32I);
    G.Functions.Upload(F.Functions.data(), F.Functions.size() * sizeof(float), GL_RGBA32F);
    if (!G.BoundaryBuffer)
    {
      glGenBuffers(1, &G.BoundaryBuffer);
    }
    glBindBuffer(GL_ARRAY_BUFFER, G.BoundaryBuffer);
    glBufferData(GL_ARRAY_BUFFER,
      GLsizeiptr(std::max<std::size_t>(F.Boundary.size(), 1) * sizeof(gumRayCastBoundaryVertex)),
      F.Boundary.empty() ? nullptr : F.Boundary.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    G.BoundaryVertices = GLsizei(F.Boundary.size());
    G.GeometryVersion = F.GeometryVersion;
    ++this->NumberOfGeometryUploads;
    if (glGetError() != GL_NO_ERROR)
    {
      vtkErrorMacro("the GPU could not hold the mesh ("
        << cells << " cells, " << this->GPUBytesPerCell * cells << " bytes): nothing drawn");
      G.GeometryVersion = ~std::uint64_t(0);
      return false;
    }
  }
  if (F.LitIsos && G.GradientVersion != F.GradientVersion)
  {
    G.Gradients.Upload(F.GradientField.data(), F.GradientField.size() * sizeof(float), GL_RGBA32F);
    G.GradientVersion = F.GradientVersion;
  }
  for (int k = 0; k < 4; ++k)
  {
    G.Lighting[k] = float(F.Lighting[k]);
  }
  gumOpenGLShaderUtilities::NormalMatrix(F.ModelToWorld, G.NormalToWorld);
  if (F.Jump && G.JumpBoundaryVersion != F.JumpBoundaryVersion)
  {
    if (!G.JumpBuffer)
    {
      glGenBuffers(1, &G.JumpBuffer);
    }
    glBindBuffer(GL_ARRAY_BUFFER, G.JumpBuffer);
    glBufferData(GL_ARRAY_BUFFER,
      GLsizeiptr(
        std::max<std::size_t>(F.JumpBoundary.size(), 1) * sizeof(gumRayCastBoundaryVertex)),
      F.JumpBoundary.empty() ? nullptr : F.JumpBoundary.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    G.JumpVertices = GLsizei(F.JumpBoundary.size());
    G.JumpBoundaryVersion = F.JumpBoundaryVersion;
  }
  if (G.NearCutVersion != F.NearCutVersion)
  {
    if (!G.NearBuffer)
    {
      glGenBuffers(1, &G.NearBuffer);
    }
    glBindBuffer(GL_ARRAY_BUFFER, G.NearBuffer);
    glBufferData(GL_ARRAY_BUFFER,
      GLsizeiptr(std::max<std::size_t>(F.NearCut.size(), 1) * sizeof(gumRayCastBoundaryVertex)),
      F.NearCut.empty() ? nullptr : F.NearCut.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    G.NearVertices = GLsizei(F.NearCut.size());
    G.NearCutVersion = F.NearCutVersion;
  }
  if (G.StateVersion != F.StateVersion)
  {
    G.State.Upload(F.State.data(), F.State.size(), GL_R8UI);
    G.StateVersion = F.StateVersion;
  }
  if (G.TableVersion != F.Tables.GetVersion())
  {
    std::string error;
    if (!F.Exact)
    {
      G.VolumeTable.Upload(F.Tables.GetVolumeTable());
    }
    else if (!G.ControlPoints.Upload(F.Tables.GetFunction(), error))
    {
      vtkErrorMacro("EXACT: " << error << "; set IntegrationMode to TABLE: nothing drawn");
      return false;
    }
    G.NumberOfIsosurfaces = int(F.IsoTexels.size() / 12);
    if (G.NumberOfIsosurfaces > 0)
    {
      G.Isosurfaces.Upload(F.IsoTexels.data(), F.IsoTexels.size() * sizeof(float), GL_RGBA32F);
    }
    G.TableVersion = F.Tables.GetVersion();
  }
  return true;
}

/// Compiles the programs on first use; the entry program, or null (after an error).
vtkShaderProgram* gumOpenGLTetrahedralRayCastMapper::ReadyPrograms(vtkOpenGLRenderWindow* renWin)
{
  GLResources& G = *this->GL;
  // ---- programs -----------------------------------------------------------------------------
  if (G.EntrySource.empty())
  {
    G.EntrySource = WithCommon(gumRayCastEntryFS);
  }
  const bool exact = this->Frame->Exact;
  const int iso = G.NumberOfIsosurfaces > 0 ? (this->Frame->LitIsos ? 2 : 1) : 0;
  const int variant = (exact ? (G.ControlPoints.IsAssociated() ? 2 : 1) : 0) + 3 * iso;
  if (G.WalkVariant != variant)
  {
    G.WalkSource = WithCommon(gumRayCastWalkFS, exact, variant % 3 == 2, iso);
    delete G.Walk;
    G.Walk = new vtkOpenGLQuadHelper(renWin, nullptr, G.WalkSource.c_str(), "");
    G.WalkVariant = variant;
  }
  if (!G.Composite)
  {
    G.Composite = new vtkOpenGLQuadHelper(renWin, nullptr, gumPreIntegratedPTCompositeFS, "");
  }
  if (!G.Walk->Program || !G.Composite->Program)
  {
    vtkErrorMacro("cannot compile the ray-casting shaders");
    return nullptr;
  }
  vtkShaderProgram* entry =
    renWin->GetShaderCache()->ReadyShaderProgram(gumRayCastEntryVS, G.EntrySource.c_str(), "");
  if (!entry)
  {
    vtkErrorMacro("cannot compile the ray-casting entry shaders");
    return nullptr;
  }
  if (!G.VAO)
  {
    G.VAO = vtkOpenGLVertexArrayObject::New();
  }
  if (!G.Query)
  {
    glGenQueries(1, &G.Query);
  }
  return entry;
}

/// Reads the rays' state (ComputeStatistics) and the image (CaptureImage) from the walk
/// framebuffer bound for reading (attachments 1 and 0).
void gumOpenGLTetrahedralRayCastMapper::ReadBack(int W, int H)
{
  vtkOpenGLState* ostate = this->GL->Context->GetState();
  if (this->ComputeStatistics)
  {
    std::vector<float> state(std::size_t(W) * std::size_t(H) * 4);
    ostate->vtkglReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, state.data());
    double steps = 0.0, skipped = 0.0;
    vtkIdType rays = 0, truncated = 0, terminated = 0, stuck = 0, paused = 0;
    for (std::size_t k = 0; k < state.size(); k += 4)
    {
      steps += state[k + 1];
      rays += state[k + 1] > 0.0f ? 1 : 0;
      const float done = std::fmod(state[k + 2], 8.0f); // done + 8 x stuck walks
      terminated += done == 1.0f ? 1 : 0;
      truncated += done == 2.0f ? 1 : 0;
      paused += done == 4.0f ? 1 : 0;
      stuck += vtkIdType(std::floor(state[k + 2] / 8.0f));
      skipped += state[k + 3];
    }
    this->LastSteps = steps;
    this->LastSkippedSteps = skipped;
    this->LastRays = rays;
    this->LastTruncatedRays = truncated;
    this->LastTerminatedRays = terminated;
    this->LastStuckWalks = stuck;
    this->LastPausedRays = paused;
  }
  if (this->CaptureImage)
  {
    gumOpenGLRenderTarget::ReadFloatImage(
      ostate, W, H, this->CapturedImage, this->CapturedImageSize);
  }
}

//------------------------------------------------------------------------------------------------
void gumOpenGLTetrahedralRayCastMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  using Clock = std::chrono::steady_clock;
  this->CapturedImageSize[0] = this->CapturedImageSize[1] = 0;
  if (!this->PrepareFrame(ren, vol))
  {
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
  gumRayCastFrame& F = *this->Frame;
  if (G.Context != renWin)
  {
    G.Release();           // in the old window's context (made current there)
    renWin->MakeCurrent(); // this window's again: the passes below draw in it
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

  if (!this->UploadChanges())
  {
    return;
  }
  F.ReportProgress(this, PROGRESS_UPLOADED);

  vtkShaderProgram* entry = this->ReadyPrograms(renWin);
  if (!entry)
  {
    return;
  }

  // ---- state we change, restored at the end -------------------------------------------------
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
  GLint source = 0; // the scene's framebuffer, for its depth
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &source);
  ostate->PushFramebufferBindings();
  ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_CULL_FACE);

  const int W = w, H = h;
  G.EnsureTargets(W, H);
  // opaque geometry: the scene's depth, where the renderer has any besides volumes
  this->LastFrameUsedSceneDepth = gumOpenGLRenderTarget::HasOpaqueGeometry(ren, vol) &&
    G.Scene.CopyDepth(ostate, source, lx, ly, w, h, W, H);
  ostate->vtkglViewport(0, 0, W, H);

  const FrameUniforms uniforms = MakeUniforms(ren, F, W, H);
  vtkTextureUnitManager* units = renWin->GetTextureUnitManager();
  std::vector<int> allocated;
  auto bind = [&](GLenum target, GLuint texture) {
    const int u = units->Allocate();
    allocated.push_back(u);
    ostate->vtkglActiveTexture(GLenum(GL_TEXTURE0 + u));
    glBindTexture(target, texture);
    return u;
  };
  const int uPlanes = bind(GL_TEXTURE_BUFFER, G.Planes.GetTexture());
  const int uNeighbors = bind(GL_TEXTURE_BUFFER, G.Neighbors.GetTexture());
  const int uFunctions = bind(GL_TEXTURE_BUFFER, G.Functions.GetTexture());
  const int uState = bind(GL_TEXTURE_BUFFER, G.State.GetTexture());
  const int uTable = bind(GL_TEXTURE_3D, G.VolumeTable.GetTexture());
  const int uControlPoints = bind(GL_TEXTURE_BUFFER, G.ControlPoints.GetTexture());
  const int uSceneDepth =
    bind(GL_TEXTURE_2D, this->LastFrameUsedSceneDepth ? G.Scene.GetDepth() : 0);
  const int uEntry = bind(GL_TEXTURE_2D, G.EntryColor);
  const int uIsosurfaces = bind(GL_TEXTURE_BUFFER, G.Isosurfaces.GetTexture());
  const int uGradients = bind(GL_TEXTURE_BUFFER, G.Gradients.GetTexture());
  const int uRayState = units->Allocate(); // rebound each pass (ping-pong)
  const int uImage = units->Allocate();
  const int uResume = units->Allocate();
  allocated.push_back(uRayState);
  allocated.push_back(uImage);
  allocated.push_back(uResume);
  const TextureUnits tu = { uPlanes, uNeighbors, uFunctions, uState, uTable, uControlPoints,
    uSceneDepth, uEntry, uRayState, uImage, uIsosurfaces, uResume, uGradients };

  // ---- progressive refinement (thesis §3.3, step 4) -----------------------------------------
  // A frame whose scene differs from the last one's (camera, volume, its matrix and property,
  // this mapper's settings, the data, the tables, the viewport, the opaque scene) is a moving
  // frame: with InteractiveStepsPerRay, every ray walks at most that many cells and pauses (a
  // partial image). A still frame (the same scene) after a partial one goes on from the
  // paused rays to the complete image; after a complete one it reuses its image.
  std::ostringstream sceneKey;
  vtkVolumeProperty* property = vol->GetProperty();
  sceneKey << ren->GetActiveCamera() << ' ' << ren->GetActiveCamera()->GetMTime() << ' ' << vol
           << ' ' << vol->GetMTime() << ' ' << vol->GetMatrix()->GetMTime() << ' ' << property
           << ' ' << property->GetMTime() << ' ' << this->GetMTime() << ' ' << F.GeometryVersion
           << ' ' << F.Tables.GetVersion() << ' ' << F.StateVersion << ' ' << F.NearCutVersion
           << ' ' << W << 'x' << H << ' ' << this->LastFrameUsedSceneDepth;
  const bool still = sceneKey.str() == G.SceneKey && !this->LastFrameUsedSceneDepth;
  G.SceneKey = sceneKey.str();
  int stepBudget = 0; // steps per ray of a moving frame, 0: none
  if (!still && this->InteractiveStepsPerRay > 0)
  {
    stepBudget = this->InteractiveStepsPerRay;
  }
  if (!still && this->LODBudget > 0.0 && G.SecondsPerStep > 0.0 && G.RaysMeasured > 0.0)
  {
    // the frame-time budget as steps per ray, from the last measured rate
    const double n = 1e-3 * this->LODBudget / (G.SecondsPerStep * G.RaysMeasured);
    const int fromTime = int(std::max(1.0, std::min(n, 1e9)));
    stepBudget = stepBudget > 0 ? std::min(stepBudget, fromTime) : fromTime;
  }
  const bool budget = stepBudget > 0;
  this->LastStepBudget = stepBudget;
  WalkSettings ws = { this->MaximumEntriesPerRay, this->MaximumStepsPerRay,
    budget ? std::min(stepBudget, this->MaximumStepsPerRay) : (1 << 30), int(F.StartCell),
    float(this->EarlyTerminationOpacity), this->LastFrameUsedSceneDepth, F.Jump };
  int current = 0, peels = 0;
  if (still && G.Incomplete)
  {
    // ---- the paused rays go on (no budget), then the peels after them ------------------------
    this->LastFrameKind = FRAME_COMPLETED;
    peels = G.Peels;
    current = G.WalkPass(renWin, uniforms, tu, ws, G.Current, false, true);
    current = G.CastPeels(renWin, entry, uniforms, tu, ws, current, peels);
  }
  else if (still)
  {
    this->LastFrameKind = FRAME_REUSED; // the complete image of the same scene
    current = G.Current;
    peels = G.Peels;
  }
  else
  {
    this->LastFrameKind = budget ? FRAME_PARTIAL : FRAME_FULL;
    // ---- 1. clear the image, the rays' state and the resume target ----------------------------
    G.BindWalkTargets(ostate, GL_DRAW_FRAMEBUFFER, 0);
    const GLenum three[3] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2 };
    glDrawBuffers(3, three);
    const float clearImage[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    const float clearState[4] = { -3.0e38f, 0.0f, 0.0f, 0.0f };
    glClearBufferfv(GL_COLOR, 0, clearImage);
    glClearBufferfv(GL_COLOR, 1, clearState);
    glClearBufferfv(GL_COLOR, 2, clearImage);
    // ---- 2. peels: entry pass, walk pass ------------------------------------------------------
    current = G.CastPeels(renWin, entry, uniforms, tu, ws, 0, peels);
  }
  this->LastStartCell = vtkIdType(F.StartCell);
  this->LastPeels = peels;
  G.Current = current;
  G.Peels = peels;

  // ---- 3. statistics and capture ------------------------------------------------------------
  G.BindWalkTargets(ostate, GL_READ_FRAMEBUFFER, current);
  ostate->vtkglPixelStorei(GL_PACK_ALIGNMENT, 4);
  this->ReadBack(W, H);
  // a partial frame leaves paused rays (unless the counters saw none)
  G.Incomplete =
    this->LastFrameKind == FRAME_PARTIAL && (!this->ComputeStatistics || this->LastPausedRays > 0);
  this->LastFrameComplete = !G.Incomplete;

  // ---- 4. over the scene --------------------------------------------------------------------
  ostate->PopFramebufferBindings();
  ostate->vtkglViewport(lx, ly, w, h);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  renWin->GetShaderCache()->ReadyShaderProgram(G.Composite->Program);
  ostate->vtkglActiveTexture(GLenum(GL_TEXTURE0 + uImage));
  glBindTexture(GL_TEXTURE_2D, G.Image[current]);
  G.Composite->Program->SetUniformi("image", uImage);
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
  vtkOpenGLCheckErrorMacro("failed after ray casting the tetrahedra");
  this->LastDrawTime = std::chrono::duration<double>(Clock::now() - start).count();
  if ((this->LastFrameKind == FRAME_FULL || this->LastFrameKind == FRAME_PARTIAL) &&
    this->ComputeStatistics && this->LastSteps > 0.0 && this->LastRays > 0)
  {
    G.SecondsPerStep = this->LastDrawTime / this->LastSteps; // the rate LODBudget plans with
    G.RaysMeasured = double(this->LastRays);
  }
  vtkDebugMacro(<< "GL_RENDERER " << this->RendererString << ": " << peels << " peels, "
                << this->LastRays << " rays, " << this->LastSteps << " steps, "
                << this->LastTruncatedRays << " truncated, draw " << this->LastDrawTime << " s");
}

void gumOpenGLTetrahedralRayCastMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
