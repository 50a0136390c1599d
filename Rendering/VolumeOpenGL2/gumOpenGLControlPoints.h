// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumOpenGLControlPoints
 * @brief A transfer function's control points in a buffer texture, for the per-fragment
 * integration across them (shaders/gumLinearPieceIntegralFS.glsl, thesis §3.2, Eq. 3.1): the
 * one upload the mappers that integrate segments exactly share (C++ only, private to
 * gum::RenderingVolumeOpenGL2; needs a current context).
 *
 * Upload() converts the function's breakpoints (gum::MakeControlPoints, float) into 3 RGBA32F
 * texels per point, ascending in s: (s, tau below, tau above, 0), (colour below, 0), (colour
 * above, 0). More points than a buffer texture holds (GL_MAX_TEXTURE_BUFFER_SIZE / 3; at least
 * 21845 by the GL 3.1 minimum) give an error and GetCount() 0: the caller falls back to its
 * table. Release() deletes the texture (the owner calls it with the context current).
 */
#ifndef gumOpenGLControlPoints_h
#define gumOpenGLControlPoints_h

#include "gumOpenGLBufferTexture.h"

#include <string>

namespace gum
{
class TransferFunction;
}

class gumOpenGLControlPoints
{
public:
  /// Replaces the points with those of `tf`; false with `error` when they do not fit (count 0).
  /// A function without points gives count 0 and true.
  bool Upload(const gum::TransferFunction& tf, std::string& error);
  void Release();

  GLuint GetTexture() const { return this->Texture.GetTexture(); }
  /// The points uploaded (the shader's numberOfControlPoints); 0: none.
  int GetCount() const { return this->Count; }
  /// The colours are associated (opacity-weighted): the shader's GUM_ASSOCIATED.
  bool IsAssociated() const { return this->Associated; }
  /// Bytes of the buffer texture.
  std::size_t GetBytes() const { return this->Texture.GetBytes(); }

private:
  gumOpenGLBufferTexture Texture;
  int Count = 0;
  bool Associated = false;
};

#endif
