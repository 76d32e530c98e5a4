// A scene: the head, the sketched wisps (as raw strokes or as captured control points), style
// mapping and how to render. Read from and written to JSON (docs/scene-format.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "Camera.h"
#include "ScalpFit.h"
#include "Stroke.h"
#include "StyleMapping.h"

namespace hs::compute {

inline constexpr int kSceneVersion = 1;
inline constexpr std::uint32_t kMaxStrandsPerWisp = 20000;
// Over all wisps of a scene; keeps a typo in a scene file from asking the GPU for gigabytes.
inline constexpr std::uint64_t kMaxSceneStrands = 4000000;
inline constexpr const char* kSceneFormatName = "hairsketch-scene";

// A scene that cannot be read; the message names the file, the field path and what was expected:
// "scene.json: wisps[3].stroke.samples[12].pressure: expected a number in [0,1], got NaN".
class SceneError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct HeadDesc {
  enum class Kind { Builtin, Obj, Ply };
  Kind kind = Kind::Builtin;
  std::filesystem::path path; // OBJ or PLY file, relative paths resolved against the scene's folder
  float scale = 1.0f;
  glm::vec3 up{0.0f, 1.0f, 0.0f}; // the file's up axis (+-x, +-y or +-z), turned to +y on loading
  std::optional<glm::vec3> front; // the file's front axis, turned to +z; none: defaultFront(up)
  ScalpFitOptions scalp;
};

struct WispDesc {
  // Exactly one of the two is given: a raw stroke (replayed through StrokeCapture) or captured
  // control points (points[0] is the root; rootUV is derived from it when absent).
  std::optional<Stroke> stroke;
  std::vector<CapturedPoint> controlPoints;
  std::optional<glm::vec2> rootUV;
  // An imported wisp (with controlPoints): its other strands as given, root first, scene units. When
  // present (even empty) every strand of the wisp keeps its exact points at rest and follows the
  // skeleton; strandCount is 1 + imitators->size() (docs/import.md).
  std::optional<std::vector<std::vector<glm::vec3>>> imitators;

  std::uint32_t strandCount = 100;  // n_i, skeleton included
  float thicknessRoot = 0.0012f;    // strand width at the root, scene units
  float thicknessTip = 0.0004f;     // ... at the tip
  float thicknessJitter = 0.25f;    // per-strand relative variation of width
  std::uint32_t seed = 1;
  // This wisp's pressure -> closeness and tilt -> fuzziness curves, in place of the scene's style.
  std::optional<StyleMapping> style;
};

struct RenderDesc {
  Camera camera;
  glm::vec3 rootColor{0.16f, 0.09f, 0.05f};
  glm::vec3 tipColor{0.38f, 0.24f, 0.13f};
  glm::vec3 skinColor{0.86f, 0.68f, 0.56f};
  glm::vec3 background{0.80f, 0.83f, 0.88f};
  std::uint32_t samplesPerSegment = 4; // render points per control-point segment
};

// Physically based animation settings (§4.1). Units: scene units and seconds.
struct PhysicsDesc {
  bool enabled = false;
  glm::vec3 gravity{0.0f, -9.81f, 0.0f};
  float frameRate = 60.0f;           // frames per second of `play`; one frame = subSteps steps
  std::uint32_t subSteps = 4;
  std::uint32_t lengthIterations = 4; // length-constraint sweeps per step
  float damping = 0.02f;             // fraction of velocity lost per step, [0,1]
  float rootStiffness = 0.9f;        // how firmly the first segment keeps its sketched direction, [0,1]
  float bendStiffness = 0.5f;        // how firmly each segment keeps its sketched direction, [0.5,1]
  float shapeStiffness = 0.02f;      // pull of every mass back to its sketched place, [0,1]
  float collisionMargin = 0.003f;    // nothing ends closer than this to the head
  float friction = 0.3f;             // fraction of tangential motion removed on contact, [0,1]
  std::uint32_t fieldResolution = 24; // GSFS grid cells along the longest side, [1, 256]
  std::uint32_t fieldFalloffCells = 0; // cells around a crossed cell that also feel it, [0, 8]
  std::uint32_t distanceResolution = 64; // head distance grid cells along the longest side, [8, 256]
  bool fullStrands = false;          // simulate every strand, not only the skeletons
};

// A global simulation force stroke (GSFS, §4.1.2, Fig. 7): drawn on the screen in physics mode, it
// becomes a force field along its path.
struct ForceStrokeDesc {
  // Where the stroke acts in depth: on the plane through the head's centre facing its camera (the
  // paper's reading), or all the way through the grid under the stroke as seen from its camera
  // (every hair the stroke was drawn over, in front of the head or behind it).
  enum class Depth { Plane, Through };

