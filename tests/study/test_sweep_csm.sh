#!/usr/bin/env bash
# acs-sweep --vehicle csm, on short windows (2 deg/s slews at 0.2 deg/s²):
#   samples — sweep.csv's csm columns; each window its slew plus the settling time; --jobs 1
#             and 2 byte-identical; --sample i equal to row i and its trials as long as the
#             window; a row equal to acs-trials --vehicle csm on the same target, window and
#             platform, with fixed failed jets too; drawn failures in their columns, with
#             --jobs and --sample; the flags that do not apply to the csm refused in one line;
#   mpi     — mpirun -np 1, 2 and 3 byte-identical to --jobs 1 (real OpenMPI, oversubscribed).
#   test_sweep_csm.sh samples|mpi ACS_SWEEP ACS_TRIALS
set -euo pipefail
mode=$1
bin=$2
trials=$3
source "$(dirname "$0")/../cli/bad_input.sh"
rate=2
accel=0.2
flags=(--vehicle csm --samples 6 --seed 3 --slew-rate-deg-s "$rate" --slew-accel-deg-s2 "$accel")

"$bin" "${flags[@]}" --jobs 1 --out "$out/j1" >"$out/j1.txt"
csv=$out/j1/sweep.csv

if [ "$mode" = mpi ]; then
  command -v mpirun >/dev/null || acs_require_or_skip mpirun
  if [ "$(id -u)" -eq 0 ]; then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  fi
  for np in 1 2 3; do
    env "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
      mpirun --oversubscribe --mca btl self,vader -np "$np" \
      "$bin" "${flags[@]}" --jobs 1 --out "$out/np$np" >/dev/null
    cmp "$csv" "$out/np$np/sweep.csv" || fail "mpirun -np $np differs from --jobs 1"
  done
  echo "acs-sweep --vehicle csm under mpirun: all checks passed"
  exit 0
fi

[ "$(head -1 "$csv")" = "sample,error,qdw,qdx,qdy,qdz,target_roll_deg,target_pitch_deg,target_yaw_deg,initial_angle_deg,final_error_deg,settle_s,path_ratio,max_deviation_deg,peak_torque_Nm,effort,converged,duration_s,propellant_kg,firings,max_mga_deg,imu_lost_s" ] ||
  fail "bad csm sweep.csv header: $(head -1 "$csv")"
[ "$(wc -l <"$csv")" -eq 13 ] || fail "not 6 samples x 2 laws in $csv"
awk -F, 'NR>1 && NF!=22 { exit 1 }' "$csv" || fail "a csm row without 22 columns"
# The window: angle / rate + rate / acceleration + 60 s, rounded up to the 0.1 s DAP period.
awk -F, -v r="$rate" -v a="$accel" \
  'NR>1 { w = $10 / r + r / a + 60; want = int(w * 10); if (want < w * 10 - 1e-9) want += 1
          if ($18 - want / 10 > 1e-9 || want / 10 - $18 > 1e-9) { print "row " NR ": " $18 " not " want / 10; exit 1 } }' \
  "$csv" || fail "a window is not the slew plus 60 s"
# Every settled trial settled inside its window, and the jets fired.
awk -F, 'NR>1 && ($12 != "" && $12 > $18 || $20 < 1 || $19 <= 0) { exit 1 }' "$csv" ||
  fail "a row settled past its window, or flew without firing"
grep -q "csm, each its slew + 60 s at 10 Hz" "$out/j1.txt" || fail "the summary does not state the window"

"$bin" "${flags[@]}" --jobs 2 --out "$out/j2" >/dev/null
cmp "$csv" "$out/j2/sweep.csv" || fail "--jobs 1 and 2 differ"

for i in 1 4 6; do
  "$bin" "${flags[@]}" --sample "$i" --out "$out/s$i" >/dev/null
  [ "$(grep "^$i," "$csv")" = "$(tail -n +2 "$out/s$i/sweep.csv")" ] ||
    fail "--sample $i does not reproduce its rows of the sweep"
  steps=$(awk -F, -v i="$i" '$1 == i { printf "%d", $18 * 10 + 0.5; exit }' "$csv")
  for kind in euler manifold; do
    [ "$(wc -l <"$out/s$i/$kind/sample$i.csv")" -eq $((steps + 2)) ] ||
      fail "sample$i.csv ($kind) does not span its window of $steps periods"
  done
