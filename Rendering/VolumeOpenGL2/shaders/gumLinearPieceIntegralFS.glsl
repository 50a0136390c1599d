// SPDX-License-Identifier: BSD-3-Clause
// gum EXACT mode: the segment integrated across the transfer function's control points in the
// fragment shader (thesis §3.2, Eq. 3.1; §2.4.1, Eq. 2.7-2.9), a line-by-line port of the float
// path of Filters/Core/gum/LinearPieceIntegral.h (gum::linear::IntegrateAcrossControlPoints,
// IntegratePiece, OneMinusExp): each piece between two control points has linear colour and
// extinction and is integrated by 5-point Gauss-Legendre on panels of optical depth <= 2,
// cancellation-free; pieces are composited front to back. Inserted after the variant's
// #defines when GUM_VOLUME_MODE is 3.
// controlPoints: 3 RGBA32F texels per point, ascending in s: (s, tau below, tau above, 0),
// (colour below, 0), (colour above, 0). GUM_ASSOCIATED (0/1) picks the colour convention.
uniform samplerBuffer controlPoints;
uniform int numberOfControlPoints; // >= 1
uniform samplerBuffer allIsoValues; // R32F, ascending (with the isosurface table)
uniform int numberOfAllIsoValues;   // 0: none

// the first isovalue the segment sf -> sb crosses, counted as the isosurface table does
// ((sf, sb] upward, [sb, sf) downward), or sb when it crosses none
float gumFirstIsoCrossed(float sf, float sb)
{
  bool up = sb > sf;
  int low = 0;
  int high = numberOfAllIsoValues;
  while (low < high) // first isovalue > sf (upward) or >= sf (downward)
  {
    int mid = (low + high) / 2;
    float v = texelFetch(allIsoValues, mid).x;
    bool below = up ? !(v > sf) : v < sf;
    low = below ? mid + 1 : low;
    high = below ? high : mid;
  }
  if (up)
  {
    return low < numberOfAllIsoValues ? min(texelFetch(allIsoValues, low).x, sb) : sb;
  }
  return low > 0 ? max(texelFetch(allIsoValues, low - 1).x, sb) : sb;
}

const float gumTruncationDepth = 20.0;
const float gumPanelDepth = 2.0;

// The loops of these functions are written out: llvmpipe ends every loop of a shader once
// their iterations together reach 65535 (LP_MAX_TGSI_LOOP_ITERATIONS), which a ray caster
// calling gumExactSegment per cell reached on long rays.
float gumOneMinusExp(float x)
{
  if (x < 0.5)
  {
    // 1 - x/n (1 - x/(n+1) (...)), n = 9 down to 2
    float sum = 1.0 - x / 9.0;
    sum = 1.0 - x / 8.0 * sum;
    sum = 1.0 - x / 7.0 * sum;
    sum = 1.0 - x / 6.0 * sum;
    sum = 1.0 - x / 5.0 * sum;
    sum = 1.0 - x / 4.0 * sum;
    sum = 1.0 - x / 3.0 * sum;
    sum = 1.0 - x / 2.0 * sum;
    return x * sum;
  }
  return 1.0 - exp(-x);
}

float gumDepthAt(float a, float b, float w)
{
  return w * (a * (1.0 - 0.5 * w) + b * (0.5 * w));
}

float gumDepthBehind(float a, float b, float w)
{
  float tau = a * (1.0 - w) + b * w;
  return (1.0 - w) * 0.5 * (tau + b);
}

float gumInvertDepth(float a, float b, float d)
{
  float root = sqrt(max(0.0, a * a + 2.0 * (b - a) * d));
  float denominator = a + root;
  if (!(denominator > 0.0))
  {
    return 1.0;
  }
  return min(1.0, max(0.0, 2.0 * d / denominator));
}

// one Gauss-Legendre node at w of weight hw, added to (P, Q, M0, M1)
void gumAddNode(float a, float b, float w, float hw, inout vec4 r)
{
  float u = gumDepthAt(a, b, w);
  float e = exp(-u);
  r.x += hw * gumOneMinusExp(u);
  r.y += hw * e * gumOneMinusExp(gumDepthBehind(a, b, w));
#if GUM_ASSOCIATED
  r.z += hw * (1.0 - w) * e;
  r.w += hw * w * e;
#endif
}

