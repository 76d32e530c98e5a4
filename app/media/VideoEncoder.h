// MP4 from the PNG frames `play` writes, through the ffmpeg program when it is installed.
#pragma once

#include <filesystem>
#include <optional>

namespace hs::app {

// The ffmpeg executable on PATH, if any.
std::optional<std::filesystem::path> findFfmpeg();

// Encodes DIR/frame-00000.png ... at `fps` into `out` (H.264, yuv420p). Writes to a temporary file
// beside `out` and renames it, so a failed encode leaves no partial video. Throws naming the file.
void encodeVideo(const std::filesystem::path& ffmpeg, const std::filesystem::path& frameDir, float fps,
                 const std::filesystem::path& out);

} // namespace hs::app
