// Global simulation force strokes (GSFS, §4.1.2, Fig. 7), the input-time half: the grid of force
// cells around the head, and a screen stroke lifted into 3D and cut at every cell wall it crosses,
// so each segment belongs to exactly one cell. ForceFieldPass splats the segments once into each
// stroke's field where it reaches (sparseForceField) and force_field.comp weighs those fields into
// one force per cell every frame, on the GPU.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "Scene.h"
#include "hair_shared.h"

namespace hs::compute {

class Head;

inline constexpr std::uint32_t kMinForceGridResolution = 1;
inline constexpr std::uint32_t kMaxForceGridResolution = 256;
// Cells around a crossed cell that also feel its force (PhysicsDesc::fieldFalloffCells).
inline constexpr std::uint32_t kMaxForceFalloffCells = 8;
// Pieces shorter than this fraction of the smallest cell side are numerical slivers (a stroke
// crossing two walls at almost the same point); they merge into the next segment, so no cell gets
// a whole force for a touch it barely felt and every midpoint lies well inside its cell.
inline constexpr float kMinForceSegmentCells = 1e-3f;

// Cubic cells, `resolution` of them along the longest side of the head mesh's bounds after padding
// them by 25% of their largest extent on every side; the grid is centred on the bounds. Throws
// std::invalid_argument for a resolution outside [1, 256] or a mesh with no extent.
gpu::GridGpu forceGrid(const Head& head, std::uint32_t resolution);

// One piece of a force stroke from a to b: what the GSFS kernel splats.
gpu::ForceSegmentGpu forceSegment(glm::vec3 a, glm::vec3 b, float strength, float startTime, float duration);

// Cuts a 3D polyline at every crossing with the grid's cell walls, keeping only what lies inside
// the grid box: one segment per cell crossing, from the point where the stroke enters the cell to
// where it leaves it (or starts/ends inside it), Fig. 7's "force vector between these points".
// Each segment lies in one cell (cells are convex); consecutive segments of a run inside the grid
// share endpoints bit for bit; on a straight stroke their lengths add up to the clipped length.
// Throws std::invalid_argument for a grid with no cells or non-finite points.
std::vector<gpu::ForceSegmentGpu> splitAtCellWalls(std::span<const glm::vec3> polyline,
                                                   const gpu::GridGpu& grid, float strength,
                                                   float startTime, float duration);

// The samples lifted onto the plane through the skull centre facing the stroke's camera, then
// split at the cell walls. Throws std::invalid_argument for fewer than 2 samples, a non-finite
// sample (naming its index), strength, start time or duration, or a skull centre behind the camera.
std::vector<gpu::ForceSegmentGpu> liftForceStroke(const ForceStrokeDesc& stroke, const Head& head,
                                                  const gpu::GridGpu& grid);

// Every stroke's segments, concatenated in stroke order (the field adds them up).
std::vector<gpu::ForceSegmentGpu> liftForceStrokes(std::span<const ForceStrokeDesc> strokes,
                                                   const Head& head, const gpu::GridGpu& grid);

} // namespace hs::compute
