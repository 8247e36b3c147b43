#!/usr/bin/env python3
"""Names of file-local helpers are unique within each library (docs/architecture.md, "Unity builds"): CI compiles
each target's sources in batches (CMAKE_UNITY_BUILD), where two .cpp files' anonymous-namespace or static helpers of
one name clash, and which files share a batch changes whenever a file is added. A clash then fails only the unity
build, and only once the batches shift (it failed a clean-clone CI run: two num() in MissionItem.cpp and
StudyReport.cpp). This finds each name defined at file scope in an anonymous namespace, or static, in more than one
.cpp of planner/, ui/ or app/, prints both places and exits 1; 0 when there is none.

Usage: check_unity_names.py REPO_ROOT"""
import collections
import os
import re
import sys

DECL_KEYWORDS = ("if", "for", "while", "switch", "return", "using", "typedef", "template", "namespace", "case")


def strip(text):
    """The source without comments, string and character literals (their braces do not count)."""
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    text = re.sub(r'R"\((.*?)\)"', lambda m: '""' + "\n" * m.group(0).count("\n"), text, flags=re.S)
    text = re.sub(r'"(\\.|[^"\\\n])*"', '""', text)
    return re.sub(r"'(\\.|[^'\\\n])+'", "''", text)


def local_names(path):
    """(name, line) of each helper defined at file scope in an anonymous namespace, or static there."""
    found = []
    depth = 0
    anonymous_at = []  # the depths at which anonymous namespaces opened
    named_depths = set()  # depths that are inside named namespaces only (file scope for our purpose)
    for n, line in enumerate(strip(open(path, encoding="utf-8", errors="replace").read()).split("\n"), 1):
        s = line.strip()
        at_scope = line[:1] not in (" ", "\t") and s and not s.startswith(("}", "#", "{"))
        in_anonymous = bool(anonymous_at) and depth == anonymous_at[-1] + 1
        namespace_scope = depth == 0 or depth in named_depths
        if at_scope and (in_anonymous or (namespace_scope and re.match(r"static\s", s))):
            if not re.match(r"(%s)\b" % "|".join(DECL_KEYWORDS), s) and not s.startswith("~"):
                m = re.match(r"(?:static\s+)?(?:inline\s+)?(?:constexpr\s+)?(?:const\s+)?(?:struct|class|enum(?:\s+class)?|union)\s+(\w+)", s)
                name = m.group(1) if m else None
                if not name:
                    m = re.match(r"[\w:<>,\s\*&]*?\b(operator\s*\S+?|\w+)\s*\(", s)
                    m = m or re.match(r"[\w:<>,\s\*&\[\]]*?\b(\w+)\s*(?:=|\[|;|\{)", s)
                    name = m.group(1) if m else None
                if name and not name.startswith("__") and not name.startswith("operator"):
                    found.append((name, n))
        opened = re.match(r"namespace\s*\{", s)
        named = re.match(r"namespace\s+[\w:]+\s*\{", s)
        if opened:
            anonymous_at.append(depth)
        if named:
            named_depths.add(depth + 1)
        depth += line.count("{") - line.count("}")
        while anonymous_at and depth <= anonymous_at[-1]:
            anonymous_at.pop()
        named_depths = {d for d in named_depths if d <= depth}
    return found


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    problems = []
    for library in ("planner", "ui", "app"):
        places = collections.defaultdict(list)
        for base, _, files in os.walk(os.path.join(root, library)):
            for f in sorted(files):
                if f.endswith(".cpp"):
                    path = os.path.join(base, f)
                    for name, line in local_names(path):
                        places[name].append(f"{os.path.relpath(path, root)}:{line}")
        for name, where in sorted(places.items()):
            files = {w.rsplit(":", 1)[0] for w in where}
            if len(files) > 1:
                problems.append(f"{library}/: the file-local name {name} is defined in {len(files)} files ({', '.join(where)}): "
                                f"a unity build that puts them in one batch fails; rename all but one, or share one in a header")
    for p in problems:
        print(p)
    if not problems:
        print("every file-local helper's name is unique within planner/, ui/ and app/")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
