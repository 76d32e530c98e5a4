// hs_fuzz_regress TARGET PATH...: runs fuzz target TARGET (FuzzTargets.h) on every file given and
// every file in every folder given (recursively, in name order), as a plain program in the normal
// build. Each input must be accepted or refused with the reader's own error; one that crashes or
// hangs ends the test (ctest reports it). An input with a sidecar FILE.expect must have the
// outcome its first line names: "accepted", or a piece of the refusal message. A folder that does
// not exist is skipped with a note (../shared/data may be absent). Exit status 1 when any input
// went wrong or none was found, 2 for a bad command line.
#include <algorithm>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "FuzzTargets.h"

namespace fs = std::filesystem;

namespace {

std::vector<std::uint8_t> readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string firstLine(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

std::string oneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s.size() > 300 ? s.substr(0, 300) + "..." : s;
}

// Whether the input at `path` went as it must; prints one line about it.
bool runOne(const hs::fuzz::Target& target, const fs::path& path) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = readAll(path);
  } catch (const std::exception& e) {
    std::cout << "FAIL " << e.what() << "\n";
    return false;
  }
  hs::fuzz::Outcome outcome;
  try {
    outcome = target.run(bytes);
  } catch (const hs::fuzz::InvariantError& e) {
    std::cout << "FAIL " << path.string() << ": accepted, but " << e.what() << "\n";
    return false;
  } catch (const std::exception& e) {
    std::cout << "FAIL " << path.string() << ": escaped the reader: " << oneLine(e.what()) << "\n";
    return false;
  } catch (...) {
    std::cout << "FAIL " << path.string() << ": escaped the reader: an exception of unknown type\n";
    return false;
  }
  const std::string result = outcome.accepted ? "accepted" : "refused: " + oneLine(outcome.message);
  fs::path expectPath = path;
  expectPath += ".expect";
  if (fs::exists(expectPath)) {
    const std::string expected = firstLine(expectPath);
    const bool ok = expected == "accepted" ? outcome.accepted
                                           : !outcome.accepted && outcome.message.find(expected) != std::string::npos;
    if (!ok) {
      std::cout << "FAIL " << path.string() << ": " << result << "; expected " << expected << "\n";
      return false;
    }
  }
  std::cout << "ok   " << path.string() << ": " << result << "\n";
  return true;
}

} // namespace

int main(int argc, char** argv) {
  const hs::fuzz::Target* target = argc >= 2 ? hs::fuzz::findTarget(argv[1]) : nullptr;
  if (!target) {
    std::cerr << "usage: hs_fuzz_regress TARGET PATH...\ntargets:\n";
    for (const hs::fuzz::Target& t : hs::fuzz::targets()) std::cerr << "  " << t.name << ": " << t.reads << "\n";
    return 2;
  }
  std::size_t inputs = 0, failures = 0;
  for (int i = 2; i < argc; ++i) {
    const fs::path root = argv[i];
    std::vector<fs::path> files;
    if (fs::is_directory(root)) {
      for (const auto& entry : fs::recursive_directory_iterator(root))
        if (entry.is_regular_file() && entry.path().extension() != ".expect") files.push_back(entry.path());
      std::sort(files.begin(), files.end());
    } else if (fs::exists(root)) {
      files.push_back(root);
    } else {
      std::cout << "skip " << root.string() << ": absent\n";
    }
    for (const fs::path& file : files) {
      ++inputs;
      if (!runOne(*target, file)) ++failures;
    }
  }
  std::cout << target->name << ": " << inputs << " inputs, " << failures << " went wrong\n";
  if (inputs == 0) std::cout << "FAIL no inputs: a test of nothing proves nothing\n";
  return failures == 0 && inputs > 0 ? 0 : 1;
}
