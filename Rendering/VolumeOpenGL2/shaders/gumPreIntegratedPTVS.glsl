//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// gum pre-integrated projected tetrahedra, exact per-fragment mode: vertex shader.
// Draws 4 indexed vertices per sorted slot (gl_VertexID = 4 slot + corner; the element buffer
// holds each slot's 4 faces); everything comes from buffer textures, so a new order costs only
// the upload of the order itself.
//  order:     R32I, the cell of each slot, back to front
//  corners:   RGBA32I, 1 texel per cell: its 4 point ids (face 0's three, then the fourth)
//  points:    RGBA32F, xyz (shifted data coordinates) and scalar
//  planes:    RGBA32F, 4 texels per cell: (outward unit normal, offset) of the face whose last
//             (provoking) vertex is corner k, k = 0..3
//  functions: RGBA32F, 2 texels per cell: (gradient, constant), (min, max, 0, 0)
uniform isamplerBuffer order;
uniform isamplerBuffer corners;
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
  int slot = gl_VertexID / 4;
  int corner = gl_VertexID - 4 * slot;
  int cell = texelFetch(order, slot).r;
  ivec4 ids = texelFetch(corners, cell);
  int pid = corner == 0 ? ids.x : (corner == 1 ? ids.y : (corner == 2 ? ids.z : ids.w));
  vec4 p = texelFetch(points, pid);
  positionMC = p.xyz;
  plane0 = texelFetch(planes, 4 * cell);
  plane1 = texelFetch(planes, 4 * cell + 1);
  plane2 = texelFetch(planes, 4 * cell + 2);
  plane3 = texelFetch(planes, 4 * cell + 3);
  linearFunction = texelFetch(functions, 2 * cell);
  scalarRange = texelFetch(functions, 2 * cell + 1).xy;
  entryFace = corner; // read from the provoking vertex: the face drawn
  cellId = cell;
  gl_Position = MCDCMatrix * vec4(p.xyz, 1.0);
}
