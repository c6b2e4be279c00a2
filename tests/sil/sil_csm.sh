#!/usr/bin/env bash
# The csm vehicle over the bus: lockstep SIL (acs-fsw and acs-plant --vehicle csm, acs/imu and
# acs/jets) writes trial CSVs and summary.csv byte-identical to the direct acs-trials
# --vehicle csm, for both laws and both platform alignments (trials 4 and 5: with P = N the
# platform is lost on both for the Euler law, so invalid samples and SAFE cross the bus too),
# and for the gimbal error with its AMGB evaluated every period.
# rate_estimator.csv is the direct run's alone (it needs the FSW's telemetry in process).
# A bad --vehicle is refused in one line (exit 2); an FSW and a plant of different vehicles
# never meet: the plant says so within its discovery wait, no hang.
source "$(dirname "$0")/common.sh"
csm_matches_direct host platform-N --trials 4,5
echo "platform-N: 5 files byte-identical"
csm_matches_direct host realigned --trials 4,5 --platform-euler-deg -40,10,26
echo "realigned: 5 files byte-identical"
# The AGC's gimbal error, its AMGB refresh declared over the bus with the run.
csm_matches_direct host gimbal --error gimbal --amgb-refresh period --platform-euler-deg -40,10,26
echo "gimbal: 3 files byte-identical"

for cmd in "$bin/acs-fsw" "$bin/acs-plant" tools/sil tools/study; do
  set +e
  "$cmd" --vehicle bogus >/dev/null 2>"$tmp/err"
  rc=$?
  set -e
  [ "$rc" -eq 2 ] || fail "$cmd --vehicle bogus exited $rc, not 2"
  [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "$cmd --vehicle bogus said more than one line: $(cat "$tmp/err")"
  grep -q "'bogus' is not one of ideal|csm" "$tmp/err" || fail "$cmd: $(cat "$tmp/err")"
done

# FSW csm, plant ideal: the plant finds no FSW reading acs/state and names the vehicle.
start fsw "$bin/acs-fsw" --vehicle csm --domain "$domain"
start plant "$bin/acs-plant" --domain "$domain" --trials 1 --duration 1 --discovery-timeout-s 2
expect_exit plant 20 3 "no FSW found on DDS domain $domain .*--vehicle ideal"
echo "csm over the bus: all checks passed"
