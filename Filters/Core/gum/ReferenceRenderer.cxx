// SPDX-License-Identifier: BSD-3-Clause
#include "gum/ReferenceRenderer.h"

#include "gum/Parallel.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <new>
#include <string>

namespace gum
{

void PixelRay(const Camera& camera, double x, double y, glm::dvec3& origin, glm::dvec3& direction)
{
  // the same construction as Camera::Ray, at a continuous image position
  const glm::dvec3 d = camera.Direction();
  const glm::dvec3 right = ScaledNormalize(glm::cross(d, ScaledNormalize(camera.viewUp)));
  const glm::dvec3 up = glm::cross(right, d);
  const double aspect = double(camera.width) / double(camera.height);
  const double u = 2.0 * x / camera.width - 1.0;
  const double v = 2.0 * y / camera.height - 1.0;
  if (camera.parallel)
  {
    origin = camera.position + (u * aspect * camera.parallelScale) * right +
      (v * camera.parallelScale) * up;
    direction = d;
  }
  else
  {
    const double h = std::tan(0.5 * camera.viewAngle * 3.14159265358979323846 / 180.0);
    origin = camera.position;
    direction = ScaledNormalize(d + (u * aspect * h) * right + (v * h) * up);
  }
}

Status ValidateRenderCamera(const Camera& camera, const double pixelOffset[2])
{
  if (camera.width <= 0 || camera.height <= 0)
  {
    return Status::Error("the image size must be positive");
  }
  if (!std::isfinite(pixelOffset[0]) || !std::isfinite(pixelOffset[1]))
  {
    return Status::Error("the pixel offset must be finite");
  }
  const glm::dvec3 view = camera.focalPoint - camera.position;
  const glm::dvec3 side = glm::cross(view, camera.viewUp);
  if (!(glm::dot(view, view) > 0.0) || !(glm::dot(side, side) > 0.0) ||
    !(camera.parallel ? camera.parallelScale > 0.0
                      : camera.viewAngle > 0.0 && camera.viewAngle < 180.0))
  {
    return Status::Error("invalid camera: position equals focal point, view up is parallel "
                         "to the view direction, or the view angle / parallel scale is invalid");
  }
  return Status::Ok();
}

Status CheckReferenceImageSize(int width, int height)
{
  const std::int64_t pixels = std::int64_t(width) * std::int64_t(height);
  if (pixels > MaximumReferencePixels)
  {
    return Status::Error("the image of " + std::to_string(width) + " x " + std::to_string(height) +
      " pixels is larger than the reference renderer's limit of " +
      std::to_string(MaximumReferencePixels) + " pixels (16384 x 16384, 4 GiB of float RGBA)");
  }
  return Status::Ok();
}

ReferenceRenderer::ReferenceRenderer(const TetMesh& mesh, const ScalarView& scalars)
  : Mesh(mesh), Scalars(scalars), Functions(mesh.Points(), mesh.Tets()), Walk(mesh)
{
}

Status ReferenceRenderer::Prepare(ProgressVisitor* progress)
{
  this->Prepared = false;
  if (this->Scalars.Size() != this->Mesh.NumberOfPoints())
  {
    return Status::Error("the scalar array has " + std::to_string(this->Scalars.Size()) +
      " values for " + std::to_string(this->Mesh.NumberOfPoints()) + " points");
  }
  for (Index p = 0; p < this->Scalars.Size(); ++p)
  {
    if (!std::isfinite(this->Scalars[p]))
    {
      return Status::Error("the scalar of point " + std::to_string(p) + " is not finite");
    }
  }
  Status status = this->Walk.Prepare(progress);
  if (!status.HasResult())
  {
    return status;
  }
  const Status functions = this->Functions.BuildLinearFunctions(this->Scalars);
  if (!functions.HasResult())
  {
    return functions;
  }
  // degenerate cells get a constant function; they are only met with zero length
  this->Prepared = true;
  return status;
}

double ReferenceRenderer::ScalarAt(Index cell, const glm::dvec3& x) const
{
  const TetView& tets = this->Mesh.Tets();
  double lo = this->Scalars[tets.Vertex(cell, 0)];
  double hi = lo;
  for (int k = 1; k < 4; ++k)
  {
    const double v = this->Scalars[tets.Vertex(cell, k)];
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  double s = glm::dot(this->Functions.CellGradient(cell), x) + this->Functions.CellOffset(cell);
  if (!std::isfinite(s))
  {
    // the gradient form overflowed (scalars near 1e308 on small cells: g and g . x beyond
    // DBL_MAX, the value NaN, and the ray transparent): the same linear function from the
    // barycentric coordinates, sum lambda_k s_k, whose terms stay below max |s_k|
    s = this->BarycentricScalar(cell, x);
  }
  return std::min(std::max(s, lo), hi);
}

double ReferenceRenderer::BarycentricScalar(Index cell, const glm::dvec3& x) const
{
  const TetView& tets = this->Mesh.Tets();
  glm::dvec3 p[4];
  double v[4];
  for (int k = 0; k < 4; ++k)
  {
    p[k] = this->Functions.CellPoint(cell, k);
    v[k] = this->Scalars[tets.Vertex(cell, k)];
  }
  const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0], e3 = p[3] - p[0], d = x - p[0];
  const double det = glm::dot(e1, glm::cross(e2, e3));
  if (det == 0.0 || !std::isfinite(det))
  {
    return 0.25 * v[0] + 0.25 * v[1] + 0.25 * v[2] + 0.25 * v[3];
  }
  const double l1 = glm::dot(d, glm::cross(e2, e3)) / det;
  const double l2 = glm::dot(d, glm::cross(e3, e1)) / det;
  const double l3 = glm::dot(d, glm::cross(e1, e2)) / det;
  return (1.0 - l1 - l2 - l3) * v[0] + l1 * v[1] + l2 * v[2] + l3 * v[3];
}

SegmentRGBA ReferenceRenderer::IntegrateRay(const glm::dvec3& origin, const glm::dvec3& direction,
  double tMin, double tMax, const SegmentShader& shader, std::vector<RaySegment>* segments,
  WalkStatistics* statistics) const
{
  thread_local std::vector<RaySegment> scratch;
  std::vector<RaySegment>& list = segments ? *segments : scratch;
  SegmentRGBA ray;
  if (!this->Prepared)
  {
    list.clear();
    return ray;
  }
  this->Walk.Walk(origin, direction, tMin, tMax, list, statistics);
  const double speed = glm::length(direction);
  for (const RaySegment& seg : list)
  {
    if (this->Skipped && this->Skipped[seg.cell])
    {
      continue; // imaginary: walked through, no material
    }
    const double sf = this->ScalarAt(seg.cell, origin + seg.tIn * direction);
    const double sb = this->ScalarAt(seg.cell, origin + seg.tOut * direction);
    ray.Under(shader.Shade(sf, sb, (seg.tOut - seg.tIn) * speed));
    if (ray.alpha >= 1.0)
    {
      break;
    }
  }
  return ray;
}

void ReferenceRenderer::PixelSegments(const Camera& camera, int i, int j,
  std::vector<RaySegment>& segments, const ReferenceRenderOptions& options) const
{
  glm::dvec3 origin, direction;
  PixelRay(camera, i + options.pixelOffset[0], j + options.pixelOffset[1], origin, direction);
  this->Walk.Walk(origin, direction, options.tMin, options.tMax, segments);
}

Status ReferenceRenderer::Render(const Camera& camera, const SegmentShader& shader,
  ReferenceImage& image, const ReferenceRenderOptions& options, ProgressVisitor* progress) const
{
  image = ReferenceImage();
  if (!this->Prepared)
  {
    return Status::Error("ReferenceRenderer::Prepare has not succeeded");
  }
  const Status cameraStatus = ValidateRenderCamera(camera, options.pixelOffset);
  if (!cameraStatus.HasResult())
  {
    return cameraStatus;
  }
  const Status size = CheckReferenceImageSize(camera.width, camera.height);
  if (!size.HasResult())
  {
    return size;
  }
  const int width = camera.width;
  const int height = camera.height;
  image.width = width;
  image.height = height;
  std::vector<std::vector<Index>> rowCells;
  std::vector<std::int64_t> counts;
  try
  {
    image.rgba.assign(std::size_t(width) * std::size_t(height) * 4, 0.0f);
    rowCells.resize(options.recordCells ? std::size_t(height) : 0);
    counts.resize(options.recordCells ? std::size_t(width) * std::size_t(height) : 0);
  }
  catch (const std::bad_alloc&)
  {
    image = ReferenceImage();
    return Status::Error("not enough memory for an image of " + std::to_string(width) + " x " +
      std::to_string(height) + " pixels");
  }

  const int threads = int(std::min<unsigned>(NumberOfThreads(), unsigned(height)));
  std::vector<RenderStatistics> locals(std::size_t(std::max(threads, 1)));
  std::vector<std::vector<RaySegment>> scratch(locals.size());
  const bool completed =
    ParallelDynamic(height, threads, progress, [&](std::int64_t row, std::int64_t slot) {
      const int j = int(row);
      RenderStatistics& local = locals[std::size_t(slot)];
      std::vector<RaySegment>& segments = scratch[std::size_t(slot)];
      for (int i = 0; i < width; ++i)
      {
        glm::dvec3 origin, direction;
        PixelRay(camera, i + options.pixelOffset[0], j + options.pixelOffset[1], origin, direction);
        const SegmentRGBA c = this->IntegrateRay(
          origin, direction, options.tMin, options.tMax, shader, &segments, &local.walk);
        float* px = image.rgba.data() + 4 * (std::size_t(i) + std::size_t(width) * j);
        px[0] = float(c.color.r);
        px[1] = float(c.color.g);
        px[2] = float(c.color.b);
        px[3] = float(c.alpha);
        ++local.rays;
        local.hitRays += segments.empty() ? 0 : 1;
        local.segments += std::int64_t(segments.size());
        if (options.recordCells)
        {
          counts[std::size_t(i) + std::size_t(width) * j] = std::int64_t(segments.size());
          for (const RaySegment& s : segments)
          {
            rowCells[j].push_back(s.cell);
          }
        }
      }
    });
  RenderStatistics total;
  for (const RenderStatistics& local : locals)
  {
    total.rays += local.rays;
    total.hitRays += local.hitRays;
    total.segments += local.segments;
    total.walk.Add(local.walk);
  }

  if (!completed)
  {
    image = ReferenceImage();
    return Status::Aborted();
  }
  if (options.recordCells)
  {
    image.cellOffsets.resize(counts.size() + 1);
    image.cellOffsets[0] = 0;
    for (std::size_t p = 0; p < counts.size(); ++p)
    {
      image.cellOffsets[p + 1] = image.cellOffsets[p] + counts[p];
    }
    image.cells.reserve(std::size_t(image.cellOffsets.back()));
    for (const auto& row : rowCells)
    {
      image.cells.insert(image.cells.end(), row.begin(), row.end());
    }
  }
  image.statistics = total;
  Status status;
  if (total.walk.stuck > 0 || total.walk.truncated > 0)
  {
    status.AddWarning(std::to_string(total.walk.stuck) + " walks found no exit face and " +
      std::to_string(total.walk.truncated) +
      " reached the step bound (inconsistent mesh); those rays may miss material");
  }
  return status;
}

} // namespace gum
