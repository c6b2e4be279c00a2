#!/usr/bin/env bash
# acs-sweep's command.txt records the words as typed, choice names included (not the values
# they stand for), and running it again gives the same sweep.csv and the same command.txt.
#   test_sweep_command.sh ACS_SWEEP
set -euo pipefail
bin=$1
source "$(dirname "$0")/../cli/bad_input.sh"
flags=(--vehicle csm --error both --fl off --design-inertia full --reference slew
  --slew-rate-deg-s 2 --slew-accel-deg-s2 0.2 --samples 2 --seed 5)
"$bin" "${flags[@]}" --jobs 2 --out "$out/first" >/dev/null
# The flags in the order of --help, each as given; --jobs and --out do not change sweep.csv.
want="build/bin/acs-sweep ${flags[*]}"
[ "$(cat "$out/first/command.txt")" = "$want" ] ||
  fail "command.txt is '$(cat "$out/first/command.txt")', not '$want'"
read -ra again <"$out/first/command.txt"
"$bin" "${again[@]:1}" --out "$out/again" >"$out/again.txt" 2>&1 ||
  fail "command.txt does not run: $(cat "$out/again.txt")"
cmp "$out/first/sweep.csv" "$out/again/sweep.csv" || fail "command.txt does not reproduce sweep.csv"
cmp "$out/first/command.txt" "$out/again/command.txt" || fail "the re-run records another command"
echo "acs-sweep command.txt: all checks passed"
