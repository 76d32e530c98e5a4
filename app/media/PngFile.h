// PNG output of rendered pictures (stb_image_write), written atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace hs::app {

// `rgba` holds width*height*4 bytes, rows top to bottom. Throws naming the file on failure.
void writePng(const std::filesystem::path& path, const std::vector<std::uint8_t>& rgba, std::uint32_t width,
              std::uint32_t height);

} // namespace hs::app
