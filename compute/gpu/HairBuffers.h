// The device buffers of one hairstyle: inputs uploaded once from a HairLayout and the scalp patch,
// and the working buffers the formation passes write (roots, frames, strand points, render points).
// Render points stay on the device: the renderer draws straight from them.
#pragma once

#include <cstdint>

#include "Buffer.h"
#include "HairLayout.h"
#include "StrandLevels.h"

namespace hs::engine {
class Context;
}

namespace hs::compute {

class ScalpPatch;

// Room for a hairstyle whose skeletons change length while its wisp and strand counts stay (the
// wisp growing under the pen): the point buffers hold at least these many elements. Zero keeps the
// layout's own size.
struct HairCapacity {
  std::uint32_t controlPoints = 0;
  std::uint32_t strandPoints = 0;
  std::uint32_t renderPoints = 0;
};

struct HairBuffers {
  HairBuffers(const engine::Context& context, const HairLayout& layout, const ScalpPatch& patch,
              const HairCapacity& capacity = {});

  std::uint32_t wispCount = 0;
  std::uint32_t strandCount = 0;
  std::uint32_t renderPointCount = 0; // the room in renderPoints
  bool explicitStrands = false;       // some strand is explicit (imported)

  engine::Buffer patch;         // uniform ScalpPatchGpu
  engine::Buffer wisps;         // WispGpu[]
  engine::Buffer controlPoints; // ControlPointGpu[] (skeleton control points)
  engine::Buffer strands;       // StrandGpu[]
  engine::Buffer roots;         // StrandRootGpu[], written by SpiralRootsPass
  engine::Buffer frames;        // FrameGpu[] per skeleton control point, written by SkeletonFramesPass
  engine::Buffer strandPoints;  // vec4[] per strand control point, ImitatorOffsetsPass + FuzzinessPass
  engine::Buffer strandRestLengths; // float[] per strand control point: the segment ending there, at rest
  engine::Buffer renderPoints;  // vec4[] per render point and one spare, SplineExpandPass
  StrandLevels levels;             // the strands' level-of-detail order, for drawing and forming fewer
  engine::Buffer strandLevelOrder; // uint[]: levels.order
  engine::Buffer explicitOffsets; // vec4[] per strand control point of explicit strands (one element when none)

  // Bytes of device memory held.
  std::uint64_t deviceBytes() const;
  // The render points read back (tests and export only), without the spare.
  std::vector<glm::vec4> readRenderPoints(const engine::Context& context) const;
};

} // namespace hs::compute
