#!/usr/bin/env python3
"""Disk-full harness of the output folder: `plan` replaces an earlier plan in the same folder with a file-size limit
(RLIMIT_FSIZE, SIGXFSZ ignored: a write past the limit fails with EFBIG as a full disk's fails with ENOSPC), in a
plain folder (swapped whole) and in one holding a subfolder (the file-by-file fallback). After every run the folder
must hold exactly one plan's files: the earlier plan's when the run failed, the new one's when it succeeded.

    full_disk_plan_folder.py CLI MISSION TRIALS [SEED]

TRIALS runs in the fallback and half as many in a plain folder, each limit drawn (seeded) below the largest file
of the plan, so that some file always fails. Bounded by its runs (each one plan), not by a clock. Exits 1 on the
first mixed folder. docs/reliability.md gives the figures.
"""
import os
import random
import resource
import shutil
import signal
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True  # no __pycache__ in the source tree from the import below
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from kill_plan_folder import snapshot  # noqa: E402


def plan(cli, mission, out, seed, limit_bytes=None):
    def limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
    return subprocess.run([cli, "plan", mission, "--out", out, "--seed", str(seed), "--quiet", "--start-utc", "12:00:00"],
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, preexec_fn=limit if limit_bytes is not None else None)


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        return 64
    cli, mission, trials = sys.argv[1], sys.argv[2], int(sys.argv[3])
    rng = random.Random(int(sys.argv[4]) if len(sys.argv) > 4 else 31)
    work = tempfile.mkdtemp(prefix="fp-full-")
    try:
        refs = {}
        for seed in (1, 2):
            d = os.path.join(work, "ref%d" % seed)
            if plan(cli, mission, d, seed).returncode != 0:
                print("full-disk test: the reference plan (seed %d) failed" % seed)
                return 1
            refs[seed] = snapshot(d)
        largest = max(os.path.getsize(os.path.join(work, "ref2", n)) for n in os.listdir(os.path.join(work, "ref2")))
        out = os.path.join(work, "out")
        counts = {}
        for trial in range(trials + trials // 2):
            fallback = trial < trials
            shutil.rmtree(out, ignore_errors=True)
            shutil.copytree(os.path.join(work, "ref1"), out)
            if fallback:
                os.mkdir(os.path.join(out, "maps"))  # a subfolder: the folder cannot be swapped whole
            limit_bytes = rng.randrange(0, largest)
            r = plan(cli, mission, out, 2, limit_bytes)
            now = snapshot(out)
            now.pop("maps", None)
            expected = refs[2] if r.returncode == 0 else refs[1]
            kind = ("fallback " if fallback else "whole ") + ("new" if r.returncode == 0 else "old")
            leftovers = [n for n in os.listdir(out) if n.startswith(".")] + [n for n in os.listdir(work) if n.startswith(".out.")]
            if now != expected or leftovers:
                print("trial %d (%s, limit %d bytes, exit %d): MIXED folder or leftovers %s\n%s"
                      % (trial, kind, limit_bytes, r.returncode, leftovers, r.stderr.decode(errors="replace")[-600:]))
                for name in sorted(set(now) | set(refs[1]) | set(refs[2])):
                    print("  %-20s now %-10s old %-10s new %-10s" % (name, now.get(name, "-")[:8], refs[1].get(name, "-")[:8],
                                                                      refs[2].get(name, "-")[:8]))
                return 1
            counts[kind] = counts.get(kind, 0) + 1
        print("full-disk test: %d runs (limits below the largest file, %d bytes): %s; 0 mixed, nothing left behind"
              % (trials + trials // 2, largest, ", ".join("%s %d" % kv for kv in sorted(counts.items()))))
        return 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
