#!/usr/bin/env bash
# acs-trials: the output layout and formats, and a clear one-line answer (exit 2) to bad input.
set -euo pipefail
bin=$1
source "$(dirname "$0")/bad_input.sh"

"$bin" --out "$out/r" >"$out/table.txt"
csvs=$(find "$out/r" -name '*.csv' ! -name summary.csv | wc -l)
[ "$csvs" -eq 12 ] || fail "expected 12 trial CSVs, found $csvs"
for e in euler manifold; do
  for k in 1 2 3 4 5 6; do
    f="$out/r/$e/trial$k.csv"
    [ -f "$f" ] || fail "missing $f"
    [ "$(head -1 "$f")" = "t,step,qw,qx,qy,qz,wx,wy,wz,ux,uy,uz,qdw,qdx,qdy,qdz,roll_deg,pitch_deg,yaw_deg,roll_d_deg,pitch_d_deg,yaw_d_deg,error_deg" ] ||
      fail "bad header in $f"
    [ "$(wc -l <"$f")" -eq 1002 ] || fail "$f should have a header and rows k = 0..1000"
    [ "$(awk -F, 'NR>1 && NF!=23' "$f" | wc -l)" -eq 0 ] || fail "$f has rows without 23 columns"
    # t is k·h, computed as a product: the last row is exactly 20.
    [ "$(tail -1 "$f" | cut -d, -f1,2)" = "20,1000" ] || fail "$f last row is not t=20, step 1000"
  done
done
[ "$(head -1 "$out/r/summary.csv")" = "run,error,fl,design_inertia,gains,target_roll_deg,target_pitch_deg,target_yaw_deg,initial_angle_deg,final_error_deg,settle_s,path_ratio,max_deviation_deg,peak_torque_Nm,effort,k_q,k_w,rate_hz,duration_s" ] ||
  fail "bad summary header"
[ "$(wc -l <"$out/r/summary.csv")" -eq 13 ] || fail "summary should have 12 rows"
# Manifold settles everywhere; Euler never settles on trials 3-6 (settle_s is column 11).
[ "$(awk -F, '$2=="manifold" && $11==""' "$out/r/summary.csv" | wc -l)" -eq 0 ] || fail "a manifold trial did not settle"
[ "$(awk -F, '$2=="euler" && $1 ~ /trial[3-6]/ && $11!=""' "$out/r/summary.csv" | wc -l)" -eq 0 ] || fail "an Euler trial 3-6 settled"
grep -q '^trial6 ' "$out/table.txt" || fail "the table was not printed"
# The help names each choice's words, not the values CLI11 maps them to.
"$bin" --help | grep -q -- '--design-inertia ENUM:simplified|full=simplified' ||
  fail "--help does not show --design-inertia's choices as words"
! "$bin" --help | grep -q -- '->' || fail "--help lists mapped values: $("$bin" --help | grep -- '->')"

# Negative target angles parse; user runs are named target1, target2.
"$bin" --target-euler-deg -90,45,120 --target-euler-deg 10,-20,30 --duration 1 --out "$out/t" >/dev/null
[ -f "$out/t/manifold/target1.csv" ] && [ -f "$out/t/euler/target2.csv" ] || fail "target runs missing"
[ ! -e "$out/t/euler/trial1.csv" ] || fail "study trials ran without --trials"

# --config all: eight sub-folders.
"$bin" --config all --trials 1 --duration 1 --out "$out/c" >/dev/null
[ "$(find "$out/c" -mindepth 1 -maxdepth 1 -type d | wc -l)" -eq 8 ] || fail "--config all did not make 8 folders"
[ -f "$out/c/manifold-fl-off-full/manifold/trial1.csv" ] || fail "missing manifold-fl-off-full run"

# A script's answers: printed, and in responses.csv beside the summary. 33 NOOPs at t = 0 fill
# the queue of four steps of 8 (commands 1-8 at step 0, 9-16 at step 1, …) and the 33rd is
# REFUSED at once; a bad argument at 0.5 s is answered BAD_ARGUMENT at its step, 0.5 × 50.
{ for i in $(seq 33); do echo "0 NOOP"; done; echo "0.5 SET_MODE 7"; } >"$out/answers.txt"
"$bin" --trials 1 --error manifold --duration 1 --commands "$out/answers.txt" --out "$out/answers" \
  >"$out/answers.out" || fail "a script the FSW partly refuses stopped the run"
want=$(echo "run,error,step,seq,opcode,status,argument"
  for i in $(seq 32); do echo "trial1,manifold,$(((i - 1) / 8)),$i,NOOP,OK,"; done
  echo "trial1,manifold,0,33,NOOP,REFUSED,"
  echo "trial1,manifold,25,34,SET_MODE,BAD_ARGUMENT,mode")
[ "$(sort "$out/answers/responses.csv")" = "$(sort <<<"$want")" ] ||
  fail "responses.csv is not the FSW's answers: $(cat "$out/answers/responses.csv")"
grep -qx "trial1 manifold step 0: command 33 NOOP REFUSED (the command queue is full)" "$out/answers.out" ||
  fail "the queue-full refusal was not printed: $(cat "$out/answers.out")"
grep -qx "trial1 manifold step 25: command 34 SET_MODE BAD_ARGUMENT (argument mode)" "$out/answers.out" ||
  fail "the bad argument's answer was not printed"
[ "$(grep -c '^trial1 manifold step' "$out/answers.out")" -eq 34 ] || fail "not every answer was printed"
# Without a script there is no responses.csv.
[ ! -e "$out/t/responses.csv" ] || fail "a run without --commands wrote responses.csv"
echo "0 NOOP" >"$out/noop.txt"
echo "1e6 SET_MODE SAFE" >>"$out/noop.txt"
check_bad "--commands: $out/noop.txt:2: time 1e6 s is past the run's end (20 s at 50 Hz)" \
  --commands "$out/noop.txt"

# Bad input: exit 2 and one line naming the flag and what is allowed.
check_bad "one of euler|gimbal|manifold|both|all" --error foo
check_bad "'1' is not one of euler|gimbal|manifold|both|all" --error 1
check_bad "'1' is not one of on|off" --fl 1
check_bad "not a decimal number in (0, 1e12]" --kq -1
check_bad "not a decimal number in (0, 1e12]" --kw nan
check_bad "distinct numbers 1-6" --trials 1,7
check_bad "distinct numbers 1-6" --trials 2,2
check_bad "three finite numbers" --target-euler-deg 1,2
check_bad "three finite numbers" --target-euler-deg 1,2,inf
check_bad "three finite numbers" --target-euler-deg 0x10,2,3
check_bad "At least 3 required" --torque-limit 1,2
check_bad "not a decimal number in (0, 1e12]" --torque-limit 1,0,3
check_bad "one of on|off" --fl maybe
check_bad "one of step|slew" --reference ramp
check_bad "not a decimal number in (0, 10000]" --rate 0
check_bad "whole number of control periods" --duration 0.015
check_bad "not expected" --bogus
echo "acs-trials CLI: all checks passed"
