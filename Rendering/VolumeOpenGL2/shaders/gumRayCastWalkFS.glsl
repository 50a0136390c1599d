//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// gum tetrahedral ray casting, walk pass (thesis §3.3): a full-viewport pass; every pixel with
// an entry from the entry pass walks its ray cell to cell until it leaves the mesh through a
// boundary face. Per cell: the exit is the nearest crossing with the planes of the faces other
// than the entry face that the ray leaves through (n_i . r > 0); t never decreases; the segment
// from t to the exit has s_f, s_b from the cell's linear function and world length l, and its
// premultiplied colour and opacity come from the pre-integration table (Eq. 3.1), composited
// front to back: C += (1 - A) c, A += (1 - A) a. Cells whose state byte is 0 (imaginary,
// transparent, NaN, flat) are walked through without integrating. Outputs: the image so far and
// the ray's state (exit t, steps, done flag, stuck walks); the pass reads the previous ones.
in vec2 texCoord;
uniform sampler2D entry;     // from the entry pass; w < 0: no entry
uniform sampler2D imageIn;   // premultiplied RGBA so far
uniform mat3 modelToWorld;   // linear part of the volume's matrix (world lengths)
uniform int maximumSteps;    // per ray, all walks together
uniform float terminationOpacity;
//VTK::Output::Dec
void main()
{
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  if (texCoord.x < -1.0)
  {
    discard; // never: keeps the quad's texture coordinate (and its vertex attribute) alive
  }
  vec4 color = texelFetch(imageIn, pixel, 0);
  vec4 state = texelFetch(rayState, pixel, 0);
  vec4 e = texelFetch(entry, pixel, 0);
  if (e.w < 0.0 || state.z != 0.0)
  {
    gl_FragData[0] = color;
    gl_FragData[1] = state;
    return;
  }
  int cell = int(e.y) * 4096 + int(e.z);
  int entryFace = int(e.w);
  vec3 o, r;
  gumPixelRay(gl_FragCoord.xy, o, r);
  o += e.x * r; // ray parameters from the entry point: small numbers inside the mesh
  float lengthScale = length(modelToWorld * r);
  float t = 0.0;
  int steps = int(state.y);
  float done = 0.0;
  float stuck = state.w;
  for (;;)
  {
    if (steps >= maximumSteps)
    {
      done = 2.0;
      break;
    }
    ++steps;
    float tExit = 3.0e38;
    int exitFace = -1;
    for (int j = 0; j < 4; ++j)
    {
      vec4 p = texelFetch(planes, 4 * cell + j);
      float den = dot(p.xyz, r);
      if (j != entryFace && den > 0.0)
      {
        float tj = (p.w - dot(p.xyz, o)) / den;
        if (tj < tExit)
        {
          tExit = tj;
          exitFace = j;
        }
      }
    }
    if (exitFace < 0)
    {
      stuck += 1.0; // no face to leave through (a cell without planes): end this walk
      break;
    }
    tExit = max(tExit, t);
    if (texelFetch(cellState, cell).r != 0u)
    {
      vec4 f = texelFetch(functions, cell);
      float sf = dot(f.xyz, o + t * r) + f.w;
      float sb = dot(f.xyz, o + tExit * r) + f.w;
      vec2 uv = vec2(sf, sb) * scalarToTexture.x + scalarToTexture.y;
      vec4 segment = gumVolumeSegment(uv, (tExit - t) * lengthScale);
      color += (1.0 - color.a) * segment;
    }
    t = tExit;
    if (color.a >= terminationOpacity)
    {
      done = 1.0;
      break;
    }
    int next = texelFetch(neighbors, cell)[exitFace];
    if (next < 0)
    {
      break; // left the mesh: the next entry pass looks behind t
    }
    cell = next >> 2;
    entryFace = next & 3;
  }
  gl_FragData[0] = color;
  gl_FragData[1] = vec4(e.x + t, float(steps), done, stuck);
}
