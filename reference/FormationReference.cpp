// CPU twin of the formation kernels (spiral roots to spline expansion); see FormationReference.h.
#include "FormationReference.h"

#include <algorithm>
#include <cmath>

#include "CollisionReference.h"
#include "HeadDistanceField.h"

#include "ScalpPatch.h" // the scalp surface is the roots' geometry input, evaluated as given, not a rule under test

namespace hs::compute::reference {

using glm::vec3;
using glm::vec4;

std::uint32_t hash(std::uint32_t v) {
  std::uint32_t state = v * 747796405u + 2891336453u;
  std::uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

namespace {
float unit(std::uint32_t h) { return static_cast<float>(h >> 8u) / 16777216.0f; }

// The strand's width scale: its layout's, or in key-frame playback both keys' streams blended.
float widthScale(const gpu::WispGpu& w, const gpu::StrandGpu& s) {
  if (!w.keyed) return s.thicknessScale;
  const auto scale = [&](std::uint32_t seed, float jitter) {
    if (s.imitatorIndex == 0) return 1.0f;
    return 1.0f + jitter * (2.0f * unit(hash(seed * 0x85EBCA6Bu ^ hash(s.imitatorIndex))) - 1.0f);
  };
  const float a = scale(w.seed, w.jitterA);
  const float b = scale(w.seedB, w.jitterB);
  return a * (1.0f - w.styleBlend) + b * w.styleBlend;
}

// Point j's fuzziness offset for fuzziness 1 and a unit sphere, from the stream of `seed`.
vec3 fuzzSample(std::uint32_t seed, std::uint32_t imitator, std::uint32_t j) {
  const std::uint32_t key = hash(seed ^ hash(imitator));
  const std::uint32_t h1 = hash(key ^ (j * 0x9E3779B9u));
  const std::uint32_t h2 = hash(h1);
  const std::uint32_t h3 = hash(h2);
  const float z = 1.0f - 2.0f * unit(h1);
  const float phi = 6.28318530718f * unit(h2);
  const float ring = std::sqrt(std::max(0.0f, 1.0f - z * z));
  return std::pow(unit(h3), 1.0f / 3.0f) * vec3(ring * std::cos(phi), ring * std::sin(phi), z);
}

vec3 controlPosition(const HairLayout& layout, std::uint32_t i) { return vec3(layout.controlPoints[i].position); }

vec3 tangentAt(const HairLayout& layout, std::uint32_t first, std::uint32_t j, std::uint32_t count) {
  const std::uint32_t prev = j == 0 ? 0 : j - 1;
  const std::uint32_t next = std::min(j + 1, count - 1);
  const vec3 d = controlPosition(layout, first + next) - controlPosition(layout, first + prev);
  const float len = glm::length(d);
  return len > 1e-12f ? d / len : vec3(0.0f, -1.0f, 0.0f);
}

gpu::FrameGpu frame(vec3 tangent, vec3 normal) {
  return {vec4(tangent, 0.0f), vec4(normal, 0.0f), vec4(glm::cross(tangent, normal), 0.0f)};
}

// strand_lengths.glsl's keptOutside(): the point `rest` from `previous` toward `toward`, turned
// about `previous` by Newton steps along the head's gradient projected onto the sphere of that
// radius until it is `margin` outside the head (kKeptRounds steps at most, each at most half of
// `rest` of arc, the slope taken as at least kKeptMinSlope); still inside after them, straight out
// of the head from `previous` at that length where that is outside, else pushed out.
vec3 keptOutside(const HeadDistanceField& head, vec3 previous, vec3 toward, float rest, float margin) {
  vec3 r = glm::normalize(toward - previous);
  vec3 kept = previous + rest * r;
  for (std::uint32_t round = 0; round < gpu::kKeptRounds; ++round) {
    vec3 g;
    const float depth = margin - headDistance(head, kept, g);
    if (depth <= 0.0f) return kept;
    const vec3 t = g - glm::dot(g, r) * r;
    const float slope = glm::length(t);
    const vec3 side = std::abs(r.y) < 0.9f ? vec3(0.0f, 1.0f, 0.0f) : vec3(1.0f, 0.0f, 0.0f);
    const vec3 along = slope > 1e-3f ? t / slope : glm::normalize(glm::cross(r, side));
    const float arc = std::min((depth + 1e-4f * head.grid().cellSize.x) / std::max(slope, gpu::kKeptMinSlope), 0.5f * rest);
    r = glm::normalize(kept + arc * along - previous);
    kept = previous + rest * r;
  }
  vec3 g;
  headDistance(head, previous, g);
  const vec3 outward = glm::dot(g, g) > 0.0f ? previous + rest * glm::normalize(g) : kept;
  if (headDistance(head, outward) >= margin) return outward;
  return headPushOutside(head, kept, margin);
}

} // namespace

std::vector<gpu::StrandRootGpu> spiralRoots(const HairLayout& layout, const ScalpPatch& patch) {
  std::vector<gpu::StrandRootGpu> roots(layout.strands.size());
  for (std::size_t i = 0; i < layout.strands.size(); ++i) {
    const gpu::StrandGpu& s = layout.strands[i];
    const gpu::WispGpu& w = layout.wisps[s.wisp];
    const bool isExplicit = (s.flags & gpu::kStrandExplicit) != 0;
    const float c = layout.controlPoints[w.firstControlPoint].closeness;
    const float theta = static_cast<float>(s.imitatorIndex) * w.spiralStep;
    const float r = isExplicit ? 0.0f : c * theta; // Eq. 2; an explicit strand stays at the wisp's (u,v)
    glm::vec2 uv = w.rootUV + r * glm::vec2(std::cos(theta), std::sin(theta)); // Eq. 4
    uv = glm::clamp(uv, glm::vec2(0.0f), glm::vec2(1.0f));
    // An explicit strand's root is the one it was given.
    roots[i].position = isExplicit ? vec4(vec3(layout.explicitOffsets[s.firstPoint]), 1.0f) : vec4(patch.position(uv), 1.0f);
    roots[i].normal = vec4(patch.normal(uv), 0.0f);
    roots[i].uv = uv;
    roots[i].pad0 = glm::vec2(0.0f);
  }
  return roots;
}

std::vector<gpu::FrameGpu> skeletonFrames(const HairLayout& layout, std::span<const gpu::StrandRootGpu> roots) {
  std::vector<gpu::FrameGpu> frames(layout.controlPoints.size());
  for (const gpu::WispGpu& w : layout.wisps) {
    const std::uint32_t first = w.firstControlPoint;
    const std::uint32_t count = w.controlPointCount;
    vec3 t = tangentAt(layout, first, 0, count);
    const vec3 surfaceNormal = vec3(roots[w.firstStrand].normal);
    vec3 n = surfaceNormal - glm::dot(surfaceNormal, t) * t;
    if (glm::dot(n, n) < 1e-8f) {
      const vec3 axis = std::abs(t.x) < 0.9f ? vec3(1, 0, 0) : vec3(0, 1, 0);
      n = glm::cross(t, axis);
    }
    n = glm::normalize(n);
    frames[first] = frame(t, n);
    for (std::uint32_t j = 1; j < count; ++j) {
      // Double reflection: reflect the frame across the bisector plane of the segment, then across
      // the plane that takes the reflected tangent onto the new tangent.
      const vec3 v1 = controlPosition(layout, first + j) - controlPosition(layout, first + j - 1);
      const float c1 = glm::dot(v1, v1);
      const vec3 nextT = tangentAt(layout, first, j, count);
      vec3 rn = n;
      vec3 rt = t;
      if (c1 > 1e-20f) {
        rn = n - (2.0f / c1) * glm::dot(v1, n) * v1;
        rt = t - (2.0f / c1) * glm::dot(v1, t) * v1;
      }
      const vec3 v2 = nextT - rt;
      const float c2 = glm::dot(v2, v2);
      vec3 nextN = c2 > 1e-20f ? rn - (2.0f / c2) * glm::dot(v2, rn) * v2 : rn;
      nextN = glm::normalize(nextN - glm::dot(nextN, nextT) * nextT);
      t = nextT;
      n = nextN;
      frames[first + j] = frame(t, n);
    }
  }
  return frames;
}

std::vector<vec4> imitatorOffsets(const HairLayout& layout, std::span<const gpu::StrandRootGpu> roots,
                                  std::span<const gpu::FrameGpu> frames) {
  std::vector<vec4> points(layout.strandPointCount);
  for (std::size_t i = 0; i < layout.strands.size(); ++i) {
    const gpu::StrandGpu& s = layout.strands[i];
    const gpu::WispGpu& w = layout.wisps[s.wisp];
    const vec3 root = vec3(roots[i].position);
    if (s.flags & gpu::kStrandExplicit) {
      const float invLastExplicit = s.pointCount > 1 ? 1.0f / static_cast<float>(s.pointCount - 1) : 0.0f;
      for (std::uint32_t j = 0; j < s.pointCount; ++j) {
        const vec4 o = layout.explicitOffsets[s.firstPoint + j];
        const std::uint32_t followed = std::min(static_cast<std::uint32_t>(o.w), w.controlPointCount - 1);
        const gpu::FrameGpu& f = frames[w.firstControlPoint + followed];
        const vec3 carried = o.x * vec3(f.normal) + o.y * vec3(f.binormal) + o.z * vec3(f.tangent);
        const vec3 p = j == 0 ? root : vec3(layout.controlPoints[w.firstControlPoint + followed].position) + carried;
        const float along = static_cast<float>(j) * invLastExplicit;
        const float width = (w.thicknessRoot + (w.thicknessTip - w.thicknessRoot) * along) * s.thicknessScale;
        points[s.firstPoint + j] = vec4(p, width);
      }
      continue;
    }
    const vec3 offset = root - vec3(roots[w.firstStrand].position);
    const gpu::FrameGpu& f0 = frames[w.firstControlPoint];
    const float a = glm::dot(offset, vec3(f0.normal));
    const float b = glm::dot(offset, vec3(f0.binormal));
    const float c = glm::dot(offset, vec3(f0.tangent));
    const float c0 = layout.controlPoints[w.firstControlPoint].closeness;
    const float invLast = w.controlPointCount > 1 ? 1.0f / static_cast<float>(w.controlPointCount - 1) : 0.0f;
    for (std::uint32_t j = 0; j < w.controlPointCount; ++j) {
      const gpu::ControlPointGpu& cp = layout.controlPoints[w.firstControlPoint + j];
      const gpu::FrameGpu& f = frames[w.firstControlPoint + j];
      const float spread = c0 > 0.0f ? cp.closeness / c0 : 1.0f;
      const vec3 carried = a * vec3(f.normal) + b * vec3(f.binormal) + c * vec3(f.tangent);
      const vec3 p = j == 0 ? root : vec3(cp.position) + spread * carried;
      const float along = static_cast<float>(j) * invLast;
      const float width = (w.thicknessRoot + (w.thicknessTip - w.thicknessRoot) * along) * widthScale(w, s);
      points[s.firstPoint + j] = vec4(p, width);
    }
  }
  return points;
}

void fuzziness(const HairLayout& layout, std::vector<vec4>& points) {
  for (const gpu::StrandGpu& s : layout.strands) {
    if (s.imitatorIndex == 0 || (s.flags & gpu::kStrandExplicit)) continue;
    const gpu::WispGpu& w = layout.wisps[s.wisp];
    for (std::uint32_t j = 1; j < w.controlPointCount; ++j) {
      const float f = layout.controlPoints[w.firstControlPoint + j].fuzziness;
      if (f <= 0.0f) continue;
      vec3 offset = fuzzSample(w.seed, s.imitatorIndex, j);
      if (w.keyed && w.seedB != w.seed) {
        const vec3 b = fuzzSample(w.seedB, s.imitatorIndex, j);
        offset = offset * (1.0f - w.styleBlend) + b * w.styleBlend;
      }
      vec4& p = points[s.firstPoint + j];
      p = vec4(vec3(p) + (f * w.fuzzinessRadius) * offset, p.w);
    }
  }
  // Strands only one of two keys draws: scaled toward their roots (WispGpu.partialFrom).
  for (const gpu::StrandGpu& s : layout.strands) {
    const gpu::WispGpu& w = layout.wisps[s.wisp];
    if (w.partialFrom == 0 || s.imitatorIndex < w.partialFrom) continue;
    const vec3 root(points[s.firstPoint]);
    for (std::uint32_t j = 1; j < s.pointCount; ++j) {
      vec4& p = points[s.firstPoint + j];
      p = vec4(root + w.partialScale * (vec3(p) - root), p.w);
    }
  }
}

void walkStrands(const HairLayout& layout, std::vector<vec4>& points, std::uint32_t lengths, std::vector<float>& rest,
                 const HeadDistanceField* head, float margin) {
  if (lengths == gpu::kLengthsRecord) rest.assign(layout.strandPointCount, 0.0f);
  for (const gpu::StrandGpu& s : layout.strands) {
    const bool explicitStrand = (s.flags & gpu::kStrandExplicit) != 0;
    for (std::uint32_t j = 1; j < s.pointCount; ++j) {
      const std::uint32_t i = s.firstPoint + j;
      const vec3 previous(points[i - 1]);
      vec3 p(points[i]);
      const bool collapsed = p == previous; // a strand not drawn at this key, on its root
      const bool collide = head && !collapsed && (!explicitStrand || lengths == gpu::kLengthsKeep);
      if (collide) p = headPushOutside(*head, p, margin);
      if (lengths == gpu::kLengthsRecord) rest[i] = glm::length(p - previous);
      if (lengths == gpu::kLengthsKeep) {
        const vec3 d = p - previous;
        if (glm::dot(d, d) > 0.0f)
          p = collide ? keptOutside(*head, previous, p, rest[i], margin) : previous + d * (rest[i] / glm::length(d));
      }
      points[i] = vec4(p, points[i].w);
    }
  }
}

std::vector<vec4> splineExpand(const HairLayout& layout, std::span<const vec4> points) {
  std::vector<vec4> out(layout.renderPointCount);
  for (const gpu::StrandGpu& s : layout.strands) {
    const std::uint32_t samples = layout.wisps[s.wisp].samplesPerSegment;
    const std::uint32_t n = s.pointCount;
    auto knot = [](vec3 a, vec3 b) { return std::max(std::sqrt(glm::length(b - a)), 1e-6f); };
    for (std::uint32_t k = 0; k + 1 < n; ++k) {
      const vec4 q1 = points[s.firstPoint + k];
      const vec4 q2 = points[s.firstPoint + k + 1];
      const vec3 p1(q1), p2(q2);
      const vec3 p0 = k > 0 ? vec3(points[s.firstPoint + k - 1]) : 2.0f * p1 - p2;
      const vec3 p3 = k + 2 < n ? vec3(points[s.firstPoint + k + 2]) : 2.0f * p2 - p1;
      const float t1 = knot(p0, p1);
      const float t2 = t1 + knot(p1, p2);
      const float t3 = t2 + knot(p2, p3);
      out[s.firstRenderPoint + k * samples] = q1;
      for (std::uint32_t m = 1; m < samples; ++m) {
        const float f = static_cast<float>(m) / static_cast<float>(samples);
        const float t = t1 + (t2 - t1) * f;
        const vec3 a1 = ((t1 - t) / t1) * p0 + (t / t1) * p1;
        const vec3 a2 = ((t2 - t) / (t2 - t1)) * p1 + ((t - t1) / (t2 - t1)) * p2;
        const vec3 a3 = ((t3 - t) / (t3 - t2)) * p2 + ((t - t2) / (t3 - t2)) * p3;
        const vec3 b1 = ((t2 - t) / t2) * a1 + (t / t2) * a2;
        const vec3 b2 = ((t3 - t) / (t3 - t1)) * a2 + ((t - t1) / (t3 - t1)) * a3;
        const vec3 c = ((t2 - t) / (t2 - t1)) * b1 + ((t - t1) / (t2 - t1)) * b2;
        out[s.firstRenderPoint + k * samples + m] = vec4(c, q1.w + (q2.w - q1.w) * f);
      }
    }
    out[s.firstRenderPoint + (n - 1) * samples] = points[s.firstPoint + n - 1];
  }
  return out;
}

} // namespace hs::compute::reference
