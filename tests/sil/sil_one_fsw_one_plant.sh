#!/usr/bin/env bash
# A run has exactly one FSW and one plant (interfaces/ICD.md, "One FSW, one plant"). One case
# per call; each prints one outcome line.
#   two-fsws       two FSWs (euler, manifold) on the domain: the plant's run is refused (exit
#                  3), naming the domain and both; a second FSW started mid-run stops the
#                  plant likewise (a failure)
#   two-plants     two plants started together on one FSW: one is served (byte-identical to
#                  the direct run), the other's run is refused by the FSW (exit 3) with a
#                  message naming the first; the FSW logs and counts the refusal, then serves
#                  a next plant correctly
#   second-plant   a second plant's target and state while a run is in progress: refused,
#                  the first plant's target kept, both counted in its telemetry (sil_probe)
#   abandoned      without --duration: a run completed, a run abandoned by its plant (the FSW
#                  paused with SIGSTOP) and a run whose plant was killed: the FSW's summary
#                  line counts 1 completed, 2 aborted, the last with its run and step
#   replaced       a plant killed -9 mid-run and a new one started at once, before the first
#                  one's lease runs out: the new one is served (byte-identical), the run of
#                  the killed one counted as aborted
source "$(dirname "$0")/common.sh"
case_name=${2:?a case: two-fsws, two-plants, second-plant, abandoned or replaced}

# expect_failure NAME LIMIT_S: the process NAME exits non-zero within LIMIT_S seconds.
expect_failure() {
  local pid_var=${1}_pid
  wait_for "${!pid_var}" "$2"
  [ "$rc" != 0 ] && [ "$rc" != timeout ] || fail "$1: exit $rc, expected a failure: $(cat "$tmp/$1.err")"
}

# names FILE PID...: FILE names each participant "... (pid PID on ...)" and the domain.
names() {
  local file=$1 pid
  shift
  grep -q "domain $domain" "$file" || fail "$file does not name domain $domain: $(cat "$file")"
  for pid in "$@"; do
    grep -q "(pid $pid on " "$file" || fail "$file does not name pid $pid: $(cat "$file")"
  done
}

two_fsws() {
  start fsw1 "$bin/acs-fsw" --domain "$domain" --error euler
  start fsw2 "$bin/acs-fsw" --domain "$domain" --error manifold
  sleep 1
  start plant "$bin/acs-plant" --domain "$domain" --error manifold --trials 3,4 --out "$tmp/out"
  wait_for "$plant_pid" 15
  [ "$rc" = "$ACS_EXIT_NO_PEER" ] || fail "plant: exit $rc with two FSWs, not $ACS_EXIT_NO_PEER: $(cat "$tmp/plant.err")"
  names "$tmp/plant.err" "$fsw1_pid" "$fsw2_pid"
  grep -q "refused run [0-9]*: another FSW is on DDS domain $domain" "$tmp/plant.err" ||
    fail "the plant was not told by an FSW: $(cat "$tmp/plant.err")"
  [ ! -e "$tmp/out/summary.csv" ] || fail "a summary was written with two FSWs"
  local at_start
  at_start="exit $rc: $(cat "$tmp/plant.err")"
  kill -TERM "$fsw2_pid"
  wait_for "$fsw2_pid" 5
  local runs_before
  runs_before=$(grep -c "first state at step" "$tmp/fsw1.err" || true)
  start long "$bin/acs-plant" --domain "$domain" --error euler --trials 6 --duration 600
  run_started fsw1 $((runs_before + 1))
  sleep 0.5
  kill -0 "$long_pid" 2>/dev/null || fail "the plant failed with one FSW: $(cat "$tmp/long.err")"
  start fsw3 "$bin/acs-fsw" --domain "$domain" --error manifold
  local t0
  t0=$(now)
  expect_failure long 10
  names "$tmp/long.err" "$fsw1_pid" "$fsw3_pid"
  echo "two-fsws: at start, plant $at_start; a second FSW mid-run: plant exit $rc after $(elapsed "$t0") s: $(cat "$tmp/long.err")"
}

