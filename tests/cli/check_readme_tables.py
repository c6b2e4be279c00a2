#!/usr/bin/python3
"""The README's result tables against the runs that measure them: every cell of the ideal
study's table ("Results") and of the CSM study's table ("The real CSM") is formatted here from
the summary.csv files of acs-trials and compared with the README's text.

Usage: check_readme_tables.py README IDEAL_SUMMARY CSM_SUMMARIES...
       check_readme_tables.py --print-csm CSM_SUMMARIES...
CSM_SUMMARIES: P_EQ_N REALIGNED (the PD, every error kind) PHASE_PLANE_P_EQ_N
PHASE_PLANE_REALIGNED (the phase-plane jet law on the gimbal error).
Exit codes: 0 every cell matches; 1 a cell differs or a table is missing (each named on stderr).
--print-csm prints the CSM table the README must hold, from the four summaries.
"""
import csv
import sys


def number(text):
    """A README number: Unicode minus, and 1.2e4 for 1.2e+04."""
    return text.replace("−", "-")


def fmt_g(value, digits):
    text = f"{value:.{digits}g}"
    if "e" in text:
        mantissa, exponent = text.split("e")
        text = f"{mantissa}e{int(exponent)}"
    return text


def angle_list(row):
    return ", ".join(f"{round(float(row[c]), 1):g}"
                     for c in ("target_roll_deg", "target_pitch_deg", "target_yaw_deg"))


def ideal_cells(row):
    settle = f"{float(row['settle_s']):.2f}" if row["settle_s"] else "never"
    return [row["run"], row["error"], angle_list(row), f"{float(row['initial_angle_deg']):.2f}",
            fmt_g(float(row["final_error_deg"]), 3), settle,
            f"{float(row['path_ratio']):.3f}", f"{float(row['max_deviation_deg']):.2f}",
            fmt_g(float(row["peak_torque_Nm"]), 4)]


def csm_cell(row):
    text = f"{fmt_g(float(row['final_error_deg']), 3)}° / {float(row['propellant_kg']):.1f} kg"
    return text + (", IMU lost" if row["imu_lost_s"] else "")


ALIGNMENTS = ("P = N", "realigned", "P = N, phase plane", "realigned, phase plane")
CSM_COLUMNS = [(error, alignment) for alignment in ALIGNMENTS[:2]
               for error in ("euler", "manifold", "gimbal")] + \
              [("gimbal", alignment) for alignment in ALIGNMENTS[2:]]


def table_after(lines, heading):
    """The rows (lists of cells) of the first table after the heading."""
    start = next((i for i, line in enumerate(lines) if line.strip() == heading), None)
    if start is None:
        return None
    rows = []
    for line in lines[start + 1:]:
        if line.startswith("|"):
            rows.append([number(c.strip()) for c in line.strip().strip("|").split("|")])
        elif rows:
            break
    return rows[2:]  # past the heading row and the rule


def read(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def csm_runs(paths):
    """The README cell of each (run, error, alignment)."""
    runs = {}
    for alignment, path in zip(ALIGNMENTS, paths):
        for r in read(path):
            runs[(r["run"], r["error"], alignment)] = csm_cell(r)
    return runs


def print_csm(paths):
    runs = csm_runs(paths)
    heading = [f"{error}, {alignment}" for error, alignment in CSM_COLUMNS]
    print("| trial | " + " | ".join(heading) + " |")
    print("|---|" + "---|" * len(heading))
    for trial in range(1, 7):
        cells = [runs.get((f"trial{trial}", e, a), "no such run") for e, a in CSM_COLUMNS]
        print(f"| {trial} | " + " | ".join(c.replace("-", "−") for c in cells) + " |")
    return 0


def main():
    if len(sys.argv) == 2 + len(ALIGNMENTS) and sys.argv[1] == "--print-csm":
        return print_csm(sys.argv[2:])
    if len(sys.argv) != 3 + len(ALIGNMENTS):
        print(" ".join(__doc__.strip().splitlines()[3:5]), file=sys.stderr)
        return 2
    readme, ideal = sys.argv[1:3]
    csm = sys.argv[3:]
    lines = open(readme, encoding="utf-8").read().splitlines()
    wrong = []

    shown = table_after(lines, "## Results (default configuration: FL on, design inertia "
                               "simplified, scalar gains)")
    measured = [ideal_cells(r) for r in read(ideal)]
    if shown is None or len(shown) != len(measured):
        wrong.append(f"the Results table has {0 if shown is None else len(shown)} rows, "
                     f"acs-trials {len(measured)}")
    else:
        for got, want in zip(shown, measured):
            if [number(c) for c in want] != got:
                wrong.append(f"Results, {want[0]} {want[1]}: README {got}, measured {want}")

    shown = table_after(lines, "## The real CSM: jets, gimbal angles, a 10 Hz DAP")
    runs = csm_runs(csm)
    if shown is None or len(shown) != 6:
        wrong.append("the CSM table lacks its six trials")
    else:
        for cells in shown:
            if len(cells) != 1 + len(CSM_COLUMNS):
                wrong.append(f"CSM table, trial {cells[0]}: {len(cells) - 1} columns, not "
                             f"{len(CSM_COLUMNS)} (euler, manifold, gimbal per alignment, then phase plane)")
            for (error, alignment), got in zip(CSM_COLUMNS, cells[1:]):
                want = number(runs.get((f"trial{cells[0]}", error, alignment), "no such run"))
                if got != want:
                    wrong.append(f"CSM table, trial {cells[0]} {error} {alignment}: README "
                                 f"'{got}', measured '{want}'")
    for w in wrong:
        print(f"check_readme_tables: {w}", file=sys.stderr)
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
