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
// Exact cells (GUM_CELLS, EXACT mode): the trilinear field is a cubic along the ray inside a
// voxel cell, not the chord between two samples. A step whose blocks hold a control point
// strictly inside their range (block value 2) walks the voxel cells it crosses (3D DDA); a cell
// whose corner range holds one (or an isovalue) is integrated from its exact cubic s(w), built
// from the 8 corner values (texelFetch): cut at the cubic's extrema (monotone parts), at every
// control point / isovalue it crosses (safeguarded Newton), and each part between two crossings
// into m equal pieces so that the chord's deviation h^2/8 max|s''| stays below chordTolerance
// times the width of the transfer function's interval; every piece with the exact linear-piece
// integration (as the reference does with its quartic, thesis §2.4). Cells without one keep the
// chord (the transfer function is linear over their range), merged into one pair per step, so
// a step that meets no such cell gives the plain pair's value.
// HYBRID (GUM_MODE 2): every step one chord from the integral functions (integralTable,
// thesis Eqs. 2.10-2.12, self-attenuated colour); a step that starts in a cell flagged near a
// hot one (cellFlags bit 1: a feature point inside a cell's corner range within the step's
// reach, built on the CPU) walks its cells, the hot ones (bit 0) on their cubic cut at its
// extrema and feature crossings, in chords within chordTolerance; one flat loop as EXACT's.
// Isosurfaces (GUM_ISO): composited at their exact crossings in such cells, IsoColor where s
// runs up along the ray, IsoBackColor where it runs down, times their opacity (thesis §3.1.2,
// the semantics of the reference's flat isosurfaces); GUM_ISO_ONLY leaves the volume out.
// GUM_SHADE (the property's Shade): each crossing lit (thesis §5.1) with the analytic gradient
// of the voxel cell's trilinear field at the exact crossing (the gradient the cell's corner
// values define there; no extra fetches, the reference's gradient) by two-sided Blinn-Phong
// with up to 8 directional lights (gum::ShadeIsosurface, gum/IsosurfaceShading.h).
// Outputs: premultiplied RGBA; the ray's counters (samples, block skips, terminated, 1).
uniform mat4 DCMCMatrix;  // clip -> point-index coordinates (the scene's depth)
// The pixel's ray, set up on the host in double (the near-plane point is affine in the fragment
// coordinates): d = rayDirection + x rayDirectionDx + y rayDirectionDy (the eye to the near
// plane, or the parallel view direction), o = rayOrigin + x rayOriginDx + y rayOriginDy +
// rayFromEye d (perspective: the eye plus d; parallel: the near-plane point), at
// (x, y) = gl_FragCoord.xy; no inverse projection in float (its far-plane w cancels).
uniform vec3 rayOrigin;
uniform vec3 rayOriginDx;
uniform vec3 rayOriginDy;
uniform float rayFromEye;
uniform vec3 rayDirection;
uniform vec3 rayDirectionDx;
uniform vec3 rayDirectionDy;
uniform vec4 fragToNDC;   // ndc.xy = gl_FragCoord.xy * fragToNDC.xy + fragToNDC.zw
uniform mat3 indexToWorld; // linear part: world lengths
uniform sampler3D volume;  // R32F, or R8 / R16 normalized; linear, clamped (TextureMode FULL)
uniform float volumeScale; // FULL: value = texel * volumeScale + volumeShift (1, 0 for R32F)
uniform float volumeShift;
uniform int volumeIntegral; // FULL: R8 / R16 texels, whose unfiltered values are integers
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
uniform float chordTolerance;  // GUM_CELLS: chord deviation / transfer-function interval width
uniform samplerBuffer isoValues; // GUM_ISO: R32F, ascending
uniform samplerBuffer isoColors; // GUM_ISO: 2 RGBA32F per isovalue: (up rgb, opacity), (down rgb, 0)
uniform int numberOfIsoValues;
uniform samplerBuffer featurePoints; // GUM_CELLS: R32F, the transfer function's user nodes
uniform int numberOfFeaturePoints;
uniform mat3 normalToWorld;  // GUM_SHADE: inverse transpose of indexToWorld (gradients)
uniform vec4 lighting;       // GUM_SHADE: ambient, diffuse, specular, specular power
uniform int numberOfLights;  // GUM_SHADE: at most 8
uniform vec3 lightDirections[8]; // GUM_SHADE: world, unit, towards the light
uniform vec3 lightDiffuse[8];
uniform vec3 lightSpecular[8];
uniform int featureSearchSteps; // GUM_MODE 2: ceil(log2(numberOfFeaturePoints + 1))
uniform sampler2D integralTable; // GUM_MODE 2: (K.rgb, T) at the nodes, rows overlapping by one
uniform sampler2D pointTable;    // GUM_MODE 2: (emission rgb, tau) at the same nodes
uniform usampler3D cellFlags;    // GUM_MODE 2: per cell, bit 0 hot, bit 1 a hot cell near
uniform vec3 scalarToNode;       // GUM_MODE 2: node coordinate u = s x + y; z: a node's width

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
  return texture(volume, (p + 0.5) / dimensions).r * volumeScale + volumeShift;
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

void gumOver(inout vec4 color, vec4 c)
{
  color += (1.0 - color.a) * c;
}

#if GUM_CELLS || GUM_MODE == 2
// the value at point c: FULL's texel; ADAPTIVE: the adaptive texture's reconstruction there
float gumCorner(ivec3 c)
{
#if GUM_ADAPTIVE
  return gumSample(vec3(c));
#else
  // R8 / R16: the texel is an integer of the input, rounded so the corners are exact
  float v = texelFetch(volume, c, 0).r * volumeScale;
  return (volumeIntegral != 0 ? floor(v + 0.5) : v) + volumeShift;
#endif
}
#endif

#if GUM_CELLS

// Binary searches written without a loop (llvmpipe's loop budget): 16 halvings, enough for
// 65535 entries (more control points take the looped gumFirstAbove).
#define GUM_HALVE(FETCH)                                                                         \
  if (low < high)                                                                                \
  {                                                                                              \
    int mid = (low + high) / 2;                                                                  \
    float v = FETCH;                                                                             \
    bool below = strictly ? !(v > s) : v < s;                                                    \
    low = below ? mid + 1 : low;                                                                 \
    high = below ? high : mid;                                                               \
  }