two_plants() {
  start fsw "$bin/acs-fsw" --domain "$domain" --error manifold
  # 300 s trials (15 001 steps, 1-2 s each at the bus's round trip, more under a sanitizer):
  # the first plant's run is still in progress when the other's first state comes, even when
  # one of them starts a second late on a loaded machine.
  "$bin/acs-trials" --error manifold --trials 2,3,4 --duration 300 --out "$tmp/direct" >/dev/null
  sleep 1
  start p1 "$bin/acs-plant" --domain "$domain" --error manifold --trials 3,4 --duration 300 --out "$tmp/p1"
  start p2 "$bin/acs-plant" --domain "$domain" --error manifold --trials 2 --duration 300 --out "$tmp/p2"
  wait_for "$p1_pid" 90
  local rc1=$rc
  wait_for "$p2_pid" 90
  local rc2=$rc
  local winner loser
  if [ "$rc1" = 0 ] && [ "$rc2" = "$ACS_EXIT_NO_PEER" ]; then
    winner=p1 loser=p2
  elif [ "$rc2" = 0 ] && [ "$rc1" = "$ACS_EXIT_NO_PEER" ]; then
    winner=p2 loser=p1
  else
    fail "expected exactly one plant served, the other refused (exit $ACS_EXIT_NO_PEER): exits $rc1 and $rc2: $(cat "$tmp/p1.err" "$tmp/p2.err")"
  fi
  local csv
  for csv in "$tmp/$winner"/trial*.csv; do
    cmp -s "$csv" "$tmp/direct/manifold/$(basename "$csv")" || fail "the plant served differs from direct: $csv"
  done
  local winner_pid=${winner}_pid loser_pid=${loser}_pid
  grep -q "refused run [0-9]*: it serves another plant" "$tmp/$loser.err" ||
    fail "the refused plant was not told so by the FSW: $(cat "$tmp/$loser.err")"
  names "$tmp/$loser.err" "${!winner_pid}"
  grep -q "refusing the runs, states and targets of 'acs-plant (pid ${!loser_pid} on " "$tmp/fsw.err" ||
    fail "the FSW does not name the plant it refused: $(cat "$tmp/fsw.err")"
  "$bin/acs-plant" --domain "$domain" --error manifold --trials 2 --duration 300 --out "$tmp/next" >/dev/null ||
    fail "the next plant failed"
  cmp -s "$tmp/next/trial2.csv" "$tmp/direct/manifold/trial2.csv" || fail "the next plant differs from direct"
  kill -TERM "$fsw_pid" || fail "the FSW is gone: $(cat "$tmp/fsw.err")"
  wait_for "$fsw_pid" 5
  grep -q ", 1 run refused" "$tmp/fsw.err" ||
    fail "the FSW's summary does not count the refusal: $(tail -1 "$tmp/fsw.err")"
  echo "two-plants: $winner served (byte-identical), $loser exit $([ $winner = p1 ] && echo "$rc2" || echo "$rc1"): $(cat "$tmp/$loser.err"); next plant byte-identical; FSW: $(tail -1 "$tmp/fsw.err")"
}

second_plant() {
  start fsw "$bin/acs-fsw" --domain "$domain" --error manifold
  "$bin/sil_probe" "$domain" second-plant || fail "second-plant probe"
  kill -0 "$fsw_pid" 2>/dev/null || fail "the FSW died"
  kill -TERM "$fsw_pid" || fail "the FSW is gone: $(cat "$tmp/fsw.err")"
  wait_for "$fsw_pid" 5
  grep -q "1 state and 2 targets of another plant refused, 1 run refused" "$tmp/fsw.err" ||
    fail "the FSW's summary does not count plant B's state, two targets and run: $(tail -1 "$tmp/fsw.err")"
}

