#!/usr/bin/env python3
"""Kill at any instant (docs/reliability.md): a run is killed with SIGKILL
at a chosen instant, then `drumdem resume` finishes it; its outputs must be
those of an uninterrupted run.

The instants come from drumdem's kill points (src/core/kill_point.hpp):
DRUMDEM_KILL_AT=NAME:N kills the run at the N-th pass through NAME, inside
the write it names, so a trial does not depend on timing or load:

  step        between two stepping chunks (during the computation)
  checkpoint  half-way through writing checkpoint.bin.tmp (or a stage's .chk)
  rename      a complete temporary file not yet renamed over its target
  vtk         half-way through writing a frame's .vtp file
  hdf5        inside an HDF5 frame: particle datasets written, contacts not,
              not flushed
  csv         half a row of monitors.csv, frames.csv or a record CSV on disk

The first trials take each point once, the rest a random point; N is drawn
at random among the passes the run makes (a draw past the last pass, so the
run ends unkilled, is drawn again lower). After each kill: trajectory.h5
must open with h5py, every frame in it readable; `drumdem resume` must
finish; then final.chk (but its run id), the final frame's .vtp files,
monitors.csv, frames.csv and every frame of trajectory.h5 (datasets and
attributes) must equal the uninterrupted run's.

usage: kill_anywhere.py DRUMDEM [--trials 20] [--seed 1] [--scenario FILE]
Prints one line a trial and "K/K identical"; exit status 1 on any failure.
"""
import argparse
import filecmp
import glob
import os
import random
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
POINTS = ["step", "checkpoint", "rename", "vtk", "hdf5", "csv"]


def drumdem(binary, *args, kill=None):
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive")
    env.pop("DRUMDEM_KILL_AT", None)
    if kill:
        env["DRUMDEM_KILL_AT"] = kill
    return subprocess.run([binary, *args, "--threads", "1", "--quiet"], capture_output=True, text=True, env=env)


def h5_frames(path):
    """Every frame of trajectory.h5 as {frame: {name: (attrs, data)}}; raises if it cannot be read."""
    import h5py
    import numpy as np
    out = {}
    with h5py.File(path, "r") as f:
        if "frames" not in f:
            return out
        for name, g in f["frames"].items():
            items = {"": (dict(g.attrs), None)}

            def visit(sub, obj, items=items):
                if isinstance(obj, h5py.Dataset):
                    items[sub] = ({k: np.asarray(v).tolist() for k, v in obj.attrs.items()}, obj[()])
                else:
                    items[sub] = ({k: np.asarray(v).tolist() for k, v in obj.attrs.items()}, None)

            g.visititems(visit)
            out[name] = items
    return out


def same_frames(a, b):
    import numpy as np
    if a.keys() != b.keys():
        return f"frames {sorted(set(a) ^ set(b))[:3]} in one file only"
    for frame in a:
        fa, fb = a[frame], b[frame]
        if fa.keys() != fb.keys():
            return f"frame {frame}: members differ"
        for k in fa:
            (aa, da), (ab, db) = fa[k], fb[k]
            if str(aa) != str(ab):
                return f"frame {frame}/{k}: attributes differ"
            if (da is None) != (db is None) or (da is not None and not np.array_equal(da, db)):
                return f"frame {frame}/{k}: data differ"
    return ""


def same_checkpoint(a, b):
    """Equal but for the run id (bytes 39..90) and so the checksum (last 8)."""
    x, y = open(a, "rb").read(), open(b, "rb").read()
    return len(x) == len(y) and x[:39] == y[:39] and x[90:-8] == y[90:-8]


def compare(ref, run):
    if not os.path.exists(os.path.join(run, "final.chk")):
        return "no final.chk"
    if not same_checkpoint(os.path.join(ref, "final.chk"), os.path.join(run, "final.chk")):
        return "final.chk differs"
    for f in ["monitors.csv", "frames.csv"]:
        if not filecmp.cmp(os.path.join(ref, f), os.path.join(run, f), shallow=False):
            return f"{f} differs"
    last = sorted(glob.glob(os.path.join(ref, "frames", "particles_*.vtp")))
    if last:
        tag = os.path.basename(last[-1])[len("particles_"):]
        for kind in ["particles_", "contacts_"]:
            a, b = os.path.join(ref, "frames", kind + tag), os.path.join(run, "frames", kind + tag)
            if not os.path.exists(b) or not filecmp.cmp(a, b, shallow=False):
                return f"final frame {kind + tag} differs"
    why = same_frames(h5_frames(os.path.join(ref, "trajectory.h5")), h5_frames(os.path.join(run, "trajectory.h5")))
    return f"trajectory.h5: {why}" if why else ""


