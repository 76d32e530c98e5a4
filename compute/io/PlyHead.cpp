// A head read from a PLY file (ASCII or binary little-endian), for scanned and exported heads such
// as the ones grooms are published with. The header is parsed strictly, every element count is
// checked against what the rest of the file can hold before anything is allocated or looped over,
// and every error names the file and the header line or the byte offset (binary) or line (ASCII
// body) and what was expected.
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <new>
#include <optional>
#include <string_view>

#include "Head.h"
#include "HeadFile.h"

namespace hs::compute {
namespace {

enum class ScalarType { Int8, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64 };

std::optional<ScalarType> scalarType(std::string_view name) {
  static constexpr std::array<std::pair<std::string_view, ScalarType>, 16> kNames{{
      {"char", ScalarType::Int8},     {"int8", ScalarType::Int8},      {"uchar", ScalarType::Uint8},
      {"uint8", ScalarType::Uint8},   {"short", ScalarType::Int16},    {"int16", ScalarType::Int16},
      {"ushort", ScalarType::Uint16}, {"uint16", ScalarType::Uint16},  {"int", ScalarType::Int32},
      {"int32", ScalarType::Int32},   {"uint", ScalarType::Uint32},    {"uint32", ScalarType::Uint32},
      {"float", ScalarType::Float32}, {"float32", ScalarType::Float32}, {"double", ScalarType::Float64},
      {"float64", ScalarType::Float64},
  }};
  for (const auto& [n, t] : kNames)
    if (n == name) return t;
  return std::nullopt;
}

std::size_t byteSize(ScalarType t) {
  switch (t) {
  case ScalarType::Int8:
  case ScalarType::Uint8: return 1;
  case ScalarType::Int16:
  case ScalarType::Uint16: return 2;
  case ScalarType::Int32:
  case ScalarType::Uint32:
  case ScalarType::Float32: return 4;
  case ScalarType::Float64: return 8;
  }
  return 0;
}

bool isInteger(ScalarType t) { return t != ScalarType::Float32 && t != ScalarType::Float64; }

// The values an integer type holds (ASCII bodies write them as text, which could say anything).
std::pair<double, double> integerRange(ScalarType t) {
  switch (t) {
  case ScalarType::Int8: return {-128.0, 127.0};
  case ScalarType::Uint8: return {0.0, 255.0};
  case ScalarType::Int16: return {-32768.0, 32767.0};
  case ScalarType::Uint16: return {0.0, 65535.0};
  case ScalarType::Int32: return {-2147483648.0, 2147483647.0};
  default: return {0.0, 4294967295.0};
  }
}

struct Property {
  std::string name;
  ScalarType type = ScalarType::Float32;
  bool isList = false;
  ScalarType countType = ScalarType::Uint8; // lists only
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
  std::size_t line = 0; // of its header line
};

// Fewest bytes one ASCII value takes: a digit and the space or newline after it.
constexpr std::uint64_t kAsciiValueBytes = 2;

enum class Encoding { Ascii, BinaryLittleEndian };

class PlyReader {
public:
  PlyReader(std::string name, std::vector<char> bytes) : mName(std::move(name)), mBytes(std::move(bytes)) {}

  void read(std::vector<glm::vec3>& positions, std::vector<std::uint32_t>& triangles) {
    parseHeader();
    for (const Element& e : mElements) {
      if (e.name == "vertex") {
        readVertices(e, positions);
      } else if (e.name == "face") {
        readFaces(e, positions.size(), triangles);
      } else {
        for (std::uint64_t i = 0; i < e.count; ++i) skipRecord(e);
      }
    }
  }

private:
  [[noreturn]] void failLine(std::size_t line, const std::string& what) const {
    throw HeadError(mName + ":" + std::to_string(line) + ": " + what);
  }
  // Where the body is: a byte offset for binary files, a line for ASCII ones.
  [[noreturn]] void failBody(const std::string& what) const {
    if (mEncoding == Encoding::Ascii) failLine(mLine, what);
    throw HeadError(mName + ": byte " + std::to_string(mOffset) + ": " + what);
  }

  static std::vector<std::string_view> split(std::string_view s) {
    std::vector<std::string_view> tokens;
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
      std::size_t j = i;
      while (j < s.size() && !(s[j] == ' ' || s[j] == '\t' || s[j] == '\r')) ++j;
      if (j > i) tokens.emplace_back(s.substr(i, j - i));
      i = j;
    }
    return tokens;
  }

