// The scalp patch: evaluation of the 6x6 Catmull-Rom surface exactly as the header (and the GLSL)
// define it, and its inverse (closest uv, ray cast) for turning a click into a root. The fit that
// drapes it over a head's skull is in ScalpPatchFit.cpp.
#include "ScalpPatch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "CatmullRomWeights.h"
#include "Head.h"

namespace hs::compute {
namespace {

using patch::catmullRomWeights;
using patch::evaluate;
using patch::Evaluation;
using patch::Weights1D;

constexpr int kTessellation = 48; // triangles per side for ray casts and the closest-uv search

glm::vec2 clampUV(glm::vec2 uv) { return glm::clamp(uv, glm::vec2(0.0f), glm::vec2(1.0f)); }

glm::vec2 tessellationUV(int i, int j) {
  return {static_cast<float>(i) / static_cast<float>(kTessellation),
          static_cast<float>(j) / static_cast<float>(kTessellation)};
}

// Two-sided Möller–Trumbore; returns t and the barycentrics of p1 and p2.
std::optional<glm::vec3> intersectTriangle(glm::vec3 origin, glm::vec3 dir, glm::vec3 p0, glm::vec3 p1,
                                           glm::vec3 p2) {
  const glm::vec3 e1 = p1 - p0;
  const glm::vec3 e2 = p2 - p0;
  const glm::vec3 pv = glm::cross(dir, e2);
  const float det = glm::dot(e1, pv);
  if (std::abs(det) < 1e-24f) {
    return std::nullopt;
  }
  const float invDet = 1.0f / det;
  const glm::vec3 tv = origin - p0;
  const float b1 = glm::dot(tv, pv) * invDet;
  if (b1 < 0.0f || b1 > 1.0f) {
    return std::nullopt;
  }
  const glm::vec3 qv = glm::cross(tv, e1);
  const float b2 = glm::dot(dir, qv) * invDet;
  if (b2 < 0.0f || b1 + b2 > 1.0f) {
    return std::nullopt;
  }
  const float t = glm::dot(e2, qv) * invDet;
  if (!(t > 0.0f)) {
    return std::nullopt;
  }
  return glm::vec3(t, b1, b2);
}

} // namespace

ScalpPatch::ScalpPatch(const std::array<glm::vec3, 36>& controlPoints) : mControlPoints(controlPoints) {
  mTessellation.resize(static_cast<std::size_t>((kTessellation + 1) * (kTessellation + 1)));
  for (int j = 0; j <= kTessellation; ++j) {
    for (int i = 0; i <= kTessellation; ++i) {
      mTessellation[static_cast<std::size_t>(j * (kTessellation + 1) + i)] = position(tessellationUV(i, j));
    }
  }
}

glm::vec3 ScalpPatch::position(glm::vec2 uv) const { return evaluate(mControlPoints, uv).position; }

glm::vec3 ScalpPatch::derivativeU(glm::vec2 uv) const { return evaluate(mControlPoints, uv).du; }

glm::vec3 ScalpPatch::derivativeV(glm::vec2 uv) const { return evaluate(mControlPoints, uv).dv; }

glm::vec3 ScalpPatch::normal(glm::vec2 uv) const {
  const Evaluation e = evaluate(mControlPoints, uv);
  const glm::vec3 n = glm::cross(e.du, e.dv);
  const float len = glm::length(n);
  return len > 0.0f ? n / len : glm::vec3(0.0f);
}

glm::vec2 ScalpPatch::closestUV(glm::vec3 p) const {
  // Best tessellation vertex first, so that Gauss-Newton starts in the right basin.
  glm::vec2 uv(0.0f);
  float best = std::numeric_limits<float>::infinity();
  for (int j = 0; j <= kTessellation; ++j) {
    for (int i = 0; i <= kTessellation; ++i) {
      const glm::vec3 d = mTessellation[static_cast<std::size_t>(j * (kTessellation + 1) + i)] - p;
      const float d2 = glm::dot(d, d);
      if (d2 < best) {
        best = d2;
        uv = tessellationUV(i, j);
      }
    }
  }
  // Gauss-Newton on |P(uv) - p|^2, projected onto [0,1]^2, with step halving so that it never
  // goes uphill (it can, far from the patch, where the residual is large).
  Evaluation e = evaluate(mControlPoints, uv);
  float error = glm::dot(e.position - p, e.position - p);
  for (int iteration = 0; iteration < 40; ++iteration) {
    const glm::vec3 r = e.position - p;
    const double a = glm::dot(e.du, e.du);
    const double b = glm::dot(e.du, e.dv);
    const double c = glm::dot(e.dv, e.dv);
    const double gu = glm::dot(e.du, r);
    const double gv = glm::dot(e.dv, r);
    const double det = a * c - b * b;
    if (!(det > 1e-30)) {
      break;
    }
    glm::vec2 step(static_cast<float>(-(c * gu - b * gv) / det), static_cast<float>(-(a * gv - b * gu) / det));
    bool improved = false;
    for (int halving = 0; halving < 12; ++halving) {
      const glm::vec2 candidate = clampUV(uv + step);
      const Evaluation ce = evaluate(mControlPoints, candidate);
      const float candidateError = glm::dot(ce.position - p, ce.position - p);
      if (candidateError <= error) {
        const float moved = glm::length(candidate - uv);
        uv = candidate;
        e = ce;
        error = candidateError;
        improved = moved > 1e-8f;
        break;
      }
      step *= 0.5f;
    }
    if (!improved) {
      break;
    }
  }
  return uv;
}

std::optional<PatchHit> ScalpPatch::raycast(glm::vec3 origin, glm::vec3 direction) const {
  const float dirLength = glm::length(direction);
  if (!(dirLength > 0.0f)) {
    return std::nullopt;
  }
  const glm::vec3 dir = direction / dirLength;
  float bestT = std::numeric_limits<float>::infinity();
  glm::vec2 bestUV(0.0f);
  const int row = kTessellation + 1;
  for (int j = 0; j < kTessellation; ++j) {
    for (int i = 0; i < kTessellation; ++i) {
      const std::size_t k = static_cast<std::size_t>(j * row + i);
      const glm::vec3& p00 = mTessellation[k];
      const glm::vec3& p10 = mTessellation[k + 1];
      const glm::vec3& p01 = mTessellation[k + static_cast<std::size_t>(row)];
      const glm::vec3& p11 = mTessellation[k + static_cast<std::size_t>(row) + 1];
      const glm::vec2 uv00 = tessellationUV(i, j);
      const glm::vec2 uv10 = tessellationUV(i + 1, j);
      const glm::vec2 uv01 = tessellationUV(i, j + 1);
      const glm::vec2 uv11 = tessellationUV(i + 1, j + 1);
      if (const auto h = intersectTriangle(origin, dir, p00, p10, p11); h && h->x < bestT) {
        bestT = h->x;
        bestUV = (1.0f - h->y - h->z) * uv00 + h->y * uv10 + h->z * uv11;
      }
      if (const auto h = intersectTriangle(origin, dir, p00, p11, p01); h && h->x < bestT) {
        bestT = h->x;
        bestUV = (1.0f - h->y - h->z) * uv00 + h->y * uv11 + h->z * uv01;
      }
    }
  }
  if (!std::isfinite(bestT)) {
    return std::nullopt;
  }
  // Newton on P(u,v) = origin + t dir, from the facet hit, to land on the true surface.
  glm::vec2 uv = bestUV;
  float t = bestT;
  for (int iteration = 0; iteration < 8; ++iteration) {
    const Evaluation e = evaluate(mControlPoints, uv);
    const glm::vec3 f = e.position - origin - t * dir;
    // Solve [du dv -dir] x = -f by Cramer's rule.
    const glm::vec3 c0 = e.du;
    const glm::vec3 c1 = e.dv;
    const glm::vec3 c2 = -dir;
    const float det = glm::dot(c0, glm::cross(c1, c2));
    if (std::abs(det) < 1e-30f) {
      break;
    }
    const glm::vec3 rhs = -f;
    const float du = glm::dot(rhs, glm::cross(c1, c2)) / det;
    const float dv = glm::dot(c0, glm::cross(rhs, c2)) / det;
    const float dt = glm::dot(c0, glm::cross(c1, rhs)) / det;
    uv = clampUV(uv + glm::vec2(du, dv));
    t += dt;
    if (std::abs(du) + std::abs(dv) < 1e-7f) {
      break;
    }
  }
  PatchHit hit;
  hit.uv = uv;
  hit.position = position(uv);
  hit.t = glm::dot(hit.position - origin, dir);
  return hit;
}

gpu::ScalpPatchGpu ScalpPatch::toGpu() const {
  gpu::ScalpPatchGpu out{};
  for (std::size_t i = 0; i < mControlPoints.size(); ++i) {
    out.controlPoints[i] = glm::vec4(mControlPoints[i], 1.0f);
  }
  return out;
}

} // namespace hs::compute