def complete_lines(path):
    text = open(path).read()
    return text.splitlines(keepends=True)[: text.count("\n")]


def compare_prefix(ref, run):
    """A run that stopped cleanly part way (resume --max-steps) against a longer
    uninterrupted one: every monitor row, frame row, VTK frame and HDF5 frame
    the run wrote equals the reference's."""
    for f in ["monitors.csv", "frames.csv"]:
        a, b = complete_lines(os.path.join(ref, f)), complete_lines(os.path.join(run, f))
        if len(b) > len(a) or a[: len(b)] != b:
            return f"{f} differs"
    for row in complete_lines(os.path.join(run, "frames.csv"))[1:]:
        for name in row.strip().split(",")[4:6]:
            if not filecmp.cmp(os.path.join(ref, name), os.path.join(run, name), shallow=False):
                return f"frame {name} differs"
    a = h5_frames(os.path.join(ref, "trajectory.h5"))
    b = h5_frames(os.path.join(run, "trajectory.h5"))
    why = same_frames({k: a.get(k, {}) for k in b}, b)
    return f"trajectory.h5: {why}" if why else ""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("drumdem")
    ap.add_argument("--trials", type=int, default=20)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--scenario", default=os.path.join(ROOT, "tests", "support", "scenarios", "kill-drum-2d.toml"))
    ap.add_argument("--work", default=None)
    args = ap.parse_args()
    binary = os.path.abspath(args.drumdem)
    work = args.work or tempfile.mkdtemp(prefix="drumdem-kill-")
    os.makedirs(work, exist_ok=True)
    rng = random.Random(args.seed)
    ref = os.path.join(work, "ref")
    shutil.rmtree(ref, ignore_errors=True)
    r = drumdem(binary, "run", args.scenario, "--out", ref)
    if r.returncode != 0:
        sys.exit(f"the uninterrupted run failed: {r.stderr.strip()}")
    upper = {p: 5000 for p in POINTS}  # passes a run makes through each point: found by the draws
    failures = 0
    for trial in range(args.trials):
        point = POINTS[trial] if trial < len(POINTS) else rng.choice(POINTS)
        run = os.path.join(work, f"trial{trial}")
        while True:
            n = rng.randint(1, upper[point])
            shutil.rmtree(run, ignore_errors=True)
            r = drumdem(binary, "run", args.scenario, "--out", run, kill=f"{point}:{n}")
            if r.returncode == -9:
                break
            if r.returncode != 0:
                sys.exit(f"trial {trial}: run failed: {r.stderr.strip()}")
            upper[point] = n - 1  # the run passed point fewer than n times
            if upper[point] < 1:
                sys.exit(f"trial {trial}: the run never passes kill point {point}")
        problems = []
        h5 = os.path.join(run, "trajectory.h5")
        opened = "no trajectory.h5 yet"
        if os.path.exists(h5):
            opened = "trajectory.h5 unreadable"
            try:
                opened = f"h5py opens it, {len(h5_frames(h5))} frames"
            except Exception as e:  # noqa: BLE001 - any failure to read is the finding
                problems.append(f"h5py cannot read trajectory.h5 after the kill: {e}")
        r = drumdem(binary, "resume", run)
        if r.returncode != 0:
            problems.append(f"resume failed: {r.stderr.strip()}")
        else:
            why = compare(ref, run)
            if why:
                problems.append(why)
        status = "identical" if not problems else "FAIL: " + "; ".join(problems)
        print(f"trial {trial + 1}: killed at {point} pass {n}; {opened}; resumed: {status}")
        failures += bool(problems)
        if not problems:
            shutil.rmtree(run, ignore_errors=True)
    print(f"{args.trials - failures}/{args.trials} identical")
    if not args.work:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
