#!/usr/bin/env python3
"""A skipped test is reported as skipped, never as passed (issue 30, point 8).

QtTest exits 0 when a test function skips, so ctest counted a clone without ../shared as all passed. Every QtTest
suite now runs through tests/qtest.sh, which exits 77 (the suites' SKIP_RETURN_CODE) when a suite passed but
skipped something. This checks that script on made-up suites, on a real suite with ../shared taken away (a user's
clone), the same with FP_REQUIRE_SHARED (CI: a failure), and that ctest runs every suite that way.

Usage: check_skips.py QTEST_SH SHARED_SUITE BUILD_TESTS_DIR [CTEST]
  SHARED_SUITE: a suite with REQUIRE_SHARED tests (tst_interop).
"""
import json
import os
import subprocess
import sys

qtest, suite, tests_dir = sys.argv[1], sys.argv[2], sys.argv[3]
ctest = sys.argv[4] if len(sys.argv) > 4 else "ctest"
failures = []


def check(what, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)
        if detail:
            print(detail)


def run(cmd, env_changes=None):
    env = dict(os.environ)
    env.pop("FP_REQUIRE_SHARED", None)
    env.pop("FP_SHARED_DIR", None)
    env.update(env_changes or {})
    p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return p.returncode, p.stdout


def fake(totals, status):
    """A command that prints a QtTest summary line and exits with status."""
    return ["bash", "-c", f"echo 'Totals: {totals}, 0 blacklisted, 1ms'; exit {status}"]


# The script on made-up suites: a pass with a skip is 77, a failure stays a failure even beside a skip (and 77
# failures is not read as a skip), a clean pass is 0.
for totals, status, want in [("3 passed, 0 failed, 1 skipped", 0, 77), ("3 passed, 1 failed, 1 skipped", 1, 1),
                             ("0 passed, 77 failed, 0 skipped", 77, 1), ("3 passed, 0 failed, 0 skipped", 0, 0),
                             ("3 passed, 0 failed, 0 skipped", 139, 139)]:
    rc, out = run(["bash", qtest] + fake(totals, status))
    check(f"qtest.sh: '{totals}', exit {status} -> {want}", rc == want, f"got {rc}\n{out}")

# A user's clone: no ../shared. The suite's shared tests skip, say why, and the suite is reported skipped.
rc, out = run(["bash", qtest, suite], {"FP_SHARED_DIR": "/nonexistent/shared"})
check("without ../shared the suite exits 77 (skipped)", rc == 77, f"got {rc}\n{out}")
check("each skip says ../shared is not beside the checkout",
      "SKIP   :" in out and "../shared is not beside this checkout" in out, out)
check("its other tests still ran and passed", "PASS   :" in out and "FAIL!" not in out, out)

# CI has ../shared and says so: a missing shared file is a failure there, not a skip.
rc, out = run(["bash", qtest, suite], {"FP_SHARED_DIR": "/nonexistent/shared", "FP_REQUIRE_SHARED": "1"})
check("with FP_REQUIRE_SHARED a missing ../shared fails the suite", rc not in (0, 77) and "FAIL!" in out, f"got {rc}\n{out}")

# ctest runs every QtTest suite through qtest.sh with SKIP_RETURN_CODE 77; the other tests that can skip say 77 too.
listing = subprocess.run([ctest, "--show-only=json-v1"], cwd=tests_dir, stdout=subprocess.PIPE, text=True, check=True)
tests = json.loads(listing.stdout)["tests"]
check("ctest lists the suites", len(tests) >= 20, f"{len(tests)} tests")
for t in tests:
    command = t.get("command", [])
    props = {p["name"]: p["value"] for p in t.get("properties", [])}
    program = os.path.basename(command[0]) if command else ""
    runs_suite = program.startswith("tst_") or program == "xvfb-run"  # a suite run straight, not through qtest.sh
    through = len(command) > 1 and command[1].endswith("/qtest.sh")
    if runs_suite and not through:
        check(f"{t['name']} runs through qtest.sh", False, " ".join(command))
    if through or t["name"].endswith("_xvfb") or t["name"] == "mission_file_readers":
        check(f"{t['name']}: SKIP_RETURN_CODE 77", str(props.get("SKIP_RETURN_CODE")) == "77", str(props))

print(f"{len(failures)} failed" if failures else "all checks passed")
sys.exit(1 if failures else 0)
