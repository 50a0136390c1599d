//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// gum pre-integrated projected tetrahedra: copies the float image of the volume (premultiplied,
// possibly at a reduced LOD resolution) into the current viewport with a full-viewport quad;
// the blend state decides how (over the scene, or added for a cyclic cluster, Eq. 4.1).
uniform sampler2D image;
in vec2 texCoord; // [0, 1]^2 over the viewport (vtkOpenGLQuadHelper's vertex shader)
//VTK::Output::Dec
void main()
{
  gl_FragData[0] = texture(image, texCoord);
}
