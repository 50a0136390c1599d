//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// gumAdaptiveTextureLookup.glsl: the lookup of an adaptive volume texture (thesis §5.3,
// Eqs. 5.1-5.3 with the thesis's corrected factors n_s (b_s - 1) / n'_s, not the published
// paper's reciprocal ones). It mirrors gum::detail::AdaptiveLookupWithFactors
// (Filters/Core/gum/AdaptiveVolumeTexture.cxx) line by line, so the CPU function is what the
// tests check; keep the two identical.
//
// gumAdaptiveIndex:  n_s x n_t x n_r RGBA32F texels (nearest): (s'_o, t'_o, r'_o) = the block's
//                    first packed texel / packed size, a = m = 2^-level
// gumAdaptivePacked: n'_s x n'_t x n'_r R32F (or native R8/R16) texels, every block (b - 1) m + 1 texels per edge
//                    (replicated faces included); fetched texel by texel, because hardware
//                    trilinear filtering uses 8-bit fixed-point weights
// s: texture coordinate in [0, 1]^3 over the padded domain, s = x / (n_s (b - 1)) for a point x
//    in voxel units.

uniform highp sampler3D gumAdaptiveIndex;
uniform highp sampler3D gumAdaptivePacked;
uniform ivec3 gumAdaptiveIndexSize;  // n_s, n_t, n_r
uniform ivec3 gumAdaptivePackedSize; // n'_s, n'_t, n'_r
uniform int gumAdaptiveBlockSize;    // b
// value = fetched * scale + shift: 1 and 0 for R32F; for native 8/16-bit texels uploaded as
// UNORM (SNORM) R8/R16, the type's maximum and 0 (the CPU function holds the values themselves)
uniform float gumAdaptiveTexelScale;
uniform float gumAdaptiveTexelShift;

float gumAdaptiveTexel(ivec3 i)
{
  return texelFetch(gumAdaptivePacked, i, 0).r * gumAdaptiveTexelScale + gumAdaptiveTexelShift;
}

float gumAdaptiveLookupWithFactors(vec3 s, vec3 k)
{
  vec3 n = vec3(gumAdaptiveIndexSize);
  vec3 np = vec3(gumAdaptivePackedSize);
  // Eq. 5.1: the index cell and its origin (s_o, t_o, r_o)
  ivec3 cell = clamp(ivec3(floor(s * n)), ivec3(0), gumAdaptiveIndexSize - 1);
  vec3 so = vec3(cell) / n;
  vec4 e = texelFetch(gumAdaptiveIndex, cell, 0);
  float m = e.a;
  // Eqs. 5.2, 5.3: packed coordinates, + half a texel (texel centres)
  vec3 sp = e.rgb + (s - so) * m * k + 0.5 / np;
  // trilinear interpolation from eight texel fetches, the texel kept inside the block
  int ext = int(m * float(gumAdaptiveBlockSize - 1) + 0.5);
  vec3 u = sp * np - 0.5;
  ivec3 i0 = ivec3(floor(e.rgb * np + 0.5));
  ivec3 i = clamp(ivec3(floor(u)), i0, i0 + ext - 1);
  vec3 f = clamp(u - vec3(i), 0.0, 1.0);
  float c00 = mix(gumAdaptiveTexel(i + ivec3(0, 0, 0)), gumAdaptiveTexel(i + ivec3(1, 0, 0)), f.x);
  float c10 = mix(gumAdaptiveTexel(i + ivec3(0, 1, 0)), gumAdaptiveTexel(i + ivec3(1, 1, 0)), f.x);
  float c01 = mix(gumAdaptiveTexel(i + ivec3(0, 0, 1)), gumAdaptiveTexel(i + ivec3(1, 0, 1)), f.x);
  float c11 = mix(gumAdaptiveTexel(i + ivec3(0, 1, 1)), gumAdaptiveTexel(i + ivec3(1, 1, 1)), f.x);
  float c0 = mix(c00, c10, f.y);
  float c1 = mix(c01, c11, f.y);
  return mix(c0, c1, f.z);
}

float gumAdaptiveLookup(vec3 s)
{
  // the constant factors n_s (b_s - 1) / n'_s of Eqs. 5.2 and 5.3 (thesis §5.3.1)
  float b1 = float(gumAdaptiveBlockSize - 1);
  vec3 k = vec3(gumAdaptiveIndexSize) * b1 / vec3(gumAdaptivePackedSize);
  return gumAdaptiveLookupWithFactors(s, k);
}

// The same lookup with the GPU's trilinear filter instead of eight fetches (the packed texture
// is then sampled with GL_LINEAR): Eqs. 5.1-5.3 as above, the packed coordinate clamped to the
// block's first and last texel centres, so the filter never reaches a neighbour's texels, and
// one filtered fetch. As fast as a full texture's lookup plus one index fetch, and with the
// hardware's filter weights, as a full texture has (8-bit fixed point on many GPUs, float on
// llvmpipe); there is no CPU mirror of it (gumPreIntegratedVolumeMapper's
// AdaptiveHardwareFiltering; off, the mapper uses gumAdaptiveLookup).
float gumAdaptiveLookupFiltered(vec3 s)
{
  vec3 n = vec3(gumAdaptiveIndexSize);
  vec3 np = vec3(gumAdaptivePackedSize);
  ivec3 cell = clamp(ivec3(floor(s * n)), ivec3(0), gumAdaptiveIndexSize - 1);
  vec3 so = vec3(cell) / n;
  vec4 e = texelFetch(gumAdaptiveIndex, cell, 0);
  float b1 = float(gumAdaptiveBlockSize - 1);
  vec3 sp = e.rgb + (s - so) * e.a * (n * b1 / np) + 0.5 / np;
  float ext = floor(e.a * b1 + 0.5);
  sp = clamp(sp, e.rgb + 0.5 / np, e.rgb + (ext + 0.5) / np);
  return texture(gumAdaptivePacked, sp).r * gumAdaptiveTexelScale + gumAdaptiveTexelShift;
}
