"""Every figure in docs/PERFORMANCE.md with the committed command that reproduces it.

    .venv/bin/python benchmarks/bench_check.py [--run] [--only TEXT] [--doc docs/PERFORMANCE.md]

Reads the document section by section (``##`` / ``###`` headings). A *command* is a line
``Command: `…` `` or any backticked ``python benchmarks/…`` / ``.venv/bin/python benchmarks/…`` /
``basinviz …`` command in the text; it covers the figures of its ``###`` subsection (a command
before the first ``###`` of a ``##`` section covers the subsections that name none).
A *figure* is a table row or text line holding a number. Sections whose heading starts with
``History`` are dated records, listed but not checked. Prints ``section | command | figure`` per
figure line, then the figures no command covers, and exits 1 if there are any.

``--run`` runs each distinct command once, in document order (``--only TEXT``: those containing
TEXT), from the repository root; compare its output with the table it covers. The benchmarks time a
shared machine: the document states the load of each run and the noise to expect.
"""
from __future__ import annotations

import argparse
import re
import shlex
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CMD = re.compile(r"`((?:\.venv/bin/)?python3? benchmarks/[^`]+|basinviz [^`]+|node benchmarks/[^`]+)`")
NUMBER = re.compile(r"\d")


@dataclass
class Figure:
    section: str
    line_no: int
    text: str
    commands: list[str]
    history: bool


def figures(doc: Path) -> list[Figure]:
    out: list[tuple[tuple[str, str], Figure]] = []
    cmds: dict[tuple[str, str], list[str]] = {}
    h2 = h3 = ""
    in_code = False
    for no, line in enumerate(doc.read_text().splitlines(), 1):
        if line.startswith("```"):
            in_code = not in_code
            continue
        if in_code:
            continue
        if line.startswith("## "):
            h2, h3 = line[3:].strip(), ""
            continue
        if line.startswith("### "):
            h3 = line[4:].strip()
            continue
        if line.startswith("# "):
            continue
        key = (h2, h3)
        for c in (c.strip() for c in CMD.findall(line)):
            if c not in cmds.setdefault(key, []):
                cmds[key].append(c)
        if not NUMBER.search(line) or re.fullmatch(r"\|?[\s\-:|]+\|?", line.strip()):
            continue
        if line.strip().startswith("Command:") or not h2:  # the preamble holds no figures
            continue
        section = f"{h2} / {h3}" if h3 else h2
        history = h2.lower().startswith("history") or h3.lower().startswith("history")
        out.append((key, Figure(section, no, line.strip(), [], history)))
    for (h2, h3), f in out:  # a subsection's commands cover all of it; a section's preamble, the whole section
        f.commands = list(cmds.get((h2, h3)) or cmds.get((h2, "")) or [])
    return [f for _, f in out]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--doc", type=Path, default=ROOT / "docs" / "PERFORMANCE.md")
    ap.add_argument("--run", action="store_true", help="run each distinct command once")
    ap.add_argument("--only", default=None, help="with --run: only the commands containing this text")
    ap.add_argument("--history", action="store_true", help="also list the history sections' lines")
    a = ap.parse_args(argv)
    figs = figures(a.doc)
    missing = [f for f in figs if not f.history and not f.commands]
    for f in figs:
        if f.history and not a.history:
            continue
        cmd = " ; ".join(f.commands) if f.commands else ("(history)" if f.history else "NO COMMAND")
        print(f"{f.section[:48]:<48} | {cmd[:90]:<90} | L{f.line_no}: {f.text[:110]}")
    current = [f for f in figs if not f.history]
    print(f"\n{len(current)} figure lines in the current report, {len(missing)} without a command; "
          f"{len(figs) - len(current)} history lines (dated records, not checked)")
    for f in missing:
        print(f"  NO COMMAND: L{f.line_no} [{f.section}] {f.text[:100]}")
    failed: list[str] = []
    if a.run:
        seen = []
        for f in current:
            for c in f.commands:
                if c not in seen and (a.only is None or a.only in c):
                    seen.append(c)
        for c in seen:
            argv_ = shlex.split(c)
            if argv_[0] in ("python", "python3"):
                argv_[0] = sys.executable
            elif argv_[0] == "basinviz":
                argv_ = [sys.executable, "-m", "basinviz.cli"] + argv_[1:]
            print(f"\n$ {c}", flush=True)
            r = subprocess.run(argv_, cwd=ROOT)
            if r.returncode:
                failed.append(c)
                print(f"command failed with exit code {r.returncode}: {c}")
        for c in failed:
            print(f"FAILED: {c}")
    return 1 if missing or failed else 0


if __name__ == "__main__":
    sys.exit(main())
