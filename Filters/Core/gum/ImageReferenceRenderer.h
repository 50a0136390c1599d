// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ImageReferenceRenderer.h
 * @brief Ground-truth volume rendering of a uniform grid (image data): one ray per pixel, cut at
 * every voxel-cell face, the trilinear field integrated to convergence inside each cell (thesis
 * §2.4 and §5.1: the image every image-data mapper of gum is measured against).
 *
 * The field is the trilinear interpolation of the point scalars over each voxel cell (the cell
 * between 8 neighbouring points; VTK's vtkImageData cells), so it is continuous and a voxel
 * cell's box is the only place where it is one polynomial. Along a ray the field inside one cell
 * is a cubic in the ray parameter (a product of three linear factors per corner). For every
 * pixel of a gum::Camera the renderer
 *  1. casts the ray through the pixel (gum::PixelRay, exactly as the tetrahedral
 *     gum::ReferenceRenderer: rays through pixel centres by default), clips it to the grid's
 *     bounding box (point to point: origin to origin + (dimensions - 1) spacing) and to
 *     [tMin, tMax];
 *  2. cuts it at every voxel-cell face it crosses (a merge of the three axes' face crossings,
 *     3D DDA; each cell is identified at the middle of its interval, so rays along a face or
 *     through edges and corners are well defined: the field is continuous there);
 *  3. inside each cell forms the cubic s(w), w in [0, 1] over the cell segment, cuts it at the
 *     extrema of the cubic (so s is monotone on every part) and at each crossing of a transfer
 *     function breakpoint (bisection on the monotone part to the last bit), so that extinction
 *     and colour are polynomials in w on every piece;
 *  4. integrates each piece: the optical depth exactly (the antiderivative of the quartic
 *     tau(s(w)), re-expanded about the piece's start so that narrow pieces keep their
 *     precision), the colour int c~ exp(-u) by adaptive Gauss-Kronrod 7/15 on panels of optical
 *     depth <= panelDepth, bisected until |K15 - G7| (times the transmittance in front) is below
 *     relativeTolerance |K15| + absoluteTolerance;
 *  5. composites the pieces front to back by optical depth (C += e^-depth C_piece,
 *     alpha = 1 - e^-depth at the end), stopping once the depth exceeds truncationDepth;
 *  6. flat isosurfaces (options.isosurfaces, the semantics of the tet mapper's flat isosurfaces
 *     and of gum::PreIntegrationMethod::Isosurfaces) are found as crossings like the
 *     breakpoints and composited at their exact position, in order with the volume; with
 *     options.lighting enabled each crossing is lit (gum::ShadeIsosurface, thesis §5.1) with
 *     the exact gradient of the cell's trilinear field at the crossing.
 * Where the cubic is linear within rounding (for instance a ray parallel to an axis, or a field
 * linear in space) the segment goes to gum::IntegrateSegment (the tet reference's exact linear
 * integrator, linearShortcut; off, the cubic path is used everywhere).
 *
 * Residual: every accepted panel adds |K15 - G7| times the transmittance in front of it, the
 * linear segments their IntegrateSegment error estimate, and a truncated ray the bound of what
 * lies behind (max colour e^-depth; associated colour: max emission * remaining length *
 * e^-depth). This sum is an upper estimate of the pixel's colour error (K15 is far more accurate
 * than G7): ImageReferenceImage::residual per pixel, ImageRenderStatistics::maxResidual.
 *
 * Conventions as the tet reference (gum::ReferenceRenderer): float RGBA with associated colour,
 * width * height * 4 values, row 0 at the bottom, over transparent black; t is the world length
 * from the eye (perspective) or the camera plane (parallel); no clipping planes but tMin / tMax.
 * The transfer function's extinction is per unit of world length (the opacity conventions are
 * the wrappers' business: gumTransferFunctionAdapter).
 *
 * Defined behaviour for awkward input:
 *  - a grid with fewer than 2 points along some axis has no voxel cell (no volume): a Warning
 *    and a transparent image (a 2D image is not a volume);
 *  - a voxel cell with a NaN or infinite corner value contributes nothing (it is transparent):
 *    its cell segments are counted (nanSegments) and the render returns a Warning;
 *  - sizes: more than maxPixels pixels, or more than maxCellVisits potential cell visits
 *    (pixels * (sum of the cell counts of the three axes), the most cells the rays can cross),
 *    are refused with an Error before anything is allocated;
 *  - an invalid camera, transfer function or option is an Error; an abort from the progress
 *    visitor gives Aborted and an empty image.
 *
 * Rendering is parallel over rows (gum::ParallelDynamic); the visitor is called from the
 * calling thread only.
 *
 * @sa gum::ReferenceRenderer (tetrahedra), gum::IntegrateSegment, gum::ImageGrid
 */
