#!/usr/bin/env python3
"""Fault test of the output folder: `plan` is killed with SIGKILL while it replaces an earlier plan in the same
folder; after every kill the folder must hold exactly one plan's files (all the earlier plan's or all the new one's,
byte for byte, MANIFEST.txt's sizes and SHA-256 matching every file it lists, nothing else but the user's own
subfolder), and nothing hidden may be left inside it.

    kill_plan_folder.py CLI MISSION TRIALS [SEED]

TRIALS kills at instants drawn (seeded, so the same trials are attempted each run) over the whole run, half of them
in its last fifth, where the files are written; every other one of them into a folder holding a subfolder (the
file-by-file fallback). Then the fallback is killed at each of its steps in turn (FP_TEST_STOP_IN_FOLDER_CHANGE=N
stops `plan` there, the test kills it): the renames a random instant hits once in a hundred trials. Where a kill left
the fallback's journal, a reader (`inspect` of a file in the folder) must first roll the change back and say so, and
the folder must then be the earlier plan. Bounded by trials and steps, not time. Prints how many kills left the old
plan, the new plan, a journal rolled back, and a staging folder beside it (cleared by the next plan); exits 1 on the
first mixed or damaged folder. docs/reliability.md gives the figures.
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
                listed, size, sha = line.split("\t")
                real = os.path.join(folder, listed)
                if (not os.path.isfile(real) or os.path.getsize(real) != int(size)
                        or hashlib.sha256(open(real, "rb").read()).hexdigest() != sha):
                    names.append("DAMAGED " + listed)
                names.append(listed)
            data = "\n".join(names).encode()
        if name == "report.json":
            data = b"\n".join(l for l in data.split(b"\n") if b'"wall_time_s"' not in l)
        out[name] = hashlib.sha256(data).hexdigest()
    return out


def whole(folder, own):
    """None when the folder holds nothing MANIFEST.txt does not list but MANIFEST.txt and `own`; else the stranger."""
    listed = {"MANIFEST.txt", own}
    for line in open(os.path.join(folder, "MANIFEST.txt")).read().splitlines():
        if line and not line.startswith("#"):
            listed.add(line.split("\t")[0])
    strangers = sorted(set(os.listdir(folder)) - listed)
    return strangers[0] if strangers else None


def plan(cli, mission, out, seed, stop_at=None):
    env = dict(os.environ)
    if stop_at is not None:
        env["FP_TEST_STOP_IN_FOLDER_CHANGE"] = str(stop_at)
    return subprocess.Popen([cli, "plan", mission, "--out", out, "--seed", str(seed), "--quiet", "--start-utc", "12:00:00"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)


JOURNAL = "MANIFEST.txt.journal"


def read_back(cli, out):
    """A reader of the folder: rolls back a journal a kill left (and must say so). Returns (journal found, stderr)."""
    found = os.path.exists(os.path.join(out, JOURNAL))
    r = subprocess.run([cli, "inspect", os.path.join(out, "UAV1.waypoints")], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    err = r.stderr.decode(errors="replace")
    if found and "the earlier files were put back" not in err:
        return found, "a journal was there and the reader did not roll it back: " + err[-400:]
    if os.path.exists(os.path.join(out, JOURNAL)):
        return found, "the journal is still there after a reader: " + err[-400:]
    return found, None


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
        counts = {"old": 0, "new": 0, "journal rolled back": 0, "staging left beside": 0}

        def check(what, fallback):
            if not os.path.isdir(out):
                print("%s: the folder is gone" % what)
                return False
            journal, problem = read_back(cli, out)
            now = snapshot(out)
            if fallback:
                now.pop("maps", None)
            stranger = whole(out, "maps" if fallback else None)
            if problem is None and stranger is None and now == refs[1]:
                counts["old"] += 1
            elif problem is None and stranger is None and now == refs[2] and not journal:
                counts["new"] += 1
            else:
                print("%s: MIXED or damaged folder%s%s" % (what, "; " + problem if problem else "",
                                                            "; not in MANIFEST.txt: " + stranger if stranger else ""))
                for name in sorted(set(now) | set(refs[1]) | set(refs[2])):
                    print("  %-20s now %-10s old %-10s new %-10s" % (name, now.get(name, "-")[:8], refs[1].get(name, "-")[:8],
                                                                      refs[2].get(name, "-")[:8]))
                return False
            counts["journal rolled back"] += journal
            if any(n.startswith(".out.fp-stage-") for n in os.listdir(work)):
                counts["staging left beside"] += 1
            return True

        def fresh(fallback):
            shutil.rmtree(out, ignore_errors=True)
            shutil.copytree(os.path.join(work, "ref1"), out)
            if fallback:
                os.mkdir(os.path.join(out, "maps"))  # a subfolder: the folder cannot be swapped whole

        for trial in range(trials):
            fallback = trial % 4 >= 2
            fresh(fallback)
            delay = rng.uniform(0, 1.2 * duration) if trial % 2 == 0 else rng.uniform(0.8 * duration, 1.05 * duration)
            p = plan(cli, mission, out, 2)
            time.sleep(delay)
            p.send_signal(signal.SIGKILL)
            p.wait()
            if not check("trial %d (kill at %.3f s%s)" % (trial, delay, ", fallback" if fallback else ""), fallback):
                return 1
        # Every step of the fallback in turn, until a run goes through unstopped.
        steps = 0
        for step in range(1, 101):
            fresh(True)
            p = plan(cli, mission, out, 2, stop_at=step)
            _, status = os.waitpid(p.pid, os.WUNTRACED)
            if not os.WIFSTOPPED(status):
                p.returncode = os.waitstatus_to_exitcode(status)
                before = counts["new"]
                if p.returncode != 0 or not check("the fallback unstopped", True) or counts["new"] != before + 1:
                    print("kill test: the fallback's unstopped run (exit %d) did not leave the new plan" % p.returncode)
                    return 1
                break
            p.send_signal(signal.SIGKILL)
            p.wait()
            steps += 1
            if not check("fallback killed at its step %d" % step, True):
                return 1
        else:
            print("kill test: the fallback was still stopping at its step 100")
            return 1
        if steps < 5 or counts["journal rolled back"] < 3:
            print("kill test: the fallback stopped at only %d steps (%d journals)" % (steps, counts["journal rolled back"]))
            return 1
        # The next plan into the folder clears whatever a kill left beside it.
        fresh(False)
        if plan(cli, mission, out, 2).wait() != 0 or snapshot(out) != refs[2]:
            print("kill test: a full plan after the kills did not leave the new plan")
            return 1
        leftovers = [n for n in os.listdir(work) if n.startswith(".out.")]
        if leftovers:
            print("kill test: left beside the folder after a full plan: %s" % leftovers)
            return 1
        print("kill test: %d trials (a full plan takes %.3f s; every other one in the file-by-file fallback) and the "
              "fallback killed at each of its %d steps: %d left the earlier plan whole (%d of them through a journal a "
              "reader rolled back), %d the new plan whole, 0 mixed; %d left a staging folder beside it, cleared by the "
              "next plan" % (trials, duration, steps, counts["old"], counts["journal rolled back"], counts["new"],
                             counts["staging left beside"]))
        return 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
