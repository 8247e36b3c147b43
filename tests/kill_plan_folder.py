#!/usr/bin/env python3
"""Fault test of the output folder: `plan` is killed with SIGKILL at random instants while it replaces an earlier
plan in the same folder; after every kill the folder must hold exactly one plan's files (all the earlier plan's or
all the new one's, byte for byte, nothing else), and nothing hidden may be left inside it.

    kill_plan_folder.py CLI MISSION TRIALS [SEED]

The kill instants are drawn (seeded, so the same trials are attempted each run) over the whole run, with half of
them in its last fifth, where the files are written. Prints how many kills left the old plan, the new plan, and a
staging folder beside it (cleared by the next plan), and exits 1 on the first mixed or damaged folder.
docs/reliability.md gives the figures.
"""
import hashlib
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time


def snapshot(folder):
    """name -> sha256 of every entry; report.json without its wall time (the one figure that varies)."""
    out = {}
    for name in sorted(os.listdir(folder)):
        path = os.path.join(folder, name)
        if not os.path.isfile(path) or os.path.islink(path):
            out[name] = "not a plain file"
            continue
        data = open(path, "rb").read()
        if name == "MANIFEST.txt":
            # Every file it lists must be there at its size; the names are what identify the plan (report.json's
            # size varies with its wall time).
            names = []
            for line in data.decode().splitlines():
                if not line or line.startswith("#"):
                    continue
                listed, size = line.split("\t")
                real = os.path.join(folder, listed)
                if not os.path.isfile(real) or os.path.getsize(real) != int(size):
                    names.append("DAMAGED " + listed)
                names.append(listed)
            data = "\n".join(names).encode()
        if name == "report.json":
            data = b"\n".join(l for l in data.split(b"\n") if b'"wall_time_s"' not in l)
        out[name] = hashlib.sha256(data).hexdigest()
    return out


def plan(cli, mission, out, seed):
    return subprocess.Popen([cli, "plan", mission, "--out", out, "--seed", str(seed), "--quiet", "--start-utc", "12:00:00"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 64
    cli, mission, trials = sys.argv[1], sys.argv[2], int(sys.argv[3])
    rng = random.Random(int(sys.argv[4]) if len(sys.argv) > 4 else 15)
    work = tempfile.mkdtemp(prefix="fp-kill-")
    try:
        refs, duration = {}, 0.0
        for seed in (1, 2):
            d = os.path.join(work, "ref%d" % seed)
            started = time.monotonic()
            rc = plan(cli, mission, d, seed).wait()
            duration = max(duration, time.monotonic() - started)
            if rc != 0:
                print("kill test: the reference plan (seed %d) exited %d" % (seed, rc))
                return 1
            refs[seed] = snapshot(d)
        if refs[1] == refs[2]:
            print("kill test: seeds 1 and 2 give identical plans; the test could not tell them apart")
            return 1
        out = os.path.join(work, "out")
        counts = {"old": 0, "new": 0, "staging left beside": 0}
        for trial in range(trials):
            shutil.rmtree(out, ignore_errors=True)
            shutil.copytree(os.path.join(work, "ref1"), out)
            delay = rng.uniform(0, 1.2 * duration) if trial % 2 == 0 else rng.uniform(0.8 * duration, 1.05 * duration)
            p = plan(cli, mission, out, 2)
            time.sleep(delay)
            p.send_signal(signal.SIGKILL)
            p.wait()
            if not os.path.isdir(out):
                print("trial %d (kill at %.3f s): the folder is gone" % (trial, delay))
                return 1
            now = snapshot(out)
            if now == refs[1]:
                counts["old"] += 1
            elif now == refs[2]:
                counts["new"] += 1
            else:
                print("trial %d (kill at %.3f s): MIXED or damaged folder" % (trial, delay))
                for name in sorted(set(now) | set(refs[1]) | set(refs[2])):
                    print("  %-20s now %-10s old %-10s new %-10s" % (name, now.get(name, "-")[:8], refs[1].get(name, "-")[:8],
                                                                      refs[2].get(name, "-")[:8]))
                return 1
            if any(n.startswith(".out.fp-stage-") for n in os.listdir(work)):
                counts["staging left beside"] += 1
        # The next plan into the folder clears whatever a kill left beside it.
        if plan(cli, mission, out, 2).wait() != 0 or snapshot(out) != refs[2]:
            print("kill test: a full plan after the kills did not leave the new plan")
            return 1
        leftovers = [n for n in os.listdir(work) if n.startswith(".out.")]
        if leftovers:
            print("kill test: left beside the folder after a full plan: %s" % leftovers)
            return 1
        print("kill test: %d trials (a full plan takes %.3f s): %d left the earlier plan whole, %d the new plan whole, "
              "0 mixed; %d left a staging folder beside it, cleared by the next plan"
              % (trials, duration, counts["old"], counts["new"], counts["staging left beside"]))
        return 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
