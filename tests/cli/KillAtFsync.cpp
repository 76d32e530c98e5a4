// A fault for tests/cli/cli_test.sh, preloaded into hairsketch (LD_PRELOAD): the process's first
// fsync() kills it with SIGKILL, so a save dies with its file written to the temporary beside the
// target and not yet renamed over it (compute/io/AtomicFile.cpp).
#include <csignal>

#include <unistd.h>

extern "C" int fsync(int) {
  ::kill(::getpid(), SIGKILL);
  return -1;
}
