#!/usr/bin/env bash
# Nothing lost, nothing half-written presented as complete, nothing silently wrong, for the
# tools that need no bus: output folders are never emptied of files the tools did not write;
# an interrupted, diverged or unwritable run leaves no file under a final name and says why
# with a non-zero exit; a bad value is refused before any work. Usage: SCRIPT BIN_DIR
set -euo pipefail
bin=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/tests/cli/bad_input.sh"

# tools/study never empties a folder it did not write, and --help prints usage.
mkdir -p "$out/mine/experiments"
echo keep >"$out/mine/README"
echo keep >"$out/mine/experiments/notes.txt"
expect "$ACS_EXIT_USAGE" "holds files tools/study did not write" "$root/tools/study" "$out/mine"
[ "$(cat "$out/mine/README" "$out/mine/experiments/notes.txt")" = "$(printf 'keep\nkeep')" ] ||
  fail "tools/study touched a folder it did not write"
(cd "$out" && "$root/tools/study" --help >/dev/null) || fail "tools/study --help failed"
[ ! -e "$out/--help" ] || fail "tools/study --help wrote a folder named --help"
expect "$ACS_EXIT_USAGE" "unknown flag '--bogus'" "$root/tools/study" --bogus
# A rerun into its own folder replaces only what it listed; a file added beside them stays.
mkdir -p "$out/ours"
acs_claim_output tools/study "$out/ours" 0
echo result >"$out/ours/summary.csv"
acs_record_output "$out/ours"
echo keep >"$out/ours/notes.txt"
acs_claim_output tools/study "$out/ours" 0
[ ! -e "$out/ours/summary.csv" ] && [ -f "$out/ours/notes.txt" ] ||
  fail "a rerun did not replace exactly the files it had written"
echo "tools/study: refuses a foreign folder, replaces only its own files, --help prints usage"

# tools/robustness likewise: a foreign folder refused before any work, bad numbers refused.
expect "$ACS_EXIT_USAGE" "holds files tools/robustness did not write" "$root/tools/robustness" "$out/mine"
[ "$(cat "$out/mine/README" "$out/mine/experiments/notes.txt")" = "$(printf 'keep\nkeep')" ] ||
  fail "tools/robustness touched a folder it did not write"
"$root/tools/robustness" --help | grep -q "Usage: tools/robustness" || fail "tools/robustness --help"
expect "$ACS_EXIT_USAGE" "SAMPLES 'many' is not a whole number" "$root/tools/robustness" "$out/r" many
expect "$ACS_EXIT_USAGE" "unknown flag '--bogus'" "$root/tools/robustness" --bogus
echo "tools/robustness: refuses a foreign folder and bad numbers, --help prints usage"

# An interrupted long run leaves only complete trial CSVs, no summary, and says so (130).
"$bin/acs-trials" --trials 1,2,3,4,5,6 --error manifold --duration 3600 --out "$out/long" \
  >/dev/null 2>"$out/long.err" &
pid=$!
for _ in $(seq 100); do [ -n "$(ls "$out/long/manifold" 2>/dev/null)" ] && break; sleep 0.05; done
sleep 0.3
kill -INT "$pid"
set +e
wait "$pid"
rc=$?
set -e
[ "$rc" -eq $((ACS_EXIT_SIGNAL_BASE + 2)) ] || fail "acs-trials after SIGINT exited $rc, not 130"
grep -q "interrupted by SIGINT at step" "$out/long.err" || fail "no interruption line: $(cat "$out/long.err")"
[ ! -e "$out/long/summary.csv" ] || fail "a summary was written for an interrupted run"
for f in "$out"/long/manifold/*.csv; do
  [ -e "$f" ] || continue
  [ "$(wc -l <"$f")" -eq 180002 ] || fail "$f is not a complete 3600 s trial"
done
no_partials "$out/long"
echo "acs-trials SIGINT: $(cat "$out/long.err")"

# A diverging loop stops at the step it ran away, exits 5, and writes nothing for the run.
expect "$ACS_EXIT_DIVERGED" "run trial4 at step [0-9]*: the plant diverged" \
  "$bin/acs-trials" --kq 1e9 --trials 4 --error euler --out "$out/div"
[ ! -e "$out/div/euler/trial4.csv" ] && [ ! -e "$out/div/summary.csv" ] ||
  fail "a diverged run left a trial CSV or a summary"
expect "$ACS_EXIT_DIVERGED" "at step [0-9]*: the plant diverged" "$bin/acs-trials" --rate 0.5 --duration 86400 --trials 3
expect "$ACS_EXIT_DIVERGED" "at step [0-9]*: the plant diverged" "$bin/acs-trials" --rate 1e-4 --duration 20000 --trials 3
no_partials "$out/div"
# The gains, rate and duration used are in the summary.
"$bin/acs-trials" --kq 60000 --kw 120000 --rate 25 --duration 4 --trials 2 --error manifold \
  --out "$out/gains" >/dev/null
[ "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i }
              NR == 2 { print $c["k_q"], $c["k_w"], $c["rate_hz"], $c["duration_s"] }' \
     "$out/gains/summary.csv")" = "60000 120000 25 4" ] || fail "summary.csv lacks the gains, rate and duration"
# Plots and reports refuse non-finite data with a clear line.
cp -r "$out/gains" "$out/nan"
sed -i '5s/^\([^,]*,[^,]*\),[^,]*/\1,nan/' "$out/nan/manifold/trial2.csv"
expect "$ACS_EXIT_USAGE" "line 5, column qw: 'nan' is not a finite number" "$root/tools/plot" "$out/nan"
expect "$ACS_EXIT_USAGE" "not a finite number" "$root/tools/report" "$out/nan"
echo "divergence: exit 5 and nothing written; plot and report refuse NaN; the summary names the gains"

