#!/usr/bin/env python3
"""The planner's layers point one way (docs/architecture.md, "Layers"): a folder of planner/ includes only folders
listed below it there, and nothing of Qt. Prints each include that breaks the order (file:line, what it includes,
and the two layers) and exits 1; exits 0 when there is none.

Usage: check_layers.py REPO_ROOT"""
import os
import re
import sys


def layer_order(doc_path):
    """The folders of the ```layers block, top first."""
    text = open(doc_path, encoding="utf-8").read()
    m = re.search(r"```layers\n(.*?)```", text, re.S)
    if not m:
        sys.exit(f"{doc_path}: no ```layers block (the planner's folders, top first); add one")
    return [line.split("#")[0].strip() for line in m.group(1).splitlines() if line.split("#")[0].strip()]


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    doc = os.path.join(root, "docs", "architecture.md")
    order = layer_order(doc)
    rank = {name: len(order) - i for i, name in enumerate(order)}  # higher is above
    planner = os.path.join(root, "planner")
    folders = sorted(d for d in os.listdir(planner) if os.path.isdir(os.path.join(planner, d)))
    problems = []
    for d in folders:
        if d not in rank:
            problems.append(f"planner/{d}/ is not in {doc}'s layers block: add it where it belongs")
    for d in folders:
        for base, _, files in os.walk(os.path.join(planner, d)):
            for f in sorted(files):
                if not f.endswith((".h", ".cpp", ".inc")):
                    continue
                path = os.path.join(base, f)
                rel = os.path.relpath(path, root)
                for n, line in enumerate(open(path, encoding="utf-8", errors="replace"), 1):
                    m = re.match(r'\s*#\s*include\s*[<"]([^">]+)[">]', line)
                    if not m:
                        continue
                    inc = m.group(1)
                    if re.match(r"Q[A-Za-z0-9]*(/|$)", inc) or inc.startswith("Qt3D"):
                        problems.append(f"{rel}:{n}: includes <{inc}>: planner/ is pure C++, nothing of Qt")
                        continue
                    top = inc.split("/")[0]
                    if "/" not in inc or top == d or not os.path.isdir(os.path.join(planner, top)):
                        continue
                    if top in rank and d in rank and rank[top] >= rank[d]:
                        problems.append(f"{rel}:{n}: {d}/ includes {inc}, but {top}/ is not below {d}/ in docs/architecture.md's layers")
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} include(s) against the layers")
        return 1
    print(f"planner/: {len(folders)} folders, every include points down the layers ({' > '.join(order)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