done

# The same target, window and platform through acs-trials: the same final error, propellant
# and firings (the target travels as printed Euler angles, so to rounding).
agree() {
  local dir=$1 row target duration
  shift
  "$bin" "${flags[@]}" "$@" --out "$out/$dir" >/dev/null
  row=$(grep -m1 '^2,' "$out/$dir/sweep.csv")
  target=$(cut -d, -f7-9 <<<"$row")
  duration=$(cut -d, -f18 <<<"$row")
  "$trials" --vehicle csm --slew-rate-deg-s "$rate" --slew-accel-deg-s2 "$accel" "$@" \
    --target-euler-deg "$target" --duration "$duration" --out "$out/$dir-trials" >/dev/null
  for kind in $(awk -F, 'NR>1 { print $2 }' "$out/$dir/sweep.csv" | sort -u); do
    awk -F, -v kind="$kind" '
      function off(a, b, tol) { return a - b > tol || b - a > tol }
      FNR == 1 { next }
      NR == FNR && $1 == 2 && $2 == kind { e = $11; p = $19; f = $20; seen = 1 }
      NR != FNR && $2 == kind { if (!seen || off($10, e, 1e-9) || off($20, p, 1e-9 * p) || $21 != f) exit 1; ok = 1 }
      END { exit !ok }' "$out/$dir/sweep.csv" "$out/$dir-trials/summary.csv" ||
      fail "sample 2 ($kind, $*) differs from acs-trials --vehicle csm on its target"
  done
}
agree nominal
agree realigned --platform-euler-deg -40,10,26
# The AGC's gimbal error sweeps too, alone or with the other two.
agree gimbal --error gimbal --platform-euler-deg -40,10,26
[ "$(cut -d, -f2 "$out/gimbal/sweep.csv" | tail -n +2 | sort -u)" = gimbal ] ||
  fail "--error gimbal swept another kind"
agree all --error all --amgb-refresh period
[ "$(awk -F, 'NR>1 { print $2 }' "$out/all/sweep.csv" | sort -u | tr '\n' ' ')" = "euler gimbal manifold " ] ||
  fail "--error all did not sweep the three kinds"
cmp -s "$out/nominal/sweep.csv" "$out/realigned/sweep.csv" && fail "--platform-euler-deg changed nothing"
# A fixed failed jet is the plant's in the sweep as in acs-trials, and changes the flight.
agree failed --fail-off A1@20 --fail-on B3@40
cut -d, -f1-22 "$out/failed/sweep.csv" | tail -n +2 | cmp -s - <(tail -n +2 "$out/nominal/sweep.csv") &&
  fail "--fail-off and --fail-on changed nothing"

# The dispersed plant: inertia and initial rate drawn, their columns after the csm's; the
# drawn values are the plant's (a row differs from the nominal sweep's), --sample reproduces.
dflags=("${flags[@]}" --inertia-moment-scatter 0.05 --inertia-product-scatter 0.2 --initial-rate-deg-s 0.2
  --initial-rate-distribution ball)
"$bin" "${dflags[@]}" --jobs 2 --out "$out/d2" >/dev/null
dcsv=$out/d2/sweep.csv
[ "$(head -1 "$dcsv" | cut -d, -f18-)" = "duration_s,propellant_kg,firings,max_mga_deg,imu_lost_s,q0w,q0x,q0y,q0z,w0x,w0y,w0z,Jxx,Jyy,Jzz,Jxy,Jxz,Jyz,inertia_redraws" ] ||
  fail "bad dispersed csm header: $(head -1 "$dcsv")"
awk -F, 'NR>1 && (NF != 36 || $23 != 1 || $27 == 0 && $28 == 0 && $29 == 0) { exit 1 }' "$dcsv" ||
  fail "a dispersed csm row without its drawn rate, or not at the identity"
cut -d, -f1-17 "$dcsv" | cmp -s - <(cut -d, -f1-17 "$csv") && fail "the dispersions changed no flight"
"$bin" "${dflags[@]}" --sample 3 --out "$out/ds3" >/dev/null
[ "$(grep "^3," "$dcsv")" = "$(tail -n +2 "$out/ds3/sweep.csv")" ] ||
  fail "dispersed: --sample 3 does not reproduce its rows"

