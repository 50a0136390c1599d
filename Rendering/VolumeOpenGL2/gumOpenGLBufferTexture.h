// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumOpenGLBufferTexture
 * @brief A GL buffer viewed as a 1D array of texels of one format (a buffer texture, TBO):
 * how gum's GL mappers hand per-cell and per-point arrays to their shaders (C++ only, private
 * to gum::RenderingVolumeOpenGL2; needs a current context for every call).
 *
 * Upload() creates the buffer and texture on first use and replaces their contents (at least
 * one texel, so that an empty array still gives a complete texture); Release() deletes both.
 * The object does not release itself: its owner calls Release() with the context current.
 */
#ifndef gumOpenGLBufferTexture_h
#define gumOpenGLBufferTexture_h

#include <vtk_glew.h>

#include <cstddef>

class gumOpenGLBufferTexture
{
public:
  /// Replaces the contents with `bytes` bytes of `data`, read as texels of `format`
  /// (e.g. GL_RGBA32F, GL_RGBA32I, GL_R32I).
  void Upload(const void* data, std::size_t bytes, GLenum format);
  /// Deletes the buffer and the texture (no-op when there are none).
  void Release();

  /// The texture to bind to GL_TEXTURE_BUFFER (0 before the first Upload).
  GLuint GetTexture() const { return this->Texture; }
  /// Bytes of the buffer's store (0 when there is none).
  std::size_t GetBytes() const { return this->Bytes; }

private:
  std::size_t Bytes = 0;
  GLuint Buffer = 0;
  GLuint Texture = 0;
};

#endif