#define GUM_HALVE16(FETCH)                                                                       \
  GUM_HALVE(FETCH) GUM_HALVE(FETCH) GUM_HALVE(FETCH) GUM_HALVE(FETCH) GUM_HALVE(FETCH)           \
  GUM_HALVE(FETCH) GUM_HALVE(FETCH) GUM_HALVE(FETCH) GUM_HALVE(FETCH) GUM_HALVE(FETCH)           \
  GUM_HALVE(FETCH) GUM_HALVE(FETCH) GUM_HALVE(FETCH) GUM_HALVE(FETCH) GUM_HALVE(FETCH)           \
  GUM_HALVE(FETCH)

// first control point with scalar > s (strictly) or >= s
int gumFirstPointAbove(float s, bool strictly)
{
  if (numberOfControlPoints > 65535)
  {
    return gumFirstAbove(s, strictly);
  }
  int low = 0;
  int high = numberOfControlPoints;
  GUM_HALVE16(texelFetch(controlPoints, 3 * mid).x)
  return low;
}

// first feature point > s (strictly) or >= s (at most 65535 of them looked at)
int gumFirstFeatureAbove(float s, bool strictly)
{
  int low = 0;
  int high = min(numberOfFeaturePoints, 65535);
  GUM_HALVE16(texelFetch(featurePoints, mid).x)
  return low;
}

// first isovalue > s (strictly) or >= s (at most 4096 isovalues)
int gumFirstIsoAbove(float s, bool strictly)
{
  int low = 0;
  int high = numberOfIsoValues;
  GUM_HALVE16(texelFetch(isoValues, mid).x)
  return low;
}

// The trilinear field of cell c: s(f) = A.x + A.y f.x + A.z f.y + A.w f.z + B.x f.x f.y +
// B.y f.x f.z + B.z f.y f.z + B.w f.x f.y f.z, f in [0, 1]^3. `hot` (all corners finite): a
// feature point (a user node of the transfer function) strictly inside the corners' range, or
// an isovalue in it.
void gumLoadCell(ivec3 c, out vec4 A, out vec4 B, out bool hot)
{
  float c000 = gumCorner(c);
  float c100 = gumCorner(c + ivec3(1, 0, 0));
  float c010 = gumCorner(c + ivec3(0, 1, 0));
  float c110 = gumCorner(c + ivec3(1, 1, 0));
  float c001 = gumCorner(c + ivec3(0, 0, 1));
  float c101 = gumCorner(c + ivec3(1, 0, 1));
  float c011 = gumCorner(c + ivec3(0, 1, 1));
  float c111 = gumCorner(c + ivec3(1, 1, 1));
  A = vec4(c000, c100 - c000, c010 - c000, c001 - c000);
  B = vec4(c110 - c100 - c010 + c000, c101 - c100 - c001 + c000, c011 - c010 - c001 + c000,
    c111 - c110 - c101 - c011 + c100 + c010 + c001 - c000);
  float lo = min(min(min(c000, c100), min(c010, c110)), min(min(c001, c101), min(c011, c111)));
  float hi = max(max(max(c000, c100), max(c010, c110)), max(max(c001, c101), max(c011, c111)));
  bool finite = gumFinite(c000 + c100 + c010 + c110 + c001 + c101 + c011 + c111);
  hot = false;
  if (finite)
  {
#if !GUM_ISO_ONLY
    int k = gumFirstFeatureAbove(lo, true);
    hot = k < numberOfFeaturePoints && texelFetch(featurePoints, k).x < hi;
#endif
#if GUM_ISO
    int i = gumFirstIsoAbove(lo, false);
    hot = hot || (i < numberOfIsoValues && texelFetch(isoValues, i).x <= hi);
#endif
  }
}

#endif

#if GUM_CELLS || GUM_MODE == 2
float gumTrilinear(vec4 A, vec4 B, vec3 f)
{
  return A.x + dot(A.yzw, f) + dot(B.xyz, vec3(f.x * f.y, f.x * f.z, f.y * f.z)) +
    B.w * f.x * f.y * f.z;
}

// coefficients (1, w, w^2, w^3) of s(a + w e)
vec4 gumCubic(vec4 A, vec4 B, vec3 a, vec3 e)
{
  vec3 xy = vec3(a.x * a.y, a.x * e.y + e.x * a.y, e.x * e.y);
  vec3 xz = vec3(a.x * a.z, a.x * e.z + e.x * a.z, e.x * e.z);
  vec3 yz = vec3(a.y * a.z, a.y * e.z + e.y * a.z, e.y * e.z);
  vec4 xyz = vec4(xy.x * a.z, xy.x * e.z + xy.y * a.z, xy.y * e.z + xy.z * a.z, xy.z * e.z);
  return vec4(A.x + dot(A.yzw, a), dot(A.yzw, e), 0.0, 0.0) + B.x * vec4(xy, 0.0) +
    B.y * vec4(xz, 0.0) + B.z * vec4(yz, 0.0) + B.w * xyz;
}

float gumPoly(vec4 q, float w)
{
  return q.x + w * (q.y + w * (q.z + w * q.w));
}

float gumPolyDerivative(vec4 q, float w)
{
  return q.y + w * (2.0 * q.z + 3.0 * w * q.w);
}

// one safeguarded Newton step towards s(w) = c on the bracket [lo, hi] (flo: the sign side of
// lo): the bracket shrinks to the side of w without the root; a step leaving it bisects
float gumNewtonStep(vec4 q, float c, float flo, inout float lo, inout float hi, float w)
{
  float f = gumPoly(q, w) - c;
  bool right = (f < 0.0) == (flo < 0.0); // the root lies beyond w
  lo = right ? w : lo;
  hi = right ? hi : w;
  float wn = w - f / gumPolyDerivative(q, w);
  wn = (wn > lo && wn < hi) ? wn : 0.5 * (lo + hi);
  return f == 0.0 ? w : wn;
}

