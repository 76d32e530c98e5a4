#!/usr/bin/env bash
# End-to-end checks of importing and exporting real files: the published groom
# ../shared/data/Bangs_100.hair on its head Bangs_head.ply imports, renders, animates and exports;
# a round trip .hair -> scene -> .hair keeps every point; USD exports are read back with Pixar's
# usd-core; bad groom and head files fail naming the file and byte or line, with no file written.
# Parts that need ../shared/data or the pxr module skip with a message when they are absent.
# Usage: import_test.sh PATH/TO/hairsketch FOLDER/OF/THIS/SCRIPT SHARED/DATA/FOLDER
set -u
hairsketch="$1"
here="$2"
data="$3"
source "$(dirname "$0")/common.sh"
python=$(command -v python3 || true)

# ---- bad input: no data needed ----
printf 'plx\nformat ascii 1.0\n' > "$work/bad.ply"
printf 'HAIR' > "$work/short.hair"
printf 'XXXX0000000000000000000000000000' > "$work/magic.hair"
printf '\x01\x00\x00\x00\x05\x00\x00\x00' > "$work/truncated.data"
cp "$work/bad.ply" "$work/head.ply"
expect_error "truncated cyHair" "short.hair: byte 4: expected hair count" \
  "$hairsketch" import "$work/short.hair" --head "$work/head.ply" --out "$work/none.json"
expect_error "wrong magic" "magic.hair: byte 0: expected the magic \"HAIR\"" \
  "$hairsketch" import "$work/magic.hair" --head "$work/head.ply" --out "$work/none.json"
expect_error "truncated USC" "truncated.data: byte 4: expected a point count for strand 0" \
  "$hairsketch" import "$work/truncated.data" --head "$work/head.ply" --out "$work/none.json"
expect_error "groom extension" "expected a groom file ending in .hair" \
  "$hairsketch" import "$work/bad.ply" --head "$work/head.ply" --out "$work/none.json"
# A header promising three billion strands, a NaN in a USC file, a PLY with an unknown property type.
{ printf 'HAIR\x00\x5e\xd0\xb2\x00\x5e\xd0\xb2\x03\x00\x00\x00'; head -c 116 /dev/zero; } > "$work/billions.hair"
expect_error "billions of strands" "header promises 3000000000 strands" \
  "$hairsketch" import "$work/billions.hair" --head "$work/head.ply" --out "$work/none.json"
{ printf '\x01\x00\x00\x00\x02\x00\x00\x00'; head -c 12 /dev/zero; printf '\x00\x00\xc0\x7f'; head -c 8 /dev/zero; } \
  > "$work/nan.data"
expect_error "NaN point" "nan.data: byte 20: expected finite coordinates for point 1 of strand 0" \
  "$hairsketch" import "$work/nan.data" --head "$work/head.ply" --out "$work/none.json"
{ printf '\x01\x00\x00\x00\x02\x00\x00\x00'; head -c 24 /dev/zero; } > "$work/tiny.data"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty half x\n' > "$work/half.ply"
expect_error "unknown PLY type" "half.ply:4: expected a property type" \
  "$hairsketch" import "$work/tiny.data" --head "$work/half.ply" --out "$work/none.json"
expect_error "bad head" "head.ply:1: expected the magic line 'ply'" \
  "$hairsketch" import "$work/tiny.data" --head "$work/head.ply" --out "$work/none.json"
[ -e "$work/none.json" ] && fail "a failed import wrote its scene" || pass

if [ ! -f "$data/Bangs_100.hair" ] || [ ! -f "$data/Bangs_head.ply" ]; then
  echo "SKIP: $data lacks Bangs_100.hair or Bangs_head.ply (third-party data); checked bad input only"
  echo "import_test: $passes passed, $failures failed"
  [ "$failures" -eq 0 ]
  exit
fi
groom="$data/Bangs_100.hair"
head="$data/Bangs_head.ply"
common=(--head "$head" --scale 0.001 --up x --front -y --cluster-radius 0.03)

expect_error "bad up axis" "--up: expected x, y, z, -x, -y or -z" \
  "$hairsketch" import "$groom" --head "$head" --up w --out "$work/none.json"
