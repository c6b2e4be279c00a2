#!/usr/bin/env bash
# The README's result tables are what acs-trials measures: the ideal study, and the CSM study
# with the platform at N and realigned to 3-2-1 (-40°, 10°, 26°) as the README states: the PD
# on each error kind, and the phase-plane jet law on the gimbal error.
set -euo pipefail
bin=$1
readme=$2
source "$(dirname "$0")/bad_input.sh"

"$bin" --out "$out/ideal" >/dev/null
"$bin" --vehicle csm --error all --out "$out/csm_n" >/dev/null
"$bin" --vehicle csm --error all --platform-euler-deg -40,10,26 --out "$out/csm_realigned" >/dev/null
"$bin" --vehicle csm --jet-law phase-plane --error gimbal --out "$out/pp_n" >/dev/null
"$bin" --vehicle csm --jet-law phase-plane --error gimbal --platform-euler-deg -40,10,26 \
  --out "$out/pp_realigned" >/dev/null
"$(dirname "$0")/check_readme_tables.py" "$readme" "$out/ideal/summary.csv" \
  "$out/csm_n/summary.csv" "$out/csm_realigned/summary.csv" "$out/pp_n/summary.csv" \
  "$out/pp_realigned/summary.csv"
echo "README: the Results and the CSM tables match acs-trials, cell by cell"
