#include "Interrupt.h"

#include <unistd.h>

#include <csignal>
#include <iostream>

namespace hs::app {

namespace {

volatile std::sig_atomic_t gSignal = 0;

extern "C" void noteSignal(int signal) { gSignal = signal; }

bool terminal() { return isatty(STDERR_FILENO) != 0; }

} // namespace

void watchInterrupts() {
  std::signal(SIGINT, noteSignal);
  std::signal(SIGTERM, noteSignal);
}

void stopIfInterrupted(const std::string& what) {
  if (gSignal == 0) return;
  endProgress();
  throw Interrupted(std::string(gSignal == SIGINT ? "interrupted (SIGINT)" : "stopped (SIGTERM)") + ": " + what);
}

void printProgress(std::uint32_t done, std::uint32_t total) {
  if (!terminal() || total == 0) return;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(static_cast<double>(done) / total * kWidth);
  std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
            << std::string(static_cast<std::size_t>(kWidth - filled), ' ') << "] " << done << "/" << total << std::flush;
}

void endProgress() {
  if (terminal()) std::cerr << "\n";
}

} // namespace hs::app
