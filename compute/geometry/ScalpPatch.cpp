// The scalp patch: evaluation of the 6x6 Catmull-Rom surface exactly as the header (and the GLSL)
// define it, its inverse (closest uv, ray cast) for turning a click into a root, and the fit that
// drapes it over a head's skull.
#include "ScalpPatch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "Head.h"

namespace hs::compute {
namespace {

constexpr int kSegments = ScalpPatch::kGrid - 1;
constexpr int kTessellation = 48; // triangles per side for ray casts and the closest-uv search

// The curve through P[-1..6] at parameter x in [0,1], written as weights on the six real control
// points: the phantom ends are linear in the real ones, so folding them in keeps the surface a
// plain weighted sum (which the fit relies on).
struct Weights1D {
  std::array<float, ScalpPatch::kGrid> value{};
  std::array<float, ScalpPatch::kGrid> derivative{}; // d/dx, x being u or v
};

Weights1D catmullRomWeights(float x) {
  x = std::clamp(x, 0.0f, 1.0f);
  const float s = x * static_cast<float>(kSegments);
  const int i = std::min(static_cast<int>(std::floor(s)), kSegments - 1);
  const float t = s - static_cast<float>(i);
  const float t2 = t * t;
  const float t3 = t2 * t;
  // Uniform Catmull-Rom (tension 1/2) blending of P[i-1], P[i], P[i+1], P[i+2].
  const float w[4] = {0.5f * (-t + 2.0f * t2 - t3), 0.5f * (2.0f - 5.0f * t2 + 3.0f * t3),
                      0.5f * (t + 4.0f * t2 - 3.0f * t3), 0.5f * (-t2 + t3)};
  const float dw[4] = {0.5f * (-1.0f + 4.0f * t - 3.0f * t2), 0.5f * (-10.0f * t + 9.0f * t2),
                       0.5f * (1.0f + 8.0f * t - 9.0f * t2), 0.5f * (-2.0f * t + 3.0f * t2)};
  Weights1D out;
  for (int j = 0; j < 4; ++j) {
    const int k = i - 1 + j;
    const float ds = static_cast<float>(kSegments); // ds/dx
    if (k < 0) {
      out.value[0] += 2.0f * w[j];
      out.value[1] -= w[j];
      out.derivative[0] += 2.0f * dw[j] * ds;
      out.derivative[1] -= dw[j] * ds;
    } else if (k > kSegments) {
      out.value[kSegments] += 2.0f * w[j];
      out.value[kSegments - 1] -= w[j];
      out.derivative[kSegments] += 2.0f * dw[j] * ds;
      out.derivative[kSegments - 1] -= dw[j] * ds;
    } else {
      out.value[static_cast<std::size_t>(k)] += w[j];
      out.derivative[static_cast<std::size_t>(k)] += dw[j] * ds;
    }
  }
  return out;
}

struct Evaluation {
  glm::vec3 position{0.0f};
  glm::vec3 du{0.0f};
  glm::vec3 dv{0.0f};
};

Evaluation evaluate(const std::array<glm::vec3, 36>& points, glm::vec2 uv) {
  const Weights1D wu = catmullRomWeights(uv.x);
  const Weights1D wv = catmullRomWeights(uv.y);
  Evaluation e;
  for (int iv = 0; iv < ScalpPatch::kGrid; ++iv) {
    glm::vec3 row(0.0f);
    glm::vec3 rowDu(0.0f);
    for (int iu = 0; iu < ScalpPatch::kGrid; ++iu) {
      const glm::vec3& p = points[static_cast<std::size_t>(iv * ScalpPatch::kGrid + iu)];
      row += wu.value[static_cast<std::size_t>(iu)] * p;
      rowDu += wu.derivative[static_cast<std::size_t>(iu)] * p;
    }
    e.position += wv.value[static_cast<std::size_t>(iv)] * row;
    e.du += wv.value[static_cast<std::size_t>(iv)] * rowDu;
    e.dv += wv.derivative[static_cast<std::size_t>(iv)] * row;
  }
  return e;
}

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

// ---- Fitting -----------------------------------------------------------------------------------

struct FitFrame {
  glm::vec3 center;
  glm::vec3 up;
  glm::vec3 front;
  glm::vec3 right;
  float radius;
};

FitFrame makeFrame(const SkullFrame& skull) {
  FitFrame f;
  f.center = skull.center;
  f.up = glm::normalize(skull.up);
  // Tolerate a front that is not quite perpendicular to up.
  f.front = glm::normalize(skull.front - glm::dot(skull.front, f.up) * f.up);
  f.right = glm::cross(f.up, f.front); // +x for y up and z front: the right ear
  f.radius = skull.radius;
  return f;
}

glm::vec3 rotate(glm::vec3 v, glm::vec3 axis, float angle) {
  const float c = std::cos(angle);
  const float s = std::sin(angle);
  return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1.0f - c);
}

// Direction from the skull centre for patch parameter (u,v). The lateral angle alpha and the
// sagittal angle beta are the two coordinates of an azimuthal equidistant map around the crown
// (angle from the crown = |(alpha, beta)|), so no pole falls inside the patch even though it spans
// more than a hemisphere; the corners are pulled in (a squircle-like squash) so that they sit at
// the temples and behind the ears rather than on the cheeks and the neck. The whole cap is then
// tilted toward the back. u grows toward the right ear and v toward the nape, which makes
// dP/du x dP/dv point out of the head.
glm::vec3 fitDirection(const FitFrame& f, const ScalpFitOptions& o, glm::vec2 uv) {
  constexpr float kCornerSquash = 0.8f; // 0: square (corners at the full diagonal), 1: disc
  constexpr float kDegrees = std::numbers::pi_v<float> / 180.0f;
  const float a = 2.0f * uv.x - 1.0f;
  const float b = 2.0f * uv.y - 1.0f;
  const float alpha = a * std::sqrt(1.0f - 0.5f * kCornerSquash * b * b) * 0.5f * o.lateralDegrees * kDegrees;
  const float beta = b * std::sqrt(1.0f - 0.5f * kCornerSquash * a * a) * 0.5f * o.sagittalDegrees * kDegrees;
  const float theta = std::sqrt(alpha * alpha + beta * beta);
  glm::vec3 d = f.up;
  if (theta > 1e-7f) {
    const glm::vec3 tangent = (alpha / theta) * f.right - (beta / theta) * f.front;
    d = std::cos(theta) * f.up + std::sin(theta) * tangent;
  }
  // Positive rotation about right carries up toward front, so the back tilt is negative.
  return glm::normalize(rotate(d, f.right, -o.backTiltDegrees * kDegrees));
}

// Distance along `dir` from the skull centre to the outermost head surface: sphere tracing in
// from well outside, then bisection. From outside, a sculpted or bumpy head (an ear, a bun) gives
// its outer skin, which is where hair lies.
float surfaceDistance(const Head& head, const FitFrame& f, glm::vec3 dir) {
  const float far = 4.0f * f.radius;
  const float minStep = 1e-3f * f.radius;
  float outside = far;
  float t = far;
  bool crossed = false;
  for (int i = 0; i < 400 && t > 0.0f; ++i) {
    const float d = head.signedDistance(f.center + t * dir);
    if (d < 0.0f) {
      crossed = true;
      break;
    }
    outside = t;
    t -= std::max(d, minStep);
  }
  if (!crossed) {
    return f.radius; // the centre is not inside the head; a sphere is the best guess
  }
  float inside = std::max(t, 0.0f);
  for (int i = 0; i < 30; ++i) {
    const float mid = 0.5f * (inside + outside);
    (head.signedDistance(f.center + mid * dir) < 0.0f ? inside : outside) = mid;
  }
  return 0.5f * (inside + outside);
}

// Solves the symmetric positive definite system m x = rhs (n unknowns, 3 right-hand sides) by
// Cholesky, in double: the normal equations of the fit are small but squared in condition.
void solveNormalEquations(std::vector<double>& m, std::vector<glm::dvec3>& rhs, int n) {
  const auto at = [&](int r, int c) -> double& { return m[static_cast<std::size_t>(r * n + c)]; };
  for (int j = 0; j < n; ++j) {
    double diag = at(j, j);
    for (int k = 0; k < j; ++k) {
      diag -= at(j, k) * at(j, k);
    }
    at(j, j) = std::sqrt(std::max(diag, 1e-300));
    for (int i = j + 1; i < n; ++i) {
      double sum = at(i, j);
      for (int k = 0; k < j; ++k) {
        sum -= at(i, k) * at(j, k);
      }
      at(i, j) = sum / at(j, j);
    }
  }
  for (int i = 0; i < n; ++i) { // forward: L y = b
    glm::dvec3 sum = rhs[static_cast<std::size_t>(i)];
    for (int k = 0; k < i; ++k) {
      sum -= at(i, k) * rhs[static_cast<std::size_t>(k)];
    }
    rhs[static_cast<std::size_t>(i)] = sum / at(i, i);
  }
  for (int i = n - 1; i >= 0; --i) { // back: L^T x = y
    glm::dvec3 sum = rhs[static_cast<std::size_t>(i)];
    for (int k = i + 1; k < n; ++k) {
      sum -= at(k, i) * rhs[static_cast<std::size_t>(k)];
    }
    rhs[static_cast<std::size_t>(i)] = sum / at(i, i);
  }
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

ScalpPatch ScalpPatch::fit(const Head& head, const ScalpFitOptions& options) {
  // Least squares instead of interpolating 36 surface points: with only six points per direction
  // over more than 180 degrees, an interpolating spline cuts inside the skull between nodes and
  // along the border (where the phantom ends make it run along chords). Fitting a dense grid of
  // lifted surface points, then raising the targets wherever the patch still dips below the lift,
  // keeps it just outside the head everywhere.
  const FitFrame frame = makeFrame(head.skull());
  constexpr int kSamples = 31;
  constexpr int kUnknowns = kGrid * kGrid;
  constexpr int kRounds = 24;

  std::vector<glm::vec2> uvs;
  std::vector<glm::vec3> surface;  // head surface point under each sample
  std::vector<glm::vec3> outward;  // head gradient there
  std::vector<std::array<float, 36>> basis;
  for (int j = 0; j < kSamples; ++j) {
    for (int i = 0; i < kSamples; ++i) {
      const glm::vec2 uv(static_cast<float>(i) / static_cast<float>(kSamples - 1),
                         static_cast<float>(j) / static_cast<float>(kSamples - 1));
      const glm::vec3 dir = fitDirection(frame, options, uv);
      const glm::vec3 s = frame.center + surfaceDistance(head, frame, dir) * dir;
      glm::vec3 n = head.gradient(s);
      if (glm::dot(n, dir) < 0.2f) {
        n = dir; // a crease or a noisy sampled field: lift along the ray instead
      }
      const Weights1D wu = catmullRomWeights(uv.x);
      const Weights1D wv = catmullRomWeights(uv.y);
      std::array<float, 36> w{};
      for (int iv = 0; iv < kGrid; ++iv) {
        for (int iu = 0; iu < kGrid; ++iu) {
          w[static_cast<std::size_t>(iv * kGrid + iu)] =
              wv.value[static_cast<std::size_t>(iv)] * wu.value[static_cast<std::size_t>(iu)];
        }
      }
      uvs.push_back(uv);
      surface.push_back(s);
      outward.push_back(n);
      basis.push_back(w);
    }
  }
  std::vector<double> normalMatrix(static_cast<std::size_t>(kUnknowns * kUnknowns), 0.0);
  for (const auto& w : basis) {
    for (int r = 0; r < kUnknowns; ++r) {
      for (int c = 0; c < kUnknowns; ++c) {
        normalMatrix[static_cast<std::size_t>(r * kUnknowns + c)] +=
            static_cast<double>(w[static_cast<std::size_t>(r)]) * static_cast<double>(w[static_cast<std::size_t>(c)]);
      }
    }
  }

  std::vector<float> extraLift(uvs.size(), 0.0f);
  std::array<glm::vec3, 36> points{};
  for (int round = 0; round < kRounds; ++round) {
    std::vector<glm::dvec3> rhs(static_cast<std::size_t>(kUnknowns), glm::dvec3(0.0));
    for (std::size_t s = 0; s < uvs.size(); ++s) {
      const glm::dvec3 target(surface[s] + (options.lift + extraLift[s]) * outward[s]);
      for (int r = 0; r < kUnknowns; ++r) {
        rhs[static_cast<std::size_t>(r)] += static_cast<double>(basis[s][static_cast<std::size_t>(r)]) * target;
      }
    }
    std::vector<double> m = normalMatrix;
    solveNormalEquations(m, rhs, kUnknowns);
    for (int k = 0; k < kUnknowns; ++k) {
      points[static_cast<std::size_t>(k)] = glm::vec3(rhs[static_cast<std::size_t>(k)]);
    }
    // Raise the targets where the fitted patch sits lower than half the lift.
    bool low = false;
    for (std::size_t s = 0; s < uvs.size(); ++s) {
      const float d = head.signedDistance(evaluate(points, uvs[s]).position);
      if (d < 0.25f * options.lift) {
        extraLift[s] += 0.5f * options.lift - d;
        low = true;
      }
    }
    if (!low) {
      break;
    }
  }
  return ScalpPatch(points);
}

} // namespace hs::compute
