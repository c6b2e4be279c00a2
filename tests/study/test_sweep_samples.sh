#!/usr/bin/env bash
# acs-sweep's dispersions and single samples: the drawn plant as columns of sweep.csv, equal
# to what each sample's trial CSV starts from; --sample i giving row i of the full sweep (and
# its trials) for several i including the last; a file and the same flags giving the same
# sweep; a longer sweep extending a shorter one; bad dispersion files and flags in one line.
set -euo pipefail
bin=$1
source "$(dirname "$0")/../cli/bad_input.sh"

flags=(--samples 40 --seed 5 --duration 2 --inertia-moment-scatter 0.1 --inertia-product-scatter 0.2
  --inertia-axis-deg 1 --initial-attitude uniform --initial-rate-deg-s 2 --initial-rate-distribution ball)
"$bin" "${flags[@]}" --jobs 2 --out "$out/full" >"$out/summary.txt"
csv=$out/full/sweep.csv
[ "$(head -1 "$csv")" = "sample,error,qdw,qdx,qdy,qdz,target_roll_deg,target_pitch_deg,target_yaw_deg,initial_angle_deg,final_error_deg,settle_s,path_ratio,max_deviation_deg,peak_torque_Nm,effort,converged,q0w,q0x,q0y,q0z,w0x,w0y,w0z,Jxx,Jyy,Jzz,Jxy,Jxz,Jyz,inertia_redraws" ] ||
  fail "bad dispersed sweep.csv header: $(head -1 "$csv")"
awk -F, 'NR>1 && NF!=31 { exit 1 }' "$csv" || fail "a dispersed row without 31 columns"
# Both rows of a sample share its draws; the rate is inside the ball of 2°/s; the tensor moved.
awk -F, 'NR>1 { key=$1; draws=""; for (i=18; i<=31; ++i) draws=draws","$i
                if (NR%2==1 && draws!=seen[key]) { print "row " NR; exit 1 } seen[key]=draws }' "$csv" ||
  fail "the two error kinds of a sample have different draws"
awk -F, 'NR>1 && sqrt($22^2+$23^2+$24^2) > 2*atan2(0, -1)/180 { exit 1 }' "$csv" ||
  fail "an initial rate outside the ball"
awk -F, 'NR>1 && $25==40823.16 { exit 1 }' "$csv" || fail "Jxx was not scattered"
grep -q '^inertia draws: ' "$out/summary.txt" || fail "the summary does not report the redraws"

# --sample i alone: the same rows as in the full sweep, and trial CSVs that start where the
# drawn plant says and end at the row's final error.
for i in 1 17 40; do
  "$bin" "${flags[@]}" --sample "$i" --out "$out/s$i" >/dev/null
  [ "$(grep "^$i," "$csv")" = "$(tail -n +2 "$out/s$i/sweep.csv")" ] ||
    fail "--sample $i does not reproduce its rows of the full sweep"
  for kind in euler manifold; do
    trial=$out/s$i/$kind/sample$i.csv
    [ "$(wc -l <"$trial")" -eq 102 ] || fail "$trial should have 101 steps (2 s at 50 Hz)"
    row=$(grep "^$i,$kind," "$csv")
    [ "$(sed -n 2p "$trial" | cut -d, -f3-9)" = "$(cut -d, -f18-24 <<<"$row")" ] ||
      fail "$trial does not start at the drawn attitude and rate"
    awk -F, -v final="$(cut -d, -f11 <<<"$row")" \
      'END { d = $23 - final; if (d < -1e-9 || d > 1e-9) exit 1 }' "$trial" ||
      fail "$trial does not end at the row's final error"
  done
  grep -q "^sample$i,euler,on,simplified,scalar," "$out/s$i/summary.csv" || fail "no summary.csv for --sample $i"
done
# The grid's last sample alone.
"$bin" --grid --grid-step-deg 30 --duration 1 --initial-rate-deg-s 3 --out "$out/grid" >/dev/null
"$bin" --grid --grid-step-deg 30 --duration 1 --initial-rate-deg-s 3 --sample 21 --out "$out/g21" >/dev/null
[ "$(grep '^21,' "$out/grid/sweep.csv")" = "$(tail -n +2 "$out/g21/sweep.csv")" ] ||
  fail "--sample 21 does not reproduce the grid's last rows"

# A sample does not depend on how many there are: 40 samples are the start of 80.
"$bin" "${flags[@]/#40/80}" --out "$out/longer" >/dev/null
[ "$(head -81 "$out/longer/sweep.csv")" = "$(cat "$csv")" ] || fail "a longer sweep changed the first samples"

