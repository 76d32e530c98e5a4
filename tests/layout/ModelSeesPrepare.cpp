// Compiled with compute/model's include path only: a header of compute/prepare, which depends on the
// model, must not be found from it (tests/layout/include_rule_test.sh expects this to fail).
#include "PreparedScene.h"

int main() { return 0; }
