#!/usr/bin/env python3
"""Writes docs/results.md from docs/results.template.md: reruns every table and checks every claim of the prose.

The template is the page's prose with directives, each a line of its own:

  @generate NAME: KIND --seed N          formation-planner-cli generate KIND --seed N --out OUT/NAME.json
  @compare NAME [check]: SCENE ARGS...   formation-planner-cli compare SCENE ARGS --out OUT/NAME; the line becomes the
                                         study's description, its table and a line "made by `COMMAND` at commit HASH"
  @script NAME: COMMAND                  a command printing a Markdown table ({CLI}, {OUT}, {BUILD} substituted)
  @image NAME FILE: docs/img/X.png       copies OUT/NAME/FILE there (the template refers to it as usual)
  @claim NAME: EXPRESSION                a Python expression on table NAME that must be true (see Table, below); a
                                         run of claim lines becomes one line naming what was checked

and, in the prose, {{NAME.ALGORITHM.FIELD}} (FIELD: mean std best worst median safe inband runs settle p evals) or
{{NAME: EXPRESSION}} for a figure of a table, so that no figure of the prose is typed by hand.

A claim that fails stops the page: the draft is written to OUT/results.md, docs/results.md is left as it was, the
failed claims are listed and the exit status is 1. The prose is then rewritten to say what the figures say.

--check reruns only the tables marked [check] (a small budget; ctest's results_claims), evaluates their claims, and
compares their rows with the rows of the same tables in docs/results.md, so that a page the code no longer gives fails.

Usage: results.py [--cli CLI] [--out OUT] [--threads N] [--page docs/results.md] [--check]
"""
import argparse
import csv
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DIRECTIVE = re.compile(r"^@(generate|compare|script|image|claim)\s+([A-Za-z0-9_-]+)(?:\s+([^:]*?))?\s*:\s*(.*)$")
PLACEHOLDER = re.compile(r"\{\{(.+?)\}\}")


def pv(p):
    """A p-value as the prose gives it."""
    if p < 1e-4:
        return f"{p:.1e}"
    if p < 0.01:
        return f"{p:.4f}"
    if p < 0.1:
        return f"{p:.3f}"
    return f"{p:.2f}"


def f1(x):
    return f"{x:.1f}"


def f2(x):
    return f"{x:.2f}"


def f3(x):
    return f"{x:.3f}"


def pct(a, b):
    """How much a is above b, in percent of b."""
    return f"{100 * (a - b) / b:+.2f}%"


class Table:
    """A table's figures for the claims and placeholders. Compare tables: algos(), mean(a), std(a), best(a), worst(a),
    median(a), safe(a), inband(a), runs(a), settle(a), evals(a), p(a) (against gepso), order() (best mean first),
    rank(a) (0 for the best mean). Script tables: rows() (dicts by column header), col(header)."""

    def __init__(self, name, kind, rows):
        self.name, self.kind, self._rows = name, kind, rows

    def ns(self):
        names = {k: getattr(self, k) for k in dir(self) if not k.startswith("_") and k not in ("ns", "name", "kind")}
        names.update(pv=pv, f1=f1, f2=f2, f3=f3, pct=pct, all=all, any=any, len=len, min=min, max=max, abs=abs,
                     sorted=sorted, sum=sum, float=float, int=int)
        return names

    def _row(self, a):
        for r in self._rows:
            if r["algorithm"] == a:
                return r
        raise KeyError(f"table {self.name} has no algorithm {a}")

    def algos(self):
        return [r["algorithm"] for r in self._rows]

    def mean(self, a): return float(self._row(a)["final_mean"])
    def std(self, a): return float(self._row(a)["final_std"])
    def best(self, a): return float(self._row(a)["final_best"])
    def worst(self, a): return float(self._row(a)["final_worst"])
    def median(self, a): return float(self._row(a)["final_median"])
    def safe(self, a): return int(self._row(a)["safe_runs"])
    def inband(self, a): return int(self._row(a)["in_band_runs"])
    def runs(self, a): return int(self._row(a)["runs"])
    def settle(self, a): return int(self._row(a)["settle_iteration"])
    def evals(self, a): return float(self._row(a)["evaluations_mean"])
    def p(self, a): return float(self._row(a)["p_value_vs_reference"])

    def order(self):
        return sorted(self.algos(), key=self.mean)

    def rank(self, a):
        return self.order().index(a)

    def rows(self):
        return self._rows

    def col(self, header):
        return [r[header] for r in self._rows]


def markdown_rows(text):
    """Dicts by header of the first Markdown table in text."""
    lines = [l for l in text.splitlines() if l.startswith("|")]
    if len(lines) < 2:
        return []
    cells = lambda l: [c.strip() for c in l.strip().strip("|").split("|")]
    head = cells(lines[0])
    return [dict(zip(head, cells(l))) for l in lines[2:]]


