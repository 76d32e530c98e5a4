// USC-HairSalon `.data` strand files (docs/formats.md): a 32-bit strand count, then per strand a
// 32-bit point count and its points as float xyz. Little-endian. The groom database's strands
// include single-point ones (a root with no hair), which are kept as read.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "CyHairFile.h"

namespace hs::compute {

// Reads every strand (thickness left empty). Throws HairFileError naming the file, the byte offset
// and what was expected for a truncated file, a negative count or one the file's size cannot hold,
// a non-finite coordinate or bytes after the last strand.
StrandSet readUscHair(const std::filesystem::path& path);
// As readUscHair, from the file's bytes; `name` starts every message.
StrandSet parseUscHair(std::vector<char> bytes, const std::string& name);

// Writes the strands (thickness ignored) atomically; throws HairFileError for a strand with no
// points, a non-finite coordinate or counts beyond 32-bit.
void writeUscHair(const StrandSet& strands, const std::filesystem::path& path);

} // namespace hs::compute
