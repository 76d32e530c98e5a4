#version 460
#extension GL_GOOGLE_include_directive : require
// The compute strand rasterizer: one invocation per render segment splats it into per-pixel sums,
// as production hair renderers do for strands thinner than a pixel. A segment is walked one pixel
// centre at a time along its major axis; at each step the two pixels across it nearest the line
// share its coverage (Wu's anti-aliased line, a share under a fifth given to the other pixel). A pixel behind the head (the head's depth, drawn
// first) gets nothing.
//   phase 0: the nearest hair's view depth per pixel (atomicMax of inverted bits);
//   phase 1: sums of colour x alpha x weight, of alpha x weight and of -log(1 - alpha), the weight
//            falling off with depth behind the nearest hair, so the front strands give the colour
//            and the transmittance is exact in any order.
// strand_resolve.frag composites the sums over the head.
#include "render_bindings.glsl"
#include "hash.glsl"
#include "hair_shading.glsl"

layout(local_size_x = 64) in;
// 0: nearest depth, 1: accumulate (a pipeline each, so the depth phase does no shading).
layout(constant_id = 0) const uint kPhase = 0u;

// Inputs as texels (lavapipe fetches them 8 invocations at a time): render points, their
// LineAttributesGpu (along as float bits, strand), the head's depth per pixel.
layout(set = 0, binding = kBindingRenderPointsIn) uniform samplerBuffer renderPoints;
layout(set = 0, binding = kBindingRenderLineAttributes) uniform usamplerBuffer attributes; // LineAttributesGpu
layout(set = 0, binding = kBindingRasterHeadDepth) uniform samplerBuffer headDepth;
layout(std430, set = 0, binding = kBindingRasterPixels) coherent buffer Pixels { uint pixels[]; };
layout(push_constant) uniform Push { StrandRasterPush push; };

// Longest walk of one segment, in pixels (a segment crossing the whole picture at 4K).
const int kMaxSteps = 4096;

struct Splat {
  vec3 color;
  float alpha; // at full coverage of a pixel step
};

void plot(ivec2 pixel, float share, float ndcDepth, float viewDepth, Splat s, ivec2 size) {
  if (share <= 0.0 || pixel.x < 0 || pixel.y < 0 || pixel.x >= size.x || pixel.y >= size.y) return;
  uint index = uint(pixel.y) * uint(size.x) + uint(pixel.x);
  if (ndcDepth >= texelFetch(headDepth, int(index)).r) return; // behind the head
  uint base = index * kRasterPixelWords;
  if (kPhase == 0u) {
    atomicMax(pixels[base], ~floatBitsToUint(viewDepth));
    return;
  }
  float nearest = uintBitsToFloat(~pixels[base]);
  float weight = exp(-max(viewDepth - nearest, 0.0) / push.depthFalloff);
  float alpha = min(s.alpha * share, 0.999);
  float aw = alpha * weight * kRasterFixedPoint;
  // Hair far behind the nearest adds no colour a fixed-point sum can hold, only its transmittance.
  if (aw >= 0.5) {
    atomicAdd(pixels[base + 1u], uint(s.color.r * aw + 0.5));
    atomicAdd(pixels[base + 2u], uint(s.color.g * aw + 0.5));
    atomicAdd(pixels[base + 3u], uint(s.color.b * aw + 0.5));
    atomicAdd(pixels[base + 4u], uint(aw + 0.5));
  }
  atomicAdd(pixels[base + 5u], uint(-log(1.0 - alpha) * kRasterFixedPoint + 0.5));
}

