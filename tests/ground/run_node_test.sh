#!/usr/bin/env bash
# Runs one of the console's browser tests under `node --test`:
#   run_node_test.sh [--e2e] TEST.mjs
# Without chromium it skips (exit 77), unless CI or ACS_REQUIRE_ALL=1 is set: then a missing
# browser fails the test. --e2e: the test needs the FSW's command handling and the open-ended
# real-time plant, and runs only with ACS_GROUND_E2E=1 (else it skips).
set -euo pipefail
e2e=0
if [ "${1:-}" = --e2e ]; then
  e2e=1
  shift
fi
chromium=${ACS_CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$chromium" ]; then
  if [ -n "${CI:-}" ] || [ "${ACS_REQUIRE_ALL:-0}" = 1 ]; then
    echo "FAIL: no chromium at $chromium, and CI or ACS_REQUIRE_ALL=1 asks for every test" >&2
    exit 1
  fi
  echo "SKIP: no chromium at $chromium (Debian: chromium; tools/test installs it)"
  exit 77
fi
if [ "$e2e" = 1 ] && [ "${ACS_GROUND_E2E:-0}" != 1 ]; then
  echo "SKIP: set ACS_GROUND_E2E=1 once acs-fsw answers commands and acs-plant flies open-ended"
  exit 77
fi
mkdir -p "${ACS_GROUND_ARTIFACTS:?}"
exec "${ACS_NODE:-node}" --test --test-reporter=spec "$1"
