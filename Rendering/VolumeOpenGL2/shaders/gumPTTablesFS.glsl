// SPDX-License-Identifier: BSD-3-Clause
// gum pre-integrated projected tetrahedra: the table lookups both fragment shaders share
// (gumPreIntegratedPTFS.glsl, gumThesisPTFS.glsl). The mapper inserts this text after the
// variant's #defines (GUM_VOLUME_MODE: 0 none, 1 3D table of Eq. 3.1, 2 the 2D table of Eq. 3.2
// linear in l, 3 none here: EXACT across the control points, gumLinearPieceIntegralFS.glsl),
// GUM_SCALAR_AXIS (0 uniform nodes, 1 nodes on the transfer function: s remapped through the
// knots of u = m(s)) and GUM_LENGTH_AXIS (0 uniform lengths, alpha tabulated; 1 optical: the
// alpha channel holds the mean extinction; gum::PreIntegrationTable's ScalarAxis, LengthAxis).
#ifndef GUM_SCALAR_AXIS
#define GUM_SCALAR_AXIS 0
#endif
#ifndef GUM_LENGTH_AXIS
#define GUM_LENGTH_AXIS 0
#endif
uniform sampler3D volumeTable;   // RGBA: premultiplied colour, opacity (or mean extinction)
uniform sampler3D isoTable;      // RGBA of the isosurfaces crossed (depth 1)
uniform vec2 scalarToTexture;    // u = s * x + y (node-centred, uniform axis)
uniform vec2 lengthToTexture;    // w = l * x + y (3D tables)
uniform float inverseMeanLength; // 1 / l_bar (2D table), 1 / longest length (3D table)
#if GUM_SCALAR_AXIS
uniform samplerBuffer scalarKnots; // (s, node index) where m changes slope, ascending
uniform int numberOfScalarKnots;   // >= 2
uniform float tableNodes;          // N

// node coordinate m(s) in [0, N - 1]: the knots' interval by bisection (<= 4096 knots), linear
float gumNodeCoordinate(float s)
{
  int lo = 0;
  int hi = numberOfScalarKnots - 1;
  vec2 a = texelFetch(scalarKnots, lo).xy;
  vec2 b = texelFetch(scalarKnots, hi).xy;
  if (s <= a.x)
  {
    return a.y;
  }
  if (s >= b.x)
  {
    return b.y;
  }
  for (int it = 0; it < 13 && hi - lo > 1; ++it)
  {
    int mid = (lo + hi) / 2;
    vec2 m = texelFetch(scalarKnots, mid).xy;
    if (m.x <= s)
    {
      lo = mid;
      a = m;
    }
    else
    {
      hi = mid;
      b = m;
    }
  }
  return a.y + (b.y - a.y) * clamp((s - a.x) / max(b.x - a.x, 1.0e-30), 0.0, 1.0);
}
#endif

// texture coordinates (front, back) of the scalars of a segment
vec2 gumTableCoordinates(float sf, float sb)
{
#if GUM_SCALAR_AXIS
  return (vec2(gumNodeCoordinate(sf), gumNodeCoordinate(sb)) + 0.5) / tableNodes;
#else
  return vec2(sf, sb) * scalarToTexture.x + scalarToTexture.y;
#endif
}

#if GUM_LENGTH_AXIS
// 1 - e^-x without cancellation for small x
float gumOneMinusExp(float x)
{
  return x < 0.03 ? x * (1.0 - x * (0.5 - x * (1.0 / 6.0 - x * (1.0 / 24.0)))) : 1.0 - exp(-x);
}
#endif

// premultiplied colour and opacity of the volume over a segment from s_f to s_b (table
// coordinates uv) of world length lw
vec4 gumVolumeSegment(vec2 uv, float lw)
{
#if GUM_VOLUME_MODE == 1 && GUM_LENGTH_AXIS
  // the mean extinction (every slice), the entry's own slice coordinate z(l) / z(lMax),
  // z = x / (1 + x), x = (tau_bar + 1 / lMax) l; alpha exact for the mean extinction
  float tau = max(texture(volumeTable, vec3(uv, lengthToTexture.y)).a, 0.0);
  float reference = tau + inverseMeanLength;
  float x = reference * min(lw, 1.0 / inverseMeanLength);
  float big = reference / inverseMeanLength;
  float z = clamp(x * (1.0 + big) / (big * (1.0 + x)), 0.0, 1.0);
  vec3 rgb = texture(volumeTable,
    vec3(uv, z * (lengthToTexture.x / inverseMeanLength) + lengthToTexture.y)).rgb;
  return vec4(rgb, gumOneMinusExp(tau * lw));
#elif GUM_VOLUME_MODE == 1
  return texture(volumeTable, vec3(uv, lw * lengthToTexture.x + lengthToTexture.y));
#elif GUM_VOLUME_MODE == 2 && GUM_LENGTH_AXIS
  // C~(l_bar) scaled by alpha(l) / alpha(l_bar): Eq. 3.2 for thin cells, exact alpha
  vec4 c2 = texture(volumeTable, vec3(uv, 0.5));
  float tau = max(c2.a, 0.0);
  float alpha = gumOneMinusExp(tau * lw);
  float depth = tau / inverseMeanLength;
  float f = depth > 1.0e-9 ? alpha / gumOneMinusExp(depth) : lw * inverseMeanLength;
  return vec4(f * c2.rgb, alpha);
#elif GUM_VOLUME_MODE == 2
  vec4 c2 = texture(volumeTable, vec3(uv, 0.5));
  float f = lw * inverseMeanLength;
  if (f * c2.a > 1.0)
  {
    f = 1.0 / c2.a; // clamp: keeps colour / opacity, opacity 1
  }
  return f * c2;
#else
  return vec4(0.0);
#endif
}

// the flat isosurfaces the segment crosses, composited in ray order (isosurface table)
vec4 gumIsoTableSegment(vec2 uv)
{
  return texture(isoTable, vec3(uv, 0.5));
}
