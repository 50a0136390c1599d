// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumOpenGLRenderTarget
 * @brief A framebuffer with an RGBA32F colour texture and an optional depth attachment, or with
 * a depth texture only (a copy of the scene's depth buffer): the off-screen images of gum's GL
 * mappers. C++ only, private to gum::RenderingVolumeOpenGL2; needs a current context for every
 * call.
 *
 * EnsureColor() (re)creates a colour target of a size (with a DEPTH_COMPONENT32F renderbuffer
 * when asked); CopyDepth() blits the depth (and stencil) of a framebuffer into a depth texture
 * of the matching format (QueryDepthFormat), scaled to the target's size. The object does not
 * release itself: its owner calls Release() with the context current.
 */
#ifndef gumOpenGLRenderTarget_h
#define gumOpenGLRenderTarget_h

#include <vtk_glew.h>

#include <cstddef>

class vtkOpenGLState;
class vtkProp;
class vtkFloatArray;
class vtkRenderer;

class gumOpenGLRenderTarget
{
public:
  /// A w x h 2D texture with clamped edges and `filter` for both minification and
  /// magnification, without data.
  static GLuint MakeTexture2D(
    GLenum internal, int w, int h, GLenum format, GLenum type, GLenum filter);

  /// The format of the depth buffer of the framebuffer bound to GL_READ_FRAMEBUFFER
  /// (`readFramebuffer` is its name; 0 the default framebuffer), to create one that a blit can
  /// copy into; false when it has no depth buffer.
  static bool QueryDepthFormat(
    GLint readFramebuffer, GLenum& internal, GLenum& format, GLenum& type, GLenum& attachment);

  /// Whether `ren` has visible opaque 3D geometry besides volumes and `self`: only then does its
  /// depth buffer hold anything a volume could be clipped by (a depth copy is worth it).
  static bool HasOpaqueGeometry(vtkRenderer* ren, vtkProp* self);

  /// The float RGBA image (w x h, row 0 at the bottom) of colour attachment 0 of the bound read
  /// framebuffer into `image` (made on first use, named "gumRGBA"), and its size into `size`:
  /// the mappers' CaptureImage.
  static void ReadFloatImage(
    vtkOpenGLState* state, int w, int h, vtkFloatArray*& image, int size[2]);

  /// (Re)creates a colour target of w x h (RGBA32F, linear filtering); with `depth` also a
  /// DEPTH_COMPONENT32F renderbuffer. Nothing happens when the size is already w x h.
  void EnsureColor(int w, int h, bool depth);

  /// Copies the depth of the viewport (x, y, w, h) of framebuffer `source` into this target's
  /// depth texture of W x H (created or recreated to match). Leaves this target bound to
  /// GL_DRAW_FRAMEBUFFER and `source` to GL_READ_FRAMEBUFFER; false when the source has no depth
  /// buffer or the blit failed.
  bool CopyDepth(vtkOpenGLState* state, GLint source, int x, int y, int w, int h, int W, int H);

  /// Deletes the framebuffer and its attachments (no-op when there are none).
  void Release();

  GLuint GetFramebuffer() const { return this->Framebuffer; }
  GLuint GetColor() const { return this->Color; }
  /// The depth texture (CopyDepth) or renderbuffer (EnsureColor with depth).
  GLuint GetDepth() const { return this->Depth; }
  /// Bytes of the attachments (RGBA32F colour, 32-bit depth; 0 when there are none).
  std::size_t GetBytes() const
  {
    return (this->Color ? 16u : 0u) * std::size_t(this->Width) * std::size_t(this->Height) +
      (this->Depth ? 4u : 0u) * std::size_t(this->Width) * std::size_t(this->Height);
  }

private:
  GLuint Framebuffer = 0;
  GLuint Color = 0;
  GLuint Depth = 0;
  bool DepthIsTexture = false;
  int Width = 0;
  int Height = 0;
  GLenum DepthFormat = 0;
};

#endif
