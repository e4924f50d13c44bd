#!/usr/bin/env python3
"""Puts one generated section into bench/RESULTS.md (or any OUT file), for the bench/run_*.sh scripts.

    results_section.py OUT SECTION_FILE NAME [--top]

The section file holds the whole block, "<!-- NAME:begin ... -->" through "<!-- NAME:end -->". An existing block of
that name is replaced in place; otherwise the block is appended (with --top: inserted under the "# " title line).
OUT is created with the title when it does not exist. Other sections are never touched.
"""
import re
import sys


def main() -> int:
    if len(sys.argv) not in (4, 5) or (len(sys.argv) == 5 and sys.argv[4] != "--top"):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    out, section_file, name = sys.argv[1:4]
    top = len(sys.argv) == 5
    section = open(section_file, encoding="utf-8").read()
    if not section.endswith("\n"):
        section += "\n"
    try:
        text = open(out, encoding="utf-8").read()
    except FileNotFoundError:
        text = "# Poinsot benchmark results\n"
    block = re.compile(r"<!-- " + re.escape(name) + r":begin.*?<!-- " + re.escape(name) + r":end -->\n?", re.S)
    if block.search(text):
        text = block.sub(lambda _: section, text, count=1)
    elif top and text.startswith("# "):
        title, _, rest = text.partition("\n")
        text = title + "\n\n" + section + "\n" + rest.lstrip("\n")
    else:
        text = text.rstrip("\n") + "\n\n" + section
    with open(out, "w", encoding="utf-8") as f:
        f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
