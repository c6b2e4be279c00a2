#!/usr/bin/env bash
# The ideal vehicle flown by the target image over the bus: at every step of the six trials of
# the study (both error kinds, 20 s at 50 Hz) the attitude is within 1e-9 rad of the host's
# (acs-trials, which the host SIL equals byte for byte: sil_equivalence), the step and time
# columns equal; at every step whose state (q, ω) equals the host's, the torque is within
# 3.2e-15 of the run's peak (the target's libm differs in the last bits: the README's target
# section, from tools/pil-compare). Once the states part (the Euler law's loop amplifies a last
# bit), the torques differ by what the state's difference makes of them, printed.
source "$(dirname "$0")/common.sh"
"$bin/acs-trials" --trials all --out "$tmp/host" >/dev/null
started=$(now)
tools/sil --target cortex-m7 --domain "$domain" --trials all --out "$tmp/m7" \
  >"$tmp/m7.log" 2>&1 || fail "tools/sil --target cortex-m7 failed: $(tail -20 "$tmp/m7.log")"
seconds=$(elapsed "$started")
for kind in euler manifold; do
  for trial in 1 2 3 4 5 6; do
    host=$tmp/host/$kind/trial$trial.csv
    m7=$tmp/m7/$kind/trial$trial.csv
    [ -f "$m7" ] || fail "$m7 was not written"
    # The geodesic angle between the two attitudes, 2 atan2(|vec|, |w|) of q_host^-1 q_m7, each step.
    python3 - "$host" "$m7" <<'PY' || fail "$kind trial$trial: the target's attitude or torque is off"
import csv, math, sys
host = list(csv.DictReader(open(sys.argv[1])))
m7 = list(csv.DictReader(open(sys.argv[2])))
steps = round(20 * 50) + 1  # the study's 20 s at 50 Hz, both ends
assert len(host) == len(m7) == steps, (len(host), len(m7), steps)
peak = max(max(abs(float(r[c])) for c in ("ux", "uy", "uz")) for r in host)
worst = worst_u = worst_same = 0.0
same = 0
for a, b in zip(host, m7):
    assert a["step"] == b["step"] and a["t"] == b["t"]
    du = max(abs(float(a[c]) - float(b[c])) for c in ("ux", "uy", "uz"))
    if all(a[c] == b[c] for c in ("qw", "qx", "qy", "qz", "wx", "wy", "wz")):
        same += 1
        worst_same = max(worst_same, du)
    qa = [float(a[c]) for c in ("qw", "qx", "qy", "qz")]
    qb = [float(b[c]) for c in ("qw", "qx", "qy", "qz")]
    (wa, *va), (wb, *vb) = qa, qb
    w = wa * wb + sum(x * y for x, y in zip(va, vb))
    cross = (va[1] * vb[2] - va[2] * vb[1], va[2] * vb[0] - va[0] * vb[2], va[0] * vb[1] - va[1] * vb[0])
    v = [wa * y - wb * x - c for x, y, c in zip(va, vb, cross)]
    worst = max(worst, 2 * math.atan2(math.sqrt(sum(x * x for x in v)), abs(w)))
    worst_u = max(worst_u, du)
print(f"{sys.argv[2]}: attitude within {worst:.3g} rad; torque within {worst_same / peak:.3g} of "
      f"the peak at the {same} steps of the same state, {worst_u / peak:.3g} over all")
sys.exit(0 if worst <= 1e-9 and same >= 1 and worst_same <= 3.2e-15 * peak else 1)
PY
  done
done
echo "ideal on the target over the bus, 12 runs in $seconds s: $(grep '^acs-agent: link' "$tmp/m7.log")"
