// The key frames of a scene as wisp lists: key 0 is the scene's wisps, each later key a whole new
// hairstyle or the previous key with its edits applied (docs/scene-format.md, "keyFrames").
#include <algorithm>
#include <string>
#include <vector>

#include "Scene.h"

namespace hs::compute {
namespace {

std::string keyPath(std::size_t keyIndex) {
  return "keyFrames.keys[" + std::to_string(keyIndex - 1) + "] (key " + std::to_string(keyIndex) + ")";
}

std::string wispRange(std::size_t count) {
  return count == 0 ? "none: it has no wisps" : "0 to " + std::to_string(count - 1);
}

} // namespace

std::vector<std::uint64_t> keyFrameStarts(const KeyFrameTimelineDesc& timeline) {
  std::vector<std::uint64_t> starts{0};
  for (const KeyFrameDesc& key : timeline.keys) starts.push_back(starts.back() + key.inbetweens + 1);
  return starts;
}

std::vector<std::vector<WispDesc>> resolveKeyFrames(const Scene& scene, const std::string& sourceName) {
  const auto fail = [&](const std::string& where, const std::string& what) {
    throw SceneError(sourceName + ": " + where + ": " + what);
  };
  std::vector<std::vector<WispDesc>> keys{scene.wisps};
  if (!scene.keyFrames.enabled()) return keys;
  if (scene.wisps.empty()) fail("wisps", "key 0 (the scene's wisps) has no wisps; a key frame needs at least one");

  for (std::size_t k = 1; k <= scene.keyFrames.keys.size(); ++k) {
    const KeyFrameDesc& desc = scene.keyFrames.keys[k - 1];
    const std::string where = keyPath(k);
    if (desc.inbetweens < 1 || desc.inbetweens > kMaxInbetweens)
      fail(where + ".inbetweens", "expected an integer in [1," + std::to_string(kMaxInbetweens) + "], got " +
                                      std::to_string(desc.inbetweens));
    const std::vector<WispDesc>& previous = keys.back();
    std::vector<WispDesc> wisps;
    if (desc.wisps) {
      if (!desc.replace.empty() || !desc.remove.empty() || !desc.add.empty())
        fail(where, "expected either \"wisps\" (a whole hairstyle) or edits (\"replace\", \"remove\", \"add\"), got both");
      wisps = *desc.wisps;
    } else {
      std::vector<char> touched(previous.size(), 0);
      const std::string range = "expected the index of a wisp of key " + std::to_string(k - 1) + " (" +
                                wispRange(previous.size()) + "), got ";
      wisps = previous;
      for (std::size_t i = 0; i < desc.replace.size(); ++i) {
        const std::uint32_t w = desc.replace[i].wisp;
        const std::string at = where + ".replace[" + std::to_string(i) + "].wisp";
        if (w >= previous.size()) fail(at, range + std::to_string(w));
        if (touched[w]) fail(at, "wisp " + std::to_string(w) + " is edited twice in this key");
        touched[w] = 1;
        wisps[w] = desc.replace[i].with;
      }
      std::vector<char> removed(previous.size(), 0);
      for (std::size_t i = 0; i < desc.remove.size(); ++i) {
        const std::uint32_t w = desc.remove[i];
        const std::string at = where + ".remove[" + std::to_string(i) + "]";
        if (w >= previous.size()) fail(at, range + std::to_string(w));
        if (touched[w]) fail(at, "wisp " + std::to_string(w) + " is edited twice in this key");
        touched[w] = 1;
        removed[w] = 1;
      }
      std::size_t kept = 0;
      for (std::size_t w = 0; w < wisps.size(); ++w)
        if (!removed[w]) {
          if (kept != w) wisps[kept] = std::move(wisps[w]);
          ++kept;
        }
      wisps.resize(kept);
      wisps.insert(wisps.end(), desc.add.begin(), desc.add.end());
    }
    if (wisps.empty()) fail(where, "the key has no wisps; a key frame needs at least one");
    std::uint64_t strands = 0;
    for (const WispDesc& w : wisps) strands += w.strandCount;
    if (strands > kMaxSceneStrands)
      fail(where, "expected at most " + std::to_string(kMaxSceneStrands) + " strands in the key, got " +
                      std::to_string(strands));
    keys.push_back(std::move(wisps));
  }
  const std::uint64_t frames = keyFrameStarts(scene.keyFrames).back();
  if (frames > kMaxTimelineFrames)
    fail("keyFrames.keys", "expected at most " + std::to_string(kMaxTimelineFrames) +
                               " frames on the timeline, got " + std::to_string(frames));
  return keys;
}

} // namespace hs::compute
