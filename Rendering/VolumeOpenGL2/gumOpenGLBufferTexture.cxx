// SPDX-License-Identifier: BSD-3-Clause
#include "gumOpenGLBufferTexture.h"

#include <algorithm>

void gumOpenGLBufferTexture::Upload(const void* data, std::size_t bytes, GLenum format)
{
  if (!this->Buffer)
  {
    glGenBuffers(1, &this->Buffer);
    glGenTextures(1, &this->Texture);
  }
  glBindBuffer(GL_TEXTURE_BUFFER, this->Buffer);
  // at least one texel so that the texture is complete
  this->Bytes = std::max<std::size_t>(bytes, 16);
  glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(this->Bytes), nullptr, GL_STATIC_DRAW);
  if (bytes)
  {
    glBufferSubData(GL_TEXTURE_BUFFER, 0, GLsizeiptr(bytes), data);
  }
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  glBindTexture(GL_TEXTURE_BUFFER, this->Texture);
  glTexBuffer(GL_TEXTURE_BUFFER, format, this->Buffer);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
}

void gumOpenGLBufferTexture::Release()
{
  if (this->Buffer)
  {
    glDeleteTextures(1, &this->Texture);
    glDeleteBuffers(1, &this->Buffer);
  }
  this->Buffer = this->Texture = 0;
  this->Bytes = 0;
}
