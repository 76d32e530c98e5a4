// CPU twin of dynamics.comp (the step and the control points rebuilt); see DynamicsReference.h.
#include "DynamicsReference.h"

#include <algorithm>
#include <cmath>

#include "HeadDistanceField.h" // kMinSlope

namespace hs::compute::reference {

using glm::vec3;
using glm::vec4;

namespace {
struct Frame {
  vec3 t, n, b;
};

Frame frameOf(const gpu::FrameGpu& f) { return {vec3(f.tangent), vec3(f.normal), vec3(f.binormal)}; }

vec3 fromFrame(const Frame& f, vec3 local) { return local.x * f.t + local.y * f.n + local.z * f.b; }

// The next frame along the chain: tangent along the segment, normal projected from the previous.
Frame advance(const Frame& f, vec3 from, vec3 to) {
  const vec3 d = to - from;
  const float len = glm::length(d);
  const vec3 t = len > 1e-12f ? d / len : f.t;
  vec3 n = f.n - glm::dot(f.n, t) * t;
  const float nLen = glm::length(n);
  n = nLen > 1e-6f ? n / nLen : glm::normalize(glm::cross(f.b, t));
  return {t, n, glm::cross(t, n)};
}
} // namespace

void dynamicsStep(const HairLayout& layout, std::span<const gpu::MassRestGpu> rest,
                  std::span<const gpu::FrameGpu> rootFrames, const gpu::DynamicsParamsGpu& params,
                  std::uint32_t sweeps, const DynamicsEnvironment& env, std::vector<gpu::MassGpu>& masses) {
  const float dt2 = params.stepSeconds * params.stepSeconds;
  const vec3 gravity(params.gravity);
  std::vector<vec4> tangents(masses.size(), vec4(0.0f));
  for (std::uint32_t w = 0; w < layout.wisps.size(); ++w) {
    const std::uint32_t first = layout.wisps[w].firstControlPoint;
    const std::uint32_t count = layout.wisps[w].controlPointCount;
    for (std::uint32_t step = 0; step < params.subSteps; ++step) {
      for (std::uint32_t j = 1; j < count; ++j) {
        gpu::MassGpu& m = masses[first + j];
        const vec3 x(m.position);
        const vec3 v = (x - vec3(m.previous)) * (1.0f - params.damping);
        vec3 a = gravity;
        if (params.useForceField != 0u) a += env.field(x);
        m.previous = vec4(x, 0.0f);
        m.position = vec4(x + v + a * dt2, 0.0f);
      }
      const Frame root = frameOf(rootFrames[w]);
      for (std::uint32_t sweep = 0; sweep < sweeps; ++sweep) {
        for (std::uint32_t j = 1; j < count; ++j) {
          gpu::MassGpu& m = masses[first + j];
          const gpu::MassRestGpu& r = rest[first + j];
          const vec3 parent(masses[first + j - 1].position);
          const float restLength = r.target.w;
          const vec3 direction = fromFrame(root, vec3(r.restDirection));
          vec3 p(m.position);
          if (sweep == 0) {
            const float k = j == 1 ? params.rootStiffness : params.bendStiffness;
            p = p + k * (parent + restLength * direction - p);
            p = p + params.shapeStiffness * (vec3(r.target) - p);
          }
          const vec3 d = p - parent;
          const float len = glm::length(d);
          p = len > 1e-12f ? parent + (restLength / len) * d : parent + restLength * direction;
          if (params.useCollision != 0u) {
            // Sampled in the first sweep of a sub-step; the later sweeps, which move a mass far
            // less, collide with the head as linearized there: one Newton step to the margin.
            vec3 q = p;
            vec4& tangent = tangents[first + j];
            if (sweep == 0) {
              q = env.pushOut(p, tangent);
            } else {
              const float distance = glm::dot(vec3(tangent), p) + tangent.w;
              const float slope2 = glm::dot(vec3(tangent), vec3(tangent));
              // Aimed 1e-4 of the margin past it, the slope taken as at least the push's least.
              if (distance < params.collisionMargin && slope2 > 0.0f)
                q = p + ((1.0001f * params.collisionMargin - distance) /
                         std::max(slope2, HeadDistanceField::kMinSlope * HeadDistanceField::kMinSlope)) *
                            vec3(tangent);
            }
            if (q != p) { // and back at its rest length from the parent, along the line to where it went
              const vec3 e = q - parent;
              const float l = glm::length(e);
              if (l > 1e-12f) q = parent + (restLength / l) * e;
            }
            if (q != p) {
              const vec3 previous(m.previous);
              m.previous = vec4(q - (1.0f - params.friction) * (p - previous), 0.0f);
              p = q;
            }
          }
          m.position = vec4(p, 0.0f);
        }
      }
    }
  }
}

void reconstruct(const HairLayout& layout, std::span<const gpu::MassRestGpu> rest,
                 std::span<const gpu::FrameGpu> rootFrames, std::span<const gpu::MassGpu> masses,
                 std::vector<gpu::ControlPointGpu>& controlPoints) {
  for (std::uint32_t w = 0; w < layout.wisps.size(); ++w) {
    const std::uint32_t first = layout.wisps[w].firstControlPoint;
    const std::uint32_t count = layout.wisps[w].controlPointCount;
    Frame frame = frameOf(rootFrames[w]);
    for (std::uint32_t j = 0; j < count; ++j) {
      const vec3 p(masses[first + j].position);
      if (j > 0) frame = advance(frame, vec3(masses[first + j - 1].position), p);
      controlPoints[first + j].position = vec4(p + fromFrame(frame, vec3(rest[first + j].detail)), 1.0f);
    }
  }
}

} // namespace hs::compute::reference
