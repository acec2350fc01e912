#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The repository stands on its own: no tracked file points outside it or at a tracker.

Fails, listing every file:line, on
  - a path that leaves the repository for the folder it was developed beside: "../" followed by
    "shared", or "shared/" followed by "reference";
  - a reference to an issue by number: the word issue (or issues), then a number, with or
    without a '#';
  - words of the team that wrote it rather than of the project (the job title of its authors,
    "the track"+"er").
A reader has the repository only: what a document needs from elsewhere is written into it
(docs/ holds the paper's setup and the OMPL log format in the project's own words).

    standalone.py ROOT
"""
import re
import subprocess
import sys
from pathlib import Path

# Spelled in pieces, so that this file does not match itself.
OUTSIDE = re.compile(r"\.\./" + r"shared\b|\bshared/" + r"reference\b")
ISSUE = re.compile(r"\bissues?\s*#?\s*[0-9]+\b|\bissue\s+#", re.IGNORECASE)
TEAM = re.compile(r"\bengineer" + r"s?\b|\bthe track" + r"er\b", re.IGNORECASE)


def tracked_files(root: Path):
    listed = subprocess.run(["git", "-C", str(root), "ls-files", "-z", "--cached", "--others",
                             "--exclude-standard"], capture_output=True)
    if listed.returncode == 0:
        return sorted({n for n in listed.stdout.decode().split("\0") if n})
    # Not a git checkout (a source archive): every file outside build folders and .git.
    return sorted(str(p.relative_to(root)) for p in root.rglob("*")
                  if p.is_file() and not any(part.startswith(("build", ".git"))
                                             for part in p.relative_to(root).parts))


def main():
    if len(sys.argv) != 2:
        print("usage: standalone.py ROOT", file=sys.stderr)
        return 2
    root = Path(sys.argv[1]).resolve()
    problems = []
    files = tracked_files(root)
    for name in files:
        path = root / name
        if not path.is_file():
            continue
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue  # binary
        for number, line in enumerate(text.splitlines(), 1):
            for pattern, what in ((OUTSIDE, "points outside the repository"),
                                  (ISSUE, "names an issue by number"),
                                  (TEAM, "speaks of the team, not the project")):
                match = pattern.search(line)
                if match:
                    problems.append(f"{name}:{number}: {what}: '{match.group(0)}' in: "
                                    f"{line.strip()[:160]}")
    if problems:
        print(f"standalone: {len(problems)} lines of the repository point outside it, at an "
              f"issue number or at the team; write what the reader needs into the repository (docs/) instead:")
        for p in problems:
            print("  " + p)
        return 1
    print(f"standalone: {len(files)} files, none points outside the repository or at an issue")
    return 0


if __name__ == "__main__":
    sys.exit(main())