// w in [lo, hi] with s(w) = c, s monotone there, s(lo) = slo, s(hi) = shi on both sides of c.
// Written without a loop (llvmpipe's loop budget, see gumLinearPieceIntegralFS.glsl): eight
// safeguarded Newton steps from the chord's root.
float gumSolve(vec4 q, float c, float lo, float hi, float slo, float shi)
{
  float flo = slo - c;
  float fhi = shi - c;
  if (flo == 0.0 || fhi == 0.0)
  {
    return flo == 0.0 ? lo : hi;
  }
  float w = lo + (hi - lo) * clamp(flo / (flo - fhi), 0.0, 1.0);
  w = gumNewtonStep(q, c, flo, lo, hi, w);
  w = gumNewtonStep(q, c, flo, lo, hi, w);
  w = gumNewtonStep(q, c, flo, lo, hi, w);
  w = gumNewtonStep(q, c, flo, lo, hi, w);
  w = gumNewtonStep(q, c, flo, lo, hi, w);
  w = gumNewtonStep(q, c, flo, lo, hi, w);
  w = gumNewtonStep(q, c, flo, lo, hi, w);
  w = gumNewtonStep(q, c, flo, lo, hi, w);
  return w;
}

#endif

#if GUM_CELLS
// no extinction over the control-point interval k (nothing to add; GUM_ASSOCIATED: never)
bool gumTransparentInterval(int k)
{
#if GUM_ASSOCIATED
  return false;
#else
  int count = numberOfControlPoints;
  if (k <= 0)
  {
    return texelFetch(controlPoints, 0).y == 0.0;
  }
  if (k >= count)
  {
    return texelFetch(controlPoints, 3 * (count - 1)).z == 0.0;
  }
  return texelFetch(controlPoints, 3 * (k - 1)).z == 0.0 &&
    texelFetch(controlPoints, 3 * k).y == 0.0;
#endif
}

// premultiplied colour and opacity of a piece of length l along which s runs linearly from sa
// to sb inside the control-point interval k ((points[k - 1], points[k]))
vec4 gumIntervalPiece(int k, float sa, float sb, float l)
{
  vec4 v0 = gumValueInInterval(k, sa);
  vec4 v1 = gumValueInInterval(k, sb);
  float d;
  vec4 r = gumIntegratePiece(v0.w * l, v1.w * l, d);
#if GUM_ASSOCIATED
  vec3 c = l * (v0.rgb * r.z + v1.rgb * r.w);
#else
  vec3 c = v0.rgb * r.x + v1.rgb * r.y;
#endif
  return vec4(c, gumOneMinusExp(d));
}

// the part [wa, wb] of the cubic q (world length L for w in [0, 1]) between two crossings, its
// scalars sa -> sb inside interval k: m chords, each within chordTolerance of the cubic
void gumCubicPart(vec4 q, int k, float wa, float wb, float sa, float sb, float L,
  inout vec4 color)
{
#if !GUM_ISO_ONLY
  if (!(wb > wa))
  {
    return;
  }
  if (gumTransparentInterval(k))
  {
    return;
  }
  int count = numberOfControlPoints;
  int m = 1;
  if (k > 0 && k < count)
  {
    vec4 pa = texelFetch(controlPoints, 3 * (k - 1));
    vec4 pb = texelFetch(controlPoints, 3 * k);
    float width = pb.x - pa.x;
    float curvature = max(abs(2.0 * q.z + 6.0 * q.w * wa), abs(2.0 * q.z + 6.0 * q.w * wb));
    float need = (wb - wa) * sqrt(curvature / (8.0 * chordTolerance * max(width, 1.0e-30)));
    m = int(clamp(ceil(need), 1.0, float(GUM_MAX_PIECES)));
  }
  float w0 = wa;
  float s0 = sa;
  for (int i = 1; i <= m; ++i)
  {
    float w1 = i == m ? wb : wa + (wb - wa) * (float(i) / float(m));
    float s1 = i == m ? sb : gumPoly(q, w1);
    gumOver(color, gumIntervalPiece(k, s0, s1, L * (w1 - w0)));
    w0 = w1;
    s0 = s1;
  }
#endif
}

#endif

#if GUM_CELLS || GUM_MODE == 2
// extrema of the cubic q in (0, 1) (roots of its derivative), ascending; 1 where none
vec2 gumExtrema(vec4 q)
{
  float c2 = 3.0 * q.w;
  float c1 = 2.0 * q.z;
  float c0 = q.y;
  float r0 = 1.0;
  float r1 = 1.0;
  float scale = abs(c0) + abs(c1) + abs(c2);
  if (abs(c2) > 1.0e-6 * scale)
  {
    float disc = c1 * c1 - 4.0 * c2 * c0;
    if (disc > 0.0)
    {
      float h = -0.5 * (c1 + (c1 >= 0.0 ? sqrt(disc) : -sqrt(disc)));
      float x0 = h / c2;
      float x1 = h != 0.0 ? c0 / h : x0;
      float lo = min(x0, x1);
      float hi = max(x0, x1);
      bool loIn = lo > 0.0 && lo < 1.0;
      bool hiIn = hi > 0.0 && hi < 1.0;
      r0 = loIn ? lo : (hiIn ? hi : 1.0);
      r1 = (loIn && hiIn) ? hi : 1.0;
    }
  }
  else if (abs(c1) > 1.0e-6 * scale)
  {
    float x = -c0 / c1;
    r0 = (x > 0.0 && x < 1.0) ? x : 1.0;
  }
  return vec2(r0, r1);
}

#endif

#if GUM_CELLS
// the start of a segment: the polynomial q of w in [0, 1] over the world length L (a voxel
// cell's cubic, or a chord: q linear) and its first monotone part [0, r.x]
void gumStartSegment(vec4 qq, float LL, out vec4 q, out float L, out vec2 r, out int part,
  out float w0, out float sw0, out float wq, out float sq)
{
  q = qq;
  L = LL;
  r = gumExtrema(qq);
  part = 0;
  w0 = 0.0;
  sw0 = qq.x;
  wq = r.x;
  sq = gumPoly(qq, wq);
}

// the start of a monotone part of the cubic with scalars sp -> sq: its direction, the
// control-point interval just past sp (k: (points[k - 1], points[k])) and the first isovalue it
// may cross (isovalues in (sp, sq] running up, [sq, sp) running down)
void gumStartPart(float sp, float sq, out bool up, out int k, out int iso)
{
  up = sq > sp;
  k = gumFirstPointAbove(sp, up);
  iso = 0;
#if GUM_ISO
  iso = up ? gumFirstIsoAbove(sp, true) : gumFirstIsoAbove(sp, false) - 1;
#endif
}
#endif

