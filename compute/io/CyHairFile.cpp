#include "CyHairFile.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <new>

#include "AtomicFile.h"

namespace hs::compute {

namespace {

constexpr std::uint32_t kHasSegments = 1;
constexpr std::uint32_t kHasPoints = 2;
constexpr std::uint32_t kHasThickness = 4;
constexpr std::uint32_t kHasTransparency = 8;
constexpr std::uint32_t kHasColors = 16;
constexpr std::size_t kHeaderBytes = 128;

template <typename T>
void put(std::vector<std::byte>& out, const T& value) {
  const auto* p = reinterpret_cast<const std::byte*>(&value);
  out.insert(out.end(), p, p + sizeof(T));
}

class Reader {
public:
  Reader(std::vector<std::byte> bytes, std::string name) : mBytes(std::move(bytes)), mName(std::move(name)) {}
  template <typename T>
  T get(const char* what) {
    if (mOffset + sizeof(T) > mBytes.size())
      throw HairFileError(mName + ": byte " + std::to_string(mOffset) + ": expected " + what + ", file ends at byte " +
                          std::to_string(mBytes.size()));
    T value;
    std::memcpy(&value, mBytes.data() + mOffset, sizeof(T));
    mOffset += sizeof(T);
    return value;
  }
  void skip(std::size_t n) { mOffset += n; }
  std::size_t offset() const { return mOffset; }
  std::size_t size() const { return mBytes.size(); }
  const std::string& name() const { return mName; }

private:
  std::vector<std::byte> mBytes;
  std::string mName;
  std::size_t mOffset = 0;
};

} // namespace

void writeCyHair(const StrandSet& strands, const std::filesystem::path& path, const std::string& info) {
  std::size_t total = 0;
  for (std::size_t i = 0; i < strands.pointCounts.size(); ++i) {
    const std::uint32_t n = strands.pointCounts[i];
    if (n < 2 || n > 65536)
      throw HairFileError(path.string() + ": strand " + std::to_string(i) + " has " + std::to_string(n) +
                          " points; cyHair stores 2 to 65,536");
    total += n;
  }
  if (total != strands.points.size()) throw HairFileError(path.string() + ": point counts do not add up to the points given");
  const bool thickness = !strands.thickness.empty();
  if (thickness && strands.thickness.size() != total)
    throw HairFileError(path.string() + ": one thickness per point expected");
  for (std::size_t i = 0; i < total; ++i) {
    const glm::vec3& p = strands.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw HairFileError(path.string() + ": point " + std::to_string(i) + " is not finite");
  }

  std::vector<std::byte> out;
  out.reserve(kHeaderBytes + strands.pointCounts.size() * 2 + total * 16);
  const char magic[4] = {'H', 'A', 'I', 'R'};
  out.insert(out.end(), reinterpret_cast<const std::byte*>(magic), reinterpret_cast<const std::byte*>(magic) + 4);
  put(out, static_cast<std::uint32_t>(strands.pointCounts.size()));
  put(out, static_cast<std::uint32_t>(total));
  put(out, kHasSegments | kHasPoints | (thickness ? kHasThickness : 0u));
  put(out, std::uint32_t{0}); // default segments
  put(out, 1.0f);             // default thickness
  put(out, 1.0f);             // default transparency
  put(out, 0.0f), put(out, 0.0f), put(out, 0.0f); // default colour
  char text[88] = {};
  std::strncpy(text, info.c_str(), sizeof(text) - 1);
  out.insert(out.end(), reinterpret_cast<const std::byte*>(text), reinterpret_cast<const std::byte*>(text) + 88);
  for (std::uint32_t n : strands.pointCounts) put(out, static_cast<std::uint16_t>(n - 1));
  for (const glm::vec3& p : strands.points) put(out, p.x), put(out, p.y), put(out, p.z);
  if (thickness)
    for (float t : strands.thickness) put(out, t);
  try {
    writeFileAtomically(path, out);
  } catch (const FileWriteError& e) {
    throw HairFileError(e.what());
  }
}

StrandSet parseCyHair(std::vector<std::byte> bytes, const std::string& name) {
  Reader r(std::move(bytes), name);
  const auto magic = r.get<std::uint32_t>("the magic \"HAIR\"");
  if (std::memcmp(&magic, "HAIR", 4) != 0) throw HairFileError(r.name() + ": byte 0: expected the magic \"HAIR\"");
  const auto hairCount = r.get<std::uint32_t>("hair count");
  const auto pointCount = r.get<std::uint32_t>("point count");
  const auto arrays = r.get<std::uint32_t>("array flags");
  const auto defaultSegments = r.get<std::uint32_t>("default segments");
  const auto defaultThickness = r.get<float>("default thickness");
  r.skip(kHeaderBytes - r.offset());
  if (!(arrays & kHasPoints)) throw HairFileError(r.name() + ": byte 12: the file has no points array");
  // Every count against the file before anything is allocated or looped over, in 64-bit
  // arithmetic (no product of two 32-bit counts wraps there). Without a segments array every
  // strand has the default segments, so the strands must add up to the point count exactly.
  if (!(arrays & kHasSegments) && std::uint64_t{hairCount} * (std::uint64_t{defaultSegments} + 1) != pointCount)
    throw HairFileError(r.name() + ": byte 16: " + std::to_string(hairCount) + " strands of the default " +
                        std::to_string(defaultSegments) + " segments (the file has no segments array) make " +
                        std::to_string(std::uint64_t{hairCount} * (std::uint64_t{defaultSegments} + 1)) +
                        " points, the header says " + std::to_string(pointCount));
  std::uint64_t expected = kHeaderBytes;
  if (arrays & kHasSegments) expected += std::uint64_t{hairCount} * 2;
  expected += std::uint64_t{pointCount} * 12;
  if (arrays & kHasThickness) expected += std::uint64_t{pointCount} * 4;
  if (arrays & kHasTransparency) expected += std::uint64_t{pointCount} * 4;
  if (arrays & kHasColors) expected += std::uint64_t{pointCount} * 12;
  if (expected > r.size())
    throw HairFileError(r.name() + ": header promises " + std::to_string(hairCount) + " strands and " +
                        std::to_string(pointCount) + " points (" + std::to_string(expected) +
                        " bytes) but the file has " + std::to_string(r.size()) + " bytes");

  StrandSet set;
  try {
    set.pointCounts.resize(hairCount);
    std::uint64_t sum = 0;
    for (std::uint32_t i = 0; i < hairCount; ++i) {
      const std::uint64_t segments =
          (arrays & kHasSegments) ? r.get<std::uint16_t>("segment count") : std::uint64_t{defaultSegments};
      set.pointCounts[i] = static_cast<std::uint32_t>(segments + 1); // at most pointCount, checked above
      sum += segments + 1;
    }
    if (sum != pointCount)
      throw HairFileError(r.name() + ": segments add up to " + std::to_string(sum) + " points, header says " +
                          std::to_string(pointCount));
    set.points.resize(pointCount);
    for (std::uint32_t i = 0; i < pointCount; ++i) {
      const std::size_t at = r.offset();
      glm::vec3 p;
      p.x = r.get<float>("point x");
      p.y = r.get<float>("point y");
      p.z = r.get<float>("point z");
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw HairFileError(r.name() + ": byte " + std::to_string(at) + ": point " + std::to_string(i) + " is not finite");
      set.points[i] = p;
    }
    if (arrays & kHasThickness) {
      set.thickness.resize(pointCount);
      for (float& t : set.thickness) t = r.get<float>("thickness");
    } else {
      set.thickness.assign(pointCount, defaultThickness);
    }
  } catch (const std::bad_alloc&) {
    throw HairFileError(r.name() + ": byte " + std::to_string(r.offset()) + ": out of memory reading " +
                        std::to_string(hairCount) + " strands and " + std::to_string(pointCount) + " points");
  }
  return set;
}

StrandSet readCyHair(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw HairFileError(path.string() + ": cannot open");
  std::vector<char> raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw HairFileError(path.string() + ": cannot read");
  std::vector<std::byte> bytes(raw.size());
  if (!raw.empty()) std::memcpy(bytes.data(), raw.data(), raw.size());
  return parseCyHair(std::move(bytes), path.string());
}

} // namespace hs::compute
