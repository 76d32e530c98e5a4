// The accepted range of every numeric scene parameter that has one, as one table of plain data.
// The scene reader (compute/io) refuses a file outside it, naming the field; the physics model
// (compute/prepare) refuses a PhysicsDesc built in C++ outside it; the window's sliders stay
// inside it. Where the solver is only stable in a narrower range than the file format could hold,
// the table has the narrower one, so a scene that loads also plays.
//
// Not listed: fields that take any finite number (positions, camera vectors, curve inputs, a force
// stroke's strength and duration), and bounds that depend on another field (a camera's far > near,
// a curve's inputMax > inputMin), which the reader checks itself.
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

namespace hs::compute {

struct ParameterRange {
  enum class Kind { Number, Integer };
  static constexpr double kUnbounded = std::numeric_limits<double>::infinity();

  // The field as written in a scene file, "[]" standing for any index ("wisps[].strands"). An
  // entry under render.camera holds for every camera (a stroke's too), one under style for a
  // wisp's own style as well, one under wisps[] for the wisps of every key frame, one under
  // wisps[].stroke.samples[] for a force stroke's samples too.
  std::string_view field;
  double lo = -kUnbounded;
  double hi = kUnbounded;
  bool loOpen = false;
  bool hiOpen = false;
  Kind kind = Kind::Number;
  int components = 1; // an [x,y,z] field has 3, each of them in the range

  // The key inside its object: "strands" for "wisps[].strands".
  constexpr std::string_view key() const { return field.substr(field.rfind('.') + 1); }
  constexpr bool hasLo() const { return lo > -kUnbounded; }
  constexpr bool hasHi() const { return hi < kUnbounded; }

  // Finite and inside; integers are compared exactly (every bound is below 2^53).
  constexpr bool contains(double v) const {
    if (!(v > -kUnbounded && v < kUnbounded)) return false; // NaN and infinities
    return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
  }
  // For a field held as a float: against the bounds as floats, so a value the reader accepted
  // and rounded to float (0.999 is 0.99900001f) is still inside.
  constexpr bool containsFloat(float v) const {
    if (!(v > -std::numeric_limits<float>::infinity() && v < std::numeric_limits<float>::infinity()))
      return false;
    const float l = static_cast<float>(lo);
    const float h = static_cast<float>(hi);
    return (loOpen ? v > l : v >= l) && (hiOpen ? v < h : v <= h);
  }

  // What the messages say is expected: "a number in [0.5,1]", "an integer in [1,64]",
  // "a finite number > 0".
  std::string text() const {
    if (kind == Kind::Integer) return "an integer in [" + formatBound(lo) + "," + formatBound(hi) + "]";
    if (hasLo() && hasHi())
      return std::string("a number in ") + (loOpen ? "(" : "[") + formatBound(lo) + "," + formatBound(hi) +
             (hiOpen ? ")" : "]");
    if (hasLo()) return "a finite number " + std::string(loOpen ? "> " : ">= ") + formatBound(lo);
    if (hasHi()) return "a finite number " + std::string(hiOpen ? "< " : "<= ") + formatBound(hi);
    return "a finite number";
  }

