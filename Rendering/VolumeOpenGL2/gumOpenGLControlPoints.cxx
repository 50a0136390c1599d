// SPDX-License-Identifier: BSD-3-Clause
#include "gumOpenGLControlPoints.h"

#include "gum/SegmentIntegrator.h"
#include "gum/TransferFunction.h"

#include <algorithm>
#include <sstream>
#include <vector>

bool gumOpenGLControlPoints::Upload(const gum::TransferFunction& tf, std::string& error)
{
  this->Count = 0;
  const std::vector<gum::linear::ControlPoint<float>> points = gum::MakeControlPoints<float>(tf);
  if (points.empty())
  {
    return true;
  }
  GLint maxTexels = 65536;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
  const std::size_t bound = std::size_t(std::max<GLint>(maxTexels, 3)) / 3;
  if (points.size() > bound)
  {
    std::ostringstream m;
    m << "the transfer function has " << points.size() << " control points, more than the " << bound
      << " a buffer texture holds here";
    error = m.str();
    return false;
  }
  std::vector<float> texels(12 * points.size(), 0.0f);
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    const gum::linear::ControlPoint<float>& c = points[k];
    float* t = texels.data() + 12 * k;
    t[0] = c.scalar;
    t[1] = c.tauBelow;
    t[2] = c.tauAbove;
    for (int i = 0; i < 3; ++i)
    {
      t[4 + i] = c.colorBelow[i];
      t[8 + i] = c.colorAbove[i];
    }
  }
  this->Texture.Upload(texels.data(), texels.size() * sizeof(float), GL_RGBA32F);
  this->Count = int(points.size());
  this->Associated = tf.GetColorKind() == gum::ColorKind::Associated;
  return true;
}

void gumOpenGLControlPoints::Release()
{
  this->Texture.Release();
  this->Count = 0;
}
