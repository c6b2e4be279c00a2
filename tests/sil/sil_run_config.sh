#!/usr/bin/env bash
# A run has one owner: the plant declares the run's configuration and the FSW flies it
# (interfaces/ICD.md, "Run configuration"). One case per call; each prints one outcome line.
#   adopts         an FSW started with other settings than the plant's flies the plant's: the
#                  csm with the platform realigned on the FSW only, and the euler law on the FSW
#                  with manifold on the plant, give the trial CSVs of acs-trials with the
#                  plant's flags, byte for byte
#   refused        runs the FSW cannot fly (a gain of -1, the other vehicle) are refused with
#                  the reason (sil_probe); nothing is flown
#   paused-plant   a plant stopped (SIGSTOP) past its lease mid-run, then continued: the FSW
#                  gave the run up and never serves it again; the plant is told, exits 4 and
#                  writes no CSV
#   handover       a run declared while the plant in service ends its service is adopted, not
#                  refused (sil_probe)
#   run-end        an end of service ends the run in force once its last state is served, and
#                  counts it completed; another run's is ignored (sil_probe)
#   late           real time with the FSW stopped 1.5 s of a 10 s run: the late torques are in
#                  summary.csv, the run is over --late-budget 0.05 and the plant exits 6
source "$(dirname "$0")/common.sh"
case_name=${2:?a case: adopts, refused, paused-plant, handover, run-end or late}

adopts() {
  "$bin/acs-trials" --vehicle csm --error manifold --trials 1 --out "$tmp/csm-direct" >/dev/null
  start fsw "$bin/acs-fsw" --domain "$domain" --vehicle csm --error manifold \
    --platform-euler-deg -40,10,26 --kq 1e3
  "$bin/acs-plant" --domain "$domain" --vehicle csm --error manifold --trials 1 \
    --out "$tmp/csm-sil" >"$tmp/csm.out" 2>"$tmp/csm.err" || fail "csm plant: $(cat "$tmp/csm.err")"
  cmp -s "$tmp/csm-sil/trial1.csv" "$tmp/csm-direct/manifold/trial1.csv" ||
    fail "the csm run is not the plant's configuration's (platform at N)"
  kill -TERM "$fsw_pid"
  wait_for "$fsw_pid" 5
  "$bin/acs-trials" --error manifold --trials 1,3 --out "$tmp/direct" >/dev/null
  "$bin/acs-trials" --error euler --trials 1,3 --out "$tmp/euler" >/dev/null
  ! cmp -s "$tmp/direct/manifold/trial3.csv" "$tmp/euler/euler/trial3.csv" ||
    fail "euler and manifold runs are the same: the comparison proves nothing"
  start fsw2 "$bin/acs-fsw" --domain "$domain" --error euler --fl off
  "$bin/acs-plant" --domain "$domain" --error manifold --trials 1,3 --out "$tmp/sil" \
    >"$tmp/sil.out" 2>"$tmp/sil.err" || fail "plant: $(cat "$tmp/sil.err")"
  local csv
  for csv in trial1.csv trial3.csv; do
    cmp -s "$tmp/direct/manifold/$csv" "$tmp/sil/$csv" || fail "$csv: the FSW did not fly the plant's manifold configuration"
  done
  grep -q "configuration [0-9a-f]\{16\} adopted" "$tmp/fsw2.err" || fail "the FSW did not log the adoption: $(cat "$tmp/fsw2.err")"
  echo "adopts: the csm FSW realigned and the euler FSW flew the plants' configurations, byte-identical to acs-trials"
}

refused() {
  start fsw "$bin/acs-fsw" --domain "$domain"
  "$bin/sil_probe" "$domain" refused-config || fail "refused-config probe"
  kill -0 "$fsw_pid" 2>/dev/null || fail "the FSW died"
  kill -TERM "$fsw_pid"
  wait_for "$fsw_pid" 5
  grep -q "0 runs completed, 0 aborted, 0 steps.*2 runs refused" "$tmp/fsw.err" ||
    fail "the FSW's summary does not count the two refusals: $(tail -1 "$tmp/fsw.err")"
  echo "refused: $(grep -c '^acs-fsw: refused run' "$tmp/fsw.err") runs refused with their reasons; FSW: $(tail -1 "$tmp/fsw.err")"
}