class Page:
    def __init__(self, args):
        self.args = args
        self.cli = os.path.abspath(args.cli)
        self.build = os.path.dirname(os.path.dirname(self.cli))
        self.out = os.path.abspath(args.out)
        self.tables = {}
        self.failed = []
        self.checked = 0
        self.commit = self._commit()

    def _commit(self):
        git = lambda *a: subprocess.run(["git", "-C", ROOT, *a], capture_output=True, text=True).stdout.strip()
        head = git("rev-parse", "--short=12", "HEAD") or "unknown"
        dirty = git("status", "--porcelain", "--untracked-files=no", "--", ".", ":(exclude)docs/results.md", ":(exclude)docs/img")
        return head + (" with uncommitted changes" if dirty else "")

    def shown(self, path):
        """A path as the page shows it: OUT for the output folder, relative to the repository otherwise."""
        if path.startswith(self.out):
            return "OUT" + path[len(self.out):]
        return os.path.relpath(path, ROOT) if os.path.isabs(path) else path

    def subst(self, text):
        return text.replace("{OUT}", self.out).replace("{CLI}", self.cli).replace("{BUILD}", self.build)

    def run(self, cmd, shell=False):
        t0 = time.time()
        r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, shell=shell,
                           executable="/bin/bash" if shell else None)
        if r.returncode != 0:
            sys.exit(f"results.py: {cmd if shell else shlex.join(cmd)} failed ({r.returncode}):\n{r.stderr[-3000:]}")
        print(f"  {time.time() - t0:6.1f} s  {cmd if shell else shlex.join(self.shown(c) for c in cmd)}", file=sys.stderr)
        return r.stdout

    def stamp(self, name, command):
        return f"Table `{name}`, made by `{command}` at commit `{self.commit}`."

    def generate(self, name, spec):
        path = os.path.join(self.out, name + ".json")
        cmd = [self.cli, "generate", *shlex.split(spec), "--out", path]
        self.run(cmd)
        self.generated = getattr(self, "generated", {})
        self.generated[name] = "formation-planner-cli " + shlex.join(["generate", *shlex.split(spec), "--out", self.shown(path)])

    def compare(self, name, spec):
        folder = os.path.join(self.out, name)
        words = shlex.split(self.subst(spec))
        cmd = [self.cli, "compare", *words, "--out", folder, "--threads", str(self.args.threads), "--quiet"]
        self.run(cmd)
        with open(os.path.join(folder, "summary.csv")) as f:
            rows = list(csv.DictReader(f))
        self.tables[name] = Table(name, "compare", rows)
        md = open(os.path.join(folder, "summary.md")).read()
        paras = md.split("\n\n")
        description = paras[1].strip()  # "30 runs per algorithm (seeds 1 .. 30), population ..."
        table = "\n".join(l for l in md.splitlines() if l.startswith("|"))
        shown = "formation-planner-cli " + shlex.join(self.shown(c) for c in cmd[1:])
        pre = ""
        for g, text in getattr(self, "generated", {}).items():
            if os.path.join(self.out, g + ".json") in words:
                pre = text + " && "
        return f"{description}\n\n{table}\n\n{self.stamp(name, pre + shown)}"

    def script(self, name, spec):
        out = self.run(self.subst(spec), shell=True)
        table = "\n".join(l for l in out.splitlines() if l.startswith("|"))
        self.tables[name] = Table(name, "script", markdown_rows(table))
        return f"{table}\n\n{self.stamp(name, spec.replace('{CLI}', 'build/app/formation-planner-cli').replace('{BUILD}', 'build').replace('{OUT}', 'OUT'))}"

    def claim(self, name, expr):
        table = self.tables.get(name)
        if table is None:
            sys.exit(f"results.py: a claim on {name} before its table: {expr}")
        self.checked += 1
        try:
            ok = bool(eval(expr, table.ns()))
        except Exception as e:  # a claim that cannot be evaluated is a failed claim
            ok, expr = False, f"{expr} ({type(e).__name__}: {e})"
        if not ok:
            self.failed.append(f"{name}: {expr}")
        return ok

    def placeholder(self, m):
        body = m.group(1).strip()
        if body in ("ELAPSED", "THREADS", "COMMIT"):
            return m.group(0)
        if ":" in body:
            name, expr = body.split(":", 1)
            table = self.tables[name.strip()]
            v = eval(expr, table.ns())
        else:
            name, _, rest = body.partition(".")
            algo, _, field = rest.rpartition(".")
            table = self.tables.get(name)
            if table is None:
                sys.exit(f"results.py: {{{{{body}}}}}: no such table")
            v = getattr(table, field)(algo)
            if field == "p":
                return pv(v)
        if isinstance(v, float):
            return f2(v)
        return str(v)

    def render(self, template, only_check=False):
        out, claims = [], []

        def flush():  # a paragraph's claims, as a paragraph after it
            if claims:
                out.extend(["", "*Checked on these figures:* " + "; ".join(f"`{c}`" for c in claims) + "."])
                claims.clear()

        for line in template.splitlines():
            m = DIRECTIVE.match(line)
            if not m:
                if not line.strip():
                    flush()
                out.append(line)
                continue
            what, name, flags, spec = m.groups()
            flags = (flags or "").replace("[", " ").replace("]", " ").split()
            if what != "claim":
                flush()
            if only_check and what != "claim" and "check" not in flags:
                continue
            if what == "generate":
                self.generate(name, spec)
            elif what == "compare":
                out.append(self.compare(name, spec))
            elif what == "script":
                out.append(self.script(name, spec))
            elif what == "image":
                src = os.path.join(self.out, name, flags[0])
                if not only_check:
                    shutil.copyfile(src, os.path.join(ROOT, spec))
            elif what == "claim":
                if only_check and name not in self.tables:
                    continue
                self.claim(name, spec)
                claims.append(spec)
                continue
        flush()
        text = "\n".join(out) + "\n"
        return PLACEHOLDER.sub(self.placeholder, text) if not only_check else text


