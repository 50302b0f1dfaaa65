#!/usr/bin/env python3
"""One granulation run in four panels (docs/granulation.md): granules and the
largest granule against time; the mass fraction in each granule size class
against time (granules.csv); where bonds break, the histogram of the drum
angle of every broken bond (bond_events.csv; counter-clockwise from +x about
the drum's axis, the drum turning counter-clockwise); and the cross-section
of the last frame (trajectory.h5), the bed in grey and each granule's members
in a colour, which shows granules inside the bed.

usage: plot-granulation-run.py OUT.png RUN_DIR TITLE
"""
import csv
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt

CLASSES = ["2", "3", "4", "5", "6_9", "10_19", "20_up"]


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main():
    out, run, title = sys.argv[1], sys.argv[2], sys.argv[3]
    monitors = [r for r in read_csv(f"{run}/monitors.csv") if r.get("granules")]
    granules = read_csv(f"{run}/granules.csv")
    events = read_csv(f"{run}/bond_events.csv")
    fig, ax = plt.subplots(2, 2, figsize=(11, 8.5))

    a = ax[0][0]
    t = [float(r["time_s"]) for r in monitors]
    a.plot(t, [int(r["granules"]) for r in monitors], label="granules")
    a.plot(t, [int(r["largest_granule"]) for r in monitors], label="largest granule (particles)")
    a.plot(t, [int(r["wet_particles"]) for r in monitors], label="wet particles", alpha=0.6)
    a.set_yscale("symlog", linthresh=10)
    a.set_xlabel("time (s)")
    a.set_title("granules over time (monitors.csv)")
    a.legend(fontsize=8)
    a.grid(alpha=0.3)

    a = ax[0][1]
    tg = np.array([float(r["time_s"]) for r in granules])
    fractions = np.array([[float(r[f"mass_fraction_{c}"]) for c in CLASSES] for r in granules])
    labels = [c.replace("_up", "+").replace("_", "-") for c in CLASSES]
    a.stackplot(tg, fractions.T, labels=labels)
    a.set_xlabel("time (s)")
    a.set_ylabel("mass fraction of the bed")
    a.set_title("size distribution: mass in granules of n particles")
    a.legend(fontsize=8, title="n", loc="upper left")
    a.grid(alpha=0.3)

    a = ax[1][0]
    broken = [float(r["drum_angle_deg"]) for r in events if r["event"] == "broken"]
    formed = [float(r["drum_angle_deg"]) for r in events if r["event"] == "formed"]
    bins = np.arange(-180, 181, 10)
    a.hist(formed, bins=bins, histtype="step", label=f"formed ({len(formed)})")
    a.hist(broken, bins=bins, alpha=0.6, label=f"broken ({len(broken)})")
    a.set_xlabel("drum angle of the contact (degrees, counter-clockwise from +x)")
    a.set_ylabel("bonds")
    a.set_title("where bonds form and break (bond_events.csv)")
    a.legend(fontsize=8)
    a.grid(alpha=0.3)

    a = ax[1][1]
    with h5py.File(f"{run}/trajectory.h5") as f:
        frame = f["frames"][sorted(f["frames"].keys())[-1]]
        x = frame["position"][:]
        r = frame["radius"][:]
        g = frame["granule"][:]
        time = frame.attrs["time"]
        centre = f["model"].attrs["drum_centre"]
        radius = f["model"].attrs["drum_radius"]
    order = np.argsort(x[:, 2])
    x, r, g = x[order], r[order], g[order]
    s = (r * 2e3) ** 2 * 12
    bed = g < 0
    a.scatter(x[bed, 0] * 1e3, x[bed, 1] * 1e3, s=s[bed], c="0.8", linewidths=0)
    cmap = plt.get_cmap("tab20")
    a.scatter(x[~bed, 0] * 1e3, x[~bed, 1] * 1e3, s=s[~bed], c=[cmap(k % 20) for k in g[~bed]], linewidths=0)
    phi = np.linspace(0, 2 * np.pi, 200)
    a.plot((centre[0] + radius * np.cos(phi)) * 1e3, (centre[1] + radius * np.sin(phi)) * 1e3, "k-", lw=0.8)
    a.set_aspect("equal")
    a.set_xlabel("x (mm)")
    a.set_ylabel("y (mm)")
    a.set_title(f"t = {time:.3f} s: granules (colours) in the bed (grey)")

    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=100)


if __name__ == "__main__":
    main()
