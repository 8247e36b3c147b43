#!/usr/bin/env python3
"""After ctest: how many tests ran, how many were skipped and why (issue 30, point 8).

A QtTest suite that skipped a function is reported by ctest as skipped (tests/qtest.sh); this reads ctest's JUnit
file (ctest --output-junit FILE) and prints each skipped suite with the reasons its functions gave, and the test
functions passed and skipped over all suites.

Usage: test-summary.py JUNIT_XML [--fail-on-skips]
  --fail-on-skips: exit 1 if anything was skipped (CI, which has ../shared, Xvfb and the locales, needs every test).
"""
import re
import sys
import xml.etree.ElementTree as ET

path = sys.argv[1]
fail_on_skips = "--fail-on-skips" in sys.argv[2:]
cases = ET.parse(path).getroot().iter("testcase")
totals = re.compile(r"^Totals: (\d+) passed, (\d+) failed, (\d+) skipped", re.M)
skip_line = re.compile(r"^SKIP\s*:\s*(.*)$", re.M)
ran = skipped = failed = 0
functions = {"passed": 0, "failed": 0, "skipped": 0}
report = []
for case in cases:
    name = case.get("name")
    out = case.findtext("system-out") or ""
    for m in totals.finditer(out):
        functions["passed"] += int(m.group(1))
        functions["failed"] += int(m.group(2))
        functions["skipped"] += int(m.group(3))
    if case.find("skipped") is not None:
        skipped += 1
        reasons = [m.group(1).strip() for m in skip_line.finditer(out)]
        t = totals.search(out)
        counted = f" ({t.group(3)} of {int(t.group(1)) + int(t.group(3))} test functions)" if t else ""
        report.append(f"  {name}{counted}:")
        report.extend(f"    {r}" for r in (reasons or ["(no reason given)"]))
    elif case.find("failure") is not None or case.get("status") == "fail":
        failed += 1
    else:
        ran += 1

print(f"tests: {ran} passed, {failed} failed, {skipped} skipped (test functions: {functions['passed']} passed, "
      f"{functions['failed']} failed, {functions['skipped']} skipped)")
if report:
    print("skipped, and why:")
    print("\n".join(report))
if skipped and fail_on_skips:
    print(f"FAIL: {skipped} tests were skipped, and this run needs every test (FP_REQUIRE_EVERY_TEST)")
    sys.exit(1)
