// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ReferenceRenderer.h
 * @brief Ground-truth volume rendering of a tetrahedral mesh: one ray per pixel, walked cell by
 * cell and integrated exactly segment by segment (thesis §2.4, §2.5.1, §3.3).
 *
 * For every pixel of a gum::Camera the renderer casts the ray through the pixel centre
 * (gum::Camera::Ray), lets gum::RayWalker list the cells it passes through front to back, and
 * evaluates the linear scalar function of each cell (TetMesh::BuildLinearFunctions) at the
 * segment's ends: s_f at entry, s_b at exit. A gum::SegmentShader turns (s_f, s_b, l) into an
 * associated colour and opacity (thesis Eq. 3.1: exact integration for the reference, or any
 * table-based approximation), and the segments are composited front to back with
 * SegmentRGBA::Under (thesis §3.3, step 3). Since the scalar is linear on each segment, the image
 * is exact up to the shader's own accuracy: this is the image every gum renderer is measured
 * against.
 *
 * Conventions:
 *  - output: float RGBA, associated (premultiplied) colour, width * height * 4 values, row 0 at
 *    the bottom (VTK's image order), over a transparent black background (0, 0, 0, 0);
 *  - perspective rays start at the camera position, orthographic rays on the plane through the
 *    camera position orthogonal to the view direction (t = 0); there are no near or far
 *    clipping planes other than ReferenceRenderOptions::tMin / tMax;
 *  - segment lengths are world-space lengths (rays have unit directions);
 *  - s at a segment end is g_t . x + ghat_t, clamped to the cell's vertex values (rounding can
 *    put x a hair outside the cell; a linear function inside a tet never leaves that range);
 *  - compositing stops only when the opacity is exactly 1 (then nothing else can change).
 *
 * Rendering is parallel over rows (dynamic scheduling on gum::NumberOfThreads() threads); the
 * progress visitor is called from the calling thread only and can abort the render.
 *
 * @sa gum::RayWalker, gum::SegmentShader, gum::ImageMetrics
 */
#ifndef gum_ReferenceRenderer_h
#define gum_ReferenceRenderer_h

#include "gum/Camera.h"
#include "gum/RayWalker.h"
#include "gum/Segment.h"
#include "gum/Status.h"
#include "gum/TetMesh.h"

#include <cstdint>
#include <limits>
#include <vector>

namespace gum
{

struct ReferenceRenderOptions
{
  /// Ray parameter (world length from the eye or camera plane) where integration starts.
  double tMin = 0.0;
  /// Ray parameter where integration ends.
  double tMax = std::numeric_limits<double>::infinity();
  /// Also record, for every pixel, the cells its ray meets front to back (ReferenceImage::cells).
  bool recordCells = false;
  /**
   * Where in its pixel a ray passes, in pixels from the pixel's lower-left corner: (0.5, 0.5)
   * is the centre (gum::Camera::Ray, the default); (0, 0) the lower-left corner, where VTK's
   * vtkUnstructuredGridVolumeRayCastMapper casts its rays (use it to compare with that class).
   */
  double pixelOffset[2] = { 0.5, 0.5 };
};

/**
 * The ray through the point (x, y) of the camera's image plane, in pixels from its lower-left
 * corner (pixel (i, j) covers [i, i + 1] x [j, j + 1]): gum::Camera::Ray generalised to any
 * position; Camera::Ray(i, j) is PixelRay(i + 0.5, j + 0.5).
 */
void PixelRay(const Camera& camera, double x, double y, glm::dvec3& origin, glm::dvec3& direction);

/**
 * Error unless the camera can cast rays (positive size, position != focal point, view up not
 * parallel to the view direction, view angle in (0, 180) or parallel scale > 0) and the pixel
 * offset is finite: the check of both reference renderers.
 */
Status ValidateRenderCamera(const Camera& camera, const double pixelOffset[2]);

/// The largest image ReferenceRenderer::Render makes: 2^28 pixels (16384 x 16384), 4 GiB of
/// float RGBA. Larger sizes are an Error before anything is allocated (issue 14: 30000^2 pixels
/// aborted in the allocation).
constexpr std::int64_t MaximumReferencePixels = std::int64_t(1) << 28;

/// Error when width * height exceeds MaximumReferencePixels (the message names both).
Status CheckReferenceImageSize(int width, int height);

struct RenderStatistics
{
  std::int64_t rays = 0;     ///< rays cast (pixels)
  std::int64_t hitRays = 0;  ///< rays that met at least one cell
  std::int64_t segments = 0; ///< positive-length segments shaded
  WalkStatistics walk;       ///< summed walker counters
};

/// The result of ReferenceRenderer::Render.
struct ReferenceImage
{
  int width = 0;
  int height = 0;
  /// width * height * 4 floats: premultiplied RGBA, pixel (i, j) at 4 * (i + width * j).
  std::vector<float> rgba;
  /// With recordCells: cells of pixel p are cells[cellOffsets[p] .. cellOffsets[p + 1]).
  std::vector<std::int64_t> cellOffsets;
  std::vector<Index> cells;
  RenderStatistics statistics;
};

class ReferenceRenderer
{
public:
  /**
   * @param mesh tetrahedra to render (outlives the renderer; its tables are used if built, never
   * modified)
   * @param scalars one value per point (outlives the renderer)
   */
  ReferenceRenderer(const TetMesh& mesh, const ScalarView& scalars);
  ReferenceRenderer(const ReferenceRenderer&) = delete;
  ReferenceRenderer& operator=(const ReferenceRenderer&) = delete;

