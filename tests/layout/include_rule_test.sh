#!/usr/bin/env bash
# The dependency rule is a compile error: with the include path a target of compute/model builds
# with (given after the compiler), a model header compiles and a header of compute/prepare (above
# the model) is not found. Exits non-zero if either does otherwise.
set -u
here="$(cd "$(dirname "$0")" && pwd)"
compiler="$1"
shift
if ! "$compiler" -std=c++20 -fsyntax-only "$@" "$here/ModelSeesModel.cpp"; then
  echo "FAIL: a model header did not compile with the model's own include path"
  exit 1
fi
if output=$("$compiler" -std=c++20 -fsyntax-only "$@" "$here/ModelSeesPrepare.cpp" 2>&1); then
  echo "FAIL: compute/model could include compute/prepare's PreparedScene.h"
  exit 1
fi
if ! grep -q "PreparedScene.h: No such file or directory" <<<"$output"; then
  echo "FAIL: the bad include failed for another reason:"
  echo "$output"
  exit 1
fi
echo "compute/model cannot include compute/prepare: $(grep -m1 'No such file' <<<"$output")"
