// Every pass a frame can record, in one table: the name its timestamp, the bench's rows and the
// CLI tests use, the shader that runs it, and the bytes it must move (every element of every
// buffer it reads or writes, once: what `bench` compares with the copy floor). Frame::passes()
// lists them in the order Frame::record() records them, which is also what sizes a GpuTimer.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace hs::compute {

struct HairLayout;
struct PreparedScene;

enum class Pass : std::uint8_t {
  KeyFrames,       // skeletons and roots between the frame's two keys (the hybrid: and the masses' rest state)
  ForceField,      // the GSFS field at the frame's time: each stroke group's splatted field by its time factor
  Dynamics,        // every sub-step of the skeletons' masses, then their control points from masses and
                   // details, and the skeleton frames
  SpiralRoots,     // strand roots on the scalp patch
  SkeletonFrames,  // frames carried along the skeletons
  ImitatorOffsets, // imitator control points from the skeleton and their offsets
  Fuzziness,       // imitator points perturbed inside their spheres
  SplineExpand,    // render points
  HeadCollision,   // render points pushed out of the head
  StrandFormation, // spiral roots, imitator offsets, fuzziness, spline expansion and head collision in one pass
  LineStrips,      // the picture's line strips: each strand's render points that the view needs (app/render)
  Render,          // the picture (app/render)
};

struct PassInfo {
  Pass pass;
  std::string_view name;
  std::string_view shader;
};

inline constexpr std::array kPasses{
    PassInfo{Pass::KeyFrames, "key frames", "keyframe_interpolate.comp, keyframe_hybrid.comp"},
    PassInfo{Pass::ForceField, "force field", "force_field.comp"},
    PassInfo{Pass::Dynamics, "dynamics", "dynamics.comp"},
    PassInfo{Pass::SpiralRoots, "spiral roots", "spiral_roots.comp"},
    PassInfo{Pass::SkeletonFrames, "skeleton frames", "skeleton_frames.comp"},
    PassInfo{Pass::ImitatorOffsets, "imitator offsets", "imitator_offsets.comp"},
    PassInfo{Pass::Fuzziness, "fuzziness", "fuzziness.comp"},
    PassInfo{Pass::SplineExpand, "spline expand", "spline_expand.comp"},
    PassInfo{Pass::HeadCollision, "head collision", "head_collision.comp"},
    PassInfo{Pass::StrandFormation, "strand formation", "strand_formation.comp"},
    PassInfo{Pass::LineStrips, "line strips", "line_indices.comp"},
    PassInfo{Pass::Render, "render", "hair.vert, hair.frag, head.vert, head.frag"},
};

constexpr const PassInfo& passInfo(Pass pass) { return kPasses[static_cast<std::size_t>(pass)]; }
constexpr std::string_view passName(Pass pass) { return passInfo(pass).name; }

// The bytes `pass` must move over one batch of hair (`layout`; the force field's grid and strokes
// from `prepared`), `hybrid` when the key frames drive the hybrid's physics. 0 for the picture's
// passes (line strips, render), whose cost is not in their bytes.
std::uint64_t passBytes(Pass pass, const HairLayout& layout, const PreparedScene& prepared, bool hybrid = false);

} // namespace hs::compute
