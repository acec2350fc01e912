#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Keep the code shown in tutorial READMEs identical to the code in main.cpp.

In main.cpp a region is the lines between two tag lines:

    // [tutorial:NAME]
    ...the code...
    // [/tutorial:NAME]

In README.md the region is shown by an include comment and the fenced block right after it:

    <!-- include: main.cpp NAME -->
    ```cpp
    ...the code...
    ```

The block must equal the region: its lines without any tag lines, with the indentation they
share removed. Every region must be shown, and every tutorials/NN_name/ folder must hold
README.md and main.cpp, be registered with physplan_add_tutorial() in tutorials/CMakeLists.txt
and be listed in tutorials/README.md.

    tutorials/sync_readme.py          check; exit 1 listing each drift
    tutorials/sync_readme.py --fix    rewrite the README blocks from main.cpp
"""

import argparse
import difflib
import pathlib
import re
import sys

TAG = re.compile(r"^\s*// \[(/?)tutorial:([A-Za-z0-9_.-]+)\]\s*$")
INCLUDE = re.compile(r"^<!--\s*include:\s*(\S+)\s+([A-Za-z0-9_.-]+)\s*-->\s*$")
FENCE_OPEN = re.compile(r"^```cpp\s*$")
FENCE_CLOSE = "```"
TUTORIAL_FOLDER = re.compile(r"^\d\d_[a-z0-9_]+$")


class Problems:
    """Collects "file:line: message" reports."""

    def __init__(self, root):
        self.root = root.parent
        self.items = []

    def add(self, path, line, message):
        where = path.relative_to(self.root) if path.is_relative_to(self.root) else path
        self.items.append(f"{where}:{line}: {message}" if line else f"{where}: {message}")


def dedent(lines):
    indents = [len(l) - len(l.lstrip(" ")) for l in lines if l.strip()]
    cut = min(indents, default=0)
    return [l[cut:] if l.strip() else "" for l in lines]


def read_regions(source, problems):
    """{name: (first line number, [lines])} of every region of a source file."""
    regions, open_regions = {}, {}
    lines = source.read_text(encoding="utf-8").splitlines()
    for number, line in enumerate(lines, start=1):
        tag = TAG.match(line)
        if tag:
            closing, name = tag.group(1) == "/", tag.group(2)
            if not closing:
                if name in open_regions or name in regions:
                    problems.add(source, number, f"region '{name}' is opened twice")
                open_regions[name] = number
                regions[name] = (number, [])
            elif name not in open_regions:
                problems.add(source, number, f"region '{name}' is closed but was never opened")
            else:
                del open_regions[name]
            continue
        for name in open_regions:  # regions may nest; tag lines belong to none of them
            regions[name][1].append(line)
    for name, number in open_regions.items():
        problems.add(source, number, f"region '{name}' is never closed (// [/tutorial:{name}])")
    return {name: (number, dedent(body)) for name, (number, body) in regions.items()}


def check_readme(readme, fix, problems):
    """Compares (or, with fix, rewrites) every included block. Returns the regions shown."""
    lines = readme.read_text(encoding="utf-8").splitlines()
    sources, shown, out = {}, set(), []
    i = 0
    while i < len(lines):
        line = lines[i]
        out.append(line)
        include = INCLUDE.match(line)
        i += 1
        if not include:
            continue
        file_name, name = include.group(1), include.group(2)
        source = readme.parent / file_name
        if not source.is_file():
            problems.add(readme, i, f"includes {file_name}, which does not exist")
            continue
        if source not in sources:
            sources[source] = read_regions(source, problems)
        if name not in sources[source]:
            problems.add(readme, i, f"includes region '{name}', which {file_name} does not have")
            continue
        shown.add((source, name))
        wanted = sources[source][name][1]

        # The block: the next non-blank line opens it, the next ``` closes it.
        j = i
        while j < len(lines) and not lines[j].strip():
            j += 1
        if j < len(lines) and FENCE_OPEN.match(lines[j]):
            k = j + 1
            while k < len(lines) and lines[k].rstrip() != FENCE_CLOSE:
                k += 1
            if k == len(lines):
                problems.add(readme, j + 1, f"the ```cpp block of region '{name}' is never closed")
                out.extend(lines[i:])
                break
            current = lines[j + 1 : k]
            if current != wanted:
                if fix:
                    print(f"{readme}: rewrote region '{name}' from {file_name}")
                else:
                    diff = difflib.unified_diff(wanted, current, f"{file_name} [{name}]",
                                                f"README.md [{name}]", lineterm="", n=1)
                    problems.add(readme, j + 1, f"region '{name}' differs from {file_name} "
                                 "(run tutorials/sync_readme.py --fix):\n    "
                                 + "\n    ".join(diff))
            i = k + 1
        elif fix:
            print(f"{readme}: added region '{name}' from {file_name}")
        else:
            problems.add(readme, i, f"include of region '{name}' is not followed by a ```cpp "
                         "block (run tutorials/sync_readme.py --fix)")
            continue
        out.extend(["```cpp", *wanted, FENCE_CLOSE])

    for source, regions in sources.items():
        for name, (number, _) in regions.items():
            if (source, name) not in shown:
                problems.add(source, number, f"region '{name}' is not shown in {readme.name} "
                             f"(add <!-- include: {source.name} {name} --> there)")
    if fix:
        text = "\n".join(out) + "\n"
        if text != readme.read_text(encoding="utf-8"):
            readme.write_text(text, encoding="utf-8")
    return shown


def check_folders(root, problems):
    """Every tutorials/NN_name/ folder is a whole tutorial, registered and listed."""
    cmake = (root / "CMakeLists.txt").read_text(encoding="utf-8")
    registered = set(re.findall(r"^\s*physplan_add_tutorial\(\s*([A-Za-z0-9_]+)", cmake, re.M))
    index = (root / "README.md").read_text(encoding="utf-8") if (root / "README.md").is_file() else ""
    folders = []
    for folder in sorted(p for p in root.iterdir() if p.is_dir()):
        if not TUTORIAL_FOLDER.match(folder.name):
            continue
        if not any(folder.iterdir()):
            print(f"note: {folder.name}/ is empty (git does not keep it); not checked yet")
            continue
        folders.append(folder)
        for needed in ("README.md", "main.cpp"):
            if not (folder / needed).is_file():
                problems.add(folder, 0, f"missing {needed}: every tutorial folder holds "
                             "README.md and main.cpp")
        if folder.name not in registered:
            problems.add(root / "CMakeLists.txt", 0, f"{folder.name} is not registered: add "
                         f"physplan_add_tutorial({folder.name} LIBS ... CHECKPOINT ...)")
        if f"{folder.name}/" not in index:
            problems.add(root / "README.md", 0, f"{folder.name} is not listed in the index "
                         f"(link it as {folder.name}/)")
    return folders


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fix", action="store_true", help="rewrite README blocks from main.cpp")
    parser.add_argument("--root", type=pathlib.Path, default=pathlib.Path(__file__).resolve().parent,
                        help="the tutorials folder (default: this script's folder)")
    args = parser.parse_args()
    root = args.root.resolve()
    problems = Problems(root)

    folders = check_folders(root, problems)
    blocks = 0
    for folder in folders:
        if (folder / "README.md").is_file():
            blocks += len(check_readme(folder / "README.md", args.fix, problems))

    if problems.items:
        print(f"{len(problems.items)} problem(s) in the tutorials:", file=sys.stderr)
        for item in problems.items:
            print(item, file=sys.stderr)
        return 1
    print(f"tutorials: {len(folders)} folders, {blocks} README code blocks, all in sync with main.cpp")
    return 0


if __name__ == "__main__":
    sys.exit(main())
