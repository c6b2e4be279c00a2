#!/usr/bin/env bash
# tools/csm-sweep-table on a hand-written csm sweep.csv: every cell from its definition (the
# Wilson interval and the percentiles computed here with awk), and one-line errors (exit 2)
# for a missing folder, a missing column and a value that is not a number.
#   test_csm_sweep_table.sh TOOLS_DIR
set -euo pipefail
tools=$1
source "$(dirname "$0")/../cli/bad_input.sh"

header=sample,error,target_pitch_deg,initial_angle_deg,final_error_deg,settle_s,converged,propellant_kg,imu_lost_s
mkdir -p "$out/synthetic"
{
  echo "$header"
  # euler: 2 of 5 converged, propellant 1 2 3 4 10 kg, one lost the IMU
  echo "1,euler,0,10,0.01,20,1,2,"
  echo "2,euler,0,20,0.02,30,1,10,"
  echo "3,euler,0,30,40,,0,1,12.5"
  echo "4,euler,0,40,50,,0,4,"
  echo "5,euler,0,50,60,,0,3,"
  # manifold: 5 of 5 converged, propellant 1.5 kg each, none lost it
  for s in 1 2 3 4 5; do echo "$s,manifold,0,10,0.01,20,1,1.5,"; done
} >"$out/synthetic/sweep.csv"

# Wilson's 95 % interval (z = 1.96) of k of n, and a linear-interpolation percentile.
wilson() {
  awk -v k="$1" -v n="$2" 'BEGIN { z = 1.96; p = k / n; d = 1 + z * z / n;
    c = (p + z * z / (2 * n)) / d; h = z * sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d;
    printf "%.4f–%.4f", c - h, c + h }'
}
euler_low_high=$(wilson 2 5)
manifold_low_high=$(wilson 5 5)
# sorted 1 2 3 4 10: p50 at position 2 (3), p90 at 3.6 (4 + 0.6 · 6), p99 at 3.96 (4 + 0.96 · 6)
expected_euler="| synthetic | euler | 5 | 0.4000 | $euler_low_high | 3.00 / 7.60 / 9.76 | 0.2000 |"
expected_manifold="| synthetic | manifold | 5 | 1.0000 | $manifold_low_high | 1.50 / 1.50 / 1.50 | 0.0000 |"
"$tools/csm-sweep-table" "$out/synthetic" >"$out/table.md"
[ "$(sed -n 3p "$out/table.md")" = "$expected_euler" ] ||
  fail "euler row '$(sed -n 3p "$out/table.md")', not '$expected_euler'"
[ "$(sed -n 4p "$out/table.md")" = "$expected_manifold" ] ||
  fail "manifold row '$(sed -n 4p "$out/table.md")', not '$expected_manifold'"

expect 2 "missing $out/nowhere/sweep.csv" "$tools/csm-sweep-table" "$out/nowhere"
mkdir -p "$out/ideal"
cut -d, -f1-7 "$out/synthetic/sweep.csv" >"$out/ideal/sweep.csv"
expect 2 "no column 'propellant_kg'" "$tools/csm-sweep-table" "$out/ideal"
mkdir -p "$out/bad"
sed 's/^4,euler,0,40,50,,0,4,$/4,euler,0,40,50,,0,four,/' "$out/synthetic/sweep.csv" >"$out/bad/sweep.csv"
expect 2 "propellant_kg" "$tools/csm-sweep-table" "$out/bad"
echo "csm-sweep-table: every cell from its definition; bad input refused in one line"
