// cyHair .hair files (layout in docs/formats.md): the strands as polylines with per-point
// thickness, so other tools and checks can read what hairsketch made.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace hs::compute {

struct StrandSet {
  std::vector<std::uint32_t> pointCounts; // per strand
  std::vector<glm::vec3> points;          // all strands' points, in order
  std::vector<float> thickness;           // per point; empty if the file had none
};

class HairFileError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Writes segments, points and thickness arrays (atomically). Throws HairFileError for a strand
// with fewer than 2 or more than 65,536 points or a non-finite coordinate, naming the strand.
void writeCyHair(const StrandSet& strands, const std::filesystem::path& path, const std::string& info);
// Reads any cyHair file; errors name the file, the byte offset and what was expected. Every count
// is checked against the file's size before anything is allocated.
StrandSet readCyHair(const std::filesystem::path& path);
// As readCyHair, from the file's bytes; `name` starts every message.
StrandSet parseCyHair(std::vector<std::byte> bytes, const std::string& name);

} // namespace hs::compute
