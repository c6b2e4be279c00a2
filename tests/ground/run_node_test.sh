#!/usr/bin/env bash
# Runs one of the console's browser tests under `node --test`:
#   run_node_test.sh TEST.mjs
# Without chromium it skips (exit 77), unless CI or ACS_REQUIRE_ALL=1 is set: then a missing
# browser fails the test.
set -euo pipefail
chromium=${ACS_CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$chromium" ]; then
  if [ -n "${CI:-}" ] || [ "${ACS_REQUIRE_ALL:-0}" = 1 ]; then
    echo "FAIL: no chromium at $chromium, and CI or ACS_REQUIRE_ALL=1 asks for every test" >&2
    exit 1
  fi
  echo "SKIP: no chromium at $chromium (Debian: chromium; tools/test installs it)"
  exit 77
fi
mkdir -p "${ACS_GROUND_ARTIFACTS:?}"
exec "${ACS_NODE:-node}" --test --test-reporter=spec "$1"
