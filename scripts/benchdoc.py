"""Writes a benchmark script's section into a Markdown report (BENCHMARKS.md): the section that
starts with the heading `section` is replaced up to the next `## ` heading, or appended."""

from __future__ import annotations

import pathlib


def write_section(target: pathlib.Path, section: str, text: str) -> None:
    old = target.read_text() if target.exists() else ""
    if section in old:
        head, _, rest = old.partition(section)
        nxt = rest.find("\n## ")
        tail = rest[nxt + 1:] if nxt >= 0 else ""
        new = head + text + ("\n" + tail if tail else "")
    else:
        new = old.rstrip("\n") + "\n\n" + text
    target.write_text(new)


def report(text: str, section: str, targets: list[pathlib.Path], tool: str) -> None:
    """Prints the section and writes it into every target."""
    print()
    print(text)
    for target in targets:
        write_section(target, section, text)
        print(f"{tool}: wrote the section to {target}")
