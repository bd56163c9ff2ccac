#!/usr/bin/env python3
"""Lists the longest function bodies and the longest files of the C++ sources, for the size
rules of docs/conventions.md (a review aid, not a test).

    scripts/function_sizes.py [--top N] [--under src/app] [--max-lines 60]

A function is a line ending in `{` whose text so far closes a parameter list `)` (with optional
qualifiers: const, override, noexcept, -> type, a constructor's initialiser list), outside a
class body's member declarations; its length is the line count from that line to its matching
brace. A heuristic on formatted code (clang-format): lambdas inside a function count toward it.
Exit 1 when --max-lines is given and a function under --under exceeds it.
"""
import argparse
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CONTROL = re.compile(r"^\s*(if|for|while|switch|catch|do|else|return|case)\b")
SIGNATURE_END = re.compile(r"\)\s*(const)?\s*(override|final|noexcept)?\s*(->\s*[\w:<>&*, ]+)?\s*\{$")


def strip(line):
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])*'", "''", line)
    return line.split("//", 1)[0].rstrip()


def functions(path):
    lines = [strip(l) for l in path.read_text(errors="replace").splitlines()]
    out = []
    i = 0
    while i < len(lines):
        text = lines[i]
        is_start = text.endswith("{") and not CONTROL.match(text) and (
            SIGNATURE_END.search(text) or re.search(r"^\s*:\s*\w|^\s*,\s*\w+[({]", text) and
            text.endswith(") {") or text.endswith("} {"))
        if not is_start or "=" in text.split("(")[0] and "operator" not in text:
            i += 1
            continue
        depth, j = 0, i
        while j < len(lines):
            depth += lines[j].count("{") - lines[j].count("}")
            if depth <= 0:
                break
            j += 1
        name = text.strip()
        k = i
        while k > 0 and "(" not in name:
            k -= 1
            name = lines[k].strip() + " " + name
        out.append((j - i + 1, f"{path.relative_to(ROOT)}:{i + 1}", name[:90]))
        i = j + 1
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--top", type=int, default=15)
    ap.add_argument("--under", default="src")
    ap.add_argument("--max-lines", type=int)
    o = ap.parse_args()
    files = sorted(p for p in (ROOT / o.under).rglob("*") if p.suffix in (".cpp", ".hpp"))
    found = sorted((f for p in files for f in functions(p)), reverse=True)
    print(f"longest functions under {o.under}:")
    for n, where, name in found[:o.top]:
        print(f"  {n:4d}  {where}  {name}")
    sizes = sorted(((len(p.read_text(errors='replace').splitlines()), p) for p in files),
                   reverse=True)
    print(f"longest files under {o.under}:")
    for n, p in sizes[:o.top]:
        print(f"  {n:4d}  {p.relative_to(ROOT)}")
    if o.max_lines and found and found[0][0] > o.max_lines:
        sys.exit(1)


if __name__ == "__main__":
    main()
