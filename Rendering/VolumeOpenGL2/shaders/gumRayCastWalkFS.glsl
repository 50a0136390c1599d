//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// gum tetrahedral ray casting, walk pass (thesis §3.3): a full-viewport pass; every pixel with
// an entry from the entry pass walks its ray cell to cell until it leaves the mesh through a
// boundary face. Per cell: the exit is the nearest crossing with the planes of the faces other
// than the entry face that the ray leaves through (n_i . r > 0); t never decreases; the segment
// from t to the exit has s_f, s_b from the cell's linear function and world length l, and its
// premultiplied colour and opacity are integrated across the transfer function's control
// points (GUM_VOLUME_MODE 3, EXACT, thesis §3.2 Eq. 3.1, the shared gumExactSegment) or read
// from the 3D pre-integration table (GUM_VOLUME_MODE 1, TABLE), composited front to back:
// C += (1 - A) c, A += (1 - A) a. Cells whose state byte is 0 (imaginary, transparent, NaN,
// flat) are walked through without integrating. With GUM_ISO 1 (isovalues set), cells whose
// state has bit 2 composite the flat isosurfaces they cross between the pieces of volume.
// A ray from the near plane's cut (entry face 4) starts inside its cell through no face.
// Progressive refinement: a ray reaching pauseSteps (its steps, all walks) pauses (done 4) with
// the cell it would walk next in the resume target; a pass with `resume` 1 goes on from there.
// Outputs: the image so far, the ray's state (exit t, steps, done flag + 8 x stuck walks,
// steps through cells not integrated: empty-space skipping) and the resume target (paused,
// cell / 4096, cell % 4096, entry face); the pass reads the previous ones.
in vec2 texCoord;
uniform sampler2D entry;     // from the entry pass; w < 0: no entry
uniform sampler2D imageIn;   // premultiplied RGBA so far
uniform mat3 modelToWorld;   // linear part of the volume's matrix (world lengths)
uniform int maximumSteps;    // per ray, all walks together
uniform float terminationOpacity;
uniform int startCell;        // perspective, eye inside the mesh: its cell, else -1
uniform int firstPeel;        // 1 in the first walk pass: rays from startCell start at the eye
uniform int useSceneDepth;    // 1: stop at the opaque scene's depth
uniform sampler2D sceneDepth; // the scene's depth buffer (window coordinates in [0, 1])
uniform sampler2D resumeIn;   // paused rays: (1, cell / 4096, cell % 4096, entry face)
uniform int resume;           // 1: only paused rays walk, from their resume texel
uniform int pauseSteps;       // a ray pauses once its steps reach this (progressive frames)
uniform int jumpTransparent;  // 1: a walk ends where it would enter a cell of state 0
//VTK::Output::Dec

// whether crossing into neighbour reference `a` (4 cell + face, or -1) leaves the mesh or,
// jumping over transparent cells, the region of cells with a nonzero state
bool gumLeavesRegion(int a)
{
  return a < 0 || (jumpTransparent != 0 && texelFetch(cellState, a >> 2).r == 0u);
}

// the volume of the segment sf -> sb of world length l: EXACT across the transfer function's
// control points (gumLinearPieceIntegralFS.glsl), else from the 3D table
vec4 gumIsoVolumeSegment(float sf, float sb, float l)
{
#if GUM_VOLUME_MODE == 3
  return gumExactSegment(sf, sb, l);
#else
  return gumVolumeSegment(vec2(sf, sb) * scalarToTexture.x + scalarToTexture.y, l);
#endif
}

