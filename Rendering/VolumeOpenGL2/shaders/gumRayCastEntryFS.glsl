//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// gum tetrahedral ray casting, entry pass (one depth peel): of the boundary faces the pixel's
// ray enters the mesh through (n . r < 0, decided by the face plane, not by the winding) and
// that lie behind the ray's last exit, the depth test keeps the nearest; its ray parameter,
// cell and face go to the entry target: (t, cell / 4096, cell % 4096, face) - two float parts
// keep cell ids exact beyond 2^24. Rays already finished (opaque, step limit) take no entry.
// Fragments of the near plane's cut (faceRef < 0) start their ray inside the cell they belong
// to, at depth 0 (face 4: none).
in vec3 positionMC;
flat in int faceRef;
//VTK::Output::Dec
void main()
{
  vec4 state = texelFetch(rayState, ivec2(gl_FragCoord.xy), 0);
  if (mod(state.z, 8.0) != 0.0)
  {
    discard; // done (opaque, step limit) or paused (progressive refinement)
  }
  vec3 o, r;
  gumPixelRay(gl_FragCoord.xy, o, r);
  if (faceRef < 0)
  {
    // the near plane's cut through cell -(faceRef + 1): the ray starts inside that cell, on
    // the near plane, through no face (4), in front of every boundary face
    int inside = -(faceRef + 1);
    gl_FragDepth = 0.0;
    gl_FragData[0] = vec4(dot(positionMC - o, r), float(inside >> 12), float(inside & 4095), 4.0);
    return;
  }
  gl_FragDepth = gl_FragCoord.z;
  int cell = faceRef >> 2;
  int face = faceRef & 3;
  vec4 plane = texelFetch(planes, 4 * cell + face);
  if (!(dot(plane.xyz, r) < 0.0))
  {
    discard; // not an entry face (or a flat cell's)
  }
  float t = dot(positionMC - o, r);
  if (!(t > state.x))
  {
    discard; // in front of the last exit: already walked
  }
  gl_FragData[0] = vec4(t, float(cell >> 12), float(cell & 4095), float(face));
}
