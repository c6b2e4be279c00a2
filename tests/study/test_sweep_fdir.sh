#!/usr/bin/env bash
# acs-sweep --vehicle csm with failed jets and the planned platform (fsw/README.md, "Failed-on
# jets" and "Platform planner"; sim/README.md, "Failed jets"):
#   every sample with a jet failed on: the FDIR's detection in its row, within the bound from
#   the failure (or from the end of its arming), the jet's set taken out, for every law that
#   ends the slew nominally; the manifold law keeping the IMU and ending the slew;
#   every sample with a jet failed off: no detection, and no law fails a slew it ends without;
#   --platform auto: every manifold sample keeps the IMU, its max |MGA| near the planner's
#   figure, which is at most asin(1/3); the flags refused as they must be.
#   test_sweep_fdir.sh ACS_SWEEP
set -euo pipefail
bin=$1
source "$(dirname "$0")/../cli/bad_input.sh"
flags=(--vehicle csm --samples 8 --seed 11 --platform auto)
bound=3.0 # [s] JetFdirLimits::kBound_s
armed=5.0 # [s] JetFdirLimits::kArmPeriods periods

"$bin" "${flags[@]}" --out "$out/nominal" >/dev/null
nominal=$out/nominal/sweep.csv
"$bin" "${flags[@]}" --fail-on-prob 1 --out "$out/on" >/dev/null
on=$out/on/sweep.csv
[ "$(head -1 "$on" | cut -d, -f23-)" = "fail_off_jet,fail_off_s,fail_on_jet,fail_on_s,fail_on_detected_s,fail_on_disabled,platform_roll_deg,platform_pitch_deg,platform_yaw_deg,planned_max_mga_deg" ] ||
  fail "bad failure and platform columns: $(head -1 "$on")"
[ "$(wc -l <"$on")" -eq 17 ] || fail "not 8 samples x 2 laws in $on"
# Columns: 2 error, 11 final_error_deg, 17 converged, 22 imu_lost_s, 25 fail_on_jet,
# 26 fail_on_s, 27 fail_on_detected_s, 28 fail_on_disabled.
# A law that does not end the slew nominally (the Euler law's tumbles) may lose the IMU or
# saturate the jets against the residual: its detection is checked only when it comes.
awk -F, -v bound="$bound" -v armed="$armed" '
  FNR == 1 { next }
  NR == FNR { ends[$1 "," $2] = $17; next }
  { from = $26 > armed ? $26 : armed
    must = ends[$1 "," $2] == 1 || $2 == "manifold"
    if ($25 == "" || $27 == "" && must || $27 != "" && ($27 < $26 || $27 - from > bound)) {
      print "row " FNR ": " $25 "@" $26 " detected at " $27; exit 1 }
    if ($27 == "") next
    n = split($28, set, "|"); hit = 0
    for (i = 1; i <= n; i++) if (set[i] == $25) hit = 1
    if (!hit || (n != 2 && n != 4)) { print "row " NR ": " $25 " not in " $28; exit 1 }
    if ($2 == "manifold" && ($17 != 1 || $22 != "")) { print "row " FNR ": manifold did not end the slew"; exit 1 } }' "$nominal" "$on" ||
  fail "a failed-on jet was not isolated within ${bound} s, or the slew did not end"

"$bin" "${flags[@]}" --fail-off-prob 1 --out "$out/off" >/dev/null
off=$out/off/sweep.csv
# The targets are the nominal sweep's (each draw has its own stream).
cmp -s <(cut -d, -f1-9 "$out/nominal/sweep.csv") <(cut -d, -f1-9 "$off") ||
  fail "the failed-off sweep flew other targets"
awk -F, 'NR > 1 && ($23 == "" || $27 != "") { exit 1 }' "$off" ||
  fail "a failed-off sample without its jet, or taken for a failed-on one"
awk -F, 'FNR == 1 { next }
  NR == FNR { ended[$1 "," $2] = $17; next }
  ended[$1 "," $2] == 1 && $17 != 1 { print $1 " " $2 " (" $23 "@" $24 ")"; exit 1 }' \
  "$out/nominal/sweep.csv" "$off" || fail "a failed-off jet made a law fail a slew it ends nominally"

# Columns: 21 max_mga_deg, 22 imu_lost_s, 26 planned_max_mga_deg (no failure columns here).
[ "$(head -1 "$nominal" | cut -d, -f18-)" = "duration_s,propellant_kg,firings,max_mga_deg,imu_lost_s,platform_roll_deg,platform_pitch_deg,platform_yaw_deg,planned_max_mga_deg" ] ||
  fail "bad --platform auto columns: $(head -1 "$nominal")"
awk -F, 'NR > 1 && ($26 > 19.4713 || $2 == "manifold" && ($22 != "" || $21 > $26 + 5)) { print "row " NR; exit 1 }' "$nominal" ||
  fail "--platform auto lost the IMU on the manifold law, or its MGA is not the planner's"

check_bad "^acs-sweep: --platform auto excludes --platform-euler-deg" --vehicle csm --platform auto \
  --platform-euler-deg 0,10,0
check_bad "^acs-sweep: --platform needs --vehicle csm" --platform auto
check_bad "platform: 'NED' is not one of N|auto" --vehicle csm --platform NED
echo "acs-sweep --vehicle csm, failed jets and --platform auto: all checks passed"
