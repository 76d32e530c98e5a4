// The nesting scan every JSON reader runs first (JsonDepth.h): the bracket that opens the level
// past the limit, found outside strings only, and every scene file refused there before it is
// parsed, whatever the nesting holds.
#include <string>

#include <gtest/gtest.h>

#include "JsonDepth.h"
#include "SceneFixtures.h"

namespace hs::compute {
namespace {

using namespace scene_test;

std::string nested(std::size_t depth, const std::string& inner = "") {
  return std::string(depth, '[') + inner + std::string(depth, ']');
}

TEST(JsonDepth, TheBracketPastTheLimitIsFound) {
  EXPECT_FALSE(findJsonNestingBeyond(nested(64)));
  EXPECT_EQ(findJsonNestingBeyond(nested(65)), 64u);
  EXPECT_EQ(findJsonNestingBeyond("  " + nested(65)), 66u);
  EXPECT_EQ(findJsonNestingBeyond(nested(3), 2), 2u);
  // Objects count as arrays do, and closing a level makes room again.
  EXPECT_FALSE(findJsonNestingBeyond(R"({"a": {"b": [1]}, "c": {"d": [2]}})", 3));
  EXPECT_EQ(findJsonNestingBeyond(R"({"a": {"b": [1]}, "c": {"d": [{}]}})", 3), 30u);
}

TEST(JsonDepth, BracketsInStringsDoNotCount) {
  EXPECT_FALSE(findJsonNestingBeyond("[\"" + std::string(100, '[') + "\"]"));
  EXPECT_FALSE(findJsonNestingBeyond(R"(["\"[[[[", "\\", "{{{{"])", 1));
  // An escaped backslash ends before the quote, so the string ends there and the bracket counts.
  EXPECT_EQ(findJsonNestingBeyond(R"(["\\", [)", 1), 7u);
}

TEST(JsonDepth, MalformedTextIsLeftToTheParser) {
  EXPECT_FALSE(findJsonNestingBeyond("]]]]}}}" + nested(64)));
  EXPECT_FALSE(findJsonNestingBeyond("[\"" + std::string(100, '[')));
  EXPECT_EQ(findJsonNestingBeyond(std::string(100, '[')), 64u);
}

TEST(JsonDepth, DeepScenesAreRefusedAtTheByte) {
  const std::string head = R"({"format": "hairsketch-scene", "version": 1, "wisps": )";
  // The wisps array is level 2, so level 65 opens 63 bytes after it.
  const std::string message = parseError(head + nested(200000) + "}");
  EXPECT_EQ(message, "scene.json: byte " + std::to_string(head.size() + 63) +
                         ": JSON nested deeper than 64 levels of arrays and objects (hairsketch reads at most 64)");
  EXPECT_CONTAINS(parseError(head + "[], \"head\": " + std::string(100000, '{')), "JSON nested deeper than 64 levels");
  // Within the limit the reader reports what is wrong with the value, as for any other.
  EXPECT_EQ(parseError(head + nested(63) + "}"), "scene.json: wisps[0]: expected an object, got an array of 1 element");
}

} // namespace
} // namespace hs::compute