# Unwritable output: exit 1, one line with the path and the reason, nothing half-written.
expect "$ACS_EXIT_FAILURE" "cannot create /proc/x/euler: No such file or directory" \
  "$bin/acs-trials" --out /proc/x --trials 1
expect "$ACS_EXIT_FAILURE" "cannot create /etc/passwd/euler: Not a directory" \
  "$bin/acs-trials" --out /etc/passwd --trials 1
mkdir -p "$out/folder/summary.csv"
expect "$ACS_EXIT_FAILURE" "cannot write $out/folder/summary.csv: it is a folder" \
  "$bin/acs-trials" --out "$out/folder" --trials 1 --duration 1
# A killed run's temporary file is removed by the next run into its folder; a live one's stays.
"$bin/acs-sweep" --samples 100000 --duration 1 --jobs 1 --out "$out/killed" >/dev/null 2>&1 &
killed=$!
until [ -n "$(find "$out/killed" -name '.sweep.csv.partial-*' 2>/dev/null)" ]; do sleep 0.1; done
kill -KILL "$killed"
wait "$killed" || true
touch "$out/killed/.sweep.csv.partial-$$"
"$bin/acs-sweep" --samples 2 --duration 1 --out "$out/killed" >/dev/null
[ ! -e "$out/killed/.sweep.csv.partial-$killed" ] || fail "a killed sweep's partial file was left"
[ -e "$out/killed/.sweep.csv.partial-$$" ] || fail "a live process's partial file was removed"
rm "$out/killed/.sweep.csv.partial-$$"
# Bad values are refused before any work, with the value as typed and the range as written.
for tool_flag in "acs-trials --out" "acs-trials --commands" "acs-plant --out" "acs-sweep --out" \
  "acs-sweep --dispersions"; do
  read -r tool flag <<<"$tool_flag"
  expect "$ACS_EXIT_USAGE" "$flag: an empty path names no file" "$bin/$tool" "$flag" ''
done
expect "$ACS_EXIT_USAGE" "'360' is not a decimal number in (0, 1\]" \
  "$bin/acs-trials" --slew-accel-deg-s2 360
expect "$ACS_EXIT_USAGE" "'10.5' is not a decimal number in (0, 10\]" \
  "$bin/acs-sweep" --slew-rate-deg-s 10.5
expect "$ACS_EXIT_USAGE" "'1e308,0,0': roll is outside \[-180, 180\] deg (SLEW_TO's range)" \
  "$bin/acs-trials" --vehicle csm --platform-euler-deg 1e308,0,0
expect "$ACS_EXIT_USAGE" "pitch is outside \[-90, 90\] deg" \
  "$bin/acs-plant" --vehicle csm --platform-euler-deg 0,90.5,0
expect "$ACS_EXIT_USAGE" "'0x10' is not a decimal number in (0, 1e12\]" "$bin/acs-trials" --kq 0x10
expect "$ACS_EXIT_USAGE" "'nan' is not a decimal number in \[0.001, 3600\]" \
  "$bin/acs-plant" --timeout-s nan --domain 0
expect "$ACS_EXIT_USAGE" "'nan' is not a decimal number" "$bin/acs-plant" --discovery-timeout-s nan
expect "$ACS_EXIT_USAGE" "--duration 1e-300 at --rate 1e-300 is less than one control period" \
  "$bin/acs-trials" --duration 1e-300 --rate 1e-300
expect "$ACS_EXIT_USAGE" "--quiet takes no value" "$bin/acs-fsw" --quiet=2
expect "$ACS_EXIT_USAGE" "'0x10' is not a whole number in \[0, 1000000000\]" "$bin/acs-fsw" --runs 0x10
expect "$ACS_EXIT_USAGE" "unknown flag '--verbose'" "$root/tools/sil" --verbose
# An unknown flag is named as such, also where a flag is required.
expect "$ACS_EXIT_USAGE" "not expected: --bogus" "$bin/acs-bus-bench" --bogus
expect "$ACS_EXIT_USAGE" "unknown argument '--bogus'" "$root/tools/lint" --bogus
expect "$ACS_EXIT_USAGE" "unknown argument '--bogus'" "$root/tools/coverage" --bogus
echo "bad values: refused before any work"
if [ "$(id -u)" -eq 0 ] && command -v unshare >/dev/null; then
  # A full disk: a private 64 KiB tmpfs in a mount namespace of this test's own.
  expect "$ACS_EXIT_FAILURE" "No space left on device" unshare -m sh -c \
    "mount -t tmpfs -o size=64k tmpfs '$out/folder' && '$bin/acs-trials' --trials 1 --out '$out/folder/full'; rc=\$?; ls -A '$out/folder/full/euler' 2>/dev/null >'$out/left'; exit \$rc"
  [ ! -s "$out/left" ] || fail "a full disk left files: $(cat "$out/left")"
  echo "full disk: $(cat "$out/stderr")"
else
  acs_require_or_skip "root and unshare for the full-disk case"
fi

echo "output safety: all checks passed"
