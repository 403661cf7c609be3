#!/usr/bin/env python3
"""Compares the lab's CSVs with Simbody's (scripts/validate.sh) and writes docs/validation.md.

    python3 tests/validation/compare.py RUNDIR OUT.md PLOT.dat

RUNDIR holds NAME.lab.csv (fivebar-headless simulate), NAME.simbody.csv (fivebar_simbody),
NAME.times (wall nanoseconds of each) and scenarios.txt (NAME<TAB>what it shows<TAB>passive-frictionless 0/1).
Per scenario: the largest |Δθ| (θ1, θ2) and |Δτ| over all common output times, the first time
|Δθ| > 1e-6 rad, and the energy: relative drift max|E − E0|/E0 of each side when the motion is
passive and frictionless (energy is conserved), else the largest |E_lab − E_simbody| in J.
"""
import csv
import os
import sys

PART_RAD = 1e-6  # "the trajectories part" threshold for the table


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main():
    run, out_md, plot = sys.argv[1], sys.argv[2], sys.argv[3]
    table = []
    with open(os.path.join(run, "scenarios.txt")) as f:
        specs = [line.rstrip("\n").split("\t") for line in f if line.strip()]
    for name, what, conservative, plotted in specs:
        a = rows(os.path.join(run, name + ".lab.csv"))
        b = rows(os.path.join(run, name + ".simbody.csv"))
        n = min(len(a), len(b))
        assert n > 1 and all(abs(float(a[i]["t"]) - float(b[i]["t"])) < 1e-9 for i in range(n)), name
        dth = dtau = 0.0
        part = None
        for i in range(n):
            d = max(abs(float(a[i]["theta1"]) - float(b[i]["theta1"])), abs(float(a[i]["theta2"]) - float(b[i]["theta2"])))
            dth = max(dth, d)
            dtau = max(dtau, abs(float(a[i]["tau1"]) - float(b[i]["tau1"])), abs(float(a[i]["tau2"]) - float(b[i]["tau2"])))
            if part is None and d > PART_RAD:
                part = float(a[i]["t"])
        ea = [float(r["energy"]) for r in a[:n]]
        eb = [float(r["energy"]) for r in b[:n]]
        if conservative == "1":
            energy = "drift %.2g / %.2g" % (max(abs(e - ea[0]) for e in ea) / ea[0], max(abs(e - eb[0]) for e in eb) / eb[0])
        else:
            energy = "max ΔE %.2g J" % max(abs(x - y) for x, y in zip(ea, eb))
        with open(os.path.join(run, name + ".times")) as f:
            tl, ts = [float(x) * 1e-9 for x in f.read().split()]  # ns → s
        table.append((name, what, float(a[n - 1]["t"]), dth, dtau, part, energy, tl, ts))
        if plotted == "1":
            with open(plot, "w") as f:
                f.write("# t theta1_lab theta2_lab theta1_simbody theta2_simbody |dtheta|\n")
                for i in range(n):
                    d = max(abs(float(a[i]["theta1"]) - float(b[i]["theta1"])), abs(float(a[i]["theta2"]) - float(b[i]["theta2"])))
                    f.write("%s %s %s %s %s %.6g\n" % (a[i]["t"], a[i]["theta1"], a[i]["theta2"], b[i]["theta1"], b[i]["theta2"], max(d, 1e-17)))
    with open(out_md + ".table", "w") as f:
        f.write("| scenario | what | duration s | max \\|Δθ\\| rad | max \\|Δτ\\| N·m | \\|Δθ\\| > 1e-6 from | energy: lab / Simbody | wall s: lab / Simbody |\n")
        f.write("|---|---|---|---|---|---|---|---|\n")
        for name, what, dur, dth, dtau, part, energy, tl, ts in table:
            f.write("| `%s` | %s | %g | %.2g | %.2g | %s | %s | %.3f / %.2f |\n" % (
                name, what, dur, dth, dtau, "never" if part is None else "%.3g s" % part, energy, tl, ts))
    print(open(out_md + ".table").read())


if __name__ == "__main__":
    main()
