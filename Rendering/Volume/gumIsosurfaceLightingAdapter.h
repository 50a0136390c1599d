// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file gumIsosurfaceLightingAdapter.h
 * @brief vtkVolumeProperty + vtkCamera + vtkLight -> gum::IsosurfaceLighting (C++ only, not
 * wrapped): how the image-data mapper and the reference renderer light shaded isosurfaces
 * (thesis §5.1), so that both read the same lights the same way.
 *
 * Enabled when the property's Shade (component 0) is on; Ambient, Diffuse, Specular and
 * SpecularPower of component 0. The lights switched on (none given, or none on: one headlight)
 * become directional lights in world coordinates: a headlight shines along the camera's
 * direction of projection (the light is at the eye, as vtkRenderer places it), a camera light
 * is taken through vtkCamera::GetCameraLightTransformMatrix, a scene light from its
 * transformed position towards its transformed focal point. Colours are the light's diffuse and
 * specular colours times its intensity. Positional lights (spot lights) are used as
 * directional lights along their axis (a note says so); at most `maximumLights` are used (a
 * note says how many were left out).
 */
#ifndef gumIsosurfaceLightingAdapter_h
#define gumIsosurfaceLightingAdapter_h

#include "gumRenderingVolumeModule.h"

#include "gum/IsosurfaceShading.h"

#include <string>

class vtkCamera;
class vtkLightCollection;
class vtkVolumeProperty;

/// Fills `lighting` (see the file comment); `notes` gets what was approximated or left out.
GUMRENDERINGVOLUME_EXPORT void gumMakeIsosurfaceLighting(vtkVolumeProperty* property,
  vtkCamera* camera, vtkLightCollection* lights, int maximumLights,
  gum::IsosurfaceLighting& lighting, std::string& notes);

#endif
