#!/usr/bin/env bash
# acs-sweep streams: 10⁸ samples (which once reserved ~22 GB up front and died) run in a few
# megabytes, written to a temporary name only; SIGTERM ends the run with exit 143 and leaves
# neither a sweep.csv nor the partial file.
set -euo pipefail
bin=$1
out=$(mktemp -d)
source "$(dirname "$0")/../cli/bad_input.sh"
pid=
cleanup() {
  [ -z "$pid" ] || kill -KILL "$pid" 2>/dev/null || true
  rm -rf "$out"
}
trap cleanup EXIT

# One-step trials: the writer is what runs, so the file grows as fast as it can.
"$bin" --samples 100000000 --duration 0.02 --jobs 2 --out "$out/big" >"$out/stdout" 2>"$out/stderr" &
pid=$!
for _ in $(seq 100); do
  partial=$(find "$out/big" -name '.sweep.csv.partial-*' -size +2M 2>/dev/null | head -1 || true)
  [ -n "$partial" ] && break
  sleep 0.1
done
[ -n "$partial" ] || fail "no growing partial sweep.csv after 10 s"
[ ! -e "$out/big/sweep.csv" ] || fail "sweep.csv exists before the sweep ended"
# The peak resident size stays small: a sweep of 10⁸ samples holds a window of records, not
# all of them (~30 GB at 312 bytes each). About 6 MB here; the bound leaves room for the
# sanitizer build, whose quarantine of freed memory holds up to 256 MB.
peak_kb=$(awk '/^VmHWM:/ { print $2 }' "/proc/$pid/status")
[ "$peak_kb" -lt 393216 ] || fail "acs-sweep peaked at $peak_kb kB for 10^8 samples"
kill -TERM "$pid"
for _ in $(seq 100); do
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
! kill -0 "$pid" 2>/dev/null || fail "acs-sweep still running 10 s after SIGTERM"
set +e
wait "$pid"
rc=$?
set -e
pid=
[ "$rc" -eq 143 ] || fail "SIGTERM gave exit $rc, not 143"
[ -z "$(ls -A "$out/big")" ] || fail "files left after SIGTERM: $(ls -A "$out/big")"
grep -q '^acs-sweep: stopped by signal 15 at samples [0-9]*-[0-9]*; no sweep.csv written$' "$out/stderr" ||
  fail "no stop message: $(tail -1 "$out/stderr")"
echo "acs-sweep streaming: all checks passed (peak $peak_kb kB)"
