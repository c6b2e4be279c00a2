#!/usr/bin/env bash
# The README's result tables are what acs-trials measures: the ideal study, and the CSM study
# with the platform at N and realigned to 3-2-1 (-40°, 10°, 26°), each error kind, as the README
# states.
set -euo pipefail
bin=$1
readme=$2
source "$(dirname "$0")/bad_input.sh"

"$bin" --out "$out/ideal" >/dev/null
"$bin" --vehicle csm --error all --out "$out/csm_n" >/dev/null
"$bin" --vehicle csm --error all --platform-euler-deg -40,10,26 --out "$out/csm_realigned" >/dev/null
"$(dirname "$0")/check_readme_tables.py" "$readme" "$out/ideal/summary.csv" \
  "$out/csm_n/summary.csv" "$out/csm_realigned/summary.csv"
echo "README: the Results and the CSM tables match acs-trials, cell by cell"
