// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumOpenGLPreIntegratedProjectedTetrahedraMapper
 * @brief OpenGL (3.2 core) implementation of gumPreIntegratedProjectedTetrahedraMapper; VTK's
 * object factory returns it for gumPreIntegratedProjectedTetrahedraMapper::New() once this
 * module is loaded.
 *
 * Per data change it uploads the per-cell data (points with scalars, face triangles, face
 * planes, linear functions) into buffer textures; per transfer-function change the tables into
 * float 3D textures; per new order the order (one int per drawn cell). A frame then:
 *  1. copies the scene's depth (opaque geometry) into a depth texture;
 *  2. draws the sorted cells' front faces into an RGBA32F framebuffer cleared to transparent
 *     black, blending premultiplied colour back to front (GL_ONE, GL_ONE_MINUS_SRC_ALPHA =
 *     Eq. 2.6); each fragment integrates its own ray segment exactly (EXACT, FAST_2D) or
 *     interpolates the thick-vertex values (THESIS_PT);
 *  3. composites each cyclic cluster with Eq. 4.1 (attenuate the image by every cell of the
 *     cluster with GL_ZERO, GL_ONE_MINUS_SRC_ALPHA; then add, for each cell, its image
 *     attenuated by the cluster's cells in front of it, found with a depth test, through a
 *     second float buffer with GL_ONE, GL_ONE);
 *  4. blends the float image over the renderer's viewport.
 * The GL_RENDERER string is kept (GetRendererString) and printed with the timings when Debug
 * is on.
 */
#ifndef gumOpenGLPreIntegratedProjectedTetrahedraMapper_h
#define gumOpenGLPreIntegratedProjectedTetrahedraMapper_h

#include "gumRenderingVolumeOpenGL2Module.h"

#include "gumPreIntegratedProjectedTetrahedraMapper.h"

#include <memory>

class GUMRENDERINGVOLUMEOPENGL2_EXPORT gumOpenGLPreIntegratedProjectedTetrahedraMapper
  : public gumPreIntegratedProjectedTetrahedraMapper
{
public:
  static gumOpenGLPreIntegratedProjectedTetrahedraMapper* New();
  vtkTypeMacro(
    gumOpenGLPreIntegratedProjectedTetrahedraMapper, gumPreIntegratedProjectedTetrahedraMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  ///@{
  /// Largest cyclic cluster composited with Eq. 4.1 (O(n^2) draws); larger ones are drawn in
  /// the sort's order with a warning. Default 64.
  vtkSetClampMacro(MaximumClusterSize, int, 2, 4096);
  vtkGetMacro(MaximumClusterSize, int);
  ///@}

  /// Whether the last frame clipped the volume by the scene's depth: only where the renderer
  /// holds visible opaque 3D props besides volumes (otherwise the fragments skip that work).
  vtkGetMacro(LastFrameUsedSceneDepth, bool);

  /// Whether the last table upload sent only the entries of a local update (two boxes of the
  /// 3D texture) rather than the whole table.
  vtkGetMacro(LastTableUploadWasPartial, bool);

protected:
  gumOpenGLPreIntegratedProjectedTetrahedraMapper();
  ~gumOpenGLPreIntegratedProjectedTetrahedraMapper() override;

  int MaximumClusterSize = 64;
  bool LastFrameUsedSceneDepth = false;
  bool LastTableUploadWasPartial = false;

private:
  gumOpenGLPreIntegratedProjectedTetrahedraMapper(
    const gumOpenGLPreIntegratedProjectedTetrahedraMapper&) = delete;
  void operator=(const gumOpenGLPreIntegratedProjectedTetrahedraMapper&) = delete;

  struct GLResources; ///< what lives on the GPU between frames
  struct Pass;        ///< one frame of Render, step by step
  std::unique_ptr<GLResources> GL;
  /// The device categories of GetMemoryInBytes from what GL holds.
  void CountDeviceMemory();
};

#endif
