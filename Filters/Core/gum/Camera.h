// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Camera.h
 * @brief A VTK-like camera for the core: what sorting needs (eye point or view direction) and
 * what ray casting needs (one ray through the centre of each pixel).
 *
 * Matches vtkCamera's conventions so wrappers can copy a vtkCamera field by field: position,
 * focal point, view up, view angle (vertical, degrees) for perspective, parallel scale (half the
 * viewport height in world units) for orthographic. Pixel (i, j) has its centre at
 * ((i + 0.5) / width, (j + 0.5) / height) of the viewport, j = 0 at the bottom (VTK's image order).
 */
#ifndef gum_Camera_h
#define gum_Camera_h

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

namespace gum
{

/**
 * v / |v| for components of any finite magnitude: v is first divided by its largest component,
 * so |v| neither overflows (|v| > 1e154 made glm::normalize return 0) nor underflows (|v| <
 * 1e-154 made it NaN). As glm::normalize where that component is 0 or not finite.
 */
inline glm::dvec3 ScaledNormalize(const glm::dvec3& v)
{
  const double m = std::max(std::abs(v.x), std::max(std::abs(v.y), std::abs(v.z)));
  return m > 0.0 && std::isfinite(m) ? glm::normalize(v / m) : glm::normalize(v);
}

struct Camera
{
  glm::dvec3 position{ 0.0, 0.0, 1.0 };
  glm::dvec3 focalPoint{ 0.0, 0.0, 0.0 };
  glm::dvec3 viewUp{ 0.0, 1.0, 0.0 };
  bool parallel = false;      ///< orthographic when true
  double viewAngle = 30.0;    ///< perspective: vertical view angle in degrees
  double parallelScale = 1.0; ///< orthographic: half the viewport height in world units
  int width = 256;            ///< pixels
  int height = 256;           ///< pixels

  /// Unit view direction (from the position towards the focal point).
  glm::dvec3 Direction() const { return ScaledNormalize(this->focalPoint - this->position); }

  /**
   * The ray through the centre of pixel (i, j): origin and unit direction. Perspective rays
   * start at the camera position; orthographic rays start on the plane through the position
   * orthogonal to the view direction.
   */
  void Ray(int i, int j, glm::dvec3& origin, glm::dvec3& direction) const
  {
    const glm::dvec3 d = this->Direction();
    const glm::dvec3 right = ScaledNormalize(glm::cross(d, ScaledNormalize(this->viewUp)));
    const glm::dvec3 up = glm::cross(right, d);
    const double aspect = double(this->width) / double(this->height);
    const double u = 2.0 * (i + 0.5) / this->width - 1.0;  // [-1, 1] left to right
    const double v = 2.0 * (j + 0.5) / this->height - 1.0; // [-1, 1] bottom to top
    if (this->parallel)
    {
      origin = this->position + (u * aspect * this->parallelScale) * right +
        (v * this->parallelScale) * up;
      direction = d;
    }
    else
    {
      const double h = std::tan(0.5 * this->viewAngle * 3.14159265358979323846 / 180.0);
      origin = this->position;
      direction = ScaledNormalize(d + (u * aspect * h) * right + (v * h) * up);
    }
  }
};

} // namespace gum

#endif