  // Reads one header line (through '\n'); false at the end of the file.
  bool headerLine(std::string_view& line) {
    if (mOffset >= mBytes.size()) return false;
    const char* begin = mBytes.data() + mOffset;
    const void* nl = std::memchr(begin, '\n', mBytes.size() - mOffset);
    const std::size_t length = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - begin) : mBytes.size() - mOffset;
    line = std::string_view(begin, length);
    mOffset += length + (nl ? 1 : 0);
    ++mLine;
    return true;
  }

  ScalarType parseType(std::string_view token) const {
    const std::optional<ScalarType> t = scalarType(token);
    if (!t)
      failLine(mLine, "expected a property type (char, uchar, short, ushort, int, uint, float, double or "
                      "int8 ... float64), got '" + std::string(token) + "'");
    return *t;
  }

  void parseHeader() {
    std::string_view line;
    if (!headerLine(line) || split(line) != std::vector<std::string_view>{"ply"})
      failLine(1, "expected the magic line 'ply'");
    bool haveFormat = false;
    while (true) {
      if (!headerLine(line)) failLine(mLine, "expected 'end_header' before the end of the file");
      const std::vector<std::string_view> t = split(line);
      if (t.empty()) continue;
      const std::string_view keyword = t[0];
      if (keyword == "comment" || keyword == "obj_info") continue;
      if (keyword == "end_header") break;
      if (keyword == "format") {
        if (t.size() != 3 || t[2] != "1.0")
          failLine(mLine, "expected 'format ascii 1.0' or 'format binary_little_endian 1.0'");
        if (t[1] == "ascii") mEncoding = Encoding::Ascii;
        else if (t[1] == "binary_little_endian") mEncoding = Encoding::BinaryLittleEndian;
        else
          failLine(mLine, "expected the format ascii or binary_little_endian, got '" + std::string(t[1]) +
                              "' (convert big-endian files first)");
        haveFormat = true;
      } else if (keyword == "element") {
        if (t.size() != 3) failLine(mLine, "expected 'element NAME COUNT'");
        Element e;
        e.name = std::string(t[1]);
        const auto [ptr, ec] = std::from_chars(t[2].data(), t[2].data() + t[2].size(), e.count);
        if (ec != std::errc() || ptr != t[2].data() + t[2].size())
          failLine(mLine, "expected a non-negative integer element count, got '" + std::string(t[2]) + "'");
        // One element of each name: a second vertex element would replace the vertices the faces
        // before it were checked against.
        if (const Element* first = find(e.name))
          failLine(mLine, "element '" + e.name + "' declared a second time (first on line " + std::to_string(first->line) +
                              "): expected one element of each name");
        e.line = mLine;
        mElements.push_back(std::move(e));
      } else if (keyword == "property") {
        if (mElements.empty()) failLine(mLine, "expected an 'element' line before the first 'property'");
        Property p;
        if (t.size() >= 2 && t[1] == "list") {
          if (t.size() != 5) failLine(mLine, "expected 'property list COUNT_TYPE ITEM_TYPE NAME'");
          p.isList = true;
          p.countType = parseType(t[2]);
          if (!isInteger(p.countType)) failLine(mLine, "expected an integer type for a list's count, got '" + std::string(t[2]) + "'");
          p.type = parseType(t[3]);
          p.name = std::string(t[4]);
        } else {
          if (t.size() != 3) failLine(mLine, "expected 'property TYPE NAME'");
          p.type = parseType(t[1]);
          p.name = std::string(t[2]);
        }
        mElements.back().properties.push_back(std::move(p));
      } else {
        failLine(mLine, "expected a header keyword (format, element, property, comment, end_header), got '" +
                            std::string(keyword) + "'");
      }
    }
    if (!haveFormat) failLine(mLine, "expected a 'format' line in the header");
    const Element* vertex = find("vertex");
    const Element* face = find("face");
    if (!vertex) failLine(mLine, "expected a 'vertex' element in the header");
    if (!face) failLine(mLine, "expected a 'face' element in the header");
    for (const char* axis : {"x", "y", "z"}) {
      bool found = false;
      for (const Property& p : vertex->properties) found = found || (p.name == axis && !p.isList);
      if (!found) failLine(mLine, std::string("expected a scalar property '") + axis + "' on the vertex element");
    }
    bool list = false;
    for (const Property& p : face->properties)
      list = list || (p.isList && (p.name == "vertex_indices" || p.name == "vertex_index") && isInteger(p.type));
    if (!list) failLine(mLine, "expected an integer list property 'vertex_indices' on the face element");
    if (vertex->count > std::numeric_limits<std::uint32_t>::max() || face->count > std::numeric_limits<std::uint32_t>::max())
      failLine(mLine, "expected at most 2^32 - 1 vertices and faces");
    checkCountsFit();
  }

