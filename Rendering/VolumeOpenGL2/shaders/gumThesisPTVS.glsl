//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// gum pre-integrated projected tetrahedra, THESIS_PT mode (thesis §3.1, Fig. 3.2): the
// Shirley-Tuchman triangles of each projected cell, computed on the CPU in normalised device
// coordinates, with (s_f, s_b, l) per vertex: the thick point's values, and (s, s, 0) at the
// silhouette. They are interpolated linearly in screen space (noperspective), as fixed-function
// hardware did: exact for orthographic views, an approximation under perspective.
in vec3 vertexNDC;
in vec3 segmentIn; // s_f, s_b, l (world length)
noperspective out vec3 segment;
void main()
{
  segment = segmentIn;
  gl_Position = vec4(vertexNDC, 1.0);
}