[ -e "$work/none.json" ] && fail "a failed import wrote its scene" || pass
expect_error "a scale past the float range" "Bangs_100.hair: strand 0, point 0: (" \
  "$hairsketch" import "$groom" --head "$head" --scale 1e37 --up x --front -y --out "$work/none.json"
grep -q "times --scale 1e+37 is past the range of a float" "$work/out.txt" && pass || fail "the overflow names the scale"
[ -e "$work/none.json" ] && fail "an overflowing import wrote its scene" || pass

# ---- import with the default root rules: some roots are snapped onto the head ----
expect_ok "import" "$hairsketch" import "$groom" "${common[@]}" --out "$work/bangs.json"
cat "$work/out.txt"
grep -q "imported: 100 strands in" "$work/out.txt" && pass || fail "import keeps all 100 strands"
[ -s "$work/bangs.json" ] && pass || fail "import wrote its scene"
expect_ok "render" "$hairsketch" render "$work/bangs.json" --size 320x180 --out "$work/bangs.png"
[ -s "$work/bangs.png" ] && pass || fail "render wrote the picture"
expect_ok "play" "$hairsketch" play "$work/bangs.json" --frames 6 --size 160x96 --out "$work/frames"
[ -s "$work/frames/frame-00005.png" ] && pass || fail "play wrote 6 frames"

# ---- round trip at rest: every point back within 1e-5 m (roots kept: tolerance = max distance) ----
expect_ok "import keeping roots" "$hairsketch" import "$groom" "${common[@]}" --root-tolerance 0.02 \
  --out "$work/exact.json"
grep -q "roots snapped onto the head: 0 " "$work/out.txt" && pass || fail "no root snapped"
expect_ok "export control points" "$hairsketch" export "$work/exact.json" --format hair --points control \
  --out "$work/exact.hair"
if [ -n "$python" ]; then
  expect_ok "round trip" "$python" "$here/compare_hair.py" "$groom" "$work/exact.hair" --scale 0.001 --up x --front=-y \
    --tolerance 1e-5
  cat "$work/out.txt"
  # With snapping, every point but the roots is still exact.
  expect_ok "export snapped" "$hairsketch" export "$work/bangs.json" --format hair --points control \
    --out "$work/snapped.hair"
  expect_ok "round trip, snapped roots" "$python" "$here/compare_hair.py" "$groom" "$work/snapped.hair" \
    --scale 0.001 --up x --front=-y --tolerance 1e-5 --skip-roots
  cat "$work/out.txt"
else
  echo "SKIP: python3 is absent; round-trip comparison not run"
fi

# ---- USD: at rest and animated, read back with usd-core ----
expect_ok "export usd" "$hairsketch" export "$work/bangs.json" --format usd --out "$work/bangs.usda"
expect_ok "export hair" "$hairsketch" export "$work/bangs.json" --format hair --out "$work/bangs.hair"
expect_ok "export usd frames" "$hairsketch" export "$work/bangs.json" --format usd --frames 4 --out "$work/anim.usda"
expect_ok "export hair frame" "$hairsketch" export "$work/bangs.json" --format hair --frame 3 --out "$work/frame3.hair"
expect_error "frames need usd" "--frames: expected --format usd" \
  "$hairsketch" export "$work/bangs.json" --format hair --frames 4 --out "$work/no.hair"
expect_error "points option" "--points: expected \"render\" or \"control\"" \
  "$hairsketch" export "$work/bangs.json" --points spline --out "$work/no.hair"
[ -e "$work/no.hair" ] && fail "a failed export wrote a file" || pass
if [ -n "$python" ]; then
  "$python" "$here/usd_check.py" "$work/bangs.usda" --hair "$work/bangs.hair" > "$work/out.txt" 2>&1
  status=$?
  if [ "$status" -eq 77 ]; then
    cat "$work/out.txt"
  else
    [ "$status" -eq 0 ] && pass || fail "usd-core reads the rest export"; cat "$work/out.txt"
    "$python" "$here/usd_check.py" "$work/anim.usda" --samples 4 --hair "$work/frame3.hair" --hair-frame 3 \
      > "$work/out.txt" 2>&1 && pass || fail "usd-core reads the animated export"
    cat "$work/out.txt"
  fi
fi

finish import_test
