// The 6x6 Catmull-Rom surface of the scalp patch as weights on its control points, shared by its
// evaluation (ScalpPatch.cpp) and its least-squares fit (ScalpPatchFit.cpp). Private to geometry/.
#pragma once

#include <algorithm>
#include <array>

#include <glm/glm.hpp>

#include "ScalpPatch.h"

namespace hs::compute::patch {

inline constexpr int kSegments = ScalpPatch::kGrid - 1;

// The curve through P[-1..6] at parameter x in [0,1], written as weights on the six real control
// points: the phantom ends are linear in the real ones, so folding them in keeps the surface a
// plain weighted sum (which the fit relies on).
struct Weights1D {
  std::array<float, ScalpPatch::kGrid> value{};
  std::array<float, ScalpPatch::kGrid> derivative{}; // d/dx, x being u or v
};

inline Weights1D catmullRomWeights(float x) {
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

inline Evaluation evaluate(const std::array<glm::vec3, 36>& points, glm::vec2 uv) {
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

} // namespace hs::compute::patch
