// Pushes every render point but each strand's root out of the head, to at least `margin` outside
// its sampled signed distance (head_collision.comp). Owns its pipeline and descriptor set (built with
// engine::ComputePipeline/DescriptorSet directly, since ComputePass is tied to FormationPush) and
// binds the strands, the render points (updated in place) and a HeadDistanceBuffers.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "ComputePass.h"

namespace hs::engine {
class Buffer;
class Context;
} // namespace hs::engine

namespace hs::compute {

struct HairBuffers;
struct HeadDistanceBuffers;

// How the render points are kept out of the head (head_collision.comp, strand_formation.comp).
enum class CollisionMethod : std::uint32_t {
  Sample = 0, // every point takes its own sample (the default: the bound saves nothing measurable, docs/performance.md)
  Bound = 1,  // a point the slope bound clears from the span's ends takes none
  // No render point takes a sample: only the control points are pushed out, by the walk along each
  // strand (strand_lengths.glsl), and the spline between them is left as it bows. A study of what
  // the render points' own collision buys (the bench's closest render point shows it).
  Control = 2,
};

class HeadCollisionPass {
public:
  // The method every pass records from then on (a bench variant; the results are the same).
  static void setMethod(CollisionMethod method);
  static CollisionMethod method();

  // `strands`: StrandGpu[strandCount]; `renderPoints`: vec4[] addressed by the strands'
  // firstRenderPoint/renderPointCount. `margin` (scene units, finite, >= 0) or std::invalid_argument.
  // The buffers must outlive the pass.
  HeadCollisionPass(const engine::Context& context, const engine::Buffer& strands, const engine::Buffer& renderPoints,
                    std::uint32_t strandCount, const HeadDistanceBuffers& head, float margin);
  // The formation's strands and render points.
  HeadCollisionPass(const engine::Context& context, const HairBuffers& hair, const HeadDistanceBuffers& head,
                    float margin);

  float margin() const { return mMargin; }

  // Records the dispatch only: no barriers, no submit. Reads and writes the render points.
  void record(VkCommandBuffer cmd) const;

private:
  ComputePass mPass;
  std::uint32_t mCount;
  float mMargin = 0.0f;
};

} // namespace hs::compute
