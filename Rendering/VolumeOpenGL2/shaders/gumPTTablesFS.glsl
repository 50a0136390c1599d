// SPDX-License-Identifier: BSD-3-Clause
// gum pre-integrated projected tetrahedra: the table lookups both fragment shaders share
// (gumPreIntegratedPTFS.glsl, gumThesisPTFS.glsl). The mapper inserts this text after the
// variant's #defines (GUM_VOLUME_MODE: 0 none, 1 3D table of Eq. 3.1, 2 the 2D table of Eq. 3.2
// linear in l, 3 none here: EXACT across the control points, gumLinearPieceIntegralFS.glsl).
uniform sampler3D volumeTable;   // RGBA: premultiplied colour, opacity
uniform sampler3D isoTable;      // RGBA of the isosurfaces crossed (depth 1)
uniform vec2 scalarToTexture;    // u = s * x + y (node-centred)
uniform vec2 lengthToTexture;    // w = l * x + y (3D tables)
uniform float inverseMeanLength; // 1 / l_bar (2D table)

// premultiplied colour and opacity of the volume over a segment from s_f to s_b (table
// coordinates uv) of world length lw
vec4 gumVolumeSegment(vec2 uv, float lw)
{
#if GUM_VOLUME_MODE == 1
  return texture(volumeTable, vec3(uv, lw * lengthToTexture.x + lengthToTexture.y));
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