abandoned() {
  start fsw "$bin/acs-fsw" --domain "$domain" --error manifold
  "$bin/acs-plant" --domain "$domain" --error manifold --trials 3 >/dev/null || fail "the normal run failed"
  # Abandoned: the FSW paused at a random step; the plant gives up after its 2 s torque timeout.
  start paused "$bin/acs-plant" --domain "$domain" --error manifold --trials 6 --duration 600
  run_started fsw 2
  sleep "$(awk -v r="$RANDOM" 'BEGIN { printf "%.2f", 0.5 + r / 32767 * 1.5 }')"
  kill -STOP "$fsw_pid"
  expect_failure paused 10
  kill -CONT "$fsw_pid"
  sleep 1  # the FSW notices the plant gone before the next one comes
  local run step
  run=$(sed -n 's/.*no torque for run \([0-9]*\) step \([0-9]*\).*/\1/p' "$tmp/paused.err")
  step=$(sed -n 's/.*no torque for run \([0-9]*\) step \([0-9]*\).*/\2/p' "$tmp/paused.err")
  [ -n "$run" ] && [ -n "$step" ] || fail "the plant did not report its stall: $(cat "$tmp/paused.err")"
  # Killed: no end of service either; the FSW notices when its lease (2 s) runs out.
  start killed "$bin/acs-plant" --domain "$domain" --error manifold --trials 6 --duration 600
  run_started fsw 3
  sleep 0.5
  kill -KILL "$killed_pid"
  wait_for "$killed_pid" 5
  sleep 3
  kill -TERM "$fsw_pid"
  wait_for "$fsw_pid" 5
  [ "$rc" = 0 ] || fail "the FSW exit $rc: $(cat "$tmp/fsw.err")"
  local line
  line=$(tail -1 "$tmp/fsw.err")
  echo "$line" | grep -q ", 1 runs completed, 2 aborted (the last: run [0-9]* after step [0-9]*)" ||
    fail "the FSW's summary does not count 1 completed and 2 aborted: $line"
  # The abandoned run: its last step answered is the step the plant stalled at (a state the
  # FSW took after it resumed) or the one before.
  grep -q "the plant went \(away\|silent\) after run $run step \($step\|$((step - 1))\)$" "$tmp/fsw.err" ||
    fail "the FSW does not report run $run aborted at step $step or $((step - 1)): $(cat "$tmp/fsw.err")"
  echo "abandoned: plant stalled at run $run step $step; FSW: $line"
}

replaced() {
  start fsw "$bin/acs-fsw" --domain "$domain" --error manifold
  "$bin/acs-trials" --error manifold --trials 3 --out "$tmp/direct" >/dev/null
  start killed "$bin/acs-plant" --domain "$domain" --error manifold --trials 6 --duration 600
  run_started fsw
  sleep 0.5
  kill -KILL "$killed_pid"
  local t0
  t0=$(now)
  "$bin/acs-plant" --domain "$domain" --error manifold --trials 3 --out "$tmp/new" >"$tmp/new.out" 2>&1 ||
    fail "the new plant was not served: $(cat "$tmp/new.out")"
  local took
  took=$(elapsed "$t0")
  cmp -s "$tmp/new/trial3.csv" "$tmp/direct/manifold/trial3.csv" || fail "the new plant's run differs from direct"
  kill -TERM "$fsw_pid"
  wait_for "$fsw_pid" 5
  grep -q ", 1 runs completed, 1 aborted" "$tmp/fsw.err" ||
    fail "the FSW does not count the killed plant's run aborted: $(tail -1 "$tmp/fsw.err")"
  echo "replaced: the new plant served in $took s, byte-identical; FSW: $(grep -o 'the plant went [a-z]* after run [0-9]* step [0-9]*' "$tmp/fsw.err"); $(tail -1 "$tmp/fsw.err")"
}

case $case_name in
  two-fsws) two_fsws ;;
  two-plants) two_plants ;;
  second-plant) second_plant ;;
  abandoned) abandoned ;;
  replaced) replaced ;;
  *) echo "unknown case '$case_name'" >&2; exit 2 ;;
esac
