# Shared by the SIL test scripts: the binaries, a scratch folder, and the processes a test
# starts: start, wait, check how they ended, and cleanup of every one of them on exit.
# fail(), expect and no_partials come from tests/cli/bad_input.sh (with the scratch folder).
# shellcheck shell=bash
set -euo pipefail
domain=$1
bin=${ACS_BIN:?ACS_BIN must point at build/bin}
tmp=$(mktemp -d)
out=$tmp
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../cli/bad_input.sh"
# start NAME CMD...: runs CMD in the background, output in $tmp/NAME.{out,err}, pid in $NAME_pid.
start() {
  local name=$1
  shift
  "$@" >"$tmp/$name.out" 2>"$tmp/$name.err" &
  pids+=($!)
  printf -v "${name}_pid" '%s' "$!"
}
# wait_for PID LIMIT_S: waits at most LIMIT_S seconds; sets rc to the exit code, or "timeout".
wait_for() {
  local pid=$1 limit=$2 waited=0
  while kill -0 "$pid" 2>/dev/null; do
    sleep 0.1
    waited=$((waited + 1))
    if [ "$waited" -ge $((limit * 10)) ]; then
      rc=timeout
      return
    fi
  done
  rc=0
  wait "$pid" 2>/dev/null || rc=$?
}
# run_started FSW [N]: waits (at most 10 s) until the FSW process named FSW has logged the
# first state of N runs (default 1), so that a kill lands mid-run even when processes start
# slowly (under ASan, about 1 s).
run_started() {
  local waited=0
  until [ "$(grep -c "first state at step" "$tmp/$1.err")" -ge "${2:-1}" ]; do
    sleep 0.1
    waited=$((waited + 1))
    [ "$waited" -lt 100 ] || fail "no run started within 10 s: $(cat "$tmp/$1.err")"
  done
}
# expect_exit NAME LIMIT_S RC PATTERN: the process started as NAME ends within LIMIT_S seconds
# with exit code RC ("failure": any but 0) and its stderr has a line matching PATTERN.
expect_exit() {
  local name=$1 limit=$2 want=$3 pattern=$4 pid_var=${1}_pid
  wait_for "${!pid_var}" "$limit"
  if [ "$want" = failure ]; then
    [ "$rc" != 0 ] && [ "$rc" != timeout ] || fail "$name: exit $rc within $limit s, not a failure"
  else
    [ "$rc" = "$want" ] || fail "$name: exit $rc within $limit s, not $want"
  fi
  grep -q -- "$pattern" "$tmp/$name.err" || fail "$name did not say '$pattern': $(cat "$tmp/$name.err")"
}
# wait_for_file PATH: waits at most 5 s for PATH to exist.
wait_for_file() {
  for _ in $(seq 100); do [ -e "$1" ] && return; sleep 0.05; done
}
now() { date +%s.%N; }
elapsed() { awk -v a="$(now)" -v b="$1" 'BEGIN { printf "%.2f", a - b }'; }
# csm_matches_direct TARGET NAME ARGS...: tools/sil --target TARGET --vehicle csm, trials 4 and
# 5 with ARGS, writes acs-trials --vehicle csm's CSVs byte for byte (rate_estimator.csv is the
# direct run's alone: it needs the FSW's telemetry in process); its log is $tmp/NAME-TARGET.log.
csm_matches_direct() {
  local target=$1 name=$2
  shift 2
  local direct=$tmp/$name-direct run=$tmp/$name-$target
  "$bin/acs-trials" --vehicle csm --trials 4,5 "$@" --out "$direct" >/dev/null
  rm "$direct/rate_estimator.csv"
  tools/sil --target "$target" --domain "$domain" --vehicle csm --trials 4,5 "$@" --out "$run" \
    >"$run.log" 2>&1 ||
    fail "tools/sil --target $target --vehicle csm $* failed: $(tail -20 "$run.log")"
  diff -r "$direct" "$run" >/dev/null || fail "$name: the $target run's CSVs differ from direct"
  [ "$(find "$run" -name '*.csv' | wc -l)" -ge 3 ] || fail "$name: not 2 trials a kind and a summary"
}
