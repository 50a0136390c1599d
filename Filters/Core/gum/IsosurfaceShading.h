// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IsosurfaceShading.h
 * @brief The lighting of shaded isosurfaces (thesis §5.1: isosurfaces in pre-integrated volume
 * rendering, lit with the gradient at the crossing), one model for the image-data mapper's
 * shader and the image-data reference renderer.
 *
 * Blinn-Phong as VTK's volume mappers use the volume property's Ambient, Diffuse, Specular and
 * SpecularPower, two-sided (the renderer's default TwoSidedLighting: a surface is lit from
 * either side):
 *
 *   colour = ka rgb + sum over lights ( kd |n.l| rgb diffuse_l + ks |n.h|^p specular_l ),
 *
 * n the unit gradient of the field at the crossing (world coordinates), l the unit direction
 * towards the light (directional lights; a headlight points along the view direction), v the
 * unit direction from the crossing towards the eye, h = normalize(l + v) (l where l + v = 0). A zero gradient (a
 * flat spot of the field) counts as facing the light and the eye (|n.l| = |n.h| = 1). The
 * shader (gumPreIntegratedVolumeFS.glsl, gumIsoShade) evaluates the same expression in float.
 */
#ifndef gum_IsosurfaceShading_h
#define gum_IsosurfaceShading_h

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <vector>

namespace gum
{

/// A directional light: the unit direction towards it and its colours (times its intensity).
struct ShadingLight
{
  glm::dvec3 direction{ 0.0, 0.0, 1.0 };
  glm::dvec3 diffuse{ 1.0 };
  glm::dvec3 specular{ 1.0 };
};

/// Whether and how isosurfaces are lit (off: flat, their colour as it is).
struct IsosurfaceLighting
{
  bool enabled = false;
  double ambient = 0.0;
  double diffuse = 1.0;
  double specular = 0.0;
  double specularPower = 1.0;
  std::vector<ShadingLight> lights;
};

/// The lit colour of a crossing with colour `rgb`, field gradient `gradient` (world, any
/// length) and unit direction `toEye` from the crossing towards the eye.
inline glm::dvec3 ShadeIsosurface(const IsosurfaceLighting& lighting, const glm::dvec3& rgb,
  const glm::dvec3& gradient, const glm::dvec3& toEye)
{
  if (!lighting.enabled)
  {
    return rgb;
  }
  const double length = glm::length(gradient);
  const bool flat = !(length > 0.0) || !std::isfinite(length);
  const glm::dvec3 n = flat ? glm::dvec3(0.0) : gradient / length;
  glm::dvec3 c = lighting.ambient * rgb;
  for (const ShadingLight& light : lighting.lights)
  {
    const glm::dvec3 sum = light.direction + toEye;
    const double sumLength = glm::length(sum);
    const glm::dvec3 h = sumLength > 0.0 ? sum / sumLength : light.direction; // light behind
    const double nl = flat ? 1.0 : std::abs(glm::dot(n, light.direction));
    const double nh = flat ? 1.0 : std::abs(glm::dot(n, h));
    c += lighting.diffuse * nl * rgb * light.diffuse +
      lighting.specular * std::pow(nh, lighting.specularPower) * light.specular;
  }
  return c;
}

} // namespace gum

#endif
