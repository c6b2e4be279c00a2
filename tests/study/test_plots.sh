#!/usr/bin/env bash
# tools/plot and tools/report on small results folders: every expected PNG, non-empty and of
# the expected pixel size; a report that lists every run and links every figure; one-line
# errors (exit 2) for a missing folder or file.
#   test_plots.sh trials|configs|sweep|dispersion|csm|errors TOOLS_DIR BIN_DIR
set -euo pipefail
mode=$1
tools=$2
bin=$3
source "$(dirname "$0")/../cli/bad_input.sh"

# The PNG signature, then width and height from the IHDR chunk (big-endian, bytes 16-23).
check_png() {
  local file=$1 width=$2 height=$3
  [ -s "$file" ] || fail "missing or empty $file"
  [ "$(od -An -tx1 -N8 "$file" | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$file is not a PNG"
  local ihdr
  ihdr=$(od -An -tx1 -j16 -N8 "$file" | tr -d ' \n')
  local w=$((16#${ihdr:0:8})) h=$((16#${ihdr:8:8}))
  [ "$w" -eq "$width" ] && [ "$h" -eq "$height" ] ||
    fail "$file is ${w}x${h}, expected ${width}x${height}"
}

# Every row of summary.csv appears as a row of the report's metrics table, and every PNG is linked.
check_report() {
  local dir=$1
  [ -s "$dir/report.md" ] || fail "no $dir/report.md"
  local run error fl inertia
  while IFS=, read -r run error fl inertia _; do
    grep -q "^| $run | $error | $fl | $inertia |" "$dir/report.md" ||
      fail "report lacks $run $error fl $fl $inertia"
  done < <(tail -n +2 "$dir/summary.csv")
  local rows
  rows=$(grep -c '^| trial' "$dir/report.md")
  [ "$rows" -eq "$(($(wc -l <"$dir/summary.csv") - 1))" ] || fail "report has $rows runs"
  local png
  for png in "$dir"/*.png; do
    grep -q "]($(basename "$png"))" "$dir/report.md" || fail "report does not show $png"
  done
}

case $mode in
  trials)
    # Two runs: the study figure has one 400-pixel column per run (the configs case has six).
    "$bin/acs-trials" --trials 3,4 --duration 2 --out "$out/r" >/dev/null
    "$tools/plot" "$out/r" >"$out/written"
    [ "$(wc -l <"$out/written")" -eq 3 ] || fail "expected 3 PNGs: $(cat "$out/written")"
    check_png "$out/r/study.png" 800 800
    for k in 3 4; do check_png "$out/r/trial${k}_error.png" 1400 800; done
    "$tools/report" "$out/r" >"$out/said"
    grep -qx "report: $out/r/report.md" "$out/said" || fail "report did not say where it is"
    check_report "$out/r"
    grep -q '| never |' "$out/r/report.md" || fail "a never-settled run is not shown as never"
    ;;
  configs)
    "$bin/acs-trials" --config all --duration 2 --out "$out/c" >/dev/null
    # The report draws the missing figures itself; six runs make the study figure's 2 x 6 grid.
    "$tools/report" "$out/c" >/dev/null
    for config in fl-on-simplified fl-on-full fl-off-simplified fl-off-full; do
      check_png "$out/c/study-$config.png" 2400 800
    done
    check_png "$out/c/configurations.png" 1600 900
    check_report "$out/c"
    ;;
  sweep)
    "$bin/acs-sweep" --samples 40 --duration 2 --out "$out/s" >/dev/null
    "$bin/acs-sweep" --grid --grid-step-deg 30 --duration 2 --out "$out/g" >/dev/null
    for dir in "$out/s" "$out/g"; do
      "$tools/plot" "$dir" >/dev/null
      check_png "$dir/sweep_error.png" 1000 600
      check_png "$dir/sweep_map.png" 1000 600
      check_png "$dir/sweep_convergence.png" 1200 500
    done
    ;;
  dispersion)
    # Two scatter levels of a dispersion study, as tools/robustness lays them out; 20 s lets
    # the manifold controller converge, so the fractions are not all 0.
    for pct in 0 20; do
      scatter=$(awk -v p="$pct" 'BEGIN { print p / 100 }')
      "$bin/acs-sweep" --samples 12 --seed 4 --inertia-moment-scatter "$scatter" \
        --inertia-product-scatter "$scatter" --out "$out/d/scatter-$pct" >/dev/null
    done
    "$tools/plot" "$out/d" >"$out/written"
    [ "$(cat "$out/written")" = "$out/d/dispersion.png"$'\n'"$out/d/dispersion.md" ] ||
      fail "expected dispersion.png and dispersion.md: $(cat "$out/written")"
    check_png "$out/d/dispersion.png" 1400 550
    md=$out/d/dispersion.md
    # Each level's convergence fraction, counted here from its sweep.csv.
    for pct in 0 20; do
      for kind in euler manifold; do
        fraction=$(awk -F, -v k="$kind" '$2==k { n++; c+=$17 } END { printf "%.4f", c/n }' \
          "$out/d/scatter-$pct/sweep.csv")
        grep -q "^| $pct % / $pct % | 0° | $kind | 12 | $fraction |" "$md" ||
          fail "dispersion.md lacks $kind at $pct % with fraction $fraction"
      done
    done
    # The worst samples' commands re-run them: the first one's rows equal its sweep's rows.
    [ "$(grep -c '^| 20 % | manifold | ' "$md")" -eq 3 ] || fail "not 3 worst manifold samples at 20 %"
    line=$(grep -m1 '^| 20 % | manifold | ' "$md")
    sample=$(cut -d'|' -f4 <<<"$line" | tr -d ' ')
    worst=$(awk -F, '$2=="manifold" && (best=="" || $11+0 > max) { max=$11+0; best=$1 } END { print best }' \
      "$out/d/scatter-20/sweep.csv")
    [ "$sample" = "$worst" ] || fail "the first listed sample $sample is not the worst ($worst)"
    read -ra rerun <<<"$(sed 's/.*`\(.*\)`.*/\1/' <<<"$line")"
    [ "${rerun[0]}" = build/bin/acs-sweep ] || fail "the re-run command is not acs-sweep's: ${rerun[*]}"
    (cd "$out" && "$bin/acs-sweep" "${rerun[@]:1}" >/dev/null)
    [ "$(grep "^$sample," "$out/d/scatter-20/sweep.csv")" = "$(tail -n +2 "$out/results/sample$sample/sweep.csv")" ] ||
      fail "the listed command does not re-run sample $sample"
    # Its folder plots as a run of acs-trials does, without the sweep's distribution figures.
    "$tools/plot" "$out/results/sample$sample" >"$out/written"
    [ "$(wc -l <"$out/written")" -eq 2 ] || fail "a --sample folder gave: $(cat "$out/written")"
    check_png "$out/results/sample$sample/sample${sample}_error.png" 1400 800
    ;;
  csm)
    # A CSM study as tools/study --vehicle csm lays it out, two trials of 30 s per alignment and
    # the three laws: one figure per alignment and law (a 400-pixel column per trial), one of
    # every law's error angle per alignment, the propellant chart.
    for align in "platform-N" "platform-realigned"; do
      platform=()
      [ "$align" = platform-N ] || platform=(--platform-euler-deg -40,10,26)
      "$bin/acs-trials" --vehicle csm --error all "${platform[@]}" --trials 4,5 --duration 30 \
        --out "$out/c/$align" >/dev/null
    done
    "$tools/plot" "$out/c" >"$out/written"
    [ "$(wc -l <"$out/written")" -eq 9 ] || fail "expected 9 PNGs: $(cat "$out/written")"
    for align in "platform-N" "platform-realigned"; do
      for kind in euler manifold gimbal; do check_png "$out/c/csm_${align}_$kind.png" 800 1300; done
      check_png "$out/c/csm_${align}_errors.png" 800 450
    done
    check_png "$out/c/csm_propellant.png" 1200 500
    "$tools/report" "$out/c" >/dev/null
    md=$out/c/report.md
    # Each run's row carries its numbers as summary.csv and rate_estimator.csv hold them.
    for align in "platform-N" "platform-realigned"; do
      while IFS=, read -r run error rest; do
        IFS=, read -ra f <<<"$run,$error,$rest"
        row=$(printf '| %s | %s | .* | %.3f | %d | %.2f | ' "$run" "$error" "${f[19]}" "${f[20]}" "${f[21]}")
        rms=$(awk -F, -v r="$run" -v e="$error" '$1==r && $2==e { printf "%.3g", $3 }' \
          "$out/c/$align/rate_estimator.csv")
        sed -n "/^## $align\$/,/^## /p" "$md" | grep -q "^$row.* | $rms | " ||
          fail "$align: no row '$row ... $rms' in report.md"
      done < <(tail -n +2 "$out/c/$align/summary.csv")
    done
    for png in "$out"/c/*.png; do
      grep -q "]($(basename "$png"))" "$md" || fail "report does not show $png"
    done
    # A diverged csm run is refused, not drawn.
    awk -F, -v OFS=, 'NR == 3 { $26 = "nan" } { print }' "$out/c/platform-N/euler/trial4.csv" \
      >"$out/bad" && mv "$out/bad" "$out/c/platform-N/euler/trial4.csv"
    set +e
    "$tools/plot" "$out/c" >/dev/null 2>"$out/err"
    rc=$?
    set -e
    [ "$rc" -eq 2 ] && [ "$(wc -l <"$out/err")" -eq 1 ] || fail "a nan MGA count gave exit $rc: $(cat "$out/err")"
    grep -q "trial4.csv line 3, column mga_cnt: 'nan' is not a finite number" "$out/err" ||
      fail "the nan is not named: $(cat "$out/err")"
    ;;
  errors)
    check_bad() {
      local expect=$1
      shift
      set +e
      "$@" >/dev/null 2>"$out/err"
      local rc=$?
      set -e
      [ "$rc" -eq 2 ] || fail "'$*' exited $rc, not 2"
      [ "$(wc -l <"$out/err")" -eq 1 ] || fail "'$*' printed more than one line: $(cat "$out/err")"
      grep -q -- "$expect" "$out/err" || fail "'$*' message lacks '$expect': $(cat "$out/err")"
    }
    check_bad "no such folder" "$tools/plot" "$out/absent"
    check_bad "neither summary.csv" "$tools/plot" "$out"
    check_bad "required" "$tools/plot"
    check_bad "no such folder" "$tools/report" "$out/absent"
    mkdir "$out/s"
    "$bin/acs-sweep" --samples 2 --duration 1 --out "$out/s" >/dev/null
    check_bad "missing $out/s/summary.csv" "$tools/report" "$out/s"
    "$bin/acs-trials" --trials 1 --duration 1 --out "$out/r" >/dev/null
    rm "$out/r/manifold/trial1.csv"
    check_bad "missing $out/r/manifold/trial1.csv" "$tools/plot" "$out/r"
    head -1 "$out/r/summary.csv" | cut -d, -f1-5 >"$out/s/summary.csv"
    check_bad "no column 'target_roll_deg'" "$tools/plot" "$out/s"
    mkdir -p "$out/study/level"
    "$bin/acs-sweep" --samples 2 --duration 1 --out "$out/study/level" >/dev/null
    rm "$out/study/level/command.txt"
    check_bad "missing $out/study/level/command.txt" "$tools/plot" "$out/study"
    ;;
  *)
    fail "unknown mode $mode"
    ;;
esac
echo "plots ($mode): all checks passed"
