//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// gum pre-integrated projected tetrahedra, THESIS_PT mode: table lookup of the interpolated
// (s_f, s_b, l) (Eq. 3.1), fragments behind the opaque scene discarded. One variant per scene
// kind (GUM_VOLUME_MODE, GUM_ISO 0/1, GUM_SCENE_DEPTH, defined before this text with
// gumPTTablesFS.glsl), as in gumPreIntegratedPTFS.glsl.
noperspective in vec3 segment;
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
  vec2 uv = gumTableCoordinates(segment.x, segment.y);
  float lw = max(segment.z, 0.0);
  vec4 color = gumVolumeSegment(uv, lw);
#if GUM_ISO
  color = color + (1.0 - color.a) * gumIsoTableSegment(uv);
#endif
  gl_FragData[0] = color;
}
