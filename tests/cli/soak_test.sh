#!/usr/bin/env bash
# A short soak of both modes: the demo hairstyle under random gusts up to 1,000 g and turning winds
# holds its invariants (hairsketch soak exits non-zero otherwise), and a bad option is refused.
set -u
source "$(dirname "$0")/common.sh"
hairsketch="$1"

expect_ok "soak" "$hairsketch" soak --sub-steps 480 --full-strands 150 --check-every 10
grep -q "skeletons simulated: 480 sub-steps" "$work/out.txt" && pass || fail "soak prints the skeleton run"
grep -q "every strand simulated: 480 sub-steps" "$work/out.txt" && pass || fail "soak prints the full-strand run"
[ "$(grep -c ": held$" "$work/out.txt")" -eq 2 ] && pass || fail "both runs hold"
expect_error "soak modes" '--modes: expected skeleton, full or both, got "all"' "$hairsketch" soak --modes all
finish "cli.soak"
