// The nesting scan of JsonDepth.h: one pass over the bytes, no recursion and no allocation.
#include "JsonDepth.h"

namespace hs::compute {

std::optional<std::size_t> findJsonNestingBeyond(std::string_view text, std::size_t maxDepth) {
  std::size_t depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') ++i; // the escaped character, '"' or '\\' included, cannot end the string
      else if (c == '"') inString = false;
      continue;
    }
    switch (c) {
    case '"': inString = true; break;
    case '[':
    case '{':
      if (++depth > maxDepth) return i;
      break;
    case ']':
    case '}':
      if (depth > 0) --depth;
      break;
    default: break;
    }
  }
  return std::nullopt;
}

std::string jsonTooDeepMessage(const std::string& source, std::size_t offset, std::size_t maxDepth) {
  const std::string limit = std::to_string(maxDepth);
  return source + ": byte " + std::to_string(offset) + ": JSON nested deeper than " + limit +
         " levels of arrays and objects (hairsketch reads at most " + limit + ")";
}

} // namespace hs::compute