void main() {
  uint i = push.firstPoint + gl_GlobalInvocationID.x;
  if (i >= push.pointCount) return;
  uvec4 a = texelFetch(attributes, int(i));
  float along0 = uintBitsToFloat(a.x);
  if (along0 >= 1.0) return;                    // a strand's last point starts no segment
  if (uintBitsToFloat(a.z) >= push.level) return; // a strand this level of detail leaves out
  vec4 p0 = texelFetch(renderPoints, int(i));
  vec4 p1 = texelFetch(renderPoints, int(i + 1u));
  vec4 c0 = camera.viewProjection * vec4(p0.xyz, 1.0);
  vec4 c1 = camera.viewProjection * vec4(p1.xyz, 1.0);
  if (c0.w <= 1e-4 || c1.w <= 1e-4) return; // behind the eye

  ivec2 size = ivec2(camera.viewport);
  // Screen position, NDC depth and 1 / view depth are affine in screen space along the segment.
  vec2 s0 = (c0.xy / c0.w * 0.5 + 0.5) * camera.viewport;
  vec2 s1 = (c1.xy / c1.w * 0.5 + 0.5) * camera.viewport;
  float z0 = c0.z / c0.w, z1 = c1.z / c1.w;
  float q0 = 1.0 / c0.w, q1 = 1.0 / c1.w;

  vec3 d3 = p1.xyz - p0.xyz;
  vec3 tangent = dot(d3, d3) > 0.0 ? normalize(d3) : vec3(0.0, 1.0, 0.0);
  float along = 0.5 * (along0 + uintBitsToFloat(texelFetch(attributes, int(i + 1u)).x));
  Splat s;
  s.color = kPhase == 0u ? vec3(0.0) : hairColor(tangent, 0.5 * (p0.xyz + p1.xyz), along, a.y);
  float widthPixels = 0.5 * (p0.w + p1.w) * push.widthScale * camera.focalPixels * 0.5 * (q0 + q1);

  vec2 d = s1 - s0;
  bool steep = abs(d.y) > abs(d.x);
  vec2 m = steep ? vec2(s0.y, s1.y) : vec2(s0.x, s1.x); // along the major axis
  vec2 n = steep ? vec2(s0.x, s1.x) : vec2(s0.y, s1.y); // across it
  vec2 z = vec2(z0, z1), q = vec2(q0, q1);
  if (m.y < m.x) {
    m = m.yx;
    n = n.yx;
    z = z.yx;
    q = q.yx;
  }
  float span = m.y - m.x;
  // A step of one pixel along the major axis crosses sqrt(1 + slope^2) of the strand's width.
  float slope = span > 0.0 ? (n.y - n.x) / span : 0.0;
  // Spread across push.minPixels pixels when each strand stands for several (the density
  // compensation, as the other primitives draw wider).
  s.alpha = shading.opacity * min(widthPixels * sqrt(1.0 + slope * slope) / push.minPixels, 1.0);

  // The pixel centres k + 0.5 in [m.x, m.y): consecutive segments of a strand share none.
  int majorSize = steep ? size.y : size.x;
  int first = max(int(ceil(m.x - 0.5)), 0);
  int last = min(int(ceil(m.y - 0.5)), majorSize); // one past
  last = min(last, first + kMaxSteps);
  for (int k = first; k < last; ++k) {
    float t = (float(k) + 0.5 - m.x) / span;
    float across = mix(n.x, n.y, t) - 0.5;
    float below = floor(across);
    // A share under a fifth goes to the other pixel: no faint fringe beside every strand.
    float f = across - below;
    f = f < 0.2 ? 0.0 : (f > 0.8 ? 1.0 : f);
    float ndcDepth = mix(z.x, z.y, t);
    float viewDepth = 1.0 / mix(q.x, q.y, t);
    int j = int(below);
    if (push.minPixels <= 1.0) {
      ivec2 pa = steep ? ivec2(j, k) : ivec2(k, j);
      ivec2 pb = steep ? ivec2(j + 1, k) : ivec2(k, j + 1);
      plot(pa, 1.0 - f, ndcDepth, viewDepth, s, size);
      plot(pb, f, ndcDepth, viewDepth, s, size);
      continue;
    }
    // Wider: each pixel across gets the part of [centre - w/2, centre + w/2) it holds.
    float lo = mix(n.x, n.y, t) - 0.5 * push.minPixels;
    for (int i = int(floor(lo)); float(i) < lo + push.minPixels; ++i) {
      float share = min(float(i + 1), lo + push.minPixels) - max(float(i), lo);
      plot(steep ? ivec2(i, k) : ivec2(k, i), share, ndcDepth, viewDepth, s, size);
    }
  }
}
