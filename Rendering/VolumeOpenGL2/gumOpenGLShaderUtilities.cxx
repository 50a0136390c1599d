// SPDX-License-Identifier: BSD-3-Clause
#include "gumOpenGLShaderUtilities.h"

#include <vtk_glew.h>

std::string gumOpenGLShaderUtilities::Specialize(const char* source,
  std::initializer_list<std::pair<const char*, int>> defines, const char* shared)
{
  const std::string text(source);
  const std::size_t eol = text.find('\n');
  std::string out = text.substr(0, eol == std::string::npos ? text.size() : eol + 1);
  for (const auto& d : defines)
  {
    out += "#define " + std::string(d.first) + " " + std::to_string(d.second) + "\n";
  }
  out += shared;
  if (eol != std::string::npos)
  {
    out += text.substr(eol + 1);
  }
  return out;
}

void gumOpenGLShaderUtilities::TransposeToFloat(const double m[16], float out[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[4 * c + r] = float(m[4 * r + c]);
    }
  }
}

void gumOpenGLShaderUtilities::NormalMatrix(const double m[16], float out[9])
{
  double lin[9], inv[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      lin[3 * r + c] = m[4 * r + c];
    }
  }
  const double d = lin[0] * (lin[4] * lin[8] - lin[5] * lin[7]) -
    lin[1] * (lin[3] * lin[8] - lin[5] * lin[6]) + lin[2] * (lin[3] * lin[7] - lin[4] * lin[6]);
  const double id = d != 0.0 ? 1.0 / d : 0.0;
  inv[0] = (lin[4] * lin[8] - lin[5] * lin[7]) * id; // inverse, row-major
  inv[1] = (lin[2] * lin[7] - lin[1] * lin[8]) * id;
  inv[2] = (lin[1] * lin[5] - lin[2] * lin[4]) * id;
  inv[3] = (lin[5] * lin[6] - lin[3] * lin[8]) * id;
  inv[4] = (lin[0] * lin[8] - lin[2] * lin[6]) * id;
  inv[5] = (lin[2] * lin[3] - lin[0] * lin[5]) * id;
  inv[6] = (lin[3] * lin[7] - lin[4] * lin[6]) * id;
  inv[7] = (lin[1] * lin[6] - lin[0] * lin[7]) * id;
  inv[8] = (lin[0] * lin[4] - lin[1] * lin[3]) * id;
  // (M^-1)^T as column-major = M^-1 row-major read as columns
  for (int k = 0; k < 9; ++k)
  {
    out[k] = float(inv[k]);
  }
}

std::string gumOpenGLShaderUtilities::RendererString()
{
  const GLubyte* r = glGetString(GL_RENDERER);
  const GLubyte* v = glGetString(GL_VERSION);
  return std::string(r ? reinterpret_cast<const char*>(r) : "unknown") + " (OpenGL " +
    (v ? reinterpret_cast<const char*>(v) : "?") + ")";
}
