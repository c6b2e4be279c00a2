#!/usr/bin/env bash
# tools/plot and tools/report on small results folders: every expected PNG, non-empty and of
# the expected pixel size; a report that lists every run and links every figure; one-line
# errors (exit 2) for a missing folder or file.
#   test_plots.sh trials|configs|sweep|csm-sweep|dispersion|csm-robustness|csm|errors TOOLS_DIR BIN_DIR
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

# counted_cells SWEEP_CSV KIND: a csm law's samples, converged and IMU-lost fractions counted
# from its columns, as the sweep table's cells (a pattern: the interval and propellant skipped).
counted_cells() {
  awk -F, -v k="$2" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $2 == k { n++; hit += $c["converged"]; lost += ($c["imu_lost_s"] != "") }
    END { printf "%d | %.4f | .* | %.4f", n, hit / n, lost / n }' "$1"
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
      "$tools/plot" "$dir" >"$out/written"
      [ "$(wc -l <"$out/written")" -eq 4 ] || fail "expected 4 PNGs: $(cat "$out/written")"
      check_png "$dir/sweep_error.png" 1000 600
      check_png "$dir/sweep_map.png" 1000 600
      check_png "$dir/sweep_convergence.png" 1200 500
      check_png "$dir/sweep_convergence_angle.png" 1200 500
    done
    ;;
  csm-sweep)
    # A csm sweep adds the propellant's CDF; its map has a row per law (IMU lost, and
    # unconverged with the IMU kept).
    "$bin/acs-sweep" --vehicle csm --samples 12 --out "$out/c" >/dev/null
    "$tools/plot" "$out/c" >"$out/written"
    [ "$(wc -l <"$out/written")" -eq 5 ] || fail "expected 5 PNGs: $(cat "$out/written")"
    check_png "$out/c/sweep_error.png" 1000 600
    check_png "$out/c/sweep_map.png" 1400 900
    check_png "$out/c/sweep_convergence.png" 1200 500
    check_png "$out/c/sweep_convergence_angle.png" 1200 500
    check_png "$out/c/sweep_propellant.png" 1000 600
    # The table's converged and IMU-lost fractions, counted here from sweep.csv's columns.
    "$tools/report" --table "$out/c" >"$out/table.md"
    for kind in euler manifold; do
      counted=$(counted_cells "$out/c/sweep.csv" "$kind")
      grep -q "^| c | $kind | $counted |\$" "$out/table.md" ||
        fail "the table's $kind row is not '$counted': $(cat "$out/table.md")"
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
        scatter=$(awk -v p="$pct" 'BEGIN { print p / 100 }')
        flags="inertia-moment-scatter $scatter, inertia-product-scatter $scatter"
        grep -q "^| scatter-$pct | $flags | $kind | 12 | $fraction |" "$md" ||
          fail "dispersion.md lacks $kind at $pct % with fraction $fraction"
      done
    done
    # The worst samples' commands re-run them: the first one's rows equal its sweep's rows.
    [ "$(grep -c '^| scatter-20 | manifold | ' "$md")" -eq 3 ] || fail "not 3 worst manifold samples at 20 %"
    line=$(grep -m1 '^| scatter-20 | manifold | ' "$md")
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
  csm-robustness)
    # tools/robustness --vehicle csm end to end on 8 samples a level, in a scratch root whose
    # cmake and dpkg-query are stand-ins (no build) and whose build/bin is this build's.
    root=$out/root
    mkdir -p "$root/tools/lib" "$root/tools/cli" "$root/build" "$out/path"
    cp "$tools/robustness" "$tools/plot" "$root/tools/"
    cp "$tools/lib/common.sh" "$root/tools/lib/"
    cp "$tools/cli/exit_codes.hpp" "$root/tools/cli/"
    ln -s "$bin" "$root/build/bin"
    printf '#!/bin/sh\n' >"$out/path/cmake"
    printf '#!/bin/sh\nprintf "install ok installed"\n' >"$out/path/dpkg-query"
    chmod +x "$out/path/cmake" "$out/path/dpkg-query"
    PATH=$out/path:$PATH "$root/tools/robustness" --vehicle csm "$out/r" 8 3 >"$out/written" 2>/dev/null
    [ "$(cat "$out/written")" = "$out/r/dispersion.png"$'\n'"$out/r/dispersion.md" ] ||
      fail "expected dispersion.png and dispersion.md: $(cat "$out/written")"
    check_png "$out/r/dispersion.png" 2100 650
    # Level 0 is the nominal csm; each level's row holds the fractions counted from its sweep.
    [ "$(cat "$out/r/level-0/command.txt")" = "build/bin/acs-sweep --vehicle csm --samples 8 --seed 3" ] ||
      fail "level 0 is not the nominal csm: $(cat "$out/r/level-0/command.txt")"
    grep -q -- "--inertia-moment-scatter 0.1 .*--initial-rate-distribution ball" "$out/r/level-2/command.txt" ||
      fail "level 2 lacks its dispersions: $(cat "$out/r/level-2/command.txt")"
    for level in level-0 level-1 level-2; do
      for kind in euler manifold; do
        counted=$(counted_cells "$out/r/$level/sweep.csv" "$kind")
        grep -q "^| $level | .* | $kind | $counted |\$" "$out/r/dispersion.md" ||
          fail "dispersion.md's $level $kind row is not '$counted'"
      done
    done
    expect 2 "--vehicle: 'bogus' is not one of ideal|csm" "$root/tools/robustness" --vehicle bogus
    expect 2 "--vehicle needs a value (allowed: ideal, csm)" "$root/tools/robustness" --vehicle
    expect 2 "unknown flag '--bogus'" "$root/tools/robustness" --bogus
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
