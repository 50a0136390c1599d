// SPDX-License-Identifier: BSD-3-Clause
#include "gumOpenGLShaderUtilities.h"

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
