// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumOpenGLPreIntegratedVolumeMapper
 * @brief OpenGL (3.2 core) implementation of gumPreIntegratedVolumeMapper; VTK's object factory
 * returns it for gumPreIntegratedVolumeMapper::New() once this module is loaded.
 *
 * Per data change it uploads the volume into an R32F 3D texture (TextureMode FULL; refused with
 * an error beyond GL_MAX_3D_TEXTURE_SIZE or MaximumTextureSize), or, TextureMode ADAPTIVE, per
 * build the adaptive texture's RGBA32F index and R32F packed textures (GL_LINEAR: the shader's
 * filtered lookup; the eight-fetch lookup uses texelFetch); per change of the blocks'
 * visibility an R8UI 3D texture of the block grid; per transfer-function change the control
 * points (EXACT, a buffer texture for gumLinearPieceIntegralFS.glsl) or the 2D table
 * (FAST_2D, gumOpenGLTableTexture). A frame then, in float targets of the viewport's size:
 *  1. copies the scene's depth where the renderer has opaque geometry;
 *  2. draws the back faces of the volume's bounding box; every fragment casts its pixel's ray
 *     (gumPreIntegratedVolumeFS.glsl) and writes the premultiplied colour and the ray's counters;
 *  3. reads the counters back (ComputeStatistics) and the image (CaptureImage);
 *  4. blends the image over the renderer's viewport.
 */
#ifndef gumOpenGLPreIntegratedVolumeMapper_h
#define gumOpenGLPreIntegratedVolumeMapper_h

#include "gumRenderingVolumeOpenGL2Module.h"

#include "gumPreIntegratedVolumeMapper.h"

#include <memory>

class GUMRENDERINGVOLUMEOPENGL2_EXPORT gumOpenGLPreIntegratedVolumeMapper
  : public gumPreIntegratedVolumeMapper
{
public:
  static gumOpenGLPreIntegratedVolumeMapper* New();
  vtkTypeMacro(gumOpenGLPreIntegratedVolumeMapper, gumPreIntegratedVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  gumOpenGLPreIntegratedVolumeMapper();
  ~gumOpenGLPreIntegratedVolumeMapper() override;

private:
  gumOpenGLPreIntegratedVolumeMapper(const gumOpenGLPreIntegratedVolumeMapper&) = delete;
  void operator=(const gumOpenGLPreIntegratedVolumeMapper&) = delete;

  bool UploadChanges();
  void ReadBack(int W, int H);
  /// UploadChanges found FULL's texture refused by the GPU and set DeviceTextureBytesLimit
  bool RetryAfterRefusedUpload = false;

  struct GLResources;
  std::unique_ptr<GLResources> GL;
};

#endif
