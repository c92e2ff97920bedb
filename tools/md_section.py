#!/usr/bin/env python3
"""Prints the first Markdown table under a heading of the Markdown read on standard input.

Usage: COMMAND | python3 tools/md_section.py "HEADING TEXT"
The heading is found by its start (`### HEADING TEXT...`); the table is the run of `|` lines
after it. For README blocks that quote one table of a command's Markdown output (the command
`tss_inverse validate` prints several), checked by tools/doc_figures.py.
"""
import sys


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__.splitlines()[2])
    heading, lines = sys.argv[1], sys.stdin.read().splitlines()
    start = next((i for i, l in enumerate(lines) if l.lstrip("#").strip().startswith(heading) and l.startswith("#")), None)
    if start is None:
        sys.exit(f"md_section.py: no heading starting with '{heading}'")
    rows = []
    for line in lines[start + 1:]:
        if line.startswith("|"):
            rows.append(line)
        elif rows or line.startswith("#"):
            break
    if not rows:
        sys.exit(f"md_section.py: no table under '{heading}'")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
