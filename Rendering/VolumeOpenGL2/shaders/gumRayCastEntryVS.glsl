//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// gum tetrahedral ray casting, entry pass: the boundary faces of the mesh (three vertices per
// face, each with the face's id 4 cell + face) and, in the first pass, the near plane's cut
// through the cells it cuts (id -(cell + 1)), nudged just behind the near clipping plane so
// that it is not clipped.
in vec3 vertexMC;
in int faceIn;
uniform mat4 MCDCMatrix; // shifted data coordinates -> clip
out vec3 positionMC;
flat out int faceRef;
void main()
{
  positionMC = vertexMC;
  faceRef = faceIn;
  gl_Position = MCDCMatrix * vec4(vertexMC, 1.0);
  if (faceIn < 0)
  {
    gl_Position.z = -0.99999 * gl_Position.w;
  }
}
