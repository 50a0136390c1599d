// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Segment.h
 * @brief What a ray segment contributes to a pixel, and the interface that computes it.
 *
 * A segment of length l along which the scalar varies linearly from s_f (front) to s_b (back)
 * contributes an associated (premultiplied) colour C and an opacity alpha (thesis Eq. 2.7-2.9,
 * 3.1). Front-to-back compositing: C' += (1 - alpha') C, alpha' += (1 - alpha') alpha.
 */
#ifndef gum_Segment_h
#define gum_Segment_h

#include <glm/vec3.hpp>

namespace gum
{

/// Associated colour and opacity of a segment (or of an accumulated ray).
struct SegmentRGBA
{
  glm::dvec3 color{ 0.0 }; ///< associated (premultiplied) colour, >= 0
  double alpha = 0.0;      ///< opacity in [0, 1]

  /// Front-to-back: composite `back` behind this.
  void Under(const SegmentRGBA& back)
  {
    const double t = 1.0 - this->alpha;
    this->color += t * back.color;
    this->alpha += t * back.alpha;
  }
};

/// Computes the contribution of one segment; implementations: exact integration, tables.
class SegmentShader
{
public:
  virtual ~SegmentShader() = default;
  /// @param sf front scalar, @param sb back scalar, @param length segment length (>= 0)
  virtual SegmentRGBA Shade(double sf, double sb, double length) const = 0;
};

} // namespace gum

#endif
