#!/usr/bin/env bash
# SIL in lockstep gives trial CSVs (and summary.csv) byte-identical to the direct run.
source "$(dirname "$0")/common.sh"
compare() {
  local name=$1
  shift
  "$bin/acs-trials" "$@" --out "$tmp/$name-direct" >/dev/null
  tools/sil --domain "$domain" "$@" --out "$tmp/$name-sil" >"$tmp/$name-sil.log" ||
    fail "tools/sil $* failed: $(cat "$tmp/$name-sil.log")"
  diff -r "$tmp/$name-direct" "$tmp/$name-sil" >/dev/null || fail "$name: SIL differs from direct"
  echo "$name: $(find "$tmp/$name-sil" -name '*.csv' | wc -l) files byte-identical"
}
compare default
compare fl-off-full --fl off --design-inertia full
compare slew --reference slew --trials 3,6

# A scripted run (sim/README.md, "Command scripts") is the same over the bus: every command
# reaches the FSW before the state it precedes. A gain of -1 must be answered BAD_ARGUMENT by
# the FSW (its log names each answer) and change nothing.
cat >"$tmp/script.txt" <<'TXT'
0     SET_GAINS 5e3 1e4
0.5   SET_GAINS -1 1
1.02  SLEW_TO   10deg -5deg 30deg 5deg/s 0.5deg/s2
12    SET_MODE  STANDBY
TXT
compare commands --trials 1,3 --commands "$tmp/script.txt"
# 33 NOOPs at t = 0: the queue takes four steps of 8, the 33rd is answered REFUSED, both ways
# (responses.csv is compared too).
for i in $(seq 33); do echo "0 NOOP"; done >"$tmp/noops.txt"
compare queue --trials 1 --duration 1 --commands "$tmp/noops.txt"
grep -qx "trial1,euler,0,33,NOOP,REFUSED," "$tmp/queue-sil/responses.csv" ||
  fail "the 33rd NOOP was not answered REFUSED over the bus: $(cat "$tmp/queue-sil/responses.csv")"
"$bin/acs-trials" --trials 1,3 --out "$tmp/no-commands" >/dev/null
! diff -rq "$tmp/no-commands" "$tmp/commands-direct" >/dev/null ||
  fail "the script changed nothing: the comparison above proves nothing"
start fsw "$bin/acs-fsw" --domain "$domain" --runs 1
start plant "$bin/acs-plant" --domain "$domain" --error manifold --trials 1 \
  --commands "$tmp/script.txt"
wait_for "$plant_pid" 60
[ "$rc" = 0 ] || fail "acs-plant --commands: exit $rc: $(cat "$tmp/plant.err")"
expect_exit fsw 10 0 "runs completed"
grep -q "command 2 SET_GAINS: BAD_ARGUMENT (argument 0) at run [0-9]* step 25$" "$tmp/fsw.err" ||
  fail "the FSW did not answer command 2 BAD_ARGUMENT at step 25 (0.5 s at 50 Hz): $(cat "$tmp/fsw.err")"
[ "$(grep -c "^acs-fsw: command [0-9]* [A-Z_]*: OK" "$tmp/fsw.err")" = 3 ] ||
  fail "the FSW did not answer the other three commands OK: $(cat "$tmp/fsw.err")"
echo "commands: the FSW answered the script (3 OK, the bad gain BAD_ARGUMENT at step 25)"

# A bad script line is refused by acs-plant exactly as by acs-trials, before any bus traffic.
printf '0 NOOP\n1 SLEW_TO 1 2\n' >"$tmp/bad.txt"
expect "$ACS_EXIT_USAGE" "bad.txt:2: " "$bin/acs-trials" --commands "$tmp/bad.txt"
cp "$out/stderr" "$tmp/trials.err"
expect "$ACS_EXIT_USAGE" "bad.txt:2: " "$bin/acs-plant" --domain "$domain" --commands "$tmp/bad.txt"
[ "$(sed 's/^acs-[a-z]*: //' "$tmp/trials.err")" = "$(sed 's/^acs-[a-z]*: //' "$out/stderr")" ] ||
  fail "acs-plant and acs-trials refuse the script differently: $(cat "$tmp/trials.err" "$out/stderr")"
echo "bad script: refused by acs-plant as by acs-trials ($(cat "$out/stderr"))"
