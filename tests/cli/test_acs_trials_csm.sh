#!/usr/bin/env bash
# acs-trials --vehicle csm: the CSM study's output layout for the three error kinds (the
# extended trial CSV, the summary's csm columns, rate_estimator.csv), the same bytes twice,
# the csm's defaults, and a clear one-line answer (exit 2) to a flag that does not fit the
# vehicle, also from acs-fsw and acs-plant. Usage: SCRIPT ACS_TRIALS ACS_FSW ACS_PLANT
set -euo pipefail
trials_bin=$1
fsw_bin=$2
plant_bin=$3
source "$(dirname "$0")/bad_input.sh"

base="t,step,qw,qx,qy,qz,wx,wy,wz,ux,uy,uz,qdw,qdx,qdy,qdz,roll_deg,pitch_deg,yaw_deg,roll_d_deg,pitch_d_deg,yaw_d_deg,error_deg"
extra="oga_cnt,iga_cnt,mga_cnt,imu_valid,on_A1,on_A2,on_A3,on_A4,on_B1,on_B2,on_B3,on_B4,on_C1,on_C2,on_C3,on_C4,on_D1,on_D2,on_D3,on_D4,propellant_kg"

"$trials_bin" --vehicle csm --error all --out "$out/r" >"$out/table.txt"
for e in euler manifold gimbal; do
  for k in 1 2 3 4 5 6; do
    f="$out/r/$e/trial$k.csv"
    [ -f "$f" ] || fail "missing $f"
    [ "$(head -1 "$f")" = "$base,$extra" ] || fail "bad header in $f"
    # 300 s at 10 Hz: rows k = 0 ... 3000, t = k·0.1 as a product (the last is exactly 300).
    [ "$(wc -l <"$f")" -eq 3002 ] || fail "$f should have a header and rows k = 0..3000"
    [ "$(awk -F, 'NR>1 && NF!=44' "$f" | wc -l)" -eq 0 ] || fail "$f has rows without 44 columns"
    [ "$(tail -1 "$f" | cut -d, -f1,2)" = "300,3000" ] || fail "$f last row is not t=300, step 3000"
    # Row 0 has used no propellant; on-times are whole ticks of 0.625 ms, 0 or 23 ... 160.
    [ "$(sed -n 2p "$f" | awk -F, '{print $44}')" = "0" ] || fail "$f row 0 holds propellant"
    bad=$(awk -F, 'NR>1 { for (i = 28; i <= 43; i++) { n = $i / 0.000625; r = int(n + 0.5);
                     if (n - r > 1e-6 || r - n > 1e-6 || (r > 0 && (r < 23 || r > 160))) print } }' "$f" | wc -l)
    [ "$bad" -eq 0 ] || fail "$f has on-times that are not 0 or 23-160 whole ticks"
  done
done
summary_header="run,error,fl,design_inertia,gains,target_roll_deg,target_pitch_deg,target_yaw_deg,initial_angle_deg,final_error_deg,settle_s,path_ratio,max_deviation_deg,peak_torque_Nm,effort,k_q,k_w,rate_hz,duration_s,propellant_kg,firings,max_mga_deg,imu_lost_s"
[ "$(head -1 "$out/r/summary.csv")" = "$summary_header" ] || fail "bad summary header"
[ "$(wc -l <"$out/r/summary.csv")" -eq 19 ] || fail "summary should have 18 rows"
# The csm's defaults: 10 Hz, 300 s, inertia-shaped gains. With P = N trial 5 loses the IMU
# for the three laws, and no other does for the manifold and gimbal laws (the Euler law strays
# into lock on 4).
[ "$(awk -F, 'NR>1 && ($18!=10 || $19!=300 || $5!="inertia")' "$out/r/summary.csv" | wc -l)" -eq 0 ] ||
  fail "a csm run is not at 10 Hz for 300 s with the csm gains"
[ "$(awk -F, 'NR>1 && $1=="trial5" && $23!=""' "$out/r/summary.csv" | wc -l)" -eq 3 ] ||
  fail "imu_lost_s should be set on trial5 for the three laws"
[ "$(awk -F, 'NR>1 && $2!="euler" && $1!="trial5" && $23!=""' "$out/r/summary.csv" | wc -l)" -eq 0 ] ||
  fail "imu_lost_s set on a manifold or gimbal trial other than trial5"
[ "$(head -1 "$out/r/rate_estimator.csv")" = "run,error,rate_error_rms_deg_s,rate_error_max_deg_s,steps" ] ||
  fail "bad rate_estimator.csv header"
[ "$(wc -l <"$out/r/rate_estimator.csv")" -eq 19 ] || fail "rate_estimator.csv should have 18 rows"
grep -q '^trial6 .*never$' "$out/table.txt" || fail "the table lacks the csm columns"

# The same bytes twice, files and table.
"$trials_bin" --vehicle csm --error all --out "$out/again" >"$out/table2.txt"
diff -r "$out/r" "$out/again" >/dev/null || fail "two direct csm runs wrote different files"
cmp -s "$out/table.txt" "$out/table2.txt" || fail "two direct csm runs printed different tables"

# The alignment changes what the IMU reads, and KALCMANU's fastest slew rate is accepted.
"$trials_bin" --vehicle csm --platform-euler-deg -40,10,26 --trials 5 --error manifold --out "$out/p" >/dev/null
[ "$(awk -F, 'NR==2 {print $23}' "$out/p/summary.csv")" = "" ] || fail "realigned trial 5 lost the IMU"
"$trials_bin" --vehicle csm --slew-rate-deg-s 2 --rate 10 --trials 1 --duration 1 >/dev/null ||
  fail "--slew-rate-deg-s 2 refused for csm"
# The ideal vehicle stays the default.
"$trials_bin" --trials 1 --duration 1 --out "$out/i1" >/dev/null
"$trials_bin" --vehicle ideal --trials 1 --duration 1 --out "$out/i2" >/dev/null
diff -r "$out/i1" "$out/i2" >/dev/null || fail "--vehicle ideal is not the default"
[ ! -e "$out/i1/rate_estimator.csv" ] || fail "the ideal vehicle wrote rate_estimator.csv"

bin=$trials_bin
check_bad "'bogus' is not one of ideal|csm" --vehicle bogus
check_bad "--slew-rate-deg-s 2.01 is above 2" --vehicle csm --slew-rate-deg-s 2.01
check_bad "runs at 10 Hz" --vehicle csm --rate 50
check_bad "--gains does not apply to --vehicle csm" --vehicle csm --gains scalar
check_bad "--platform-euler-deg needs --vehicle csm" --platform-euler-deg 1,2,3
check_bad "three finite numbers" --vehicle csm --platform-euler-deg 1,2
check_bad "whole number of control periods" --vehicle csm --duration 0.25
check_bad "^acs-trials: --error all needs --vehicle csm: the gimbal error takes the IMU's gimbal angles" --error all
check_bad "--amgb-refresh applies to the gimbal error only (--error gimbal or all)" --vehicle csm --amgb-refresh period
check_bad "'bogus' is not one of 1hz|period" --vehicle csm --error gimbal --amgb-refresh bogus
for bin in "$fsw_bin" "$plant_bin"; do
  check_bad "'bogus' is not one of ideal|csm" --vehicle bogus
  check_bad "--error gimbal needs --vehicle csm" --error gimbal
  check_bad "'all' is not one of euler|gimbal|manifold" --vehicle csm --error all
done
echo "acs-trials --vehicle csm CLI: all checks passed"
