// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class gumOpenGLTableTexture
 * @brief A pre-integration table (gum::PreIntegrationTable) as an RGBA32F 3D texture with
 * linear filtering and clamped edges: x the front scalar node, y the back scalar node, z the
 * length slice (one slice for 2D tables). C++ only, private to gum::RenderingVolumeOpenGL2;
 * needs a current context for every call.
 *
 * Upload() sends the whole table (a 1 x 1 x 1 transparent texel for an empty one).
 * UploadRegion() sends only the entries a local table update rewrote (thesis §2.5.2; see
 * gumTransferFunctionTableCache::Result): the boxes front <= high, back >= low and
 * front >= low, back <= high, every length; CanUploadRegion() says whether the texture holds a
 * table of the same resolution to patch. The object does not release itself: its owner calls
 * Release() with the context current.
 */
#ifndef gumOpenGLTableTexture_h
#define gumOpenGLTableTexture_h

#include <vtk_glew.h>

#include <cstddef>

namespace gum
{
class PreIntegrationTable;
}

class gumOpenGLTableTexture
{
public:
  /// The whole table.
  void Upload(const gum::PreIntegrationTable& table);
  /// Whether the texture holds a table of `table`'s scalar and length resolution.
  bool CanUploadRegion(const gum::PreIntegrationTable& table) const;
  /// The entries with a front or back node in [low, high] (node indices, clamped).
  void UploadRegion(const gum::PreIntegrationTable& table, int low, int high);
  /// Deletes the texture (no-op when there is none).
  void Release();

  /// The texture to bind to GL_TEXTURE_3D (0 before the first Upload).
  GLuint GetTexture() const { return this->Texture; }
  /// Bytes of the texture (RGBA32F texels; 0 when there is none).
  std::size_t GetBytes() const { return this->Bytes; }

private:
  std::size_t Bytes = 0;
  GLuint Texture = 0;
  int ScalarResolution = 0; ///< of the last whole upload
  int LengthResolution = 0;
};

#endif
