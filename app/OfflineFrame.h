// One headless frame of a prepared scene: every formation pass and the render, recorded into one
// command buffer in order with the barriers between them and a GPU timestamp after each pass, then
// submitted once. Pictures and strands are read back only after the frame has finished.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "CyHairFile.h"
#include "GpuTimer.h"
#include "HairRenderer.h"
#include "PreparedScene.h"
#include "WispFormation.h"

namespace hs::app {

class OfflineFrame {
public:
  // Without a size, no renderer is created (export needs only the strands).
  OfflineFrame(const engine::Context& context, const compute::PreparedScene& scene,
               std::optional<glm::uvec2> pictureSize);

  // Forms the hair and, if there is a renderer, draws it. Returns the GPU time of each pass.
  std::vector<engine::PassTime> run(const compute::Camera& camera, const RenderStyle& style);

  std::vector<std::uint8_t> readPixels() const;
  compute::StrandSet readStrands() const;
  const compute::WispFormation& formation() const { return mFormation; }
  const HairRenderer* renderer() const { return mRenderer ? &*mRenderer : nullptr; }

private:
  const engine::Context& mContext;
  const compute::PreparedScene& mScene;
  compute::WispFormation mFormation;
  std::optional<HairRenderer> mRenderer;
  engine::GpuTimer mTimer;
};

} // namespace hs::app
