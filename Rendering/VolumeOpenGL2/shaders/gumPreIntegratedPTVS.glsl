//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// gum pre-integrated projected tetrahedra, exact per-fragment mode: vertex shader.
// Draws 12 vertices (4 face triangles) per sorted slot; everything comes from buffer textures
// indexed by gl_VertexID, so a new order costs only the upload of the order itself.
//  order:     R32I, the cell of each slot, back to front
//  triangles: RGBA32I, 3 texels per cell: the 12 point ids of its faces (CCW from outside)
//  points:    RGBA32F, xyz (shifted data coordinates) and scalar
//  planes:    RGBA32F, 4 texels per cell: (outward unit normal, offset) of each face
//  functions: RGBA32F, 2 texels per cell: (gradient, constant), (min, max, 0, 0)
uniform isamplerBuffer order;
uniform isamplerBuffer triangles;
uniform samplerBuffer points;
uniform samplerBuffer planes;
uniform samplerBuffer functions;
uniform mat4 MCDCMatrix; // shifted data coordinates -> clip coordinates

out vec3 positionMC;
flat out vec4 plane0;
flat out vec4 plane1;
flat out vec4 plane2;
flat out vec4 plane3;
flat out vec4 linearFunction;
flat out vec2 scalarRange;
flat out int entryFace;
flat out int cellId;

void main()
{
  int slot = gl_VertexID / 12;
  int corner = gl_VertexID - 12 * slot;
  int cell = texelFetch(order, slot).r;
  ivec4 ids = texelFetch(triangles, 3 * cell + corner / 4);
  int k = corner - 4 * (corner / 4);
  int pid = k == 0 ? ids.x : (k == 1 ? ids.y : (k == 2 ? ids.z : ids.w));
  vec4 p = texelFetch(points, pid);
  positionMC = p.xyz;
  plane0 = texelFetch(planes, 4 * cell);
  plane1 = texelFetch(planes, 4 * cell + 1);
  plane2 = texelFetch(planes, 4 * cell + 2);
  plane3 = texelFetch(planes, 4 * cell + 3);
  linearFunction = texelFetch(functions, 2 * cell);
  scalarRange = texelFetch(functions, 2 * cell + 1).xy;
  entryFace = corner / 3;
  cellId = cell;
  gl_Position = MCDCMatrix * vec4(p.xyz, 1.0);
}
