// SPDX-License-Identifier: BSD-3-Clause
#include "gumIsosurfaceLightingAdapter.h"

#include <vtkCamera.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkMatrix4x4.h>
#include <vtkVolumeProperty.h>

#include <cmath>

namespace
{
glm::dvec3 Unit(const glm::dvec3& v, const glm::dvec3& fallback)
{
  const double n = glm::length(v);
  return n > 0.0 && std::isfinite(n) ? v / n : fallback;
}

glm::dvec3 Vec(const double* p)
{
  return glm::dvec3(p[0], p[1], p[2]);
}

/// The point p (homogeneous 1) through the row-major 4x4 m.
glm::dvec3 Transform(vtkMatrix4x4* m, const double* p)
{
  const double in[4] = { p[0], p[1], p[2], 1.0 };
  double out[4];
  m->MultiplyPoint(in, out);
  const double w = out[3] != 0.0 ? out[3] : 1.0;
  return glm::dvec3(out[0] / w, out[1] / w, out[2] / w);
}
} // namespace

void gumMakeIsosurfaceLighting(vtkVolumeProperty* property, vtkCamera* camera,
  vtkLightCollection* lights, int maximumLights, gum::IsosurfaceLighting& lighting,
  std::string& notes)
{
  lighting = gum::IsosurfaceLighting();
  notes.clear();
  if (!property || !camera || !property->GetShade(0))
  {
    return;
  }
  lighting.enabled = true;
  lighting.ambient = property->GetAmbient(0);
  lighting.diffuse = property->GetDiffuse(0);
  lighting.specular = property->GetSpecular(0);
  lighting.specularPower = property->GetSpecularPower(0);
  const glm::dvec3 eye = Vec(camera->GetPosition());
  const glm::dvec3 focal = Vec(camera->GetFocalPoint());
  const glm::dvec3 headlight = Unit(eye - focal, glm::dvec3(0.0, 0.0, 1.0));
  int positional = 0;
  int left = 0;
  if (lights)
  {
    lights->InitTraversal();
    while (vtkLight* light = lights->GetNextItem())
    {
      if (!light->GetSwitch())
      {
        continue;
      }
      if (int(lighting.lights.size()) >= maximumLights)
      {
        ++left;
        continue;
      }
      gum::ShadingLight l;
      if (light->LightTypeIsHeadlight())
      {
        l.direction = headlight;
      }
      else if (light->LightTypeIsCameraLight())
      {
        vtkMatrix4x4* m = camera->GetCameraLightTransformMatrix();
        l.direction = Unit(
          Transform(m, light->GetPosition()) - Transform(m, light->GetFocalPoint()), headlight);
      }
      else
      {
        double p[3], f[3];
        light->GetTransformedPosition(p);
        light->GetTransformedFocalPoint(f);
        l.direction = Unit(Vec(p) - Vec(f), headlight);
      }
      positional += light->GetPositional() ? 1 : 0;
      const double intensity = light->GetIntensity();
      l.diffuse = intensity * Vec(light->GetDiffuseColor());
      l.specular = intensity * Vec(light->GetSpecularColor());
      lighting.lights.push_back(l);
    }
  }
  if (lighting.lights.empty() && left == 0)
  {
    gum::ShadingLight l;
    l.direction = headlight;
    lighting.lights.push_back(l);
  }
  if (positional > 0)
  {
    notes += std::to_string(positional) +
      " positional light(s) used as directional lights along their axis; ";
  }
  if (left > 0)
  {
    notes += std::to_string(left) + " light(s) beyond the first " + std::to_string(maximumLights) +
      " are not used; ";
  }
}
