#include "AtomicFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include <unistd.h>

namespace hs::compute {

void writeFileAtomically(const std::filesystem::path& path, std::span<const std::byte> bytes) {
  namespace fs = std::filesystem;
  const fs::path target = path.empty() ? path : fs::absolute(path);
  if (target.empty()) throw FileWriteError("cannot write: empty file name");
  if (fs::is_directory(target)) throw FileWriteError(path.string() + ": cannot write: is a directory");
  const fs::path folder = target.parent_path();
  if (!fs::is_directory(folder)) throw FileWriteError(path.string() + ": cannot write: folder " + folder.string() + " does not exist");

  std::random_device entropy;
  const fs::path temp = folder / ("." + target.filename().string() + ".tmp-" + std::to_string(entropy()));
  std::FILE* file = std::fopen(temp.c_str(), "wb");
  if (!file) throw FileWriteError(path.string() + ": cannot write: " + std::strerror(errno));
  bool ok = bytes.empty() || std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  int savedErrno = ok ? 0 : errno;
  if (ok && std::fflush(file) != 0) ok = false, savedErrno = errno;
  if (ok && ::fsync(fileno(file)) != 0) ok = false, savedErrno = errno;
  if (std::fclose(file) != 0 && ok) ok = false, savedErrno = errno;
  if (!ok) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw FileWriteError(path.string() + ": cannot write: " + std::strerror(savedErrno));
  }
  std::error_code renameError;
  fs::rename(temp, target, renameError);
  if (renameError) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw FileWriteError(path.string() + ": cannot replace: " + renameError.message());
  }
}

} // namespace hs::compute
