// The fuzz targets of FuzzTargets.h. Each calls the entry function the program itself reads that
// kind of file with, on the input's bytes instead of a file, catches only the error type the
// reader documents, and checks what an accepted input gave against the reader's promises.
#include "FuzzTargets.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "CyHairFile.h"
#include "Head.h"
#include "HeadFile.h"
#include "HidDescriptor.h"
#include "HidTestDescriptors.h"
#include "InputScript.h"
#include "ParameterRanges.h"
#include "PenReport.h"
#include "PreparedScene.h"
#include "ReportRecording.h"
#include "Scene.h"
#include "SceneFile.h"
#include "UscHairFile.h"

namespace hs::fuzz {
namespace {

using Bytes = std::span<const std::uint8_t>;
namespace tablet = app::input;

Outcome refused(const std::exception& e) { return {false, e.what()}; }

void check(bool ok, std::string_view broken) {
  if (!ok) throw InvariantError(std::string(broken));
}

bool finite(glm::vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// ---- scenes -----------------------------------------------------------------------------------

std::uint64_t strandsOf(const std::vector<compute::WispDesc>& wisps) {
  std::uint64_t n = 0;
  for (const auto& w : wisps) n += w.strandCount;
  return n;
}

std::size_t pointsOf(const std::vector<compute::WispDesc>& wisps) {
  std::size_t n = 0;
  for (const auto& w : wisps) {
    n += w.controlPoints.size() + (w.stroke ? w.stroke->samples.size() : 0);
    if (w.imitators)
      for (const auto& strand : *w.imitators) n += strand.size();
  }
  return n;
}

// The scene in `input`, saved and read back, with its key frames resolved; nothing when the reader
// refuses it (`refusal` says why).
std::optional<compute::Scene> readScene(Bytes input, Outcome& refusal) {
  const std::string text(input.begin(), input.end());
  compute::Scene scene;
  try {
    scene = compute::parseScene(text, "fuzz.json"); // resolves the key frames too
  } catch (const compute::SceneError& e) {
    refusal = refused(e);
    return std::nullopt;
  }
  // A scene that loads also saves (SceneFile.h), and what it saves loads back to itself.
  try {
    const std::string saved = compute::sceneToJson(scene);
    check(compute::sceneToJson(compute::parseScene(saved, "saved.json")) == saved,
          "a loaded scene, saved and loaded again, saves differently");
  } catch (const compute::SceneError& e) {
    throw InvariantError(std::string("a scene that loads does not save and load again: ") + e.what());
  }
  const auto keys = compute::resolveKeyFrames(scene, "fuzz.json");
  const std::size_t keyCount = scene.keyFrames.enabled() ? scene.keyFrames.keys.size() + 1 : 1;
  check(keys.size() == keyCount, "resolveKeyFrames gave " + std::to_string(keys.size()) + " keys for " +
                                     std::to_string(scene.keyFrames.keys.size()) + " key frames");
  return scene;
}

Outcome scene(Bytes input) {
  Outcome refusal;
  return readScene(input, refusal) ? Outcome{true, {}} : refusal;
}

// The built-in head, made once (its distance grid takes most of a second): every prepared scene
// gets a copy of its mesh and frame and asks it for distances.
class SharedBuiltinHead final : public compute::Head {
public:
  SharedBuiltinHead() {
    static const std::unique_ptr<compute::Head> builtin = compute::makeProceduralHead();
    mHead = builtin.get();
    mMesh = mHead->mesh();
    mSkull = mHead->skull();
    mDescription = mHead->description();
  }
  float signedDistance(glm::vec3 p) const override { return mHead->signedDistance(p); }
  glm::vec3 gradient(glm::vec3 p) const override { return mHead->gradient(p); }

private:
  const compute::Head* mHead = nullptr;
};

// Preparing replays every stroke, builds every layout and samples the head's distance: cheap for
// the small scenes a fuzzer makes, not for one that asks for millions of strands or the finest
// grids, so those are only read.
constexpr std::uint64_t kMaxPreparedStrands = 20000;
constexpr std::size_t kMaxPreparedPoints = 4000;
constexpr std::uint32_t kMaxPreparedGrid = 64;

Outcome scenePrepared(Bytes input) {
  Outcome refusal;
  const std::optional<compute::Scene> scene = readScene(input, refusal);
  if (!scene) return refusal;
  std::uint64_t strands = 0;
  std::size_t points = 0;
  for (const auto& wisps : compute::resolveKeyFrames(*scene, "fuzz.json")) {
    strands += strandsOf(wisps);
    points += pointsOf(wisps);
  }
  for (const auto& f : scene->forceStrokes) points += f.stroke.samples.size();
  // A head file would be read from wherever the scene points; only the built-in head is prepared.
  if (scene->head.kind != compute::HeadDesc::Kind::Builtin || strands > kMaxPreparedStrands ||
      points > kMaxPreparedPoints || scene->physics.distanceResolution > kMaxPreparedGrid ||
      scene->physics.fieldResolution > kMaxPreparedGrid)
    return {true, {}};
  try {
    const compute::PreparedScene prepared =
        compute::prepareScene(*scene, "fuzz.json", std::make_unique<SharedBuiltinHead>());
    const auto& layout = prepared.layout;
    check(layout.wispCount() == prepared.wisps.size(), "a layout wisp per captured wisp");
    check(prepared.keyFrames.has_value() == scene->keyFrames.enabled(), "a key-frame timeline exactly when there are keys");
    for (const auto& w : prepared.wisps)
      for (const auto& p : w.points) check(finite(p.position), "a captured control point that is not finite");
  } catch (const compute::SceneError& e) {
    return refused(e); // a stroke off the scalp, a key edit of a missing wisp, ...
  }
  return {true, {}};
}

// ---- grooms -----------------------------------------------------------------------------------

void checkStrands(const compute::StrandSet& s, bool thicknessPerPoint) {
  std::uint64_t total = 0;
  for (const std::uint32_t n : s.pointCounts) total += n;
  check(total == s.points.size(), "point counts add up to " + std::to_string(total) + ", " +
                                      std::to_string(s.points.size()) + " points read");
  check(thicknessPerPoint ? s.thickness.size() == s.points.size() : s.thickness.empty(), "one thickness per point");
  check(std::all_of(s.points.begin(), s.points.end(), finite), "a point that is not finite");
}

Outcome cyHair(Bytes input) {
  std::vector<std::byte> bytes(input.size());
  if (!input.empty()) std::memcpy(bytes.data(), input.data(), input.size());
  try {
    checkStrands(compute::parseCyHair(std::move(bytes), "fuzz.hair"), true);
  } catch (const compute::HairFileError& e) {
    return refused(e);
  }
  return {true, {}};
}

Outcome uscHair(Bytes input) {
  try {
    checkStrands(compute::parseUscHair(std::vector<char>(input.begin(), input.end()), "fuzz.data"), false);
  } catch (const compute::HairFileError& e) {
    return refused(e);
  }
  return {true, {}};
}

// ---- heads ------------------------------------------------------------------------------------

Outcome objMesh(Bytes input) {
  std::istringstream in(std::string(input.begin(), input.end()));
  compute::ObjMesh m;
  try {
    m = compute::parseObjMesh(in, "fuzz.obj");
  } catch (const compute::HeadError& e) {
    return refused(e);
  }
  check(!m.cornerPositions.empty() && m.cornerPositions.size() % 3 == 0, "whole triangles, at least one");
  check(m.cornerNormals.size() == m.cornerPositions.size(), "a normal index per corner");
  for (const std::uint32_t i : m.cornerPositions) check(i < m.positions.size(), "a corner past the positions");
  for (const std::int64_t n : m.cornerNormals)
    check(n >= -1 && n < static_cast<std::int64_t>(m.normals.size()), "a corner's normal past the normals");
  check(std::all_of(m.positions.begin(), m.positions.end(), finite), "a position that is not finite");
  return {true, {}};
}

Outcome plyMesh(Bytes input) {
  compute::MeshData m;
  try {
    m = compute::parsePlyMesh(std::vector<char>(input.begin(), input.end()), "fuzz.ply");
  } catch (const compute::HeadError& e) {
    return refused(e);
  }
  check(!m.triangles.empty() && m.triangles.size() % 3 == 0, "whole triangles, at least one");
  for (const std::uint32_t i : m.triangles) check(i < m.positions.size(), "a corner past the vertices");
  check(std::all_of(m.positions.begin(), m.positions.end(), finite), "a vertex that is not finite");
  return {true, {}};
}

// ---- tablets ----------------------------------------------------------------------------------

void checkSample(const tablet::PenSample& s) {
  const auto within = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  check(within(s.x, 0, 1) && within(s.y, 0, 1), "a pen position outside 0..1");
  check(within(s.pressure, 0, 1), "a pressure outside 0..1");
  check(within(s.tiltX, -90, 90) && within(s.tiltY, -90, 90), "a tilt outside -90..90 degrees");
  check(s.inRange || (!s.tip && s.pressure == 0.0f), "a pen out of range that touches or presses");
}

void checkDescriptor(const tablet::HidDescriptor& d) {
  for (const auto* reports : {&d.inputs, &d.outputs, &d.features})
    for (const auto& [id, report] : *reports) {
      check(report.id == id, "a report filed under another ID");
      for (const tablet::HidField& f : report.fields) {
        check(f.bitSize >= 1 && f.bitSize <= 32, "a field of " + std::to_string(f.bitSize) + " bits");
        check(std::uint64_t{f.bitOffset} + std::uint64_t{f.bitSize} * f.count <= report.bitLength,
              "a field past the end of its report");
      }
    }
}

// Every pen report of `d` decoded from `data`: the report's own bytes from `data` (cycled), all
// zeros and all ones, with its ID in front when the descriptor uses IDs.
void decodeEverything(const tablet::HidDescriptor& d, Bytes data) {
  std::optional<tablet::PenReportDecoder> decoder;
  try {
    decoder.emplace(d, [](const std::string&) {});
  } catch (const std::runtime_error&) {
    return; // no pen in it: refused by the decoder, as documented
  }
  std::size_t next = 0;
  for (const std::uint8_t id : decoder->penReportIds()) {
    const tablet::HidReport* report = d.findInput(id);
    check(report != nullptr, "a pen report the descriptor does not have");
    for (int fill = 0; fill < 3; ++fill) {
      std::vector<std::uint8_t> bytes(report->byteLength(), fill == 1 ? 0xFF : 0x00);
      if (fill == 2)
        for (std::uint8_t& b : bytes) b = data.empty() ? 0x5A : data[next++ % data.size()];
      if (d.usesReportIds) bytes[0] = id;
      const auto sample = decoder->decode(bytes, 0.0);
      check(sample.has_value(), "a pen report of its own length not decoded");
      checkSample(*sample);
    }
  }
}

Outcome hidDescriptor(Bytes input) {
  tablet::HidDescriptor d;
  try {
    d = tablet::parseHidDescriptor(input);
  } catch (const tablet::HidDescriptorError& e) {
    return refused(e);
  }
  checkDescriptor(d);
  decodeEverything(d, input);
  return {true, {}};
}

// The first byte picks one of the tests' descriptors (tests/cpu/HidTestDescriptors.h); the rest is
// reports, each a length byte and that many bytes (the last one cut short by the end of input).
Outcome penReports(Bytes input) {
  if (input.empty()) return {false, "empty input: no descriptor chosen"};
  const std::array<const std::vector<std::uint8_t>*, 3> descriptors{&test::kGenericPen, &test::kWacomPen,
                                                                   &test::kNoIdPen};
  const tablet::HidDescriptor d = tablet::parseHidDescriptor(*descriptors[input[0] % descriptors.size()]);
  tablet::PenReportDecoder decoder(d, [](const std::string&) {});
  std::uint64_t reports = 0;
  for (std::size_t at = 1; at < input.size();) {
    const std::size_t length = std::min<std::size_t>(input[at], input.size() - at - 1);
    const auto sample = decoder.decode(input.subspan(at + 1, length), static_cast<double>(reports));
    if (sample) checkSample(*sample);
    ++reports;
    at += 1 + length;
  }
  check(decoder.decoded() + decoder.droppedShort() + decoder.unknownReportIds() + decoder.otherReports() == reports,
        "reports neither decoded nor counted as dropped");
  return {true, {}};
}

Outcome recording(Bytes input) {
  tablet::ReportRecording r;
  try {
    r = tablet::decodeRecording(input, "fuzz.hsrec");
  } catch (const tablet::RecordingError& e) {
    return refused(e);
  }
  // One encoding per recording: what decodes encodes back to the same bytes.
  const std::vector<std::uint8_t> again = tablet::encodeRecording(r);
  check(std::equal(again.begin(), again.end(), input.begin(), input.end()), "a decoded recording encodes differently");
  try {
    tablet::HidDescriptor d = tablet::parseHidDescriptor(r.descriptor);
    checkDescriptor(d);
    for (const tablet::PenSample& s : tablet::replaySamples(r, [](const std::string&) {})) checkSample(s);
  } catch (const tablet::HidDescriptorError& e) {
    return refused(e);
  } catch (const std::runtime_error& e) { // the decoder's "no input report with a pen"
    return refused(e);
  }
  return {true, {}};
}

// ---- input scripts ----------------------------------------------------------------------------

Outcome inputScript(Bytes input) {
  app::RecordedScript script;
  try {
    script = app::parseScript(std::string_view(reinterpret_cast<const char*>(input.data()), input.size()),
                              "fuzz.json");
  } catch (const std::runtime_error& e) {
    return refused(e);
  }
  constexpr auto pressure = compute::parameterRange("wisps[].stroke.samples[].pressure");
  std::uint64_t frame = 0;
  for (const auto& [f, e] : script.events) {
    check(f >= frame, "frames that go back");
    frame = f;
    check(std::isfinite(e.position.x) && std::isfinite(e.position.y) && std::isfinite(e.amount),
          "a position or amount that is not finite");
    check(pressure.contains(e.pressure), "a pressure out of its range");
    if (e.tilt) check(std::abs(e.tilt->x) <= 90.0f && std::abs(e.tilt->y) <= 90.0f, "a tilt past 90 degrees");
    if (e.kind == app::InputEvent::Kind::Resize)
      check(e.size.x >= 16 && e.size.y >= 16 && e.size.x <= 8192 && e.size.y <= 8192, "a window size out of range");
  }
  return {true, {}};
}

constexpr std::array kTargets{
    Target{"scene", "scene JSON: read, saved and read again, key frames resolved", scene},
    Target{"scene_prepare", "scene JSON as scene, then small scenes prepared on the built-in head", scenePrepared},
    Target{"cyhair", "cyHair .hair grooms", cyHair},
    Target{"usc", "USC-HairSalon .data grooms", uscHair},
    Target{"obj", "OBJ head meshes", objMesh},
    Target{"ply", "PLY head meshes, ASCII and binary", plyMesh},
    Target{"hid_descriptor", "HID report descriptors, and pen reports of each one's own layout", hidDescriptor},
    Target{"pen_report", "pen reports against the tests' descriptors", penReports},
    Target{"recording", "tablet report recordings (.hsrec), replayed", recording},
    Target{"input_script", "the window's input scripts", inputScript},
};

} // namespace

std::span<const Target> targets() { return kTargets; }

const Target* findTarget(std::string_view name) {
  for (const Target& t : kTargets)
    if (t.name == name) return &t;
  return nullptr;
}

} // namespace hs::fuzz
