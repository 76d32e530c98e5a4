// Writing a file so that it is either completely the new content or untouched: a temporary file in
// the same folder, flushed and closed, then renamed over the target. Used for every file the
// program writes (scenes, strands, pictures), so a failed save never damages the previous file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <stdexcept>

namespace hs::compute {

class FileWriteError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Throws FileWriteError naming the path and the reason; leaves no temporary file behind.
void writeFileAtomically(const std::filesystem::path& path, std::span<const std::byte> bytes);

} // namespace hs::compute
