#!/usr/bin/env bash
# agent_csm.sh DOMAIN ALIGNMENT ERROR: the CSM flown by the target image over the bus
# (tools/sil --target cortex-m7: QEMU mps2-an500, acs-agent, acs-plant), the six trials of the
# study at 300 s with the law ERROR (euler|manifold) and the platform ALIGNMENT (N: at N;
# realigned: 3-2-1 -40,10,26, the study's other): trial CSVs and summary.csv byte-identical to
# the direct acs-trials --vehicle csm.
source "$(dirname "$0")/common.sh"
case ${2:-} in
  N) alignment=() ;;
  realigned) alignment=(--platform-euler-deg -40,10,26) ;;
  *) fail "agent_csm.sh: the alignment '${2:-}' is not one of N|realigned" ;;
esac
case ${3:-} in
  euler | manifold) error=$3 ;;
  *) fail "agent_csm.sh: the law '${3:-}' is not one of euler|manifold" ;;
esac
name=platform-$2-$error
started=$(now)
csm_matches_direct cortex-m7 "$name" --trials all --error "$error" "${alignment[@]}"
echo "$name: 7 files byte-identical in $(elapsed "$started") s; $(grep '^acs-agent: link' "$tmp/$name-cortex-m7.log")"
