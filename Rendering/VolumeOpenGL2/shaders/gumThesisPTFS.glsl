//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// gum pre-integrated projected tetrahedra, THESIS_PT mode: table lookup of the interpolated
// (s_f, s_b, l) (Eq. 3.1), fragments behind the opaque scene discarded. One variant per scene
// kind (GUM_VOLUME_MODE, GUM_ISO 0/1, GUM_SCENE_DEPTH), as in gumPreIntegratedPTFS.glsl.
#ifndef GUM_VOLUME_MODE
#define GUM_VOLUME_MODE 1
#endif
#ifndef GUM_ISO
#define GUM_ISO 0
#endif
#ifndef GUM_SCENE_DEPTH
#define GUM_SCENE_DEPTH 1
#endif
noperspective in vec3 segment;
uniform sampler3D volumeTable;
uniform sampler3D isoTable;
uniform vec2 scalarToTexture;
uniform vec2 lengthToTexture;
uniform float inverseMeanLength;
uniform sampler2D sceneDepth;
//VTK::Output::Dec
void main()
{
#if GUM_SCENE_DEPTH
  if (gl_FragCoord.z >= texelFetch(sceneDepth, ivec2(gl_FragCoord.xy), 0).r)
  {
    discard;
  }
#endif
  vec2 uv = segment.xy * scalarToTexture.x + scalarToTexture.y;
  float lw = max(segment.z, 0.0);
  vec4 color = vec4(0.0);
#if GUM_VOLUME_MODE == 1
  color = texture(volumeTable, vec3(uv, lw * lengthToTexture.x + lengthToTexture.y));
#elif GUM_VOLUME_MODE == 2
  {
    vec4 c2 = texture(volumeTable, vec3(uv, 0.5));
    float f = lw * inverseMeanLength;
    if (f * c2.a > 1.0)
    {
      f = 1.0 / c2.a;
    }
    color = f * c2;
  }
#endif
#if GUM_ISO
  {
    vec4 iso = texture(isoTable, vec3(uv, 0.5));
    color = color + (1.0 - color.a) * iso;
  }
#endif
  gl_FragData[0] = color;
}
