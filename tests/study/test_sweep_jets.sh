#!/usr/bin/env bash
# acs-sweep --vehicle csm with the vehicle's own dispersions (centre of mass, jet thrust,
# direction, valve delay, on-time error), on short windows (2 deg/s slews): their columns and
# drawn values; --jobs 1 and 2 and --sample i byte-identical; each quantity from its own
# stream; the dispersion file as the flags; bad values and the ideal vehicle refused in one
# line; and at the README's level 2 the manifold law converging wherever it does nominally.
#   test_sweep_jets.sh ACS_SWEEP
set -euo pipefail
bin=$1
source "$(dirname "$0")/../cli/bad_input.sh"
flags=(--vehicle csm --samples 6 --seed 3 --slew-rate-deg-s 2 --slew-accel-deg-s2 0.2)
jets=(--com-offset-m 0.1 --jet-thrust-scatter 0.05 --jet-misalignment-deg 1 --valve-delay-ms 4
  --min-impulse-scatter 0.2)

"$bin" "${flags[@]}" --jobs 1 --out "$out/nominal" >/dev/null
"$bin" "${flags[@]}" "${jets[@]}" --jobs 1 --out "$out/j1" >/dev/null
csv=$out/j1/sweep.csv
header="com_x_m,com_y_m,com_z_m"
for quantity in thrust_scale misalignment_deg valve_delay_ms on_error_ms; do
  for jet in A1 A2 A3 A4 B1 B2 B3 B4 C1 C2 C3 C4 D1 D2 D3 D4; do
    header+=",${quantity}_$jet"
  done
done
[ "$(head -1 "$csv" | cut -d, -f23-)" = "$header" ] || fail "bad jet columns: $(head -1 "$csv")"
[ "$(head -1 "$csv" | cut -d, -f1-22)" = "$(head -1 "$out/nominal/sweep.csv")" ] ||
  fail "the jet columns do not follow the csm's"
# Columns 23-25 the offset, 26-41 thrust, 42-57 misalignment, 58-73 delay, 74-89 error: each
# plausible for its 1-sigma (6 sigma) and not all nominal.
awk -F, '
  function abs(x) { return x < 0 ? -x : x }
  NR == 1 { next }
  NF != 89 { print "row " NR ": " NF " columns"; exit 1 }
  { for (c = 23; c <= 25; c++) if (abs($c) > 0.6) { print "offset " $c; exit 1 }
    for (c = 26; c <= 41; c++) if (abs($c - 1) > 0.3) { print "thrust " $c; exit 1 }
    for (c = 42; c <= 57; c++) if ($c < 0 || $c > 6 * 1.42) { print "misalignment " $c; exit 1 }
    for (c = 58; c <= 73; c++) if ($c < 0 || $c >= 4) { print "delay " $c; exit 1 }
    for (c = 74; c <= 89; c++) if (abs($c) > 6 * 2.8) { print "error " $c; exit 1 }
    if ($26 == 1 || $42 == 0 || $58 == 0 || $74 == 0) { print "row " NR " not dispersed"; exit 1 } }' \
  "$csv" || fail "a drawn jet value out of its range"
cut -d, -f1-17 "$csv" | cmp -s - <(cut -d, -f1-17 "$out/nominal/sweep.csv") &&
  fail "the jets' dispersions changed no flight"

# The rule is on the values: the five flags at 0 are the nominal sweep, to the byte.
"$bin" "${flags[@]}" --com-offset-m 0 --jet-thrust-scatter 0 --jet-misalignment-deg 0 \
  --valve-delay-ms 0 --min-impulse-scatter 0 --out "$out/zero" >/dev/null
cmp "$out/zero/sweep.csv" "$out/nominal/sweep.csv" || fail "the jet flags at 0 are not the nominal sweep"

"$bin" "${flags[@]}" "${jets[@]}" --jobs 2 --out "$out/j2" >/dev/null
cmp "$csv" "$out/j2/sweep.csv" || fail "--jobs 1 and 2 differ"
for i in 2 5; do
  "$bin" "${flags[@]}" "${jets[@]}" --sample "$i" --out "$out/s$i" >/dev/null
  [ "$(grep "^$i," "$csv")" = "$(tail -n +2 "$out/s$i/sweep.csv")" ] ||
    fail "--sample $i does not reproduce its rows"