#if GUM_SHADE
// the gradient of the cell's trilinear field (gumLoadCell's A, B) at cell coordinates f
vec3 gumCellGradient(vec4 A, vec4 B, vec3 f)
{
  return vec3(A.y + B.x * f.y + B.y * f.z + B.w * f.y * f.z,
    A.z + B.x * f.x + B.z * f.z + B.w * f.x * f.z, A.w + B.y * f.x + B.z * f.y + B.w * f.x * f.y);
}

// one light of gumShade (written out: llvmpipe's loop budget)
#define GUM_LIGHT(I)                                                                             \
  if (I < numberOfLights)                                                                        \
  {                                                                                              \
    vec3 l = lightDirections[I];                                                                 \
    vec3 hv = l + toEye;                                                                         \
    float hl = length(hv);                                                                       \
    vec3 h = hl > 0.0 ? hv / hl : l;                                                             \
    float nl = still ? 1.0 : abs(dot(n, l));                                                     \
    float nh = still ? 1.0 : abs(dot(n, h));                                                     \
    c += lighting.y * nl * rgb * lightDiffuse[I];                                                \
    c += lighting.z * pow(nh, lighting.w) * lightSpecular[I];                                    \
  }

// the lit colour of a crossing (gum::ShadeIsosurface): colour rgb, world gradient g, unit
// direction towards the eye; a zero gradient counts as facing the light and the eye
vec3 gumShade(vec3 rgb, vec3 g, vec3 toEye)
{
  float glen = length(g);
  bool still = !(glen > 0.0) || isinf(glen);
  vec3 n = still ? vec3(0.0) : g / glen;
  vec3 c = lighting.x * rgb;
  GUM_LIGHT(0) GUM_LIGHT(1) GUM_LIGHT(2) GUM_LIGHT(3)
  GUM_LIGHT(4) GUM_LIGHT(5) GUM_LIGHT(6) GUM_LIGHT(7)
  return c;
}
#endif

#if GUM_MODE == 2
// HYBRID: the integral functions (thesis Eqs. 2.10-2.12) at node coordinate u = m(s), the
// hardware's linear filter inside a row (rows overlap by one node)
vec4 gumNodeLookup(sampler2D table, float s)
{
  const float W = float(GUM_INTEGRAL_WIDTH);
  const float R = float(GUM_INTEGRAL_ROWS);
  float u = clamp(s * scalarToNode.x + scalarToNode.y, 0.0, R * (W - 1.0));
  float row = min(floor(u / (W - 1.0)), R - 1.0);
  float x = u - row * (W - 1.0);
  return texture(table, vec2((x + 0.5) / W, (row + 0.5) / R));
}

// premultiplied colour and opacity of a piece of world length l along which s runs linearly
// from sa to sb: the mean extinction and emission over [sa, sb] from the integral functions
// ((K(sb) - K(sa)) / (sb - sa)), or for a piece within two nodes' width the values at its
// middle; opacity exact for that mean, colour as if the emission were in constant ratio to the
// extinction along the piece (exact for a constant colour; thesis §2.5 with gum's
// self-attenuation, PreIntegrationMethod::IntegralFunctionsAttenuated)
vec4 gumIntegralChord(float sa, float sb, vec4 Ia, vec4 Ib, float l)
{
  float h = scalarToNode.z;
  float ds = sb - sa;
  vec4 mean = (Ib - Ia) / (abs(ds) > 0.0 ? ds : 1.0);
  if (abs(ds) < 2.0 * h)
  {
    mean = gumNodeLookup(pointTable, 0.5 * (sa + sb));
  }
  float depth = max(mean.w, 0.0) * l;
  float alpha = depth < 1.0e-3 ? depth * (1.0 - 0.5 * depth) : 1.0 - exp(-depth);
  float ratio = depth < 1.0e-3 ? 1.0 - 0.5 * depth : alpha / depth;
  return vec4(max(mean.rgb, vec3(0.0)) * (l * ratio), alpha);
}

vec4 gumIntegralPiece(float sa, float sb, float l)
{
  return gumIntegralChord(sa, sb, gumNodeLookup(integralTable, sa),
    gumNodeLookup(integralTable, sb), l);
}

// first feature point > s (strictly) or >= s: featureSearchSteps halvings
int gumFeatureAbove(float s, bool strictly)
{
  int low = 0;
  int high = numberOfFeaturePoints;
  for (int i = 0; i < featureSearchSteps; ++i)
  {
    int mid = (low + high) / 2;
    float v = texelFetch(featurePoints, mid).x;
    bool below = strictly ? !(v > s) : v < s;
    low = (low < high && below) ? mid + 1 : low;
    high = (low < high && !below) ? mid : high;
  }
  return low;
}

// the part [wa, wb] of the cubic q (world length L for w in [0, 1]) with scalars sa -> sb inside
// the feature interval of width `width`: m chords within chordTolerance of the cubic (the
// chord's deviation h^2/8 max|s''| against the width), each from the integral functions
void gumHotPiece(vec4 q, float wa, float wb, float sa, float sb, float L, float width,
  inout vec4 color)
{
  float curvature = max(abs(2.0 * q.z + 6.0 * q.w * wa), abs(2.0 * q.z + 6.0 * q.w * wb));
  float need = (wb - wa) * sqrt(curvature / (8.0 * chordTolerance * max(width, 1.0e-30)));
  int m = int(clamp(ceil(need), 1.0, float(GUM_MAX_PIECES)));
  float w0 = wa;
  float s0 = sa;
  for (int i = 1; i <= m; ++i)
  {
    float w1 = i == m ? wb : wa + (wb - wa) * (float(i) / float(m));
    float s1 = i == m ? sb : gumPoly(q, w1);
    gumOver(color, gumIntegralPiece(s0, s1, L * (w1 - w0)));
    w0 = w1;
    s0 = s1;
  }
}

// the width of the feature interval a piece lies in before crossing feature j (running up:
// (f[j - 1], f[j]); down: (f[j], f[j + 1])); unbounded intervals: the scalar range
float gumFeatureWidth(int j, bool up)
{
  int a = up ? j - 1 : j;
  int b = a + 1;
  bool bounded = a >= 0 && b < numberOfFeaturePoints;
  float fa = texelFetch(featurePoints, clamp(a, 0, numberOfFeaturePoints - 1)).x;
  float fb = texelFetch(featurePoints, clamp(b, 0, numberOfFeaturePoints - 1)).x;
  return bounded ? fb - fa : 1.0e30;
}

