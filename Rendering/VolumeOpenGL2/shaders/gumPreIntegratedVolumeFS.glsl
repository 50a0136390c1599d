//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// gum pre-integrated volume ray casting (thesis §5.1, pre-integrated texture-based rendering as
// ray casting): the pixel's ray through the volume's bounding box in point-index coordinates
// (point (i, j, k) at (i, j, k); the box is [0, n - 1]^3), from the near plane (the camera may
// be inside the box) to the box's exit or the opaque scene (GUM_SCENE_DEPTH). Trilinear samples
// at t_k = t_in + k dt, dt the world step Delta over the world length of a unit of t; each pair
// (s_f, s_b) of consecutive samples is a segment of length Delta with s linear along it,
// integrated exactly across the transfer function's control points (GUM_MODE 0:
// gumLinearPieceIntegralFS.glsl, thesis Eq. 3.1 / §2.4.1) or looked up in the 2D table of the
// constant length Delta (GUM_MODE 1; the last, shorter segment by opacity correction), and
// composited front to back (Eq. 2.6). Segments with a NaN / Inf end add nothing.
// Empty-space skipping (GUM_SKIP): at a sample in a block whose scalar range is transparent the
// ray jumps to its last sample position t_k inside that block (the same positions as without
// skipping: those segments add nothing). The ray stops at terminationOpacity or maximumSamples.
// Outputs: premultiplied RGBA; the ray's counters (samples, block skips, terminated, 1).
uniform mat4 DCMCMatrix;  // clip -> point-index coordinates
uniform vec4 fragToNDC;   // ndc.xy = gl_FragCoord.xy * fragToNDC.xy + fragToNDC.zw
uniform mat3 indexToWorld; // linear part: world lengths
uniform sampler3D volume;  // R32F, linear, clamped (TextureMode FULL)
uniform vec3 adaptiveToTexture; // GUM_ADAPTIVE: point index -> s of gumAdaptiveLookup
uniform vec3 dimensions;   // points per axis
uniform usampler3D blocks; // R8UI per block: 1 integrate, 0 transparent
uniform vec3 blockCounts;
uniform float blockSize;   // cells per block edge
uniform float sampleDistance; // Delta, world units
uniform float terminationOpacity;
uniform int maximumSamples;
uniform sampler2D sceneDepth; // GUM_SCENE_DEPTH: the opaque scene's depth, this target's pixels
uniform sampler3D volumeTable; // GUM_MODE 1: the 2D table of length Delta (one slice)
uniform vec2 scalarToTexture;  // GUM_MODE 1: u = s * x + y

//VTK::Output::Dec

// s at point-index position p: FULL's hardware-trilinear texture, or (GUM_ADAPTIVE) the adaptive
// texture's lookup (thesis §5.3, Eqs. 5.1-5.3; gumAdaptiveTextureLookup.glsl)
float gumSample(vec3 p)
{
#if GUM_ADAPTIVE == 2
  return gumAdaptiveLookupFiltered(p * adaptiveToTexture);
#elif GUM_ADAPTIVE
  return gumAdaptiveLookup(p * adaptiveToTexture);
#else
  return texture(volume, (p + 0.5) / dimensions).r;
#endif
}

bool gumFinite(float s)
{
  return !isnan(s) && !isinf(s);
}

// premultiplied colour and opacity of the segment sf -> sb of world length l
vec4 gumPair(float sf, float sb, float l)
{
#if GUM_MODE == 0
  return gumExactSegment(sf, sb, l);
#else
  vec4 c = texture(volumeTable, vec3(vec2(sf, sb) * scalarToTexture.x + scalarToTexture.y, 0.5));
  if (l < sampleDistance && c.a > 0.0)
  {
    // the shorter last segment: opacity correction 1 - (1 - a)^(l / Delta), same colour ratio
    float a = 1.0 - pow(max(1.0 - c.a, 0.0), l / sampleDistance);
    c = vec4(c.rgb * (a / c.a), a);
  }
  return c;
#endif
}

