#!/usr/bin/env bash
# The CSM flown by the target image over the bus (tools/sil --target cortex-m7: QEMU
# mps2-an500, acs-agent, acs-plant): trial CSVs and summary.csv byte-identical to the direct
# acs-trials --vehicle csm, both laws, trials 4 and 5 (the platform lost and SAFE on the Euler
# law) with the platform at N for the whole 300 s, and realigned (-40,10,26) for 60 s.
source "$(dirname "$0")/common.sh"
csm_matches_direct cortex-m7 platform-N
echo "platform-N: 5 files byte-identical; $(grep '^acs-agent: link' "$tmp/platform-N-cortex-m7.log")"
csm_matches_direct cortex-m7 realigned --platform-euler-deg -40,10,26 --duration 60
echo "realigned: 5 files byte-identical; $(grep '^acs-agent: link' "$tmp/realigned-cortex-m7.log")"
echo "csm on the target over the bus: all checks passed"