void main()
{
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  if (texCoord.x < -1.0)
  {
    discard; // never: keeps the quad's texture coordinate (and its vertex attribute) alive
  }
  vec4 color = texelFetch(imageIn, pixel, 0);
  vec4 state = texelFetch(rayState, pixel, 0);
  vec4 e = texelFetch(entry, pixel, 0);
  vec4 paused = texelFetch(resumeIn, pixel, 0);
  // a camera inside the mesh: in the first pass every ray starts in the eye's cell at t = 0
  // (through no face) instead of at a boundary entry
  bool fromEye = startCell >= 0 && firstPeel != 0 && resume == 0;
  bool resumed = resume != 0 && mod(state.z, 8.0) == 4.0;
  if (resumed)
  {
    // a paused ray goes on at its last exit, in the cell it would have walked next
    e = vec4(state.x, paused.y, paused.z, paused.w);
    state.z -= 4.0;
  }
  if (!resumed && ((e.w < 0.0 && !fromEye) || mod(state.z, 8.0) != 0.0 || resume != 0))
  {
    gl_FragData[0] = color;
    gl_FragData[1] = state;
    gl_FragData[2] = paused;
    return;
  }
  if (fromEye)
  {
    e = vec4(0.0, 0.0, 0.0, -1.0);
  }
  int cell = fromEye ? startCell : int(e.y) * 4096 + int(e.z);
  int entryFace = int(e.w);
  vec3 o, r;
  gumPixelRay(gl_FragCoord.xy, o, r);
  o += e.x * r; // ray parameters from the entry point: small numbers inside the mesh
  // opaque geometry: the ray stops at the scene's depth (the point unprojected from the depth
  // buffer, its parameter along the unit direction r)
  float tStop = 3.0e38;
  if (useSceneDepth != 0)
  {
    float z = texelFetch(sceneDepth, pixel, 0).r;
    if (z < 1.0)
    {
      vec4 q = DCMCMatrix * vec4(gl_FragCoord.xy * fragToNDC.xy + fragToNDC.zw, 2.0 * z - 1.0, 1.0);
      tStop = dot(q.xyz / q.w - o, r);
    }
  }
  float lengthScale = length(modelToWorld * r);
  float slack = 1.0e-5 * abs(e.x) + 1.0e-30; // rounding of the plane crossings, relative
  float t = 0.0;
  int steps = int(state.y);
  float done = 0.0;
  float stuck = floor(state.z / 8.0);
  float skipped = state.w;
  for (;;)
  {
    if (steps >= pauseSteps && steps < maximumSteps)
    {
      done = 4.0; // paused: this frame's steps are spent; `cell` and `entryFace` are next
      break;
    }
    if (steps >= maximumSteps)
    {
      done = 2.0;
      break;
    }
    ++steps;
    float tExit = 3.0e38;
    int exitFace = -1;
    vec4 tj = vec4(3.0e38);
    for (int j = 0; j < 4; ++j)
    {
      vec4 p = texelFetch(planes, 4 * cell + j);
      float den = dot(p.xyz, r);
      if (j != entryFace && den > 0.0)
      {
        tj[j] = (p.w - dot(p.xyz, o)) / den;
        if (tj[j] < tExit)
        {
          tExit = tj[j];
          exitFace = j;
        }
      }
    }
    ivec4 across = texelFetch(neighbors, cell);
    if (exitFace >= 0 && gumLeavesRegion(across[exitFace]))
    {
      // tie rule at the boundary: where the ray passes (nearly) through an edge or vertex of
      // the boundary (of the mesh, or jumping, of the region integrated), a face into a
      // neighbour of the region that the ray leaves through within the rounding slack is
      // preferred to leaving (leaving would skip what lies behind, up to the next entry)
      for (int j = 0; j < 4; ++j)
      {
        if (tj[j] <= tExit + slack && !gumLeavesRegion(across[j]))
        {
          exitFace = j;
        }
      }
    }
    if (exitFace < 0)
    {
      stuck += 1.0; // no face to leave through (a cell without planes): end this walk
      break;
    }
    bool atStop = tExit >= tStop;
    tExit = max(atStop ? tStop : tExit, t);
    uint cellBits = texelFetch(cellState, cell).r;
    if (cellBits != 0u)
    {
      vec4 f = texelFetch(functions, cell);
      float sf = dot(f.xyz, o + t * r) + f.w;
      float sb = dot(f.xyz, o + tExit * r) + f.w;
#if GUM_ISO
      // bit 1: the volume is integrated; bit 2: the cell's scalar range holds an isovalue, whose
      // crossings are composited between the pieces of volume (gumIsoCrossingsFS.glsl)
      if ((cellBits & 2u) != 0u)
      {
        gumShadeCell = cell;
        gumShadeFrom = o + t * r;
        gumShadeTo = o + tExit * r;
        gumShadeView = normalize(modelToWorld * r);
        gumCompositeWithIsos(sf, sb, (tExit - t) * lengthScale, (cellBits & 1u) != 0u, color);
      }
      else
#endif
      {
        color += (1.0 - color.a) * gumIsoVolumeSegment(sf, sb, (tExit - t) * lengthScale);
      }
    }
    else
    {
      skipped += 1.0; // transparent (or imaginary, NaN, flat): walked, not integrated
    }
    t = tExit;
    if (atStop)
    {
      done = 3.0; // reached the opaque scene
      break;
    }
    if (color.a >= terminationOpacity)
    {
      done = 1.0;
      break;
    }
    int next = across[exitFace];
    if (gumLeavesRegion(next))
    {
      // left the mesh (or, jumping, the region integrated): the next entry pass looks behind t
      break;
    }
    cell = next >> 2;
    entryFace = next & 3;
  }
  gl_FragData[0] = color;
  // the next entry pass takes entries behind this exit, with a little slack (relative 1e-5):
  // where the ray leaves through a boundary face and re-enters at once (a concave edge or
  // vertex it passes through), rounding may put the re-entry a hair in front of the exit.
  // After a walk of (almost) zero length there is no slack, so a ray cannot take the same
  // entry again.
  float exitT = e.x + t;
  // a paused ray keeps its exact exit: it goes on from there in its next cell
  gl_FragData[1] = vec4(t > 2.0 * slack && done != 4.0 ? exitT - slack : exitT, float(steps),
    done + 8.0 * stuck, skipped);
  gl_FragData[2] = done == 4.0 ? vec4(1.0, float(cell >> 12), float(cell & 4095), float(entryFace))
                               : vec4(0.0);
}