# Drawn failures: their columns, each failure empty or a jet A1-D4 failed from a time inside
# the slew (angle / rate + rate / acceleration), then the FDIR's detection (test_sweep_fdir.sh
# checks it); --jobs and --sample as for the targets.
fflags=("${flags[@]}" --fail-off-prob 0.5 --fail-on-prob 0.5)
"$bin" "${fflags[@]}" --jobs 1 --out "$out/f1" >/dev/null
fcsv=$out/f1/sweep.csv
[ "$(head -1 "$fcsv" | cut -d, -f23-)" = "fail_off_jet,fail_off_s,fail_on_jet,fail_on_s,fail_on_detected_s,fail_on_disabled" ] ||
  fail "bad failure columns: $(head -1 "$fcsv")"
awk -F, -v r="$rate" -v a="$accel" '
  function bad(jet, t) { return jet == "" ? t != "" : jet !~ /^[ABCD][1-4]$/ || t < 0 || t > $10 / r + r / a }
  NR > 1 && (NF != 28 || bad($23, $24) || bad($25, $26)) { exit 1 }' "$fcsv" ||
  fail "a failure column is not empty or a jet failed inside its slew"
awk -F, 'NR > 1 && ($23 != "" || $25 != "") { n++ } END { exit !n }' "$fcsv" ||
  fail "no sample drew a failure at probability 0.5"
"$bin" "${fflags[@]}" --jobs 2 --out "$out/f2" >/dev/null
cmp "$fcsv" "$out/f2/sweep.csv" || fail "failures: --jobs 1 and 2 differ"
"$bin" "${fflags[@]}" --sample 5 --out "$out/fs5" >/dev/null
[ "$(grep "^5," "$fcsv")" = "$(tail -n +2 "$out/fs5/sweep.csv")" ] ||
  fail "failures: --sample 5 does not reproduce its rows"

# What the csm sweep does not take, and what it bounds as acs-trials does.
check_bad "^acs-sweep: --duration does not apply to --vehicle csm: each sample's window is its slew" \
  --vehicle csm --duration 10
check_bad "^acs-sweep: --initial-attitude and --initial-euler-deg do not apply to --vehicle csm" \
  --vehicle csm --initial-attitude uniform
check_bad "^acs-sweep: --initial-attitude and --initial-euler-deg do not apply to --vehicle csm" \
  --vehicle csm --initial-euler-deg 0,10,0
printf 'initial-attitude = "uniform"\n' >"$out/set.toml"
check_bad "^acs-sweep: --dispersions: initial-attitude and --dispersions: initial-euler-deg do not apply" \
  --vehicle csm --dispersions "$out/set.toml"
check_bad "^acs-sweep: --gains does not apply to --vehicle csm" --vehicle csm --gains scalar
check_bad "^acs-sweep: --error gimbal needs --vehicle csm" --error gimbal
check_bad "^acs-sweep: --amgb-refresh applies to the gimbal error only" --vehicle csm --amgb-refresh period
check_bad "^acs-sweep: --vehicle csm runs at 10 Hz" --vehicle csm --rate 50
check_bad "^acs-sweep: --slew-rate-deg-s 5 is above 2, the fastest csm slew" --vehicle csm --slew-rate-deg-s 5
check_bad "^acs-sweep: --platform-euler-deg needs --vehicle csm" --platform-euler-deg 0,10,0
check_bad "platform-euler-deg: .*0,95,0" --vehicle csm --platform-euler-deg 0,95,0
check_bad "vehicle: 'lm' is not one of ideal|csm" --vehicle lm
check_bad "^acs-sweep: --fail-off-prob needs --vehicle csm" --fail-off-prob 0.5
check_bad "^acs-sweep: --fail-on needs --vehicle csm" --fail-on A1@3
check_bad "^acs-sweep: --fail-off excludes --fail-off-prob" --vehicle csm --fail-off A1@3 --fail-off-prob 0.5
check_bad "fail-on-prob: .*1.5" --vehicle csm --fail-on-prob 1.5
check_bad "fail-on: 'E1@3' is not JET@T" --vehicle csm --fail-on E1@3
echo "acs-sweep --vehicle csm: all checks passed"
