#!/usr/bin/env python3
#  swimFoam: bio-inspired swimmer simulation on OpenFOAM
#  Copyright (C) 2026 swimFoam developers
#  License: GPL-3.0-or-later (see LICENSE)
"""References of a source tree that lead outside it or nowhere.

Usage: docLinks.py TOP

Checks every file git tracks under TOP (text files; binaries are skipped;
so is this checker with its test, which spell the patterns as data):
  - no reference to files outside the repository: an absolute /work/ path,
    a shared/ folder, the specification's spec/*.md files, or a bare
    cases.md, kinematics.md or metrics.md outside doc/ (those names exist only
    as doc/ pages, so a bare one means the old specification);
  - every doc/<page>.md named anywhere exists, and its #anchor, if given, is
    a heading of that page;
  - every relative Markdown link [text](target) of a .md file leads to a
    tracked file (or directory), and its #anchor to a heading of the target
    page (GitHub's heading anchors: lower case, punctuation dropped, spaces
    as hyphens, repeats numbered -1, -2, ...).
Prints one line per problem (file:line: what) and exits 1 if there is any.
"""

import re
import subprocess
import sys
from pathlib import Path

# This checker and its test spell the forbidden patterns as data
SELF = ("tests/cases/lib/docLinks.py", "tests/cases/test_docLinks.sh")

OUTSIDE = [
    (re.compile(r"/work/"), "an absolute /work/ path"),
    (re.compile(r"(?<![\w-])shared/"), "a shared/ folder outside the repository"),
    (re.compile(r"(?<![\w-])spec/[\w.-]*\.md"), "the specification's spec/ files"),
]
BARE_PAGE = re.compile(r"(?<![\w./-])(cases|kinematics|metrics)\.md")
DOC_REF = re.compile(r"(?<![\w.-])doc/([\w.-]+\.md)(#[\w-]+)?")
MD_LINK = re.compile(r"\]\(([^()\s]+)\)")


def tracked_files(top):
    out = subprocess.run(
        ["git", "-C", str(top), "ls-files", "-z"],
        check=True, capture_output=True,
    ).stdout.decode()
    return [p for p in out.split("\0") if p]


def read_text(path):
    data = path.read_bytes()
    if b"\0" in data[:8192]:
        return None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return None


def slug(heading):
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def anchors(text):
    """GitHub's anchors of the page's headings (outside fenced code)."""
    found = set()
    seen = {}
    fenced = False
    for line in text.splitlines():
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        m = None if fenced else re.match(r"#{1,6}\s+(.*?)\s*#*\s*$", line)
        if m:
            base = slug(m.group(1))
            n = seen.get(base, 0)
            seen[base] = n + 1
            found.add(base if n == 0 else f"{base}-{n}")
    return found


def main(top):
    top = Path(top).resolve()
    files = tracked_files(top)
    tracked = set(files)
    directories = {str(Path(f).parent) for f in files}
    texts = {}
    for f in files:
        texts[f] = read_text(top / f) if (top / f).is_file() else None

    anchor_cache = {}

    def page_anchors(rel):
        if rel not in anchor_cache:
            text = texts.get(rel)
            anchor_cache[rel] = anchors(text) if text is not None else set()
        return anchor_cache[rel]

    problems = []
    for f in files:
        text = texts[f]
        if text is None or f in SELF:
            continue
        in_doc = f.startswith("doc/")
        for lineno, line in enumerate(text.splitlines(), 1):
            where = f"{f}:{lineno}"
            for pattern, what in OUTSIDE:
                if pattern.search(line):
                    problems.append(f"{where}: points at {what}: {line.strip()}")
            if not in_doc:
                for m in BARE_PAGE.finditer(line):
                    problems.append(
                        f"{where}: bare {m.group(0)} (the old specification;"
                        f" point at a doc/ page): {line.strip()}"
                    )
            for m in DOC_REF.finditer(line):
                page = "doc/" + m.group(1)
                if page not in tracked:
                    problems.append(f"{where}: {page} does not exist")
                elif m.group(2) and m.group(2)[1:] not in page_anchors(page):
                    problems.append(
                        f"{where}: {page} has no heading {m.group(2)}"
                    )
            if not f.endswith(".md"):
                continue
            for m in MD_LINK.finditer(line):
                target = m.group(1)
                if re.match(r"[a-z][a-z0-9+.-]*:", target):
                    continue        # http:, https:, mailto:
                path, _, anchor = target.partition("#")
                if path:
                    rel = str(Path(*_normal((Path(f).parent / path).parts)))
                    if rel.startswith(".."):
                        problems.append(f"{where}: link {target} leaves the repository")
                        continue
                    if rel not in tracked and rel not in directories:
                        problems.append(f"{where}: link {target}: {rel} is not in the repository")
                        continue
                else:
                    rel = f
                if anchor and rel.endswith(".md") and anchor not in page_anchors(rel):
                    problems.append(f"{where}: link {target}: {rel} has no heading #{anchor}")

    for p in problems:
        print(p)
    print(f"docLinks: {len(files)} tracked files, {len(problems)} problems")
    return 1 if problems else 0


def _normal(parts):
    """Path parts with '.' and 'dir/..' removed; a leading '..' is kept."""
    out = []
    for part in parts:
        if part == ".":
            continue
        if part == ".." and out and out[-1] != "..":
            out.pop()
        else:
            out.append(part)
    return out or ["."]


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
