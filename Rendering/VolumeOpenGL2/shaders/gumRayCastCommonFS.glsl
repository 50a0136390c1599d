// SPDX-License-Identifier: BSD-3-Clause
// gum tetrahedral ray casting: what its entry and walk fragment shaders share (the mapper
// inserts this text after the first line, with gumPTTablesFS.glsl). The ray of a pixel, in the
// shifted data coordinates of the mesh buffers: orthographic rays start on the near plane and
// run along the view direction, perspective rays start at the eye; both shaders compute it
// from gl_FragCoord the same way, so the entry's ray parameter and the walk's agree. The ray is
// set up on the host in double, affine in the fragment coordinates (x, y): origin = rayOrigin +
// x rayOriginDx + y rayOriginDy (the eye, or the near-plane point), direction = rayDirection +
// x rayDirectionDx + y rayDirectionDy (the eye to the near-plane point, or the view direction),
// so no near point from a float inverse projection is subtracted from the eye (that lost
// precision by about |eye| / near).
uniform mat4 DCMCMatrix;   // clip -> shifted data coordinates (the scene's depth)
uniform vec4 fragToNDC;    // ndc.xy = gl_FragCoord.xy * fragToNDC.xy + fragToNDC.zw
uniform vec3 rayOrigin;
uniform vec3 rayOriginDx;
uniform vec3 rayOriginDy;
uniform vec3 rayDirection;
uniform vec3 rayDirectionDx;
uniform vec3 rayDirectionDy;
uniform samplerBuffer planes;     // RGBA32F, 4 texels per cell: (outward unit n_i, d_i)
uniform isamplerBuffer neighbors; // RGBA32I, 1 texel per cell: 4 a_{t,i} + f_{t,i}, or -1
uniform samplerBuffer functions;  // RGBA32F, 1 texel per cell: (g_t, ghat_t)
uniform usamplerBuffer cellState; // R8UI, 1 texel per cell: 1 integrate, 0 walk through
uniform sampler2D rayState;       // per pixel: last exit t, steps, done (1 opaque, 2 step
                                  // limit, 3 scene, 4 paused) + 8 x stuck walks, steps skipped
                                  // (state 0)

void gumPixelRay(vec2 frag, out vec3 origin, out vec3 direction)
{
  origin = rayOrigin + frag.x * rayOriginDx + frag.y * rayOriginDy;
  direction = normalize(rayDirection + frag.x * rayDirectionDx + frag.y * rayDirectionDy);
}