  // Every element count against what the body can hold, before anything is allocated or looped
  // over: a record takes at least its scalars' and list counts' bytes (binary) or 2 bytes a value
  // (ASCII), every list empty. A record type of no properties takes no bytes, so any count of it
  // would fit; it is refused unless the count is 0. 64-bit arithmetic, overflow checked.
  void checkCountsFit() const {
    const std::uint64_t available = mBytes.size() - mOffset;
    std::uint64_t needed = 0;
    for (const Element& e : mElements) {
      if (e.count == 0) continue;
      if (e.properties.empty())
        failLine(e.line, "element '" + e.name + "' has " + std::to_string(e.count) +
                             " records but no properties (0 bytes each): expected a 'property' line after it, or a "
                             "count of 0");
      std::uint64_t record = 0;
      for (const Property& p : e.properties)
        record += mEncoding == Encoding::Ascii ? kAsciiValueBytes : byteSize(p.isList ? p.countType : p.type);
      std::uint64_t bytes = 0;
      const bool overflow = __builtin_mul_overflow(record, e.count, &bytes) || __builtin_add_overflow(needed, bytes, &needed);
      // The last ASCII value may end the file without a newline.
      const std::uint64_t slack = mEncoding == Encoding::Ascii ? 1 : 0;
      if (overflow || needed > available + slack) {
        const std::string counts = "element '" + e.name + "' (line " + std::to_string(e.line) + ") has " +
                                   std::to_string(e.count) + " records of at least " + std::to_string(record) +
                                   " bytes" + (mEncoding == Encoding::Ascii ? " (2 a value)" : "");
        throw HeadError(mName + ": byte " + std::to_string(mOffset) + ": the header's element counts need at least " +
                        (overflow ? std::string("2^64") : std::to_string(needed)) + " bytes of data (" + counts +
                        "), the file has " + std::to_string(available));
      }
    }
  }

  const Element* find(std::string_view name) const {
    for (const Element& e : mElements)
      if (e.name == name) return &e;
    return nullptr;
  }

  // ---- body values ----
  double binaryValue(ScalarType t, const std::string& what) {
    const std::size_t n = byteSize(t);
    if (mOffset + n > mBytes.size())
      failBody("expected " + what + ", the file ends at byte " + std::to_string(mBytes.size()));
    const char* p = mBytes.data() + mOffset;
    mOffset += n;
    static_assert(std::endian::native == std::endian::little, "the binary reader assumes a little-endian host");
    switch (t) {
    case ScalarType::Int8: return static_cast<double>(static_cast<std::int8_t>(*p));
    case ScalarType::Uint8: return static_cast<double>(static_cast<std::uint8_t>(*p));
    case ScalarType::Int16: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
    case ScalarType::Uint16: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    case ScalarType::Int32: { std::int32_t v; std::memcpy(&v, p, 4); return v; }
    case ScalarType::Uint32: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
    case ScalarType::Float32: { float v; std::memcpy(&v, p, 4); return static_cast<double>(v); }
    case ScalarType::Float64: { double v; std::memcpy(&v, p, 8); return v; }
    }
    return 0.0;
  }

  // ASCII: values are whitespace separated, one record a line.
  void nextAsciiLine() {
    while (true) {
      if (mOffset >= mBytes.size()) failBody("expected another record, the file ends");
      std::string_view line;
      headerLine(line);
      mTokens = split(line);
      mToken = 0;
      if (!mTokens.empty()) return;
    }
  }

  double asciiValue(ScalarType t, const std::string& what) {
    if (mToken >= mTokens.size()) failBody("expected " + what + ", the line ends");
    const std::string_view token = mTokens[mToken++];
    double value = 0.0;
    const char* begin = token.data();
    if (begin != token.data() + token.size() && *begin == '+') ++begin;
    const auto [ptr, ec] = std::from_chars(begin, token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size())
      failBody("expected a number for " + what + ", got '" + std::string(token) + "'");
    if (isInteger(t) && (value != std::floor(value) || value < integerRange(t).first || value > integerRange(t).second))
      failBody("expected an integer in the property's type range for " + what + ", got '" + std::string(token) + "'");
    return value;
  }

  double value(ScalarType t, const std::string& what) {
    return mEncoding == Encoding::Ascii ? asciiValue(t, what) : binaryValue(t, what);
  }
  void beginRecord() {
    if (mEncoding == Encoding::Ascii) nextAsciiLine();
  }
  void endRecord(const std::string& element) {
    if (mEncoding == Encoding::Ascii && mToken != mTokens.size())
      failBody("expected the end of the " + element + " record, got '" + std::string(mTokens[mToken]) + "'");
  }

