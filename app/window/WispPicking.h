// Which wisp a click in the window means: the one whose skeleton passes closest to the pixel on
// screen, within a few pixels, counting only the parts of skeletons the head does not hide.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "Camera.h"
#include "Head.h"

namespace hs::app {

// `skeletons[i]` is wisp i's skeleton points, root first. Returns the index of the wisp with a
// visible skeleton segment within `maxPixels` of `pixel` (the closest one), or nothing.
std::optional<std::size_t> pickWisp(std::span<const std::vector<glm::vec3>> skeletons, const compute::Camera& camera,
                                    const compute::Head& head, glm::vec2 pixel, float maxPixels = 10.0f);

} // namespace hs::app
