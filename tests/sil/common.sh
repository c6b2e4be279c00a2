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