def page_table(page_text, name):
    """The rows of table NAME in a written page: the Markdown table just above its stamp line."""
    lines = page_text.splitlines()
    for i, l in enumerate(lines):
        if l.startswith(f"Table `{name}`, made by"):
            j = i - 1
            while j >= 0 and not lines[j].startswith("|"):
                j -= 1
            rows = []
            while j >= 0 and lines[j].startswith("|"):
                rows.insert(0, lines[j])
                j -= 1
            return rows
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cli", default=os.path.join(ROOT, "build/app/formation-planner-cli"))
    ap.add_argument("--out", default=None, help="the studies' folder (default: studies/results; --check: a temporary one)")
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--template", default=os.path.join(ROOT, "docs/results.template.md"))
    ap.add_argument("--page", default=os.path.join(ROOT, "docs/results.md"))
    ap.add_argument("--check", action="store_true", help="rerun only the [check] tables and check their claims and rows")
    args = ap.parse_args()
    tmp = None
    if args.out is None:
        if args.check:
            tmp = tempfile.mkdtemp(prefix="fp-results-")
            args.out = tmp
        else:
            args.out = os.path.join(ROOT, "studies/results")
    os.makedirs(args.out, exist_ok=True)
    page = Page(args)
    template = open(args.template).read()
    t0 = time.time()
    if args.check:
        page.render(template, only_check=True)
        written = open(args.page).read()
        for name, table in page.tables.items():
            rows = page_table(written, name)
            fresh = [l for l in (open(os.path.join(page.out, name, "summary.md")).read().splitlines()) if l.startswith("|")]
            if rows != fresh:
                page.failed.append(f"{name}: {os.path.relpath(args.page, ROOT)}'s table is not what today's code gives:\n  page:  "
                                   + "\n         ".join(rows or ["(no table)"]) + "\n  today: " + "\n         ".join(fresh))
        if not page.tables:
            page.failed.append(f"{args.template} marks no table [check]: nothing was checked")
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)
        for f in page.failed:
            print("FAIL " + f)
        print(f"{len(page.tables)} tables rerun, {page.checked} claims checked, {len(page.failed)} failed "
              f"({time.time() - t0:.1f} s)")
        return 1 if page.failed else 0
    body = page.render(template)
    minutes = (time.time() - t0) / 60
    body = body.replace("{{ELAPSED}}", f"{minutes:.0f} minutes" if minutes >= 1.5 else f"{minutes * 60:.0f} s")
    body = body.replace("{{THREADS}}", str(args.threads)).replace("{{COMMIT}}", page.commit)
    draft = os.path.join(args.out, "results.md")
    open(draft, "w").write(body)
    for f in page.failed:
        print("FAIL " + f, file=sys.stderr)
    print(f"{len(page.tables)} tables, {page.checked} claims checked, {len(page.failed)} failed; "
          f"{minutes:.1f} minutes; draft {draft}", file=sys.stderr)
    if page.failed:
        print(f"{args.page} left as it was: rewrite the prose of {os.path.relpath(args.template, ROOT)} to say what "
              "the figures say, then rerun", file=sys.stderr)
        return 1
    shutil.copyfile(draft, args.page)
    print(f"wrote {args.page}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
