#!/usr/bin/env bash
# The ideal vehicle flown by the target image over the bus: at every step of trials 3 and 6
# (both error kinds, 10 s at 50 Hz) the attitude is within 1e-9 rad of the host's (the target's
# libm may differ in the last bits: fsw/README.md, "Target build"), the torque within 1e-12 of
# the run's peak, and the step columns equal.
source "$(dirname "$0")/common.sh"
"$bin/acs-trials" --trials 3,6 --duration 10 --out "$tmp/host" >/dev/null
tools/sil --target cortex-m7 --domain "$domain" --trials 3,6 --duration 10 --out "$tmp/m7" \
  >"$tmp/m7.log" 2>&1 || fail "tools/sil --target cortex-m7 failed: $(tail -20 "$tmp/m7.log")"
for kind in euler manifold; do
  for run in trial3 trial6; do
    host=$tmp/host/$kind/$run.csv
    m7=$tmp/m7/$kind/$run.csv
    [ -f "$m7" ] || fail "$m7 was not written"
    # The geodesic angle between the two attitudes, 2 atan2(|vec|, |w|) of q_host^-1 q_m7, each step.
    python3 - "$host" "$m7" <<'PY' || fail "$kind $run: the target's attitude or torque is off"
import csv, math, sys
host = list(csv.DictReader(open(sys.argv[1])))
m7 = list(csv.DictReader(open(sys.argv[2])))
assert len(host) == len(m7) and len(host) == 501, (len(host), len(m7))
peak = max(max(abs(float(r[c])) for c in ("ux", "uy", "uz")) for r in host)
worst = worst_u = 0.0
for a, b in zip(host, m7):
    assert a["step"] == b["step"] and a["t"] == b["t"]
    qa = [float(a[c]) for c in ("qw", "qx", "qy", "qz")]
    qb = [float(b[c]) for c in ("qw", "qx", "qy", "qz")]
    (wa, *va), (wb, *vb) = qa, qb
    w = wa * wb + sum(x * y for x, y in zip(va, vb))
    cross = (va[1] * vb[2] - va[2] * vb[1], va[2] * vb[0] - va[0] * vb[2], va[0] * vb[1] - va[1] * vb[0])
    v = [wa * y - wb * x - c for x, y, c in zip(va, vb, cross)]
    worst = max(worst, 2 * math.atan2(math.sqrt(sum(x * x for x in v)), abs(w)))
    worst_u = max(worst_u, max(abs(float(a[c]) - float(b[c])) for c in ("ux", "uy", "uz")))
print(f"{sys.argv[2]}: attitude within {worst:.3g} rad, torque within {worst_u / peak:.3g} of the peak")
sys.exit(0 if worst <= 1e-9 and worst_u <= 1e-12 * peak else 1)
PY
  done
done
echo "ideal on the target over the bus: $(grep '^acs-agent: link' "$tmp/m7.log")"
