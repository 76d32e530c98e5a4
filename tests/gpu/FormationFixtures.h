// Small seeded hairstyles for formation tests: a hand-made scalp patch (a spherical cap) and wisps
// with varied control-point counts, closeness and fuzziness, so no capture code is involved.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "Buffer.h"
#include "Context.h"
#include "FormationPass.h"
#include "HairBuffers.h"
#include "CollisionReference.h"
#include "FormationReference.h"
#include "HairLayout.h"
#include "Head.h"
#include "HeadDistanceBuffers.h"
#include "HeadDistanceField.h"
#include "ScalpPatch.h"

namespace hs::test {

template <typename T>
void upload(engine::Context& context, engine::Buffer& buffer, const std::vector<T>& data) {
  engine::uploadBuffer(context, buffer, data.data(), data.size() * sizeof(T));
}

// The built-in head inside the cap patch (capPatch: its skull 1.2 cm inside it) and a wide margin,
// 2 cm, so that many points of hair on the cap start inside it.
struct HeadCase {
  explicit HeadCase(engine::Context& context) : field(head(), 64), sdf(context, field) {}
  static const compute::Head& head() {
    static const std::unique_ptr<compute::Head> h = compute::makeProceduralHead();
    return *h;
  }
  const compute::HeadDistanceField field;
  const compute::HeadDistanceBuffers sdf;
  const float margin = 0.02f;
};

// The reference chain the fused strand formation is held to, from the reference roots and frames:
// the strand points after imitator offsets and fuzziness, the render points they expand to, and the
// same with the head (the walk pushing control points out of it, then the render points' collision).
struct ReferenceChain {
  std::vector<glm::vec4> strandPoints, expanded; // without a head
  std::vector<glm::vec4> walked, renderPoints;   // with the head case
};
inline ReferenceChain referenceChain(const compute::HairLayout& layout, std::span<const gpu::StrandRootGpu> roots,
                                     std::span<const gpu::FrameGpu> frames, const HeadCase& head) {
  ReferenceChain c;
  c.strandPoints = compute::reference::imitatorOffsets(layout, roots, frames);
  compute::reference::fuzziness(layout, c.strandPoints);
  c.expanded = compute::reference::splineExpand(layout, c.strandPoints);
  c.walked = c.strandPoints;
  std::vector<float> noLengths;
  compute::reference::walkStrands(layout, c.walked, gpu::kLengthsFree, noLengths, &head.field, head.margin);
  c.renderPoints = compute::reference::splineExpand(layout, c.walked);
  compute::reference::headCollision(layout.strands, c.renderPoints, head.field, head.margin);
  return c;
}

// One formation kernel alone, submitted and waited for (its inputs uploaded by the test).
inline void runAlone(engine::Context& context, const compute::HairBuffers& buffers, compute::Pass pass) {
  const compute::FormationPass kernel(context, buffers, pass);
  context.submitAndWait([&](VkCommandBuffer cmd) { kernel.record(cmd); });
}

inline compute::ScalpPatch capPatch(float radius = 0.1f) {
  std::array<glm::vec3, 36> points{};
  for (int iv = 0; iv < 6; ++iv)
    for (int iu = 0; iu < 6; ++iu) {
      const float alpha = (static_cast<float>(iu) / 5.0f - 0.5f) * 2.6f; // left ear .. right ear
      const float beta = (static_cast<float>(iv) / 5.0f - 0.5f) * 2.6f;  // front .. back
      const glm::vec3 d = glm::normalize(glm::vec3(std::sin(alpha), std::cos(alpha) * std::cos(beta),
                                                   std::cos(alpha) * std::sin(beta)));
      points[static_cast<std::size_t>(iv * 6 + iu)] = radius * d;
    }
  return compute::ScalpPatch(points);
}

struct SeededRandom {
  std::uint32_t state;
  float next() {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 16777216.0f;
  }
};

struct TestHair {
  std::vector<compute::CapturedWisp> wisps;
  std::vector<compute::WispInput> inputs;
  compute::HairLayout layout;
};

// `strandCounts[i]` strands and `pointCounts[i]` control points for wisp i. Strands hang from the
// patch with a wave; closeness and fuzziness vary along each strand unless `plain` is set.
// `styleSeed` (when not 0) replaces `seed` in the wisps' style seeds only: the same hair with other
// fuzziness and width streams.
inline TestHair makeTestHair(const compute::ScalpPatch& patch, std::vector<std::uint32_t> strandCounts,
                             std::vector<std::uint32_t> pointCounts, std::uint32_t seed, bool plain = false,
                             std::uint32_t samplesPerSegment = 4, std::uint32_t styleSeed = 0) {
  TestHair hair;
  SeededRandom random{seed};
  hair.wisps.resize(strandCounts.size());
  for (std::size_t w = 0; w < strandCounts.size(); ++w) {
    compute::CapturedWisp& wisp = hair.wisps[w];
    wisp.rootUV = {0.15f + 0.7f * random.next(), 0.15f + 0.7f * random.next()};
    const glm::vec3 root = patch.position(wisp.rootUV);
    const glm::vec3 normal = patch.normal(wisp.rootUV);
    const glm::vec3 side = glm::normalize(glm::cross(normal, glm::vec3(0, 0, 1)) + glm::vec3(0.01f));
    glm::vec3 p = root;
    for (std::uint32_t j = 0; j < pointCounts[w]; ++j) {
      compute::CapturedPoint cp;
      if (j > 0) {
        const glm::vec3 dir = glm::normalize(0.6f * normal + glm::vec3(0, -1, 0) +
                                             0.5f * std::sin(static_cast<float>(j)) * side);
        p += 0.02f * dir;
      }
      cp.position = p;
      const float along = static_cast<float>(j) / static_cast<float>(pointCounts[w] - 1);
      cp.closeness = plain ? 0.001f : 0.0006f + 0.001f * random.next() + 0.0008f * along;
      cp.fuzziness = plain ? 0.0f : (j % 3 == 0 ? 0.0f : random.next());
      wisp.points.push_back(cp);
    }
  }
  for (std::size_t w = 0; w < strandCounts.size(); ++w) {
    compute::WispStyle style;
    style.strandCount = strandCounts[w];
    style.seed = (styleSeed != 0 ? styleSeed : seed) * 31u + static_cast<std::uint32_t>(w);
    hair.inputs.push_back({&hair.wisps[w], style});
  }
  compute::FormationSettings settings;
  settings.samplesPerSegment = samplesPerSegment;
  hair.layout = compute::buildHairLayout(hair.inputs, settings);
  return hair;
}

// |gpu - cpu| <= atol + rtol * |cpu| for every float; names the first element that differs.
inline ::testing::AssertionResult closeFloats(const float* gpu, const float* cpu, std::size_t count,
                                              std::size_t floatsPerElement, const char* elementName, float atol,
                                              float rtol) {
  for (std::size_t i = 0; i < count; ++i) {
    const float g = gpu[i];
    const float c = cpu[i];
    if (!(std::abs(g - c) <= atol + rtol * std::abs(c))) {
      std::ostringstream s;
      s << elementName << " " << i / floatsPerElement << ", component " << i % floatsPerElement << ": gpu " << g
        << ", cpu " << c << " (|diff| " << std::abs(g - c) << ")";
      return ::testing::AssertionFailure() << s.str();
    }
  }
  return ::testing::AssertionSuccess();
}

template <typename T>
::testing::AssertionResult closeElements(const std::vector<T>& gpu, const std::vector<T>& cpu, const char* name,
                                         float atol, float rtol = 1e-5f) {
  if (gpu.size() < cpu.size())
    return ::testing::AssertionFailure() << name << ": gpu has " << gpu.size() << ", cpu " << cpu.size();
  return closeFloats(reinterpret_cast<const float*>(gpu.data()), reinterpret_cast<const float*>(cpu.data()),
                     cpu.size() * sizeof(T) / sizeof(float), sizeof(T) / sizeof(float), name, atol, rtol);
}

// One formation kernel alone, then its output read back and compared with the reference's.
template <typename T>
::testing::AssertionResult kernelMatches(engine::Context& context, const compute::HairBuffers& buffers,
                                         compute::Pass pass, const engine::Buffer& output,
                                         const std::vector<T>& expected, const char* name, float atol) {
  runAlone(context, buffers, pass);
  return closeElements(engine::readBufferAs<T>(context, output), expected, name, atol);
}

} // namespace hs::test