paused_plant() {
  start fsw "$bin/acs-fsw" --domain "$domain" --error manifold
  start plant "$bin/acs-plant" --domain "$domain" --error manifold --trials 6 --duration 3600 --out "$tmp/out"
  run_started fsw
  sleep 1
  kill -STOP "$plant_pid"
  sleep 4  # past the plant's lease (2 s) at the FSW
  kill -CONT "$plant_pid"
  expect_exit plant 15 "$ACS_EXIT_STALLED" "abandoned run [0-9]*: "
  [ -z "$(ls -A "$tmp/out")" ] || fail "the abandoned run left files: $(ls -A "$tmp/out")"
  grep -q "the plant went away after run" "$tmp/fsw.err" || fail "the FSW did not give the run up: $(cat "$tmp/fsw.err")"
  [ "$(grep -c "first state at step" "$tmp/fsw.err")" = 1 ] || fail "the run was served again: $(cat "$tmp/fsw.err")"
  echo "paused-plant: exit $rc, no file: $(tail -1 "$tmp/plant.err")"
}

handover() {
  start fsw "$bin/acs-fsw" --domain "$domain"
  "$bin/sil_probe" "$domain" handover || fail "handover probe: $(cat "$tmp/fsw.err")"
  echo "handover: the next plant's run adopted after the end of service"
}

run_end() {
  start fsw "$bin/acs-fsw" --domain "$domain"
  "$bin/sil_probe" "$domain" run-end || fail "run-end probe: $(cat "$tmp/fsw.err")"
  kill -TERM "$fsw_pid"
  wait_for "$fsw_pid" 5
  grep -q ", 1 runs completed, 0 aborted, 7 steps" "$tmp/fsw.err" ||
    fail "the FSW does not count run 51 (steps 0-6) completed: $(cat "$tmp/fsw.err")"
  grep -q "an end of service of run 50 from .* ignored: not the run in force" "$tmp/fsw.err" ||
    fail "the FSW did not log the end of run 50 ignored: $(cat "$tmp/fsw.err")"
  grep -q "the plant ended its service after run 51 step 6$" "$tmp/fsw.err" ||
    fail "the FSW did not end the service after step 6: $(cat "$tmp/fsw.err")"
  echo "run-end: run 51 completed at step 6 by its end of service; FSW: $(tail -1 "$tmp/fsw.err")"
}

late() {
  start fsw "$bin/acs-fsw" --domain "$domain" --error manifold
  start plant "$bin/acs-plant" --domain "$domain" --error manifold --mode realtime --trials 3 \
    --duration 10 --late-budget 0.05 --out "$tmp/rt"
  run_started fsw
  sleep 2
  kill -STOP "$fsw_pid"
  sleep 1.5
  kill -CONT "$fsw_pid"
  wait_for "$plant_pid" 30
  [ "$rc" = "$ACS_EXIT_DEGRADED" ] || fail "plant exit $rc, not $ACS_EXIT_DEGRADED (degraded): $(cat "$tmp/plant.out" "$tmp/plant.err")"
  grep -q "^acs-plant: degraded: .*--late-budget 0.05" "$tmp/plant.out" || fail "no degraded line: $(cat "$tmp/plant.out")"
  # summary.csv's last three columns, by their header: late_torques, periods, degraded.
  local row
  row=$(awk -F, 'NR == 1 && ($(NF-2) != "late_torques" || $(NF-1) != "periods" || $NF != "degraded") { exit 1 }
                 NR == 2 { print $(NF-2), $(NF-1), $NF }' "$tmp/rt/summary.csv") ||
    fail "summary.csv does not end with late_torques,periods,degraded: $(head -1 "$tmp/rt/summary.csv")"
  local late periods degraded
  read -r late periods degraded <<<"$row"
  # 1.5 s stopped at 50 Hz: about 75 periods without their torque; at least 50 of them late.
  [ "$periods" = 501 ] && [ "$late" -ge 50 ] && [ "$degraded" = 1 ] ||
    fail "summary.csv: $late late of $periods, degraded $degraded (expected >= 50 of 501, degraded 1)"
  echo "late: exit $rc, $late late torques of $periods in summary.csv, degraded"
}

case $case_name in
  adopts) adopts ;;
  refused) refused ;;
  paused-plant) paused_plant ;;
  handover) handover ;;
  run-end) run_end ;;
  late) late ;;
  *) echo "unknown case '$case_name'" >&2; exit 2 ;;
esac
