#!/usr/bin/env bash
# A 10 s real-time run of trial 3 (90° roll, manifold error) over the bus flies the vehicle to
# its target, judged against the direct in-process run of the same trial (acs-trials):
#
#   * late torques: at most 100 of the 501 periods (20 %). A late torque leaves the plant on
#     the held torque for one period; over a lossy link at 10 % (tools/netns-sil, 49-71 late
#     of 1001 per 20 s run) every trial still converged. On an idle machine a run has 0 late,
#     on this 2-core machine under a load of 10 (other builds beside it) 51: the bound leaves
#     room for that and still fails an FSW that misses its deadlines as a rule.
#   * final error: below 1.8°, the study's settling band (2 % of the 90° initial angle), i.e.
#     the run has settled; the direct run ends at 0.143°, a silent FSW (zero torque) at 90°.
#   * with no late torque the plant applied the FSW's answer to every state, as the direct run
#     does: the final error is then the direct run's, to the digit.
#
# Latency and jitter are printed as figures of the machine, not judged.
source "$(dirname "$0")/common.sh"
max_late=100
settle_band_deg=1.8
tools/sil --domain "$domain" --mode realtime --duration 10 --trials 3 --error manifold \
  --out "$tmp/rt" | tee "$tmp/rt.log"
"$bin/acs-trials" --duration 10 --trials 3 --error manifold --out "$tmp/direct" >/dev/null ||
  fail "acs-trials (the direct reference) failed"

late=$(sed -n 's/.*realtime: \([0-9]*\) late torques of \([0-9]*\);.*/\1 \2/p' "$tmp/rt.log")
[ -n "$late" ] || fail "no real-time figures printed"
read -r late periods <<<"$late"
[ "$periods" -eq 501 ] || fail "$periods periods, not the 501 of 10 s at 50 Hz"
[ "$late" -le "$max_late" ] || fail "$late late torques of $periods (at most $max_late)"

# summary.csv: column 10 is final_error_deg (the header is checked, not assumed).
final_of() {
  awk -F, 'NR == 1 && $10 != "final_error_deg" { exit 1 } NR == 2 { print $10 }' "$1/summary.csv" ||
    fail "$1/summary.csv: column 10 is not final_error_deg"
}
final=$(final_of "$tmp/rt")
direct=$(final_of "$tmp/direct")
echo "final error ${final} deg (direct run ${direct} deg), ${late} late torques of ${periods}"
awk -v f="$final" -v b="$settle_band_deg" 'BEGIN { exit !(f < b) }' ||
  fail "final error ${final} deg is not below the settling band ${settle_band_deg} deg"
if [ "$late" -eq 0 ] && [ "$final" != "$direct" ]; then
  fail "no late torque, yet the final error ${final} deg differs from the direct run's ${direct} deg"
fi
