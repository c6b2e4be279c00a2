# Shared by the SIL test scripts: the binaries, a scratch folder, and cleanup of every
# process a test starts.
# shellcheck shell=bash
set -euo pipefail
domain=$1
bin=${ACS_BIN:?ACS_BIN must point at build/bin}
tmp=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# missing_prerequisite REASON: a prerequisite of the test is missing. Skips (CTest's skip
# code 77) on a developer's machine; fails where every test must run (CI non-empty, or
# ACS_REQUIRE_ALL=1, as .ci/run sets), so that a test cannot vanish from a run silently.
missing_prerequisite() {
  if [ -n "${CI:-}" ] || [ "${ACS_REQUIRE_ALL:-}" = 1 ]; then
    fail "$* (every test must run here: CI='${CI:-}' ACS_REQUIRE_ALL='${ACS_REQUIRE_ALL:-}')"
  fi
  echo "SKIP: $*"
  exit 77
}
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
now() { date +%s.%N; }
elapsed() { awk -v a="$(now)" -v b="$1" 'BEGIN { printf "%.2f", a - b }'; }