  // Whole bounds as integers (100000, not 1e+05), others as the shortest exact decimal.
  static std::string formatBound(double v) {
    char buf[64];
    const bool whole = v > -1e15 && v < 1e15 && v == static_cast<double>(static_cast<std::int64_t>(v));
    const auto r = whole ? std::to_chars(buf, buf + sizeof buf, static_cast<std::int64_t>(v))
                         : std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
  }
};

namespace parameter_ranges {
using Kind = ParameterRange::Kind;
} // namespace parameter_ranges

// Integer bounds that are limits elsewhere (64 control points, 16 samples per segment, 20000
// strands per wisp, 10000 in-betweens) are checked against those constants where both are seen
// (compute/io/SceneReader.cpp); seeds are 32-bit.
// clang-format off
inline constexpr auto kParameterRanges = [] {
  using namespace parameter_ranges;
  return std::to_array<ParameterRange>({
    {.field = "head.scale", .lo = 0, .loOpen = true},
    {.field = "head.scalp.lateralDegrees", .lo = 0, .hi = 360, .loOpen = true},
    {.field = "head.scalp.sagittalDegrees", .lo = 0, .hi = 360, .loOpen = true},
    {.field = "head.scalp.backTiltDegrees", .lo = -90, .hi = 90},
    {.field = "head.scalp.lift", .lo = 0, .hi = 1},

    // Closeness is a spiral coefficient (patch uv per radian), fuzziness a fraction.
    {.field = "style.pressureToCloseness.outputMin", .lo = 0},
    {.field = "style.pressureToCloseness.outputMax", .lo = 0},
    {.field = "style.pressureToCloseness.gamma", .lo = 0, .loOpen = true},
    {.field = "style.tiltToFuzziness.outputMin", .lo = 0, .hi = 1},
    {.field = "style.tiltToFuzziness.outputMax", .lo = 0, .hi = 1},
    {.field = "style.tiltToFuzziness.gamma", .lo = 0, .loOpen = true},

    {.field = "capture.pointSpacingPixels", .lo = 0.5, .hi = 1000},
    {.field = "capture.surfaceMargin", .lo = 0, .hi = 1},
    {.field = "capture.maxControlPoints", .lo = 2, .hi = 64, .kind = Kind::Integer},
    {.field = "capture.loops.minConvexity", .lo = 0, .hi = 1},
    {.field = "capture.loops.minPoints", .lo = 3, .hi = 10000, .kind = Kind::Integer},
    {.field = "capture.helixPitchFactor", .lo = 0, .hi = 10, .loOpen = true},

    {.field = "fuzzinessRadius", .lo = 0},
    {.field = "spiralStepDegrees", .lo = 0, .hi = 360, .loOpen = true, .hiOpen = true},

    {.field = "render.camera.fovYDegrees", .lo = 1, .hi = 179, .loOpen = true, .hiOpen = true},
    {.field = "render.camera.width", .lo = 16, .hi = 16384, .kind = Kind::Integer},
    {.field = "render.camera.height", .lo = 16, .hi = 16384, .kind = Kind::Integer},
    {.field = "render.camera.near", .lo = 0, .loOpen = true},
    {.field = "render.rootColor", .lo = 0, .hi = 1, .components = 3},
    {.field = "render.tipColor", .lo = 0, .hi = 1, .components = 3},
    {.field = "render.skinColor", .lo = 0, .hi = 1, .components = 3},
    {.field = "render.background", .lo = 0, .hi = 1, .components = 3},
    {.field = "render.samplesPerSegment", .lo = 1, .hi = 16, .kind = Kind::Integer},

    {.field = "wisps[].strands", .lo = 1, .hi = 20000, .kind = Kind::Integer},
    {.field = "wisps[].thicknessRoot", .lo = 0, .loOpen = true},
    {.field = "wisps[].thicknessTip", .lo = 0, .loOpen = true},
    {.field = "wisps[].thicknessJitter", .lo = 0, .hi = 1, .hiOpen = true},
    {.field = "wisps[].seed", .lo = 0, .hi = 4294967295.0, .kind = Kind::Integer},
    {.field = "wisps[].rootUV", .lo = 0, .hi = 1, .components = 2},
    {.field = "wisps[].stroke.samples[].pressure", .lo = 0, .hi = 1},
    {.field = "wisps[].stroke.samples[].tiltX", .lo = -90, .hi = 90},
    {.field = "wisps[].stroke.samples[].tiltY", .lo = -90, .hi = 90},
    {.field = "wisps[].stroke.samples[].t", .lo = 0},
    {.field = "wisps[].controlPoints[].closeness", .lo = 0},
    {.field = "wisps[].controlPoints[].fuzziness", .lo = 0, .hi = 1},

    // The solver's ranges (compute/prepare/PhysicsModel.cpp), narrower than the format's:
    {.field = "physics.gravity", .lo = -1e5, .hi = 1e5, .components = 3},
    // A frame is 1 / frameRate seconds; below one frame a second the step outruns the constraints.
    {.field = "physics.frameRate", .lo = 1, .hi = 1000},
    {.field = "physics.subSteps", .lo = 1, .hi = 64, .kind = Kind::Integer},
    {.field = "physics.lengthIterations", .lo = 1, .hi = 64, .kind = Kind::Integer},
    // Losing all velocity every step freezes the hair in mid-air.
    {.field = "physics.damping", .lo = 0, .hi = 0.999},
    {.field = "physics.rootStiffness", .lo = 0, .hi = 1},
    // Below about 0.5 the pulls of a long chain of masses on each other resonate and the strand
    // runs away (seen on the demo's 30-mass wisps at 0.4).
    {.field = "physics.bendStiffness", .lo = 0.5, .hi = 1},
    {.field = "physics.shapeStiffness", .lo = 0, .hi = 1},
    // Scene units; a margin of a whole head's size pushes every mass off into space.
    {.field = "physics.collisionMargin", .lo = 0, .hi = 1},
    {.field = "physics.friction", .lo = 0, .hi = 1},
    {.field = "physics.fieldResolution", .lo = 1, .hi = 256, .kind = Kind::Integer},
    {.field = "physics.fieldFalloffCells", .lo = 0, .hi = 8, .kind = Kind::Integer},
    {.field = "physics.distanceResolution", .lo = 8, .hi = 256, .kind = Kind::Integer},

    {.field = "forceStrokes[].startTime", .lo = 0},

    {.field = "keyFrames.dragNoise", .lo = 0},
    {.field = "keyFrames.seed", .lo = 0, .hi = 4294967295.0, .kind = Kind::Integer},
    {.field = "keyFrames.matchDistance", .lo = 0, .hi = 2, .loOpen = true},
    {.field = "keyFrames.physicsWeight", .lo = 0, .hi = 1},
    {.field = "keyFrames.keys[].inbetweens", .lo = 1, .hi = 10000, .kind = Kind::Integer},
  });
}();
// clang-format on

// The entry of `field`, at compile time: a name not in the table does not compile.
consteval ParameterRange parameterRange(std::string_view field) {
  for (const ParameterRange& r : kParameterRanges)
    if (r.field == field) return r;
  throw "parameterRange: no such field in kParameterRanges";
}

namespace parameter_ranges {
consteval bool wellFormed() {
  for (std::size_t i = 0; i < kParameterRanges.size(); ++i) {
    const ParameterRange& r = kParameterRanges[i];
    if (!(r.lo <= r.hi) || r.components < 1) return false;
    // Integer ranges are closed and whole at both ends: the reader compares them as integers.
    if (r.kind == Kind::Integer &&
        (!r.hasLo() || !r.hasHi() || r.loOpen || r.hiOpen || r.lo < 0 ||
         r.lo != static_cast<double>(static_cast<std::uint64_t>(r.lo)) ||
         r.hi != static_cast<double>(static_cast<std::uint64_t>(r.hi))))
      return false;
    for (std::size_t j = 0; j < i; ++j)
      if (kParameterRanges[j].field == r.field) return false;
  }
  return true;
}
static_assert(wellFormed(), "kParameterRanges: a duplicate field, an empty range or a non-integer integer bound");
} // namespace parameter_ranges

} // namespace hs::compute