  Stroke stroke;              // screen samples and the camera they were drawn with
  float strength = 40.0f;     // acceleration in scene units / s^2
  float startTime = 0.0f;     // seconds on the timeline
  float duration = 1.0f;      // a gust fades out linearly over this time; <= 0: a steady wind
  Depth depth = Depth::Plane;
};

// Key-frame animation (§4.2). Key 0 is the scene's `wisps`; every later key is either a whole new
// hairstyle (`wisps`) or the previous key with some wisps re-sketched, removed or added, applied in
// that order (indices refer to the previous key's wisps).
struct WispEdit {
  std::uint32_t wisp = 0; // index into the previous key's wisps
  WispDesc with;
};

inline constexpr std::uint32_t kMaxInbetweens = 10000;     // n_ib of one transition
inline constexpr std::uint64_t kMaxTimelineFrames = 1000000; // over all transitions

struct KeyFrameDesc {
  std::uint32_t inbetweens = 24; // n_ib: frames between the previous key and this one, [1, kMaxInbetweens]
  std::optional<std::vector<WispDesc>> wisps; // the whole hairstyle of this key, or:
  std::vector<WispEdit> replace;              // re-sketched wisps of the previous key
  std::vector<std::uint32_t> remove;          // wisps of the previous key that shrink away
  std::vector<WispDesc> add;                  // new wisps, growing out of their roots
};

struct KeyFrameTimelineDesc {
  std::vector<KeyFrameDesc> keys; // keys 1, 2, ...; empty: no key-frame animation
  float dragNoise = 0.004f;       // drag-noise amplitude at the tip, scene units (0: none)
  std::uint32_t seed = 1;         // drag-noise stream; the same seed replays the same motion
  // Wisps of consecutive keys whose roots are further apart than this in patch (u,v) are not
  // matched: one shrinks into its root, the other grows out of its own.
  float matchDistance = 0.15f;
  // 0: pure key frames. Above 0, the hybrid: the skeletons are simulated (gravity, GSFS strokes,
  // head collision) and pulled toward the key-frame path, less firmly the closer this is to 1.
  float physicsWeight = 0.0f;

  bool enabled() const { return !keys.empty(); }
};

struct Scene {
  int version = kSceneVersion;
  HeadDesc head;
  StyleMapping style;
  CaptureOptions capture;
  float fuzzinessRadius = 0.01f; // sphere radius at fuzziness 1, scene units
  float spiralStepDegrees = 30.0f;
  std::vector<WispDesc> wisps;
  RenderDesc render;
  PhysicsDesc physics;
  std::vector<ForceStrokeDesc> forceStrokes;
  KeyFrameTimelineDesc keyFrames;
};

// The wisps of every key: [0] is scene.wisps, [k] key k with its edits applied. Throws SceneError
// naming `sourceName` and the key for a key with no wisps or an edit of a wisp the previous key
// does not have.
std::vector<std::vector<WispDesc>> resolveKeyFrames(const Scene& scene, const std::string& sourceName);
// The timeline frame each key lands on: [0] = 0, [k] = [k-1] + keys[k-1].inbetweens + 1.
std::vector<std::uint64_t> keyFrameStarts(const KeyFrameTimelineDesc& timeline);

} // namespace hs::compute
