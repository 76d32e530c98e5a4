#include "UscHairFile.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <new>

#include "AtomicFile.h"

namespace hs::compute {

namespace {

class Bytes {
public:
  Bytes(std::vector<char> bytes, std::string name) : mBytes(std::move(bytes)), mName(std::move(name)) {}

  [[noreturn]] void fail(std::size_t offset, const std::string& what) const {
    throw HairFileError(mName + ": byte " + std::to_string(offset) + ": " + what);
  }
  template <typename T>
  T get(const std::string& what) {
    if (sizeof(T) > remaining())
      fail(mOffset, "expected " + what + ", the file ends at byte " + std::to_string(mBytes.size()));
    T value;
    std::memcpy(&value, mBytes.data() + mOffset, sizeof(T));
    mOffset += sizeof(T);
    return value;
  }
  std::size_t offset() const { return mOffset; }
  std::size_t remaining() const { return mBytes.size() - mOffset; }

private:
  std::vector<char> mBytes;
  std::string mName;
  std::size_t mOffset = 0;
};

template <typename T>
void put(std::vector<std::byte>& out, const T& value) {
  const auto* p = reinterpret_cast<const std::byte*>(&value);
  out.insert(out.end(), p, p + sizeof(T));
}

} // namespace

StrandSet parseUscHair(std::vector<char> bytes, const std::string& name) {
  Bytes r(std::move(bytes), name);
  const auto strandCount = r.get<std::int32_t>("the strand count (int32)");
  // Every strand takes at least its 4-byte point count, so the size bounds the count before any
  // allocation.
  if (strandCount < 0 || static_cast<std::uint64_t>(strandCount) * 4 > r.remaining())
    r.fail(0, "expected a strand count in [0, " + std::to_string(r.remaining() / 4) + "] (the file has " +
                  std::to_string(r.remaining()) + " bytes after it), got " + std::to_string(strandCount));
  StrandSet set;
  try {
    set.pointCounts.reserve(static_cast<std::size_t>(strandCount));
    for (std::int32_t s = 0; s < strandCount; ++s) {
      const std::size_t at = r.offset();
      const auto pointCount = r.get<std::int32_t>("the point count (int32) of strand " + std::to_string(s));
      const std::uint64_t laterStrands = static_cast<std::uint64_t>(strandCount - s - 1) * 4;
      if (pointCount < 0 || static_cast<std::uint64_t>(pointCount) * 12 + laterStrands > r.remaining())
        r.fail(at, "expected a point count for strand " + std::to_string(s) + " in [0, " +
                       std::to_string(r.remaining() > laterStrands ? (r.remaining() - laterStrands) / 12 : 0) +
                       "] (what is left of the file), got " + std::to_string(pointCount));
      set.pointCounts.push_back(static_cast<std::uint32_t>(pointCount));
      for (std::int32_t i = 0; i < pointCount; ++i) {
        const std::size_t pointAt = r.offset();
        glm::vec3 p;
        p.x = r.get<float>("x");
        p.y = r.get<float>("y");
        p.z = r.get<float>("z");
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
          r.fail(pointAt, "expected finite coordinates for point " + std::to_string(i) + " of strand " +
                              std::to_string(s) + ", got (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " +
                              std::to_string(p.z) + ")");
        set.points.push_back(p);
      }
    }
  } catch (const std::bad_alloc&) {
    r.fail(r.offset(), "out of memory reading " + std::to_string(strandCount) + " strands (" +
                           std::to_string(set.points.size()) + " points so far)");
  }
  if (r.remaining() != 0)
    r.fail(r.offset(), "expected the end of the file after " + std::to_string(strandCount) + " strands, " +
                           std::to_string(r.remaining()) + " bytes follow");
  return set;
}

StrandSet readUscHair(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw HairFileError(path.string() + ": cannot open");
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw HairFileError(path.string() + ": cannot read");
  return parseUscHair(std::move(bytes), path.string());
}

void writeUscHair(const StrandSet& strands, const std::filesystem::path& path) {
  if (strands.pointCounts.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw HairFileError(path.string() + ": more strands than a USC file can count");
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < strands.pointCounts.size(); ++i) {
    if (strands.pointCounts[i] < 1 || strands.pointCounts[i] > static_cast<std::uint32_t>(std::numeric_limits<std::int32_t>::max()))
      throw HairFileError(path.string() + ": strand " + std::to_string(i) + " has " +
                          std::to_string(strands.pointCounts[i]) + " points, expected at least 1");
    total += strands.pointCounts[i];
  }
  if (total != strands.points.size()) throw HairFileError(path.string() + ": point counts do not add up to the points given");
  std::vector<std::byte> out;
  out.reserve(4 + 4 * strands.pointCounts.size() + 12 * strands.points.size());
  put(out, static_cast<std::int32_t>(strands.pointCounts.size()));
  std::size_t next = 0;
  for (const std::uint32_t n : strands.pointCounts) {
    put(out, static_cast<std::int32_t>(n));
    for (std::uint32_t i = 0; i < n; ++i, ++next) {
      const glm::vec3 p = strands.points[next];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw HairFileError(path.string() + ": point " + std::to_string(next) + " is not finite");
      put(out, p.x), put(out, p.y), put(out, p.z);
    }
  }
  try {
    writeFileAtomically(path, out);
  } catch (const FileWriteError& e) {
    throw HairFileError(e.what());
  }
}

} // namespace hs::compute
