// How deep a JSON text nests, found by a scan of its bytes before any parser or document walks it.
// Every JSON file hairsketch reads (scenes, recovery files, input scripts) is held to kMaxJsonDepth
// levels of arrays and objects: copying, comparing and dumping an nlohmann document recurse once per
// level, so a file nested a few thousand levels deep would overflow the stack. A scene nests at most
// 10 levels (keyFrames.keys[].replace[].with.imitators[][]), an input script 3.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace hs::compute {

inline constexpr std::size_t kMaxJsonDepth = 64;

// The byte offset of the first '[' or '{' outside a string that opens a level deeper than
// `maxDepth`; none when the text stays within it. The scan needs no valid JSON: an unterminated
// string or an unmatched bracket is left for the parser to report.
std::optional<std::size_t> findJsonNestingBeyond(std::string_view text, std::size_t maxDepth = kMaxJsonDepth);

// "SOURCE: byte N: JSON nested deeper than 64 levels of arrays and objects ...", for the error
// each reader throws.
std::string jsonTooDeepMessage(const std::string& source, std::size_t offset, std::size_t maxDepth = kMaxJsonDepth);

} // namespace hs::compute
