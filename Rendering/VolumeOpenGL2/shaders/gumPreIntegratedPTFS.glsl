//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// gum pre-integrated projected tetrahedra, exact per-fragment mode: fragment shader.
// The fragment lies on the face its ray enters through (back faces are culled). The exit is the
// nearest of the other faces' planes along the ray (thesis §3.3, Fig. 3.14); s_f, s_b come from
// the cell's linear function, l is converted to world length, the ray is clipped at the depth of
// the opaque geometry already drawn, and the segment's premultiplied colour and opacity are
// integrated across the transfer function's control points (EXACT, GUM_VOLUME_MODE 3) or
// looked up in the pre-integration table (Eq. 3.1 or the 2D table of Eq. 3.2), mixed with the
// isosurfaces when isovalues are set (thesis §3.1.2): from the isosurface table (TABLE), or the
// isovalues the segment crosses are found here (gumIsoCrossingsFS.glsl, inserted with the
// tables; FLAT: unlit; SMOOTH: each lit at its crossing with the per-vertex gradients
// interpolated there, a per-cell affine field, and a headlight); EXACT composites each crossing
// at its place between the pieces of volume.
// The mapper compiles one variant per scene kind, defining before this text GUM_PERSPECTIVE
// (0/1), GUM_VOLUME_MODE (see gumPTTablesFS.glsl, inserted with them), GUM_ISO (0 none, 1 the
// isosurface table, 2 crossings per fragment and lit, 3 the same unlit) and GUM_SCENE_DEPTH
// (0/1): a software rasteriser such as llvmpipe executes both sides of every branch under a
// mask, so unused table lookups would cost every fragment.
in vec3 positionMC;
flat in vec4 plane0;
flat in vec4 plane1;
flat in vec4 plane2;
flat in vec4 plane3;
flat in vec4 linearFunction;
flat in vec2 scalarRange;
flat in int entryFace;
flat in int cellId;

uniform vec3 eyeMC;            // perspective: rays from eyeMC; else parallel along directionMC
uniform vec3 directionMC;
uniform mat3 modelToWorld;     // linear part of the volume's matrix (world lengths)
uniform sampler2D sceneDepth;  // depth of the opaque scene, same pixels as this framebuffer
uniform mat4 DCMCMatrix;       // clip -> shifted data coordinates
uniform vec4 fragToNDC;        // ndc.xy = gl_FragCoord.xy * fragToNDC.xy + fragToNDC.zw

//VTK::Output::Dec

#if GUM_ISO == 2 || GUM_ISO == 3
// the volume between two crossings (gumCompositeWithIsos): EXACT across the control points;
// without EXACT the crossings are composited alone (never called)
vec4 gumIsoVolumeSegment(float sf, float sb, float l)
{
#if GUM_VOLUME_MODE == 3
  return gumExactSegment(sf, sb, l);
#else
  return vec4(0.0);
#endif
}
#endif

float exitDistance(vec4 plane, vec3 p, vec3 r, float best)
{
  float den = dot(plane.xyz, r);
  return den > 0.0 ? min(best, (plane.w - dot(plane.xyz, p)) / den) : best;
}

void main()
{
  vec3 p = positionMC;
#if GUM_PERSPECTIVE
  vec3 r = normalize(p - eyeMC);
#else
  vec3 r = directionMC;
#endif
  vec4 face =
    entryFace == 0 ? plane0 : (entryFace == 1 ? plane1 : (entryFace == 2 ? plane2 : plane3));
  if (dot(face.xyz, r) >= 0.0)
  {
    discard; // not an entry face (culling disagreed with the ray: edge-on)
  }
  float t = 3.0e38;
  t = exitDistance(plane0, p, r, t);
  t = exitDistance(plane1, p, r, t);
  t = exitDistance(plane2, p, r, t);
  t = exitDistance(plane3, p, r, t);
  float l = t < 1.0e38 ? max(t, 0.0) : 0.0;
#if GUM_SCENE_DEPTH
  {
    float z = texelFetch(sceneDepth, ivec2(gl_FragCoord.xy), 0).r;
    if (z < 1.0)
    {
      vec4 q = DCMCMatrix * vec4(gl_FragCoord.xy * fragToNDC.xy + fragToNDC.zw, 2.0 * z - 1.0, 1.0);
      float tq = dot(q.xyz / q.w - p, r);
      if (tq <= 0.0)
      {
        discard; // the cell is behind the opaque surface here
      }
      l = min(l, tq);
    }
  }
#endif
  float sf = clamp(dot(linearFunction.xyz, p) + linearFunction.w, scalarRange.x, scalarRange.y);
  float sb = clamp(dot(linearFunction.xyz, p + l * r) + linearFunction.w, scalarRange.x,
    scalarRange.y);
  float lw = l * length(modelToWorld * r);
  vec2 uv = gumTableCoordinates(sf, sb);
#if GUM_VOLUME_MODE == 3 && (GUM_ISO == 2 || GUM_ISO == 3)
  // EXACT with the crossings found here: the volume between them is integrated across the
  // control points and composited with each isosurface at its place below
  vec4 color = vec4(0.0);
#elif GUM_VOLUME_MODE == 3 && GUM_ISO == 1
  // EXACT with the isosurface table: the volume in front of the first isovalue crossed, then
  // the isosurfaces (the exact form of the iso-stopped table, thesis §3.1.2)
  float stop = gumFirstIsoCrossed(sf, sb);
  vec4 color = gumExactSegment(sf, stop, sb != sf ? lw * ((stop - sf) / (sb - sf)) : lw);
#elif GUM_VOLUME_MODE == 3
  vec4 color = gumExactSegment(sf, sb, lw); // across the control points (EXACT)
#else
  vec4 color = gumVolumeSegment(uv, lw);
#endif
#if GUM_ISO == 2 || GUM_ISO == 3
  {
    // the crossings in (s_f, s_b] (resp. [s_b, s_f)), front to back, as the isosurface table
    // counts them (gumIsoCrossingsFS.glsl)
    gumShadeCell = cellId;
    gumShadeFrom = p;
    gumShadeTo = p + l * r;
    gumShadeView = normalize(modelToWorld * r);
#if GUM_VOLUME_MODE == 3
    gumCompositeWithIsos(sf, sb, lw, true, color); // the volume between them too
#else
    // without EXACT the isosurfaces are composited behind the whole segment's volume
    vec4 iso = vec4(0.0);
    gumCompositeWithIsos(sf, sb, lw, false, iso);
    color = color + (1.0 - color.a) * iso;
#endif
  }
#elif GUM_ISO == 1
  {
    // the volume in front of the first isosurface (iso-stopped table), then the isosurfaces
    color = color + (1.0 - color.a) * gumIsoTableSegment(uv);
  }
#endif
  gl_FragData[0] = color;
}