// (P, Q, M0, M1) of one piece with the depths a = tau0 L, b = tau1 L; .w of depth in `depth`
vec4 gumIntegratePiece(float a, float b, out float depth)
{
  a = min(a, 1.0e30);
  b = min(b, 1.0e30);
  depth = 0.5 * a + 0.5 * b;
  bool truncated = depth > gumTruncationDepth;
  float covered = truncated ? gumTruncationDepth : depth;
  int panels = max(1, int(ceil(covered / gumPanelDepth)));
  vec4 r = vec4(0.0);
  float w0 = 0.0;
  for (int k = 1; k <= panels; ++k)
  {
    float w1 = (k == panels && !truncated)
      ? 1.0
      : max(w0, gumInvertDepth(a, b, covered * float(k) / float(panels)));
    float h = w1 - w0;
    // 5-point Gauss-Legendre on [w0, w1]
    gumAddNode(a, b, w0 + h * 0.0469100770306680036, h * 0.118463442528094544, r);
    gumAddNode(a, b, w0 + h * 0.230765344947158454, h * 0.239314335249683234, r);
    gumAddNode(a, b, w0 + h * 0.5, h * 0.284444444444444444, r);
    gumAddNode(a, b, w0 + h * 0.769234655052841546, h * 0.239314335249683234, r);
    gumAddNode(a, b, w0 + h * 0.953089922969331996, h * 0.118463442528094544, r);
    w0 = w1;
  }
  if (truncated)
  {
    r.x += 1.0 - w0;
  }
  return r;
}

float gumPointScalar(int k)
{
  return texelFetch(controlPoints, 3 * k).x;
}

// first control point with scalar > s (strictly) or >= s
int gumFirstAbove(float s, bool strictly)
{
  int low = 0;
  int high = numberOfControlPoints;
  while (low < high)
  {
    int mid = (low + high) / 2;
    float v = gumPointScalar(mid);
    bool below = strictly ? !(v > s) : v < s;
    low = below ? mid + 1 : low;
    high = below ? high : mid;
  }
  return low;
}

// extinction (.w) and colour (.rgb) at s inside (points[k - 1], points[k])
vec4 gumValueInInterval(int k, float s)
{
  int count = numberOfControlPoints;
  if (k <= 0)
  {
    return vec4(texelFetch(controlPoints, 1).rgb, texelFetch(controlPoints, 0).y);
  }
  if (k >= count)
  {
    int last = 3 * (count - 1);
    return vec4(texelFetch(controlPoints, last + 2).rgb, texelFetch(controlPoints, last).z);
  }
  vec4 a = texelFetch(controlPoints, 3 * (k - 1));
  vec4 b = texelFetch(controlPoints, 3 * k);
  float width = b.x - a.x;
  float r = width > 0.0 ? min(1.0, max(0.0, (s - a.x) / width)) : 0.0;
  vec3 ca = texelFetch(controlPoints, 3 * (k - 1) + 2).rgb;
  vec3 cb = texelFetch(controlPoints, 3 * k + 1).rgb;
  return vec4(ca * (1.0 - r) + cb * r, a.z * (1.0 - r) + b.y * r);
}

// premultiplied colour and opacity of the segment sf -> sb of world length l
vec4 gumExactSegment(float sf, float sb, float l)
{
  int count = numberOfControlPoints;
  bool up = sb > sf;
  float span = sb - sf;
  int k = gumFirstAbove(sf, up);
  float x0 = sf;
  vec4 v0 = gumValueInInterval(k, sf);
  vec3 color = vec3(0.0);
  float depth = 0.0;
  // at most count + 1 pieces: the loop bound never truncates
  for (int piece = 0; piece <= count && depth <= gumTruncationDepth; ++piece)
  {
    bool inside = up ? (k < count && gumPointScalar(k) < sb)
                     : (k > 0 && gumPointScalar(k - 1) > sb);
    int j = up ? k : k - 1; // the control point crossed when inside
    float x1 = inside ? gumPointScalar(j) : sb;
    vec4 v1;
    if (inside)
    {
      vec4 p = texelFetch(controlPoints, 3 * j);
      v1 = vec4(texelFetch(controlPoints, 3 * j + (up ? 1 : 2)).rgb, up ? p.y : p.z);
    }
    else
    {
      v1 = gumValueInInterval(k, sb);
    }
    float pieceLength = span != 0.0 ? l * ((x1 - x0) / span) : l;
    if (pieceLength > 0.0)
    {
      float d;
      vec4 s = gumIntegratePiece(v0.w * pieceLength, v1.w * pieceLength, d);
      float front = exp(-depth);
#if GUM_ASSOCIATED
      color += front * pieceLength * (v0.rgb * s.z + v1.rgb * s.w);
#else
      color += front * (v0.rgb * s.x + v1.rgb * s.y);
#endif
      depth += d;
    }
    if (!inside)
    {
      break;
    }
    vec4 p = texelFetch(controlPoints, 3 * j);
    v0 = vec4(texelFetch(controlPoints, 3 * j + (up ? 2 : 1)).rgb, up ? p.z : p.y);
    x0 = x1;
    k = up ? k + 1 : k - 1;
  }
  return vec4(color, gumOneMinusExp(depth));
}
