#!/usr/bin/env bash
# Process faults: one case per call. Each case prints one outcome line.
#   realtime-restart  real time: kill -9 the FSW at t = 5 s, restart it at 7 s; the new FSW
#                     gets the target in force, is in TRACK within 3 steps of its first
#                     state, and the trial converges
#   plant-restart     a plant run, the plant gone, a new plant: the FSW serves it unchanged
#   kill-fsw          lockstep, FSW killed -9 at a random step: the plant reports, exits != 0 in 5 s
#   kill-plant        lockstep, plant killed -9 at a random step: the FSW (--runs 1) reports,
#                     exits != 0 in 5 s
source "$(dirname "$0")/common.sh"
case_name=${2:?a case: realtime-restart, plant-restart, kill-fsw or kill-plant}

realtime_restart() {
  start fsw1 "$bin/acs-fsw" --domain "$domain" --error manifold
  start plant "$bin/acs-plant" --domain "$domain" --error manifold --mode realtime --trials 3 --out "$tmp/rt"
  sleep 5.1
  kill -KILL "$fsw1_pid"
  sleep 2
  start fsw2 "$bin/acs-fsw" --domain "$domain" --error manifold
  wait_for "$plant_pid" 30
  [ "$rc" = 0 ] || fail "realtime plant exit $rc: $(cat "$tmp/plant.err")"
  first=$(sed -n 's/.*first state at step \([0-9]*\).*/\1/p' "$tmp/fsw2.err" | head -1)
  track=$(sed -n 's/.*step \([0-9]*\): mode TRACK.*/\1/p' "$tmp/fsw2.err" | head -1)
  [ -n "$first" ] && [ -n "$track" ] || fail "restarted FSW never tracked: $(cat "$tmp/fsw2.err")"
  [ $((track - first)) -le 3 ] || fail "restarted FSW in TRACK $((track - first)) steps after its first state"
  final=$(awk -F, 'NR == 2 { print $10 }' "$tmp/rt/summary.csv")
  awk -v f="$final" 'BEGIN { exit !(f < 0.05) }' || fail "trial did not converge: final error $final deg"
  late=$(sed -n 's/.*realtime: \([0-9]*\) late torques.*/\1/p' "$tmp/plant.out")
  echo "realtime-restart: new FSW first state step $first, TRACK at step $track; $late late torques; final error $final deg"
}

plant_restart() {
  start fsw "$bin/acs-fsw" --domain "$domain" --error euler
  "$bin/acs-trials" --error euler --trials 4 --out "$tmp/direct" >/dev/null
  for n in 1 2; do
    "$bin/acs-plant" --domain "$domain" --error euler --trials 4 --out "$tmp/p$n" >/dev/null ||
      fail "plant $n failed"
    cmp -s "$tmp/p$n/trial4.csv" "$tmp/direct/euler/trial4.csv" || fail "plant $n run differs from direct"
  done
  kill -0 "$fsw_pid" 2>/dev/null || fail "the FSW exited between plants"
  echo "plant-restart: two plants in turn, one FSW: both runs byte-identical to the direct run"
}

random_delay() { awk -v r="$RANDOM" 'BEGIN { printf "%.2f", 0.5 + r / 32767 * 2.5 }'; }

# kill_one VICTIM: lockstep; one side is killed -9 at a random time mid-run and the other must
# report and exit non-zero within 5 s (the FSW knows the run length and serves one run). The
# run is an hour long (180 000 steps, about 15 s at the bus's round trip), so that the kill at
# most 3 s in always comes mid-run.
kill_one() {
  local victim=$1 survivor report
  start fsw "$bin/acs-fsw" --domain "$domain" --runs 1
  start plant "$bin/acs-plant" --domain "$domain" --error manifold --trials 6 --duration 3600
  run_started fsw
  sleep "$(random_delay)"
  if [ "$victim" = fsw ]; then
    survivor=plant; report='stalled at step [0-9]*'
  else
    survivor=fsw; report='went away after run [0-9]* step [0-9]*'
  fi
  local victim_pid=${victim}_pid
  kill -KILL "${!victim_pid}"
  local t0
  t0=$(now)
  expect_exit "$survivor" 5 failure "$report"
  echo "kill-$victim: $survivor exit $rc after $(elapsed "$t0") s ($(grep -o "$report" "$tmp/$survivor.err"))"
}

case $case_name in
  realtime-restart) realtime_restart ;;
  plant-restart) plant_restart ;;
  kill-fsw) kill_one fsw ;;
  kill-plant) kill_one plant ;;
  *) echo "unknown case '$case_name'" >&2; exit 2 ;;
esac
