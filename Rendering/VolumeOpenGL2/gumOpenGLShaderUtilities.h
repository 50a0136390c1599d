// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumOpenGLShaderUtilities
 * @brief Shader-text, uniform and context helpers of gum's GL mappers (C++ only, private to
 * gum::RenderingVolumeOpenGL2; static functions, no GL context needed but by RendererString).
 *
 * Specialize() makes one compiled variant of a shader per scene kind: `#define NAME VALUE`
 * lines and shared GLSL text (e.g. the table lookups of gumPTTablesFS.glsl) inserted after the
 * text's first line (VTK's `//VTK::System::Dec`, which becomes the `#version` line), so that a
 * software rasteriser never pays for a branch on a uniform that a scene does not use.
 */
#ifndef gumOpenGLShaderUtilities_h
#define gumOpenGLShaderUtilities_h

#include <initializer_list>
#include <string>
#include <utility>

class gumOpenGLShaderUtilities
{
public:
  /// `source` with the `defines` and then `shared` inserted after its first line.
  static std::string Specialize(const char* source,
    std::initializer_list<std::pair<const char*, int>> defines, const char* shared);

  /// A row-major double 4x4 matrix (VTK's) as the column-major float one GLSL expects.
  static void TransposeToFloat(const double m[16], float out[16]);

  /// The normals' matrix of a row-major double 4x4 affine matrix (VTK's): the inverse transpose
  /// of its linear 3x3 part, column-major as GLSL's mat3 expects; zeros when that part is
  /// singular.
  static void NormalMatrix(const double m[16], float out[9]);

  /// GL_RENDERER and GL_VERSION of the current context, "RENDERER (OpenGL VERSION)" (needs a
  /// current context).
  static std::string RendererString();
};

#endif
