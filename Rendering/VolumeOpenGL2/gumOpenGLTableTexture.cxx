// SPDX-License-Identifier: BSD-3-Clause
#include "gumOpenGLTableTexture.h"

#include "gum/PreIntegrationTable.h"

#include <algorithm>

void gumOpenGLTableTexture::Upload(const gum::PreIntegrationTable& table)
{
  if (!this->Texture)
  {
    glGenTextures(1, &this->Texture);
  }
  glBindTexture(GL_TEXTURE_3D, this->Texture);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  const int n = std::max(1, table.ScalarResolution());
  const int nl = std::max(1, table.LengthResolution());
  const float zero[4] = { 0, 0, 0, 0 };
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA32F, table.IsEmpty() ? 1 : n, table.IsEmpty() ? 1 : n,
    table.IsEmpty() ? 1 : nl, 0, GL_RGBA, GL_FLOAT,
    table.IsEmpty() ? zero : table.GetData().data());
  glBindTexture(GL_TEXTURE_3D, 0);
  this->ScalarResolution = table.ScalarResolution();
  this->LengthResolution = table.LengthResolution();
  this->Bytes = table.IsEmpty() ? 16 : std::size_t(n) * std::size_t(n) * std::size_t(nl) * 16;
}

bool gumOpenGLTableTexture::CanUploadRegion(const gum::PreIntegrationTable& table) const
{
  return this->Texture && this->ScalarResolution == table.ScalarResolution() &&
    this->LengthResolution == table.LengthResolution();
}

void gumOpenGLTableTexture::UploadRegion(const gum::PreIntegrationTable& table, int low, int high)
{
  const int n = table.ScalarResolution();
  const int nl = table.LengthResolution();
  low = std::max(low, 0);
  high = std::min(high, n - 1);
  glBindTexture(GL_TEXTURE_3D, this->Texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, n);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, n);
  // box (x: fronts [x0, x1], y: backs [y0, y1], all lengths)
  const auto box = [&](int x0, int x1, int y0, int y1) {
    if (x1 < x0 || y1 < y0)
    {
      return;
    }
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, x0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, y0);
    glTexSubImage3D(GL_TEXTURE_3D, 0, x0, y0, 0, x1 - x0 + 1, y1 - y0 + 1, nl, GL_RGBA, GL_FLOAT,
      table.GetData().data());
  };
  box(0, high, low, n - 1);
  box(low, n - 1, 0, high);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  glBindTexture(GL_TEXTURE_3D, 0);
}

void gumOpenGLTableTexture::Release()
{
  if (this->Texture)
  {
    glDeleteTextures(1, &this->Texture);
  }
  this->Texture = 0;
  this->Bytes = 0;
  this->ScalarResolution = this->LengthResolution = 0;
}