// One hot cell: the cubic q of the cell's part of the ray (w in [0, 1], world length L), cut
// at its extrema into monotone parts and each part at the feature points it crosses
// (safeguarded Newton), every piece into chords within chordTolerance (gumHotPiece)
void gumHotCell(vec4 q, float L, inout vec4 color)
{
  vec2 r = gumExtrema(q);
  float w0 = 0.0;
  float s0 = q.x;
  for (int part = 0; part < 3; ++part)
  {
    float wEnd = part == 0 ? r.x : (part == 1 ? r.y : 1.0);
    if (wEnd > w0)
    {
      float sEnd = gumPoly(q, wEnd);
      bool up = sEnd > s0;
      int j = up ? gumFeatureAbove(s0, true) : gumFeatureAbove(s0, false) - 1;
      float wc = w0;
      float sc = s0;
      for (int c = 0; c < numberOfFeaturePoints; ++c)
      {
        float f = texelFetch(featurePoints, clamp(j, 0, numberOfFeaturePoints - 1)).x;
        bool inside = up ? (j < numberOfFeaturePoints && f < sEnd) : (j >= 0 && f > sEnd);
        if (!inside)
        {
          break;
        }
        float wf = gumSolve(q, f, wc, wEnd, sc, sEnd);
        gumHotPiece(q, wc, wf, sc, f, L, gumFeatureWidth(j, up), color);
        wc = wf;
        sc = f;
        j += up ? 1 : -1;
      }
      gumHotPiece(q, wc, wEnd, sc, sEnd, L, gumFeatureWidth(j, up), color);
      w0 = wEnd;
      s0 = sEnd;
    }
  }
}

#endif

// exit parameter of the ray o + t d (inverse direction inv) from the box [lo, hi]
float gumExit(vec3 o, vec3 inv, vec3 lo, vec3 hi)
{
  vec3 ta = (lo - o) * inv;
  vec3 tb = (hi - o) * inv;
  vec3 t = max(ta, tb);
  return min(min(t.x, t.y), t.z);
}

// The block of the sample at t, kept while the ray is inside it (t < tBlockExit): its value
// (0 transparent, 1 integrate, 2 exact cells) is fetched once per block, not once per step.
void gumEnterBlock(vec3 o, vec3 d, vec3 inv, vec3 boxMax, float t, inout float tBlockExit,
  inout uint blockValue)
{
  if (t >= tBlockExit)
  {
    vec3 p = o + t * d;
    ivec3 block = clamp(ivec3(floor(p / blockSize)), ivec3(0), ivec3(blockCounts) - 1);
    blockValue = texelFetch(blocks, block, 0).r;
    vec3 lo = vec3(block) * blockSize;
    tBlockExit = gumExit(o, inv, lo, min(lo + blockSize, boxMax));
  }
}

// Empty-space skipping: the jump from sample t to the ray's last sample position before tExit,
// the exit of a transparent block (k, s0 and the counters follow; done: the ray ends there).
float gumJumpTo(vec3 o, vec3 d, float tIn, float tOut, float dt, float t, float tExit,
  inout int k, inout int skips, inout int samples, inout float s0, inout bool done)
{
  int k2 = int(floor((tExit - tIn) / dt));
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
  return t;
}

// Empty-space skipping: at a sample t in a transparent block the ray jumps to its last sample
// position inside that block (k, s0 and the counters follow; done: the ray ends there).
float gumSkip(vec3 o, vec3 d, vec3 inv, vec3 boxMax, float tIn, float tOut, float dt, float t,
  inout int k, inout int skips, inout int samples, inout float s0, inout bool done,
  inout float tBlockExit, inout uint blockValue)
{
  gumEnterBlock(o, d, inv, boxMax, t, tBlockExit, blockValue);
  if (blockValue == 0u)
  {
    t = gumJumpTo(o, d, tIn, tOut, dt, t, tBlockExit, k, skips, samples, s0, done);
  }
  return t;
}

// Empty-space skipping of the exact cells' loop: at a sample t in a transparent block the ray
// jumps to its last sample position inside that block (k, s0 and the counters follow; done:
// the ray ends there); the block is looked up at every step.
float gumSkipHere(vec3 o, vec3 d, vec3 inv, vec3 boxMax, float tIn, float tOut, float dt, float t,
  inout int k, inout int skips, inout int samples, inout float s0, inout bool done)
{
  vec3 p = o + t * d;
  ivec3 block = clamp(ivec3(floor(p / blockSize)), ivec3(0), ivec3(blockCounts) - 1);
  if (texelFetch(blocks, block, 0).r == 0u)
  {
    vec3 lo = vec3(block) * blockSize;
    float tb = gumExit(o, inv, lo, min(lo + blockSize, boxMax));
    t = gumJumpTo(o, d, tIn, tOut, dt, t, tb, k, skips, samples, s0, done);
  }
  return t;
}

