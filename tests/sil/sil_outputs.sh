#!/usr/bin/env bash
# Output safety over the bus: tools/sil touches only the files it writes; acs-plant ended by
# SIGINT or SIGTERM, or left by a stalled FSW, leaves no file under a final name that is not
# complete and says so in one line with its exit code; unwritable output is a clear error.
source "$(dirname "$0")/common.sh"
lines() { wc -l <"$1"; }

# tools/sil into an acs-trials --config all folder keeps the eight configuration summaries.
"$bin/acs-trials" --config all --trials 1 --duration 1 --out "$tmp/all" >/dev/null
before=$(cat "$tmp"/all/*/summary.csv | md5sum)
tools/sil --domain "$domain" --trials 1 --duration 1 --out "$tmp/all" >/dev/null ||
  fail "tools/sil into a --config all folder failed"
[ "$(cat "$tmp"/all/*/summary.csv | md5sum)" = "$before" ] || fail "tools/sil changed a configuration summary"
[ "$(lines "$tmp/all/summary.csv")" -eq 3 ] || fail "the combined summary is not the two SIL runs"
no_partials "$tmp/all"
echo "tools/sil: the eight --config all summaries are untouched"

# acs-plant stopped by a signal mid-run: exit 128 + N, one line, only complete CSVs, no summary.
for sig in INT TERM; do
  start fsw "$bin/acs-fsw" --domain "$domain" --error manifold --quiet
  start plant "$bin/acs-plant" --domain "$domain" --error manifold --trials 3,6 --duration 600 \
    --out "$tmp/$sig"
  wait_for_file "$tmp/$sig/.trial3.csv.partial-$plant_pid"
  sleep 0.5
  kill -"$sig" "$plant_pid"
  expect_exit plant 10 $((ACS_EXIT_SIGNAL_BASE + $(kill -l "$sig"))) \
    "run trial3 interrupted by SIG$sig at step [0-9]*; trial3.csv not written"
  [ -z "$(ls -A "$tmp/$sig")" ] || fail "SIG$sig left files: $(ls -A "$tmp/$sig")"
  kill -KILL "$fsw_pid"
  echo "acs-plant SIG$sig: exit $rc: $(tail -1 "$tmp/plant.err")"
done

# The FSW stalls (SIGSTOP) mid-run: the plant exits 4 and leaves no truncated trial CSV.
start fsw "$bin/acs-fsw" --domain "$domain" --error manifold --quiet
start plant "$bin/acs-plant" --domain "$domain" --error manifold --trials 1,3 --timeout-s 1 \
  --discovery-timeout-s 10 --duration 600 --out "$tmp/stall"
wait_for_file "$tmp/stall/.trial1.csv.partial-$plant_pid"
sleep 0.5
kill -STOP "$fsw_pid"
expect_exit plant 10 "$ACS_EXIT_STALLED" "run trial1 stalled at step [0-9]*: .*; trial1.csv not written"
kill -KILL "$fsw_pid"
[ -z "$(ls -A "$tmp/stall")" ] || fail "a stall left files: $(ls -A "$tmp/stall")"
echo "FSW stalled: exit $rc: $(tail -1 "$tmp/plant.err")"

# Unwritable output after discovery: exit 1 and one line with the path and the reason.
start fsw "$bin/acs-fsw" --domain "$domain" --error manifold --quiet
expect "$ACS_EXIT_FAILURE" "cannot create /proc/x: No such file or directory" \
  "$bin/acs-plant" --domain "$domain" --trials 1 --out /proc/x
mkdir -p "$tmp/folder/summary.csv"
expect "$ACS_EXIT_FAILURE" "cannot write $tmp/folder/summary.csv: it is a folder" \
  "$bin/acs-plant" --domain "$domain" --trials 1 --duration 1 --out "$tmp/folder"
kill -KILL "$fsw_pid"
expect_among "$ACS_EXIT_FAILURE" "cannot create /proc/x" \
  tools/sil --domain "$domain" --trials 1 --duration 1 --out /proc/x
echo "unwritable output: exit 1 with the path and the reason, from acs-plant and tools/sil"
