#!/usr/bin/env bash
# tools/report's tables on hand-written sweep.csv files: the sweep table (--table) of a csm and
# an ideal sweep, a sweep folder's report (per law and per 30° bin of the rotation angle) and a
# dispersion study's report, every cell from its definition (the Wilson interval and the
# percentiles computed here with awk and by hand); one-line errors (exit 2) for a missing
# folder, an empty one, a missing column, a value that is not a number, an unknown flag and a
# folder --table does not take.
#   test_report_tables.sh TOOLS_DIR
set -euo pipefail
tools=$1
source "$(dirname "$0")/../cli/bad_input.sh"

header=sample,error,target_pitch_deg,initial_angle_deg,final_error_deg,settle_s,converged,propellant_kg,max_mga_deg,imu_lost_s
mkdir -p "$out/synthetic"
{
  echo "$header"
  # euler: 2 of 5 converged, propellant 2 10 1 4 3 kg, sample 3 lost the IMU; 10–20° holds
  # samples 1 and 2, 30–40° samples 3 to 5
  echo "1,euler,0,12,0.01,20,1,2,10,"
  echo "2,euler,0,15,0.02,30,1,10,20,"
  echo "3,euler,0,30,40,,0,1,85,12.5"
  echo "4,euler,0,35,50,,0,4,30,"
  echo "5,euler,0,38,60,,0,3,40,"
  # manifold: 5 of 5 converged, propellant 1.5 kg each, none lost it
  for s in 1 2 3 4 5; do echo "$s,manifold,0,$((s * 10)),0.01,20,1,1.5,10,"; done
} >"$out/synthetic/sweep.csv"

# Wilson's 95 % interval (z = 1.96) of k of n.
wilson() {
  awk -v k="$1" -v n="$2" 'BEGIN { z = 1.96; p = k / n; d = 1 + z * z / n;
    c = (p + z * z / (2 * n)) / d; h = z * sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d;
    printf "%.4f–%.4f", c - h, c + h }'
}
# Linear-interpolation percentiles, by hand:
# euler, sorted 1 2 3 4 10: p50 at position 2 (3), p90 at 3.6 (4 + 0.6 · 6), p99 at 3.96 (4 + 0.96 · 6)
euler="5 | 0.4000 | $(wilson 2 5) | 3.00 / 7.60 / 9.76 | 0.2000"
manifold="5 | 1.0000 | $(wilson 5 5) | 1.50 / 1.50 / 1.50 | 0.0000"

# --table: one row per folder and law; an ideal sweep beside a csm one has no csm cells.
mkdir -p "$out/ideal"
cut -d, -f1-7 "$out/synthetic/sweep.csv" >"$out/ideal/sweep.csv"
"$tools/report" --table "$out/synthetic" "$out/ideal" >"$out/table.md"
expected="| sweep | law | samples | converged | 95 % interval | propellant p50 / p90 / p99 [kg] | IMU lost |
|---|---|---|---|---|---|---|
| synthetic | euler | $euler |
| synthetic | manifold | $manifold |
| ideal | euler | 5 | 0.4000 | $(wilson 2 5) | – | – |
| ideal | manifold | 5 | 1.0000 | $(wilson 5 5) | – | – |"
[ "$(cat "$out/table.md")" = "$expected" ] || fail "--table gave
$(cat "$out/table.md")
not
$expected"

# A sweep folder's report: per law, then per 10° bin (30° falls in 30–40°, as acs-sweep bins).
# euler 10–20°, 2 10: p50 6, p90 2 + 0.9 · 8, p99 2 + 0.99 · 8; 30–40°, sorted 1 3 4: p50 3,
# p90 at position 1.8 (3 + 0.8 · 1), p99 at 1.98 (3 + 0.98 · 1)
"$tools/report" "$out/synthetic" >"$out/said"
[ "$(tail -1 "$out/said")" = "report: $out/synthetic/report.md" ] || fail "report said $(cat "$out/said")"
md=$out/synthetic/report.md
for row in "| synthetic | euler | $euler |" "| synthetic | manifold | $manifold |" \
  "| euler | 10–20 | 2 | 1.0000 | $(wilson 2 2) | 6.00 / 9.20 / 9.92 | 0.0000 |" \
  "| euler | 20–30 | 0 | – | – | – | – |" \
  "| euler | 30–40 | 3 | 0.0000 | $(wilson 0 3) | 3.00 / 3.80 / 3.98 | 0.3333 |" \
  "| manifold | 30–40 | 1 | 1.0000 | $(wilson 1 1) | 1.50 / 1.50 / 1.50 | 0.0000 |" \
  "| manifold | 170–180 | 0 | – | – | – | – |"; do
  grep -qxF -- "$row" "$md" || fail "report.md lacks '$row'"
done
for png in sweep_error sweep_map sweep_convergence sweep_convergence_angle sweep_propellant; do
  [ -s "$out/synthetic/$png.png" ] && grep -qF "]($png.png)" "$md" || fail "report lacks $png.png"
done

# A dispersion study's report: each level by its name and the flags the levels differ in.
for level in level-0 level-1; do
  mkdir -p "$out/study/$level"
  cp "$out/synthetic/sweep.csv" "$out/study/$level/"
done
echo "build/bin/acs-sweep --vehicle csm --samples 5" >"$out/study/level-0/command.txt"
echo "build/bin/acs-sweep --vehicle csm --samples 5 --com-offset-m 0.05" >"$out/study/level-1/command.txt"
"$tools/report" "$out/study" >/dev/null
for row in "| level-0 | none | euler | $euler |" "| level-1 | com-offset-m 0.05 | manifold | $manifold |" \
  "| level-1 | euler | 5 | 60 | never | \`build/bin/acs-sweep --vehicle csm --samples 5 --com-offset-m 0.05 --sample 5 --out results/sample5\` |"; do
  grep -qxF -- "$row" "$out/study/report.md" || fail "the study's report.md lacks '$row'"
done

expect 2 "no such folder: $out/nowhere" "$tools/report" --table "$out/nowhere"
mkdir -p "$out/empty"
expect 2 "$out/empty has neither summary.csv" "$tools/report" "$out/empty"
expect 2 "unrecognized arguments: --bogus" "$tools/report" --bogus "$out/synthetic"
expect 2 "one DIR without --table, not 2" "$tools/report" "$out/synthetic" "$out/ideal"
expect 2 "--table takes acs-sweep folders .*; $out/study is a dispersion folder" \
  "$tools/report" --table "$out/study"
mkdir -p "$out/no-imu"
cut -d, -f1-9 "$out/synthetic/sweep.csv" >"$out/no-imu/sweep.csv"
expect 2 "no column 'imu_lost_s'" "$tools/report" --table "$out/no-imu"
mkdir -p "$out/bad"
sed 's/^4,euler,0,35,50,,0,4,30,$/4,euler,0,35,50,,0,four,30,/' "$out/synthetic/sweep.csv" >"$out/bad/sweep.csv"
expect 2 "sweep.csv line 5, column propellant_kg: 'four' is not a number" \
  "$tools/report" --table "$out/bad"
echo "report tables: every cell from its definition; bad input refused in one line"