void main()
{
  vec2 ndc = gl_FragCoord.xy * fragToNDC.xy + fragToNDC.zw;
  vec2 frag = gl_FragCoord.xy;
  vec3 d = rayDirection + frag.x * rayDirectionDx + frag.y * rayDirectionDy;
  vec3 o = rayOrigin + frag.x * rayOriginDx + frag.y * rayOriginDy + rayFromEye * d; // t = 0: near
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
  float tBlockExit = -1.0; // the current block: p(t) lies in it while t < tBlockExit
  uint blockValue = 1u;
#if GUM_MODE == 2
  // HYBRID: one flat loop. The plain steps run in a loop of their own (one sample, or a jump
  // over a transparent block as below, and one chord from the integral functions); a step that
  // starts in a cell near a hot one leaves it, and each iteration of the outer loop walks one
  // voxel cell of that step (3D DDA; the hot ones on their cubic, gumHotCell, the others merged
  // into chords between them). llvmpipe executes a loop body under a mask for all lanes of a
  // SIMD group, a nested loop at least once per iteration: a walk nested in every step cost
  // 3x the plain steps even with 0.3 % of the cells hot
  ivec3 cellStep = ivec3(dd.x > 0.0 ? 1 : -1, dd.y > 0.0 ? 1 : -1, dd.z > 0.0 ? 1 : -1);
  vec3 tDelta = abs(inv);
  ivec3 cellMax = ivec3(dimensions) - 2;
  bool walking = false; // the step [t, tn] (s0 -> s1) is walked cell by cell
  float tn = t;
  float s1 = s0;
  bool last = false;
  ivec3 cell = ivec3(0);
  vec3 tNext = vec3(0.0);
  float ta = t; // the walk's position; (tc, sc): the end of the last hot cell (chord start)
  float tc = t;
  float sc = s0;
  vec4 I0 = gumNodeLookup(integralTable, s0); // the integral functions at s0
  int events = 0;
  while (!done)
  {
    done = ++events > 8 * maximumSamples; // a safety bound: every event advances the ray
    while (!walking && !done)
    {
      tn = tIn + float(k + 1) * dt;
      bool jump = false;
      int k2 = k + 1;
#if GUM_SKIP
      gumEnterBlock(o, d, inv, boxMax, t, tBlockExit, blockValue);
      // the last sample a thousandth of a step inside the block's exit: float rounding of t
      // must not put it into the next block's cells (its scalar outside the block's range,
      // whose nodes the classification checked); a jump one step shorter changes nothing
      k2 = int(floor((tBlockExit - tIn) / dt - 1.0e-3));
      jump = blockValue == 0u && k2 > k;
      tn = jump ? tIn + float(k2) * dt : tn;
      skips += jump ? 1 : 0;
#endif
      last = tn >= tOut;
      tn = last ? tOut : tn;
      s1 = gumSample(o + tn * d);
      ++samples;
      float l = (tn - t) * lengthPerT;
      ivec3 c0 = clamp(ivec3(floor(o + t * d)), ivec3(0), cellMax);
      walking = !jump && l > 0.0 && (texelFetch(cellFlags, c0, 0).r & 2u) != 0u;
      if (walking)
      {
        cell = c0;
        tNext = (vec3(c0) + vec3(greaterThan(cellStep, ivec3(0))) - o) * inv;
        ta = t;
        tc = t;
        sc = s0;
      }
      vec4 I1 = gumNodeLookup(integralTable, s1);
      if (!walking)
      {
        if (!jump && l > 0.0 && gumFinite(s0) && gumFinite(s1))
        {
          gumOver(color, gumIntegralChord(s0, s1, I0, I1, l));
        }
        terminated = color.a >= terminationOpacity ? 1.0 : 0.0;
        done = last || terminated > 0.0 || samples >= maximumSamples;
        s0 = s1;
        t = tn;
        k = jump ? k2 : k + 1;
      }
      I0 = I1; // a walked step ends at s1 too
    }
    if (walking && !done)
    {
      // one cell of the walked step: its part [ta, tb]
      float tExit = min(min(tNext.x, tNext.y), tNext.z);
      float tb = min(tExit, tn);
      if (tb > ta && (texelFetch(cellFlags, cell, 0).r & 1u) != 0u)
      {
        float c000 = gumCorner(cell);
        float c100 = gumCorner(cell + ivec3(1, 0, 0));
        float c010 = gumCorner(cell + ivec3(0, 1, 0));
        float c110 = gumCorner(cell + ivec3(1, 1, 0));
        float c001 = gumCorner(cell + ivec3(0, 0, 1));
        float c101 = gumCorner(cell + ivec3(1, 0, 1));
        float c011 = gumCorner(cell + ivec3(0, 1, 1));
        float c111 = gumCorner(cell + ivec3(1, 1, 1));
        vec4 A = vec4(c000, c100 - c000, c010 - c000, c001 - c000);
        vec4 B = vec4(c110 - c100 - c010 + c000, c101 - c100 - c001 + c000,
          c011 - c010 - c001 + c000, c111 - c110 - c101 - c011 + c100 + c010 + c001 - c000);
        vec3 fa = o + ta * dd - vec3(cell);
        vec3 fb = o + tb * dd - vec3(cell);
        float sa = gumTrilinear(A, B, fa);
        if (ta > tc && gumFinite(sc) && gumFinite(sa))
        {
          gumOver(color, gumIntegralPiece(sc, sa, (ta - tc) * lengthPerT));
        }
        gumHotCell(gumCubic(A, B, fa, fb - fa), (tb - ta) * lengthPerT, color);
        tc = tb;
        sc = gumTrilinear(A, B, fb);
      }
      if (tExit < tn)
      {
        int axis =
          tNext.x <= tNext.y ? (tNext.x <= tNext.z ? 0 : 2) : (tNext.y <= tNext.z ? 1 : 2);
        cell[axis] += cellStep[axis];
        tNext[axis] += tDelta[axis];
        cell = clamp(cell, ivec3(0), cellMax);
        ta = max(ta, tb);
      }
      else
      {
        // the chord from the last hot cell to the step's end; the step is done
        if (tn > tc && gumFinite(sc) && gumFinite(s1))
        {
          gumOver(color, gumIntegralPiece(sc, s1, (tn - tc) * lengthPerT));
        }
        walking = false;
        terminated = color.a >= terminationOpacity ? 1.0 : 0.0;
        done = last || terminated > 0.0 || samples >= maximumSamples;
        s0 = s1;
        t = tn;
        ++k;
      }
    }
  }
#elif !GUM_CELLS
  // One sample per iteration: the next step's far end, or (GUM_SKIP) at a sample in a
  // transparent block the block's last sample position, with no pair (every segment before it
  // lies inside the block). The block's value is fetched once per block (gumEnterBlock).
  while (!done)
  {
    float tn = tIn + float(k + 1) * dt;
    bool jump = false;
    int k2 = k + 1;
#if GUM_SKIP
    gumEnterBlock(o, d, inv, boxMax, t, tBlockExit, blockValue);
    k2 = int(floor((tBlockExit - tIn) / dt));
    jump = blockValue == 0u && k2 > k;
    tn = jump ? tIn + float(k2) * dt : tn;
    skips += jump ? 1 : 0;
#endif
    bool last = tn >= tOut;
    tn = last ? tOut : tn;
    float s1 = gumSample(o + tn * d);
    ++samples;
    float l = (tn - t) * lengthPerT;
    if (!jump && l > 0.0 && gumFinite(s0) && gumFinite(s1))
    {
      gumOver(color, gumPair(s0, s1, l));
    }
    terminated = color.a >= terminationOpacity ? 1.0 : 0.0;
    // a jump to the box's exit ends the ray: the rest lies in the transparent block
    done = last || terminated > 0.0 || samples >= maximumSamples;
    s0 = s1;
    t = tn;
    k = jump ? k2 : k + 1;
  }
#else
  // One flat loop, one event per iteration: a step (phase 0), one voxel cell of a step that
  // meets a block with a control point inside (phase 1), or one crossing inside such a cell
  // (phase 2). Rays of one SIMD group that are in different phases share the iterations
  // (llvmpipe counts a shader's loop iterations against one budget of 65535: nested loops
  // under divergent branches would add up).
  ivec3 cellStep = ivec3(dd.x > 0.0 ? 1 : -1, dd.y > 0.0 ? 1 : -1, dd.z > 0.0 ? 1 : -1);
  vec3 tDelta = abs(inv);
  ivec3 cellMax = ivec3(dimensions) - 2;
  ivec3 cell = ivec3(0);
  vec3 tNext = vec3(0.0);
  bool walking = false; // cell / tNext are the walk's state at ta
  ivec3 loaded = ivec3(-1);
  vec4 cellA = vec4(0.0);
  vec4 cellB = vec4(0.0);
  bool cellHot = false;
  int phase = 0;
  // the step [t, tn] (s0 -> s1)
  float tn = t;
  float s1 = s0;
  bool last = false;
  // phase 1: the walk's position ta in the step, the chord (tc, sc) -> through cells without
  // a control point, whether the current cell ends the step
  float ta = t;
  float tc = t;
  float sc = s0;
  bool stepEnds = false;
  // phase 2: the cell's cubic q over w in [0, 1] (world length L), its extrema r, the current
  // part [w0, wq] (scalars sw0 -> sq), its direction, interval and next isovalue
  vec4 q = vec4(0.0);
  float L = 0.0;
  vec2 r = vec2(1.0);
  int part = 0;
  float w0 = 0.0;
  float sw0 = 0.0;
  float wq = 0.0;
  float sq = 0.0;
  bool up = true;
  int interval = 0;
  int iso = 0;
  int count = numberOfControlPoints;
  // a cell waiting behind the chord in front of it; the step's last chord (then the next step)
  bool cellQueued = false;
  vec4 cellQ = vec4(0.0);
  float cellL = 0.0;
  bool finishAfter = false;
  int events = 0;
#if GUM_SHADE
  // the ray interval of the current segment (w in [0, 1]) and whether it is a cell's cubic
  // (its gradient: the loaded cell's) or a chord; the queued cell's interval
  float shadeT0 = t;
  float shadeT1 = t;
  bool shadeCell = false;
  float cellT0 = t;
  float cellT1 = t;
  vec3 toEye = -normalize(indexToWorld * d);
#endif
  while (!done)
  {
    bool finish = false;
    bool endOfStep = false;
    // a safety bound (every event advances the ray, a crossing or a part)
    done = ++events > 64 * maximumSamples;
    // the steps that meet no block with a control point, in a loop of their own (llvmpipe runs
    // every branch of a loop body under a mask: the cells' code must not slow these down)
    while (phase == 0 && !done)
    {
#if GUM_SKIP
      float before = t;
      t = gumSkipHere(o, d, inv, boxMax, tIn, tOut, dt, t, k, skips, samples, s0, done);
      walking = walking && t == before;
#endif
      if (!done)
      {
        tn = tIn + float(k + 1) * dt;
        last = tn >= tOut;
        tn = last ? tOut : tn;
        s1 = gumSample(o + tn * d);
        ++samples;
        // the blocks the step touches (at most two per axis for a step within a block's size)
        vec3 p0 = o + t * d;
        vec3 p1 = o + tn * d;
        ivec3 b0 = clamp(ivec3(floor(min(p0, p1) / blockSize)), ivec3(0), ivec3(blockCounts) - 1);
        ivec3 b1 = clamp(ivec3(floor(max(p0, p1) / blockSize)), ivec3(0), ivec3(blockCounts) - 1);
        bool hotStep = any(greaterThan(b1 - b0, ivec3(1))) ||
          texelFetch(blocks, b0, 0).r == 2u || texelFetch(blocks, b1, 0).r == 2u;
        if (!hotStep && any(notEqual(b0, b1)))
        {
          hotStep = texelFetch(blocks, ivec3(b1.x, b0.y, b0.z), 0).r == 2u ||
            texelFetch(blocks, ivec3(b0.x, b1.y, b0.z), 0).r == 2u ||
            texelFetch(blocks, ivec3(b0.x, b0.y, b1.z), 0).r == 2u ||
            texelFetch(blocks, ivec3(b1.x, b1.y, b0.z), 0).r == 2u ||
            texelFetch(blocks, ivec3(b1.x, b0.y, b1.z), 0).r == 2u ||
            texelFetch(blocks, ivec3(b0.x, b1.y, b1.z), 0).r == 2u;
        }
        if (hotStep)
        {
          if (!walking)
          {
            cell = clamp(ivec3(floor(p0)), ivec3(0), cellMax);
            tNext = (vec3(cell) + vec3(greaterThan(cellStep, ivec3(0))) - o) * inv;
            walking = true;
          }
          ta = t;
          tc = t;
          sc = s0;
          phase = 1;
        }
        else
        {
          walking = false;
#if !GUM_ISO_ONLY
          float l = (tn - t) * lengthPerT;
          if (l > 0.0 && gumFinite(s0) && gumFinite(s1))
          {
            gumOver(color, gumPair(s0, s1, l));
          }
#endif
          terminated = color.a >= terminationOpacity ? 1.0 : 0.0;
          done = last || terminated > 0.0 || samples >= maximumSamples;
          s0 = s1;
          t = tn;
          ++k;
        }
      }
    }
    if (done)
    {
      break;
    }
    if (phase == 1)
    {
      // the current cell's part [ta, tb] of the step
      float tExit = min(min(tNext.x, tNext.y), tNext.z);
      float tb = min(tExit, tn);
      stepEnds = tExit >= tn;
      bool entered = false;
      if (tb > ta)
      {
        if (any(notEqual(cell, loaded)))
        {
          gumLoadCell(cell, cellA, cellB, cellHot);
          loaded = cell;
        }
        if (cellHot)
        {
          // the chord through the cells before this one (if any), then this cell's cubic
          vec3 fa = o + ta * d - vec3(cell);
          vec3 fb = o + tb * d - vec3(cell);
          float sa = gumTrilinear(cellA, cellB, fa);
          cellQ = gumCubic(cellA, cellB, fa, fb - fa);
          cellL = (tb - ta) * lengthPerT;
          cellQueued = ta > tc && gumFinite(sc) && gumFinite(sa);
#if GUM_SHADE
          cellT0 = ta;
          cellT1 = tb;
          shadeT0 = cellQueued ? tc : ta;
          shadeT1 = cellQueued ? ta : tb;
          shadeCell = !cellQueued;
#endif
          gumStartSegment(cellQueued ? vec4(sc, sa - sc, 0.0, 0.0) : cellQ,
            cellQueued ? (ta - tc) * lengthPerT : cellL, q, L, r, part, w0, sw0, wq, sq);
          gumStartPart(sw0, sq, up, interval, iso);
          tc = tb;
          sc = gumTrilinear(cellA, cellB, fb);
          entered = true;
          phase = 2;
        }
      }
      if (!stepEnds)
      {
        // the next cell along the axis whose face comes first
        int axis = tNext.x <= tNext.y ? (tNext.x <= tNext.z ? 0 : 2) : (tNext.y <= tNext.z ? 1 : 2);
        cell[axis] += cellStep[axis];
        tNext[axis] += tDelta[axis];
        cell = clamp(cell, ivec3(0), cellMax);
        ta = max(ta, tb);
      }
      else if (!entered)
      {
        endOfStep = true;
      }
    }
    else
    {
      // one event of the current monotone part: a control point or isovalue crossed, or its end
      bool point = up ? (interval < count && gumPointScalar(interval) < sq)
                      : (interval > 0 && gumPointScalar(interval - 1) > sq);
      float target = point ? gumPointScalar(up ? interval : interval - 1) : sq;
      bool isCrossing = false;
#if GUM_ISO
      if (up ? (iso < numberOfIsoValues && texelFetch(isoValues, iso).x <= sq)
             : (iso >= 0 && texelFetch(isoValues, iso).x >= sq))
      {
        float v = texelFetch(isoValues, iso).x;
        isCrossing = !point || (up ? v <= target : v >= target);
        target = isCrossing ? v : target;
      }
#endif
      bool partDone = false;
      if (point && !isCrossing && gumTransparentInterval(interval) &&
        gumTransparentInterval(up ? interval + 1 : interval - 1))
      {
        interval += up ? 1 : -1; // from one transparent interval into the next: no position
      }
      else
      {
        bool crossing = point || isCrossing;
        float w1 = crossing ? gumSolve(q, target, w0, wq, sw0, sq) : wq;
        gumCubicPart(q, interval, w0, w1, sw0, target, L, color);
        w0 = w1;
        sw0 = target;
#if GUM_ISO
        if (isCrossing)
        {
          vec4 front = texelFetch(isoColors, 2 * iso);
          vec3 c = up ? front.rgb : texelFetch(isoColors, 2 * iso + 1).rgb;
#if GUM_SHADE
          {
            // the gradient at the crossing: the loaded cell's (a chord: the cell it lies in)
            vec3 p = o + mix(shadeT0, shadeT1, w1) * d;
            ivec3 gc = shadeCell ? loaded : clamp(ivec3(floor(p)), ivec3(0), cellMax);
            vec4 gA = cellA;
            vec4 gB = cellB;
            if (any(notEqual(gc, loaded)))
            {
              bool unused;
              gumLoadCell(gc, gA, gB, unused);
            }
            vec3 g = gumCellGradient(gA, gB, clamp(p - vec3(gc), 0.0, 1.0));
            c = gumShade(c, normalToWorld * g, toEye);
          }
#endif
          gumOver(color, vec4(front.a * c, front.a));
          iso += up ? 1 : -1;
        }
#endif
        if (!isCrossing && point)
        {
          interval += up ? 1 : -1;
        }
        partDone = !crossing;
      }
      if (partDone)
      {
        float next = part == 0 ? r.y : 1.0;
        if (wq < 1.0)
        {
          // the next monotone part [wq, next]
          ++part;
          w0 = wq;
          sw0 = sq;
          wq = next;
          sq = gumPoly(q, wq);
          gumStartPart(sw0, sq, up, interval, iso);
        }
        else if (cellQueued)
        {
          cellQueued = false; // the chord is done: the cell
#if GUM_SHADE
          shadeT0 = cellT0;
          shadeT1 = cellT1;
          shadeCell = true;
#endif
          gumStartSegment(cellQ, cellL, q, L, r, part, w0, sw0, wq, sq);
          gumStartPart(sw0, sq, up, interval, iso);
        }
        else if (finishAfter)
        {
          finish = true; // the step's last chord is done
        }
        else
        {
          phase = 1;
          endOfStep = stepEnds;
        }
      }
      finish = finish || color.a >= terminationOpacity;
    }
    if (endOfStep)
    {
      // the chord from the last cell with a control point to the step's end
      if (tn > tc && gumFinite(sc) && gumFinite(s1))
      {
        gumStartSegment(vec4(sc, s1 - sc, 0.0, 0.0), (tn - tc) * lengthPerT, q, L, r, part, w0,
          sw0, wq, sq);
        gumStartPart(sw0, sq, up, interval, iso);
#if GUM_SHADE
        shadeT0 = tc;
        shadeT1 = tn;
        shadeCell = false;
#endif
        finishAfter = true;
        phase = 2;
      }
      else
      {
        finish = true;
      }
    }
    if (finish)
    {
      phase = 0;
      finishAfter = false;
      cellQueued = false;
      terminated = color.a >= terminationOpacity ? 1.0 : 0.0;
      done = last || terminated > 0.0 || samples >= maximumSamples;
      s0 = s1;
      t = tn;
      ++k;
    }
  }
#endif
  gl_FragData[0] = color;
  gl_FragData[1] = vec4(float(samples), float(skips), terminated, 1.0);
}
