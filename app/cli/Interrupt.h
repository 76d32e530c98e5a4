// Ctrl+C (SIGINT) and SIGTERM during a long command: the handler only notes the signal; the frame
// loops of play, export and demo check it between frames and stop by throwing Interrupted, which
// main reports (exit status 130). Every file is written atomically, so a stop never leaves half a
// file: the frames finished before it are whole, nothing after it is begun.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace hs::app {

struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Installs the handlers (once, from main).
void watchInterrupts();
// Throws Interrupted saying `what` was done and what was not, if a signal has arrived.
void stopIfInterrupted(const std::string& what);

// "[#####     ] done/total" on standard error, when it is a terminal.
void printProgress(std::uint32_t done, std::uint32_t total);
// Ends a progress line (a newline when one was drawn).
void endProgress();

} // namespace hs::app