# The same set from a file: the same sweep.csv, and command.txt spells it out as flags.
cat >"$out/set.toml" <<'TOML'
# the dispersions of the flags above
inertia-moment-scatter = 0.1
inertia-product-scatter = 0.2
inertia-axis-deg = 1
initial-attitude = "uniform"
initial-rate-deg-s = 2
initial-rate-distribution = "ball"
TOML
"$bin" --samples 40 --seed 5 --duration 2 --dispersions "$out/set.toml" --out "$out/file" >/dev/null
cmp "$csv" "$out/file/sweep.csv" || fail "the dispersion file and the flags give different sweeps"
cmp "$out/full/command.txt" "$out/file/command.txt" || fail "command.txt depends on where the set came from"
printf '[initial]\nattitude = "fixed"\ninitial-euler-deg = 10, 20, 30\n' >"$out/set.ini"
printf 'initial-euler-deg = 10, 20, 30\n' >"$out/flat.ini"
"$bin" --samples 3 --duration 1 --dispersions "$out/flat.ini" --out "$out/ini" >/dev/null
# Every sample starts at the 3-2-1 quaternion of (10°, 20°, 30°), from its half-angle products.
awk -F, 'function c(a) { return cos(a * atan2(0, -1) / 360) }
         function s(a) { return sin(a * atan2(0, -1) / 360) }
         function off(a, b) { return a - b > 1e-12 || b - a > 1e-12 }
         NR > 1 { w = c(10)*c(20)*c(30) + s(10)*s(20)*s(30); x = s(10)*c(20)*c(30) - c(10)*s(20)*s(30)
                  y = c(10)*s(20)*c(30) + s(10)*c(20)*s(30); z = c(10)*c(20)*s(30) - s(10)*s(20)*c(30)
                  if (off($18, w) || off($19, x) || off($20, y) || off($21, z)) exit 1 }' \
  "$out/ini/sweep.csv" || fail "an INI list did not fix the start at (10, 20, 30) deg"

bad_file() {
  local expect=$1 text=$2
  printf '%s\n' "$text" >"$out/bad.toml"
  check_bad "^acs-sweep: --dispersions $out/bad.toml: $expect" --dispersions "$out/bad.toml"
}
bad_file "inertia-moment-scatter: 'abc' is not a decimal number in \[0, 0.3\]" "inertia-moment-scatter = abc"
bad_file "inertia-product-scatter: '1.5' is not a decimal number in \[0, 1\]" "inertia-product-scatter = 1.5"
bad_file "'inertia_axis_deg' is not a dispersion key; the keys are inertia-moment-scatter," "inertia_axis_deg = 1"
bad_file "'samples' is not a dispersion key" "samples = 5"
bad_file "line 2: 'inertia-moment-scatter: 0.05' is not key = value; the keys are" \
  "$(printf '# a colon for the equals sign\ninertia-moment-scatter: 0.05')"
bad_file "initial-attitude: 'sideways' is not one of fixed|uniform" "initial-attitude = sideways"
bad_file "initial-rate-distribution: 'cube' is not one of shell|ball" "initial-rate-distribution = cube"
bad_file "initial-euler-deg: At least 3 required" "initial-euler-deg = [10, 20]"
bad_file "initial-euler-deg is the fixed initial attitude; it cannot go with initial-attitude uniform" \
  "$(printf 'initial-attitude = uniform\ninitial-euler-deg = [1, 2, 3]')"
check_bad "^acs-sweep: --dispersions $out/set.ini: section \[initial\]: sections are not used" \
  --dispersions "$out/set.ini"
check_bad "^acs-sweep: --dispersions $out/absent.toml: not a readable file" --dispersions "$out/absent.toml"
check_bad "excludes --dispersions" --dispersions "$out/set.toml" --inertia-axis-deg 1
check_bad "inertia-moment-scatter: '0.31' is not a decimal number in \[0, 0.3\]" --inertia-moment-scatter 0.31
check_bad "inertia-axis-deg: 'inf' is not a decimal number in \[0, 10\]" --inertia-axis-deg inf
check_bad "initial-euler-deg: '1e9' is not a decimal number in \[-360, 360\]" --initial-euler-deg 1e9,0,0
check_bad "cannot go with --initial-attitude uniform" --initial-attitude uniform --initial-euler-deg 0,5,0
check_bad "initial-attitude: 'random' is not one of fixed|uniform" --initial-attitude random
echo "acs-sweep samples and dispersions: all checks passed"