done

# Each quantity from its own stream: dispersed alone, its columns are the same draws, and the
# others nominal.
alone() {
  local name=$1 first=$2 last=$3
  shift 3
  "$bin" "${flags[@]}" "$@" --out "$out/$name" >/dev/null
  cmp -s <(cut -d, -f"$first-$last" "$csv") <(cut -d, -f"$first-$last" "$out/$name/sweep.csv") ||
    fail "$name alone draws other values than with the other dispersions"
  awk -F, -v f="$first" -v l="$last" 'NR > 1 { for (c = 23; c <= 89; c++) if ((c < f || c > l) &&
      $c != (c >= 26 && c <= 41 ? 1 : 0)) exit 1 }' "$out/$name/sweep.csv" ||
    fail "$name alone moved another quantity off nominal"
}
alone com 23 25 --com-offset-m 0.1
alone thrust 26 41 --jet-thrust-scatter 0.05
alone direction 42 57 --jet-misalignment-deg 1
alone delay 58 73 --valve-delay-ms 4
alone error 74 89 --min-impulse-scatter 0.2

# The dispersion file's keys are the flags' names; its sweep is the flags' sweep.
printf 'com-offset-m = 0.1\njet-thrust-scatter = 0.05\njet-misalignment-deg = 1\nvalve-delay-ms = 4\nmin-impulse-scatter = 0.2\n' \
  >"$out/jets.toml"
"$bin" "${flags[@]}" --dispersions "$out/jets.toml" --out "$out/file" >/dev/null
cmp "$csv" "$out/file/sweep.csv" || fail "the dispersion file's sweep differs from the flags'"
grep -q -- "--valve-delay-ms 4" "$out/file/command.txt" || fail "command.txt lacks the file's keys"

for flag in --com-offset-m --jet-thrust-scatter --jet-misalignment-deg --valve-delay-ms \
  --min-impulse-scatter; do
  check_bad "^acs-sweep: $flag: '-0.1' is not a decimal number in \[0, " --vehicle csm "$flag" -0.1
  check_bad "^acs-sweep: $flag: 'nan' is not a decimal number in \[0, " --vehicle csm "$flag" nan
  check_bad "^acs-sweep: $flag needs --vehicle csm: the ideal vehicle has no jets" "$flag" 0.01
done
check_bad "jet-thrust-scatter: '0.3' is not a decimal number in \[0, 0.2\]" --vehicle csm \
  --jet-thrust-scatter 0.3
check_bad "valve-delay-ms: '60' is not a decimal number in \[0, 50\]" --vehicle csm --valve-delay-ms 60
check_bad "^acs-sweep: --dispersions: com-offset-m needs --vehicle csm" --dispersions "$out/jets.toml"
printf 'valve-delay-ms = -2\n' >"$out/bad.toml"
check_bad "^acs-sweep: --dispersions .*valve-delay-ms: '-2' is not a decimal number in \[0, 50\]" \
  --vehicle csm --dispersions "$out/bad.toml"

# The FSW copes: at level 2 (and the 0.5 deg/s slews of the README's sweep) the manifold law
# converges on every sample it converges on nominally.
level2=(--vehicle csm --samples 20 --seed 1 --jobs 2 --error manifold)
"$bin" "${level2[@]}" --out "$out/l2-nominal" >/dev/null
"$bin" "${level2[@]}" "${jets[@]}" --out "$out/l2" >/dev/null
lost=$(join -t, <(awk -F, 'NR > 1 && $17 == 1 { print $1 }' "$out/l2-nominal/sweep.csv" | sort) \
  <(awk -F, 'NR > 1 && $17 == 0 { print $1 }' "$out/l2/sweep.csv" | sort) | tr '\n' ' ')
[ -z "$lost" ] || fail "at level 2 the manifold law loses samples $lost it converges on nominally"
[ "$(awk -F, 'NR > 1 && $17 == 1' "$out/l2-nominal/sweep.csv" | wc -l)" -ge 15 ] ||
  fail "the nominal manifold law converges on fewer than 15 of 20"
echo "acs-sweep --vehicle csm, the jets' dispersions: all checks passed"