#ifndef gum_ImageReferenceRenderer_h
#define gum_ImageReferenceRenderer_h

#include "gum/Camera.h"
#include "gum/PreIntegrationTable.h"
#include "gum/ImageGrid.h"
#include "gum/IsosurfaceShading.h"
#include "gum/Segment.h"
#include "gum/Status.h"
#include "gum/TransferFunction.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace gum
{

struct ImageReferenceOptions
{
  /// Ray parameter (world length from the eye or camera plane) where integration starts.
  double tMin = 0.0;
  /// Ray parameter where integration ends.
  double tMax = std::numeric_limits<double>::infinity();
  /// Where in its pixel a ray passes, in pixels from its lower-left corner (centre: 0.5, 0.5).
  double pixelOffset[2] = { 0.5, 0.5 };
  /// Panel acceptance: |K15 - G7| e^-front <= relativeTolerance |K15| e^-front +
  /// absoluteTolerance; relativeTolerance in (0, 1e-3], absoluteTolerance in [0, 1e-3].
  double relativeTolerance = 1e-10;
  double absoluteTolerance = 1e-13;
  /// Largest optical depth of one panel, (0, 4].
  double panelDepth = 1.0;
  /// Optical depth after which a ray stops (what lies behind is below e^-depth), [20, 700].
  double truncationDepth = 40.0;
  /// Deepest bisection of one piece, [0, 60]; a panel accepted there above the tolerance is
  /// counted (unconverged) and its estimate is still part of the residual.
  int maxBisections = 40;
  /// Send cell segments on which the field is linear within rounding to gum::IntegrateSegment.
  bool linearShortcut = true;
  /**
   * Flat isosurfaces (sorted by value): where the field crosses one, the ray composites its
   * colour (colorIncreasing when the scalar runs up along the ray, colorDecreasing when it runs
   * down) times its opacity and is attenuated by 1 - opacity; an opaque one ends the ray. A
   * crossing counts when the value lies in (s_a, s_b] of a monotone part running up (resp.
   * [s_b, s_a) running down), so a ray through a voxel face on the isosurface counts it once;
   * a ray along a plateau at the isovalue does not (as gum::PreIntegrationMethod::Isosurfaces).
   */
  std::vector<Isosurface> isosurfaces;
  /// Only the isosurfaces: the volume (the transfer function) is not integrated.
  bool isosurfacesOnly = false;
  /**
   * Shaded isosurfaces (enabled): each crossing's colour is lit by gum::ShadeIsosurface with
   * the gradient of the trilinear field of the voxel cell it lies in, at the exact crossing
   * (analytic, in double; world units: the cell gradient divided by the spacing), and the
   * direction from the crossing to the eye (minus the ray's direction). The lights' directions
   * are in the grid's frame (that of the camera). Off (default): flat isosurfaces.
   */
  IsosurfaceLighting lighting;
  /// Largest image (pixels) and largest pixels * (cells along x + y + z) accepted.
  std::int64_t maxPixels = std::int64_t(1) << 26;
  double maxCellVisits = 1e10;
};

/// Counters of one or many rays.
struct ImageRayStatistics
{
  std::int64_t cellSegments = 0;   ///< positive-length parts of rays inside voxel cells
  std::int64_t linearSegments = 0; ///< of those, integrated as linear (linearShortcut)
  std::int64_t nanSegments = 0;    ///< of those, skipped: a corner value is NaN or infinite
  std::int64_t pieces = 0;         ///< monotone pieces between breakpoints (cubic path)
  std::int64_t panels = 0;         ///< accepted Gauss-Kronrod panels
  std::int64_t evaluations = 0;    ///< integrand evaluations
  std::int64_t unconverged = 0;    ///< panels accepted at maxBisections above the tolerance
  std::int64_t truncated = 0;      ///< rays stopped at truncationDepth
  std::int64_t isoCrossings = 0;   ///< isosurface crossings composited
  double residual = 0.0;           ///< summed colour error estimate (largest channel)

  void Add(const ImageRayStatistics& o)
  {
    this->cellSegments += o.cellSegments;
    this->linearSegments += o.linearSegments;
    this->nanSegments += o.nanSegments;
    this->pieces += o.pieces;
    this->panels += o.panels;
    this->evaluations += o.evaluations;
    this->unconverged += o.unconverged;
    this->truncated += o.truncated;
    this->isoCrossings += o.isoCrossings;
    this->residual += o.residual;
  }
};

struct ImageRenderStatistics
{
  std::int64_t rays = 0;    ///< rays cast (pixels)
  std::int64_t hitRays = 0; ///< rays that crossed at least one voxel cell
  ImageRayStatistics sum;   ///< summed over all rays
  double maxResidual = 0.0; ///< largest residual of one pixel (colour, largest channel)
};

/// The result of ImageReferenceRenderer::Render.
struct ImageReferenceImage
{
  int width = 0;
  int height = 0;
  /// width * height * 4 floats: premultiplied RGBA, pixel (i, j) at 4 * (i + width * j).
  std::vector<float> rgba;
  /// width * height: the residual (estimated colour error, largest channel) of each pixel.
  std::vector<float> residual;
  ImageRenderStatistics statistics;
};

/// Error when an option is outside its documented range.
Status ValidateImageReferenceOptions(const ImageReferenceOptions& options);

class ImageReferenceRenderer
{
public:
  /// @param grid point scalars on a uniform grid (a view: the data must outlive the renderer)
  template <typename T>
  explicit ImageReferenceRenderer(const ImageGrid<T>& grid)
    : Grid(grid.geometry), Validation(grid.Validate())
  {
    const T* data = grid.data;
    const int components = grid.numberOfComponents;
    const int component = grid.component;
    this->Fetch = [data, components, component](
                    std::int64_t p) { return double(data[p * components + component]); };
  }

  /// The grid view's validation (Render returns it when it is an Error).
  const Status& GridStatus() const { return this->Validation; }

  /**
   * Renders the camera's view (camera.width x camera.height pixels) with transfer function `tf`
   * (extinction per world length). See the file comment for the errors and warnings.
   */
  Status Render(const Camera& camera, const TransferFunction& tf, ImageReferenceImage& image,
    const ImageReferenceOptions& options = {}, ProgressVisitor* progress = nullptr) const;

  /**
   * Integrates one ray origin + t direction (direction of any nonzero length; t measured in
   * units of it), t in [tMin, tMax]. Neither the grid nor tf nor the options are checked here
   * (Render does). Optionally adds its counters to `statistics`.
   */
  SegmentRGBA IntegrateRay(const TransferFunction& tf, const glm::dvec3& origin,
    const glm::dvec3& direction, double tMin, double tMax, const ImageReferenceOptions& options,
    ImageRayStatistics* statistics = nullptr) const;

  /// The trilinear field at x (clamped into the bounding box); NaN for an invalid grid.
  double ScalarAt(const glm::dvec3& x) const;

  const ImageGeometry& Geometry() const { return this->Grid; }

private:
  ImageGeometry Grid;
  Status Validation;
  std::function<double(std::int64_t)> Fetch;
};

} // namespace gum

#endif