// exit parameter of the ray o + t d (inverse direction inv) from the box [lo, hi]
float gumExit(vec3 o, vec3 inv, vec3 lo, vec3 hi)
{
  vec3 ta = (lo - o) * inv;
  vec3 tb = (hi - o) * inv;
  vec3 t = max(ta, tb);
  return min(min(t.x, t.y), t.z);
}

void main()
{
  vec2 ndc = gl_FragCoord.xy * fragToNDC.xy + fragToNDC.zw;
  vec4 a = DCMCMatrix * vec4(ndc, -1.0, 1.0);
  vec4 b = DCMCMatrix * vec4(ndc, 1.0, 1.0);
  vec3 o = a.xyz / a.w;
  vec3 d = b.xyz / b.w - o; // t in [0, 1]: near to far plane
  vec3 dd = vec3(abs(d.x) < 1.0e-30 ? 1.0e-30 : d.x, abs(d.y) < 1.0e-30 ? 1.0e-30 : d.y,
    abs(d.z) < 1.0e-30 ? 1.0e-30 : d.z);
  vec3 inv = 1.0 / dd;
  vec3 boxMax = dimensions - 1.0;
  vec3 t0 = (vec3(0.0) - o) * inv;
  vec3 t1 = (boxMax - o) * inv;
  vec3 tlo = min(t0, t1);
  vec3 thi = max(t0, t1);
  float tIn = max(max(tlo.x, tlo.y), max(tlo.z, 0.0));
  float tOut = min(min(thi.x, thi.y), thi.z);
#if GUM_SCENE_DEPTH
  {
    float z = texelFetch(sceneDepth, ivec2(gl_FragCoord.xy), 0).r;
    if (z < 1.0)
    {
      vec4 q = DCMCMatrix * vec4(ndc, 2.0 * z - 1.0, 1.0);
      tOut = min(tOut, dot(q.xyz / q.w - o, d) / dot(d, d));
    }
  }
#endif
  if (!(tOut > tIn))
  {
    discard;
  }
  float lengthPerT = length(indexToWorld * d);
  float dt = sampleDistance / lengthPerT;
  vec4 color = vec4(0.0);
  int k = 0;
  float t = tIn;
  float s0 = gumSample(o + t * d);
  int samples = 1;
  int skips = 0;
  float terminated = 0.0;
  bool done = false;
  while (!done)
  {
#if GUM_SKIP
    {
      vec3 p = o + t * d;
      ivec3 block = clamp(ivec3(floor(p / blockSize)), ivec3(0), ivec3(blockCounts) - 1);
      if (texelFetch(blocks, block, 0).r == 0u)
      {
        vec3 lo = vec3(block) * blockSize;
        float tb = gumExit(o, inv, lo, min(lo + blockSize, boxMax));
        int k2 = int(floor((tb - tIn) / dt));
        if (k2 > k)
        {
          ++skips;
          k = k2;
          t = tIn + float(k2) * dt;
          done = t >= tOut; // the rest of the ray lies in this block
          if (!done)
          {
            s0 = gumSample(o + t * d);
            ++samples;
          }
        }
      }
    }
#endif
    if (!done)
    {
      float tn = tIn + float(k + 1) * dt;
      bool last = tn >= tOut;
      tn = last ? tOut : tn;
      float s1 = gumSample(o + tn * d);
      ++samples;
      float l = (tn - t) * lengthPerT;
      if (l > 0.0 && gumFinite(s0) && gumFinite(s1))
      {
        vec4 c = gumPair(s0, s1, l);
        color += (1.0 - color.a) * c;
      }
      terminated = color.a >= terminationOpacity ? 1.0 : 0.0;
      done = last || terminated > 0.0 || samples >= maximumSamples;
      s0 = s1;
      t = tn;
      ++k;
    }
  }
  gl_FragData[0] = color;
  gl_FragData[1] = vec4(float(samples), float(skips), terminated, 1.0);
}
