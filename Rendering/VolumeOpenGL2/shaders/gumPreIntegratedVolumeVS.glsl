//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// gum pre-integrated volume ray casting (thesis §5.1): the faces of the volume's bounding box in
// point-index coordinates; the mapper culls the front faces, so every pixel whose ray meets the
// box gets one fragment, also with the camera inside the box.
in vec3 vertexMC;
uniform mat4 MCDCMatrix; // point-index coordinates -> clip
void main()
{
  gl_Position = MCDCMatrix * vec4(vertexMC, 1.0);
}