  std::uint64_t listCount(const Property& p) {
    const double count = value(p.countType, "the item count of list '" + p.name + "'");
    if (count < 0.0) failBody("expected a non-negative item count for list '" + p.name + "'");
    return static_cast<std::uint64_t>(count);
  }

  void skipRecord(const Element& e) {
    beginRecord();
    for (const Property& p : e.properties) {
      const std::uint64_t n = p.isList ? listCount(p) : 1;
      for (std::uint64_t k = 0; k < n; ++k) value(p.type, "property '" + p.name + "' of " + e.name);
    }
    endRecord(e.name);
  }

  void readVertices(const Element& e, std::vector<glm::vec3>& positions) {
    positions.resize(e.count);
    for (std::uint64_t i = 0; i < e.count; ++i) {
      beginRecord();
      glm::vec3 p{0.0f};
      for (const Property& prop : e.properties) {
        const std::uint64_t n = prop.isList ? listCount(prop) : 1;
        for (std::uint64_t k = 0; k < n; ++k) {
          const std::size_t at = mOffset;
          const double v = value(prop.type, "property '" + prop.name + "' of vertex " + std::to_string(i));
          const int axis = prop.isList ? -1 : prop.name == "x" ? 0 : prop.name == "y" ? 1 : prop.name == "z" ? 2 : -1;
          if (axis < 0) continue;
          if (!std::isfinite(v) || std::abs(v) > double(std::numeric_limits<float>::max())) {
            mOffset = at;
            failBody("expected a finite " + prop.name + " coordinate of vertex " + std::to_string(i) + ", got " +
                     std::to_string(v));
          }
          p[axis] = static_cast<float>(v);
        }
      }
      endRecord("vertex");
      positions[i] = p;
    }
  }

  void readFaces(const Element& e, std::size_t vertexCount, std::vector<std::uint32_t>& triangles) {
    if (vertexCount == 0) failBody("expected the vertex element before the face element");
    std::vector<std::uint32_t> corners;
    for (std::uint64_t i = 0; i < e.count; ++i) {
      beginRecord();
      for (const Property& prop : e.properties) {
        const bool indices = prop.isList && (prop.name == "vertex_indices" || prop.name == "vertex_index");
        const std::uint64_t n = prop.isList ? listCount(prop) : 1;
        if (indices && n < 3) failBody("expected at least 3 vertices in face " + std::to_string(i) + ", got " + std::to_string(n));
        corners.clear();
        for (std::uint64_t k = 0; k < n; ++k) {
          const std::size_t at = mOffset;
          const double v = value(prop.type, "property '" + prop.name + "' of face " + std::to_string(i));
          if (!indices) continue;
          if (v < 0.0 || v >= static_cast<double>(vertexCount)) {
            mOffset = at;
            failBody("expected a vertex index in [0, " + std::to_string(vertexCount - 1) + "] in face " +
                     std::to_string(i) + ", got " + std::to_string(static_cast<std::int64_t>(v)));
          }
          corners.push_back(static_cast<std::uint32_t>(v));
        }
        for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
          triangles.push_back(corners[0]);
          triangles.push_back(corners[k]);
          triangles.push_back(corners[k + 1]);
        }
      }
      endRecord("face");
    }
  }

  std::string mName;
  std::vector<char> mBytes;
  std::size_t mOffset = 0;
  std::size_t mLine = 0;
  Encoding mEncoding = Encoding::Ascii;
  std::vector<Element> mElements;
  std::vector<std::string_view> mTokens;
  std::size_t mToken = 0;
};

} // namespace

MeshData parsePlyMesh(std::vector<char> bytes, const std::string& name) {
  MeshData mesh;
  try {
    PlyReader(name, std::move(bytes)).read(mesh.positions, mesh.triangles);
  } catch (const std::bad_alloc&) {
    throw HeadError(name + ": out of memory reading the PLY mesh (" + std::to_string(mesh.positions.size()) +
                    " vertices, " + std::to_string(mesh.triangles.size() / 3) + " triangles so far)");
  }
  if (mesh.triangles.empty()) throw HeadError(name + ": no faces");
  return mesh;
}

std::unique_ptr<Head> loadPlyHead(const std::filesystem::path& path, float scale, glm::vec3 up,
                                  std::optional<glm::vec3> front) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw HeadError(path.string() + ": cannot open the head file (does it exist and is it readable?)");
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw HeadError(path.string() + ": cannot read the head file");
  MeshData mesh = parsePlyMesh(std::move(bytes), path.string());
  return makeMeshHead(path.filename().string(), std::move(mesh.positions), std::move(mesh.triangles), scale, up, front);
}

} // namespace hs::compute
