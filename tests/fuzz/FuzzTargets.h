// The fuzz targets: one function per reader from an input's bytes to an outcome. An input is
// accepted (and what the reader made of it is checked against the reader's promises), or refused
// with the reader's own error type, whose message is returned. Anything else escapes: another
// exception (std::bad_alloc, an nlohmann error, InvariantError for a broken promise), a crash or a
// hang. libFuzzer reports each of those (LibFuzzerMain.cpp), and the regression test
// (RegressionMain.cpp) runs the same functions on every kept input in the normal build.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hs::fuzz {

// A reader accepted an input but what it returned breaks what its header promises.
class InvariantError : public std::logic_error {
public:
  using std::logic_error::logic_error;
};

struct Outcome {
  bool accepted = false;
  std::string message; // the refusal, when not accepted
};

struct Target {
  std::string_view name; // hs_fuzz_<name>, tests/fuzz/corpus/<name>, tests/fuzz/regressions/<name>
  std::string_view reads;
  Outcome (*run)(std::span<const std::uint8_t> input);
};

std::span<const Target> targets();
const Target* findTarget(std::string_view name); // nullptr when there is none of that name

} // namespace hs::fuzz
