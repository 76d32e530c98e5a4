#include "PngFile.h"

#include <cstddef>
#include <stdexcept>

#include "AtomicFile.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace hs::app {

namespace {
void append(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::byte>*>(context);
  const auto* bytes = static_cast<const std::byte*>(data);
  out->insert(out->end(), bytes, bytes + size);
}
} // namespace

void writePng(const std::filesystem::path& path, const std::vector<std::uint8_t>& rgba, std::uint32_t width,
              std::uint32_t height) {
  if (rgba.size() != std::size_t{width} * height * 4) throw std::invalid_argument("writePng: pixel count mismatch");
  std::vector<std::byte> encoded;
  const int w = static_cast<int>(width);
  const int h = static_cast<int>(height);
  if (!stbi_write_png_to_func(append, &encoded, w, h, 4, rgba.data(), w * 4))
    throw std::runtime_error(path.string() + ": PNG encoding failed");
  compute::writeFileAtomically(path, encoded);
}

} // namespace hs::app
