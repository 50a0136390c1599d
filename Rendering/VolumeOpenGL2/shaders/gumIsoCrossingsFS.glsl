// SPDX-License-Identifier: BSD-3-Clause
// gum: flat isosurfaces composited exactly between the pieces of volume of one segment (thesis
// §3.1.2, the exact form of the iso-stopped mix): the segment s_f -> s_b of world length l
// crosses the isovalues in (s_f, s_b] when it runs up the scalar, in [s_b, s_f) when it runs
// down (so consecutive segments of a ray count each crossing once: no double blending); the
// volume in front of each crossing is integrated (the includer's gumIsoVolumeSegment: across
// the control points, or from the 3D table), then the isosurface is composited with its colour
// for that direction and its opacity, front to back; the isovalues are found by binary search
// (any number). Shared by the tetrahedral ray caster (gumRayCastWalkFS.glsl) and the
// projected-tetrahedra fragments that find their crossings (gumPreIntegratedPTFS.glsl, GUM_ISO
// 2 and 3; without EXACT they composite the isosurfaces alone, behind the whole segment's
// volume).
// GUM_ISO 2 (in both): the crossings are lit (smooth shading, thesis §3.1.2) with the per-vertex
// gradients interpolated in the segment's cell (a per-cell affine field) and a headlight.
// isosurfaces: RGBA32F, 3 texels per isovalue, ascending: (v, 0, 0, 0), (colour running up,
// opacity), (colour running down, opacity) (gumVolumeRenderFrame::PackIsosurfaces).
uniform samplerBuffer isosurfaces;
uniform int numberOfIsosurfaces;
uniform samplerBuffer gradients; // GUM_ISO 2: 3 texels per cell, rows (A_r, b_r) of A x + b
uniform mat3 normalToWorld;      // inverse transpose of the volume matrix's linear part
uniform vec4 lighting;           // ambient, diffuse, specular, specular power

// premultiplied colour and opacity of the volume between sf and sb (length l): the includer's
vec4 gumIsoVolumeSegment(float sf, float sb, float l);

// the segment being composited (its cell, ends, view direction in world), for lit crossings:
// the includer sets them before gumCompositeWithIsos
int gumShadeCell = 0;
vec3 gumShadeFrom = vec3(0.0);
vec3 gumShadeTo = vec3(0.0);
vec3 gumShadeView = vec3(0.0, 0.0, 1.0);

// the colour of a crossing at the fraction w of the segment: GUM_ISO 2 lit with the cell's
// interpolated gradient field and a headlight, else as it is (flat)
vec3 gumIsoShade(vec3 rgb, float w)
{
#if GUM_ISO == 2
  vec3 q = mix(gumShadeFrom, gumShadeTo, w);
  vec4 a0 = texelFetch(gradients, 3 * gumShadeCell);
  vec4 a1 = texelFetch(gradients, 3 * gumShadeCell + 1);
  vec4 a2 = texelFetch(gradients, 3 * gumShadeCell + 2);
  vec3 g = normalToWorld * vec3(dot(a0.xyz, q) + a0.w, dot(a1.xyz, q) + a1.w,
    dot(a2.xyz, q) + a2.w);
  float glen = length(g);
  float c = glen > 0.0 ? abs(dot(g / glen, gumShadeView)) : 1.0; // headlight: light = view
  return rgb * (lighting.x + lighting.y * c) + vec3(lighting.z * pow(c, lighting.w));
#else
  return rgb;
#endif
}

// first isovalue index with v > s (strictly) or v >= s
int gumFirstIsoAbove(float s, bool strictly)
{
  int low = 0;
  int high = numberOfIsosurfaces;
  while (low < high)
  {
    int mid = (low + high) / 2;
    float v = texelFetch(isosurfaces, 3 * mid).x;
    bool below = strictly ? !(v > s) : v < s;
    low = below ? mid + 1 : low;
    high = below ? high : mid;
  }
  return low;
}

// composites the segment sf -> sb (world length l) onto `color`: the volume between the
// crossings (when `volume`) and each isosurface crossed, front to back
void gumCompositeWithIsos(float sf, float sb, float l, bool volume, inout vec4 color)
{
  float ds = sb - sf;
  float s0 = sf; // where the volume not yet composited starts
  if (ds != 0.0)
  {
    bool up = ds > 0.0;
    int k = up ? gumFirstIsoAbove(sf, true) : gumFirstIsoAbove(sf, false) - 1;
    for (int n = 0; n < numberOfIsosurfaces; ++n)
    {
      if (up ? k >= numberOfIsosurfaces : k < 0)
      {
        break;
      }
      float v = texelFetch(isosurfaces, 3 * k).x;
      if (up ? v > sb : v < sb)
      {
        break;
      }
      vec4 surface = texelFetch(isosurfaces, 3 * k + (up ? 1 : 2));
      if (volume)
      {
        color += (1.0 - color.a) * gumIsoVolumeSegment(s0, v, l * ((v - s0) / ds));
      }
      color += (1.0 - color.a) * surface.a * vec4(gumIsoShade(surface.rgb, (v - sf) / ds), 1.0);
      s0 = v;
      k += up ? 1 : -1;
    }
  }
  if (volume)
  {
    color += (1.0 - color.a) * gumIsoVolumeSegment(s0, sb, ds != 0.0 ? l * ((sb - s0) / ds) : l);
  }
}
