// The fit that drapes the scalp patch over a head's skull (§3.1): control points placed along
// directions from the skull centre and lifted above the surface, then solved by least squares so
// the surface passes through the sampled scalp.
#include "ScalpPatch.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "CatmullRomWeights.h"
#include "Head.h"

namespace hs::compute {
namespace {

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
      const patch::Weights1D wu = patch::catmullRomWeights(uv.x);
      const patch::Weights1D wv = patch::catmullRomWeights(uv.y);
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
      const float d = head.signedDistance(patch::evaluate(points, uvs[s]).position);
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