  /**
   * Builds the walker (adjacency if missing, BVH) and the per-cell linear functions. Errors:
   * bad point ids, a scalar array of the wrong length, a non-finite coordinate or scalar (named).
   * Warnings from the walker (inverted, flat cells, non-manifold faces) are passed on.
   */
  Status Prepare(ProgressVisitor* progress = nullptr);

  /**
   * Renders the camera's view (camera.width x camera.height pixels). Returns Aborted (and an
   * empty image) when the visitor stops it, an Error for an invalid camera or a missing
   * Prepare, a Warning when some walks were stuck or truncated (counted in the statistics).
   */
  Status Render(const Camera& camera, const SegmentShader& shader, ReferenceImage& image,
    const ReferenceRenderOptions& options = {}, ProgressVisitor* progress = nullptr) const;

  /**
   * Integrates one ray: origin + t direction (direction of any nonzero length; lengths passed to
   * the shader are world lengths), t in [tMin, tMax]. Optionally returns its segments.
   */
  SegmentRGBA IntegrateRay(const glm::dvec3& origin, const glm::dvec3& direction, double tMin,
    double tMax, const SegmentShader& shader, std::vector<RaySegment>* segments = nullptr,
    WalkStatistics* statistics = nullptr) const;

  /**
   * The front-to-back cell sequence of pixel (i, j) of `camera` (the visibility-sorting oracle):
   * the segments of its ray (through options.pixelOffset) for t in [options.tMin, options.tMax].
   */
  void PixelSegments(const Camera& camera, int i, int j, std::vector<RaySegment>& segments,
    const ReferenceRenderOptions& options = {}) const;

  /**
   * Cells that rays walk through but never integrate: the imaginary cells of a convexified mesh
   * (gum::Convexify), which fill the gaps of the convex hull and carry no material. One flag per
   * cell (nonzero: skipped), outliving the renderer; nullptr (default): every cell integrated.
   * The walk, and so PixelSegments, still lists them.
   */
  void SetSkippedCells(const std::uint8_t* flags) { this->Skipped = flags; }

  /**
   * The scalar of cell `cell` at point x (its linear function, clamped to its vertex values).
   * Where g . x + ghat overflows (vertex scalars near 1e308 on small cells) it is evaluated from
   * the barycentric coordinates of x instead, so any finite scalars give a finite value.
   */
  double ScalarAt(Index cell, const glm::dvec3& x) const;

  const RayWalker& Walker() const { return this->Walk; }
  bool IsPrepared() const { return this->Prepared; }

private:
  double BarycentricScalar(Index cell, const glm::dvec3& x) const;

  const TetMesh& Mesh;
  ScalarView Scalars;
  TetMesh Functions; ///< views of the mesh + its linear functions
  RayWalker Walk;
  const std::uint8_t* Skipped = nullptr;
  bool Prepared = false;
};

} // namespace gum

#endif
