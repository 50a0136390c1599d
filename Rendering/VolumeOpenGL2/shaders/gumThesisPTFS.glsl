//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// gum pre-integrated projected tetrahedra, THESIS_PT mode: table lookup of the interpolated
// (s_f, s_b, l) (Eq. 3.1), fragments behind the opaque scene discarded.
noperspective in vec3 segment;
uniform sampler3D volumeTable;
uniform sampler3D isoTable;
uniform int volumeMode;        // 0: none, 1: 3D table (Eq. 3.1), 2: 2D linear in l (Eq. 3.2)
uniform int useIso;
uniform vec2 scalarToTexture;
uniform vec2 lengthToTexture;
uniform float inverseMeanLength;
uniform sampler2D sceneDepth;
uniform int useSceneDepth;
//VTK::Output::Dec
void main()
{
  if (useSceneDepth != 0 && gl_FragCoord.z >= texelFetch(sceneDepth, ivec2(gl_FragCoord.xy), 0).r)
  {
    discard;
  }
  vec2 uv = segment.xy * scalarToTexture.x + scalarToTexture.y;
  float lw = max(segment.z, 0.0);
  vec4 color = vec4(0.0);
  if (volumeMode == 1)
  {
    color = texture(volumeTable, vec3(uv, lw * lengthToTexture.x + lengthToTexture.y));
  }
  else if (volumeMode == 2)
  {
    vec4 c2 = texture(volumeTable, vec3(uv, 0.5));
    float f = lw * inverseMeanLength;
    if (f * c2.a > 1.0)
    {
      f = 1.0 / c2.a;
    }
    color = f * c2;
  }
  if (useIso != 0)
  {
    vec4 iso = texture(isoTable, vec3(uv, 0.5));
    color = color + (1.0 - color.a) * iso;
  }
  gl_FragData[0] = color;
}
