#!/usr/bin/env python3
"""Long-run health (docs/reliability.md): a whole run killed with SIGKILL
every few minutes and resumed each time must equal the uninterrupted run bit
for bit: final.chk (but its run id), monitors.csv, frames.csv, the last
frame's .vtp files and every frame of trajectory.h5 (scripts/kill_anywhere.py
compares them). The default is the full cascading-3d run (50,000 spheres:
hours on a few cores); it is not part of `make test`.

usage: long_kill_resume.py DRUMDEM [--scenario scenarios/cascading-3d.toml]
           [--every 300] [--threads N] [--duration S] [--checkpoint-interval S]
           [--work DIR] [--alongside]
--duration and --checkpoint-interval rewrite those keys (a shortened form);
--every is the wall-clock time between kills, s (each kill comes that
long after the start or resume of the process it kills). --alongside runs
the uninterrupted reference at the same time as the killed run (each on
--threads threads) instead of before it.
"""
import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import kill_anywhere  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def wait_reference(process, t0):
    if process.wait() != 0:
        sys.exit(f"the uninterrupted run exited with status {process.returncode}")
    print(f"uninterrupted run: {time.time() - t0:.0f} s", flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("drumdem")
    ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "cascading-3d.toml"))
    ap.add_argument("--every", type=float, default=300.0)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--duration", type=float, default=None)
    ap.add_argument("--checkpoint-interval", type=float, default=None)
    ap.add_argument("--work", default=None)
    ap.add_argument("--alongside", action="store_true")
    args = ap.parse_args()
    binary = os.path.abspath(args.drumdem)
    work = args.work or tempfile.mkdtemp(prefix="drumdem-long-")
    os.makedirs(work, exist_ok=True)
    scenario = os.path.join(work, "scenario.toml")
    text = open(args.scenario).read()
    if args.duration is not None:
        text = re.sub(r"(?m)^duration\s*=\s*[^#\n]+", f"duration = {args.duration!r}  ", text)
    if args.checkpoint_interval is not None:
        text = re.sub(r"(?m)^checkpoint_interval\s*=\s*[^#\n]+", f"checkpoint_interval = {args.checkpoint_interval!r}  ",
                      text)
    open(scenario, "w").write(text)
    env = dict(os.environ, OMP_WAIT_POLICY="passive")
    env.pop("DRUMDEM_KILL_AT", None)
    common = ["--threads", str(args.threads), "--quiet"]

    ref, run = os.path.join(work, "ref"), os.path.join(work, "run")
    for d in (ref, run):
        shutil.rmtree(d, ignore_errors=True)
    t0 = time.time()
    reference = subprocess.Popen([binary, "run", scenario, "--out", ref, *common], env=env)
    if not args.alongside:
        wait_reference(reference, t0)

    kills, t0 = 0, time.time()
    cmd = [binary, "run", scenario, "--out", run, *common]
    while True:
        p = subprocess.Popen(cmd, env=env)
        try:
            status = p.wait(timeout=args.every)
        except subprocess.TimeoutExpired:
            p.send_signal(signal.SIGKILL)
            p.wait()
            kills += 1
            print(f"kill {kills} at {time.time() - t0:.0f} s", flush=True)
            cmd = [binary, "resume", run, *common]
            continue
        if status != 0:
            sys.exit(f"{' '.join(cmd)} exited with status {status}")
        break
    print(f"killed and resumed run: {kills} kills, {time.time() - t0:.0f} s", flush=True)
    if args.alongside:
        wait_reference(reference, t0)
    why = kill_anywhere.compare(ref, run)
    print("identical to the uninterrupted run" if not why else f"FAIL: {why}")
    if not args.work and not why:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if why else 0


if __name__ == "__main__":
    sys.exit(main())
