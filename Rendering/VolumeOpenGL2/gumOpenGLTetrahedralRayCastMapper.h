// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumOpenGLTetrahedralRayCastMapper
 * @brief OpenGL (3.2 core) implementation of gumTetrahedralRayCastMapper; VTK's object factory
 * returns it for gumTetrahedralRayCastMapper::New() once this module is loaded.
 *
 * Per data change it uploads the per-cell layout into buffer textures (planes RGBA32F x 4,
 * neighbours RGBA32I, functions RGBA32F, state R8UI) and the boundary faces into a vertex
 * buffer; per transfer-function change the table into a float 3D texture. A frame then, in
 * float targets of the viewport's size:
 *  1. clears the image (transparent black) and the rays' state;
 *  2. repeats: draw the boundary faces into the entry target (RGBA32F + depth, nearest entry
 *     behind each ray's last exit; an occlusion query counts the rays that enter again; none:
 *     stop), then walk every entering ray in a full-viewport pass that reads the image and the
 *     state and writes their next versions (two ping-pong pairs);
 *  3. reads the rays' state back for the statistics (ComputeStatistics) and the image for
 *     CaptureImage;
 *  4. blends the image over the renderer's viewport.
 */
#ifndef gumOpenGLTetrahedralRayCastMapper_h
#define gumOpenGLTetrahedralRayCastMapper_h

#include "gumRenderingVolumeOpenGL2Module.h"

#include "gumTetrahedralRayCastMapper.h"

#include <memory>

class vtkOpenGLRenderWindow;
class vtkShaderProgram;

class GUMRENDERINGVOLUMEOPENGL2_EXPORT gumOpenGLTetrahedralRayCastMapper
  : public gumTetrahedralRayCastMapper
{
public:
  static gumOpenGLTetrahedralRayCastMapper* New();
  vtkTypeMacro(gumOpenGLTetrahedralRayCastMapper, gumTetrahedralRayCastMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  gumOpenGLTetrahedralRayCastMapper();
  ~gumOpenGLTetrahedralRayCastMapper() override;

private:
  gumOpenGLTetrahedralRayCastMapper(const gumOpenGLTetrahedralRayCastMapper&) = delete;
  void operator=(const gumOpenGLTetrahedralRayCastMapper&) = delete;

  bool UploadChanges();
  vtkShaderProgram* ReadyPrograms(vtkOpenGLRenderWindow* renWin);
  void ReadBack(int W, int H);

  struct GLResources;
  std::unique_ptr<GLResources> GL;
};

#endif
