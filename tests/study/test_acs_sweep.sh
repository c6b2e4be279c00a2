#!/usr/bin/env bash
# acs-sweep: a byte-identical sweep.csv whatever --jobs is, its layout, the grid, the command
# it records, and a clear one-line answer (exit 2) to bad input.
set -euo pipefail
bin=$1
source "$(dirname "$0")/../cli/bad_input.sh"

# Short trials keep it fast; initial rates exercise the second draw per sample.
for jobs in 1 2; do
  "$bin" --samples 60 --seed 11 --duration 2 --initial-rate-deg-s 2 --jobs "$jobs" \
    --out "$out/j$jobs" >"$out/summary$jobs.txt"
done
cmp "$out/j1/sweep.csv" "$out/j2/sweep.csv" || fail "sweep.csv differs between --jobs 1 and 2"
csv=$out/j1/sweep.csv
[ "$(head -1 "$csv")" = "sample,error,qdw,qdx,qdy,qdz,target_roll_deg,target_pitch_deg,target_yaw_deg,initial_angle_deg,final_error_deg,settle_s,path_ratio,max_deviation_deg,peak_torque_Nm,effort,converged" ] ||
  fail "bad sweep.csv header"
[ "$(wc -l <"$csv")" -eq 121 ] || fail "expected 60 targets x 2 error kinds = 120 rows"
# Rows ordered by (sample, error): sample n on rows 2n and 2n+1, euler first.
awk -F, 'NR>1 { n=int(NR/2); k=(NR%2==0)?"euler":"manifold";
                if ($1!=n || $2!=k) { print "row " NR; exit 1 } }' "$csv" || fail "rows out of order"
awk -F, 'NR>1 && NF!=17 { exit 1 }' "$csv" || fail "a row without 17 columns"
awk -F, 'NR>1 && $17!=0 && $17!=1 { exit 1 }' "$csv" || fail "converged is not 0 or 1"
grep -q '^|pitch| >= 89 deg' "$out/summary1.txt" || fail "no |pitch| bin in the summary"
grep -q 'trials/s$' "$out/summary1.txt" || fail "no trials/s in the summary"
# Without initial rates the targets are the same (one stream, rates drawn after targets).
"$bin" --samples 60 --seed 11 --duration 2 --error manifold --out "$out/norate" >/dev/null
[ "$(cut -d, -f1-6 "$out/norate/sweep.csv")" = "$(grep -v ',euler,' "$csv" | cut -d, -f1-6)" ] ||
  fail "the targets depend on --initial-rate-deg-s or --error"

# DIR/command.txt gives the same sweep.csv again (the flags that matter, none that do not).
[ "$(cat "$out/j1/command.txt")" = "build/bin/acs-sweep --duration 2 --samples 60 --seed 11 --initial-rate-deg-s 2" ] ||
  fail "command.txt is not the sweep's command: $(cat "$out/j1/command.txt")"
read -ra again <"$out/j1/command.txt"
"$bin" "${again[@]:1}" --out "$out/again" >/dev/null
cmp "$out/j1/sweep.csv" "$out/again/sweep.csv" || fail "command.txt does not reproduce sweep.csv"

# The grid at 30°: angles 30 … 180 by pitches 0 … min(angle, 90): 2+3+4 + 3×4 = 21 targets.
"$bin" --grid --grid-step-deg 30 --duration 1 --out "$out/grid" >/dev/null
[ "$(wc -l <"$out/grid/sweep.csv")" -eq 43 ] || fail "the 30° grid should have 21 targets"

check_bad "not a whole number in \[1, 100000000\]" --samples 0
check_bad "not an integer in \[0, 2^64 - 1\]" --seed -1
check_bad "not an integer in \[0, 2^64 - 1\]" --seed 18446744073709551616
check_bad "excludes" --grid --samples 5
check_bad "requires --grid" --grid-step-deg 10
check_bad "does not divide 90" --grid --grid-step-deg 7
check_bad "not a decimal number in \[0, 500\]" --initial-rate-deg-s nan
check_bad "not a decimal number in \[0, 500\]" --initial-rate-deg-s -1
check_bad "not a whole number in \[1, 1024\]" --jobs 0
check_bad "whole number of control periods" --duration 0.015
check_bad "one of euler|gimbal|manifold|both|all" --error foo
check_bad "not a decimal number in (0, 1e12]" --kq 0
check_bad "not expected" --trials 1
check_bad "cannot create the folder" --out /dev/null/x
check_bad "not a sample of this sweep (1 to 1000)" --sample 1001
check_bad "not a sample of this sweep (1 to 21)" --grid --grid-step-deg 30 --sample 22
check_bad "not an integer in \[1, 2^64 - 1\]" --sample x
echo "acs-sweep: all checks passed"
