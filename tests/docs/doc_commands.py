#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Every shell block of the learning path, run as written.

The documents, in the order a student reads them: README.md, tutorials/README.md, the steps
tutorials/NN_*/README.md, tutorials/coursework/README.md and every README.md below it. A shell
block is a fenced block tagged sh, bash or shell. It runs with bash -e -o pipefail, from the
repository root, after the blocks before it, in one fresh copy of the repository, so that one
build folder serves them all as it serves the student. HTML comments right before a block
(blank lines between are allowed) change that, one directive each:

    <!-- doc-test: skip (why it cannot run here) -->     never run; the reason is required
    <!-- doc-test: cwd tutorials/coursework/01_x -->     run from this folder (relative to the root)
    <!-- doc-test: exit 1 (why the command fails) -->    the block must exit with this status
    <!-- doc-test: expect (NOT YET DONE) -->             its output must match this regex
    <!-- doc-test: needs ompl_benchmark_statistics -->   run only where these programs exist;
                                                         with CI=true a missing one is a failure
    <!-- doc-test: timeout 1800 -->                      seconds (default 900)

Every fence in these documents must name its language (```text for output), so that no shell
command hides in an untagged block.

    doc_commands.py check ROOT             the documents parse: fences tagged, directives known
    doc_commands.py list ROOT              the blocks in order, with where and how each runs
    doc_commands.py run ROOT --work DIR    copy ROOT's files into DIR/checkout and run every block
        [--from DOC:LINE]                  keep DIR's builds, refresh the copy, start at that block

`run` copies the files git lists (tracked, and new ones not ignored), makes the copy a git
repository of its own (tutorial 12 restores a file with git), sets HOME to DIR/home (the
coursework installs into $HOME/physplan-install) and drops compiler launchers such as ccache,
so that the build is a student's first build (PHYSPLAN_DOC_TEST_CACHE=1 keeps them: a cache
changes how soon an object is there, not what it is). It stops at the first block that fails, prints
the block, where it is, and the end of its output; every block's output is in DIR/log/.
"""
import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

SHELL_LANGUAGES = {"sh", "bash", "shell"}
DEFAULT_TIMEOUT = 900
FENCE = re.compile(r"^(\s*)(`{3,}|~{3,})\s*([^\s`]*)\s*$")
DIRECTIVE = re.compile(r"^\s*<!--\s*doc-test:\s*(.*?)\s*-->\s*$")


@dataclass
class Block:
    doc: str  # relative to the root
    line: int  # of the opening fence, from 1
    code: str
    cwd: str = "."
    skip: str = ""  # the reason, if skipped
    exit_status: int = 0
    exit_reason: str = ""
    expect: str = ""  # a regex the output must match
    needs: list = field(default_factory=list)
    timeout: int = DEFAULT_TIMEOUT

    def where(self):
        return f"{self.doc}:{self.line}"


class DocError(Exception):
    pass


def documents(root: Path):
    """The learning path's documents, in reading order (paths relative to root)."""
    docs = ["README.md", "tutorials/README.md"]
    docs += sorted(str(p.relative_to(root)) for p in root.glob("tutorials/[0-9][0-9]_*/README.md"))
    coursework = root / "tutorials/coursework"
    if (coursework / "README.md").exists():
        docs.append("tutorials/coursework/README.md")
        docs += sorted(str(p.relative_to(root)) for p in coursework.glob("*/**/README.md"))
    return [d for d in docs if (root / d).exists()]


def parse_directive(text, where, block_args):
    """Applies one directive's text to block_args (a dict)."""
    word, _, rest = text.partition(" ")
    rest = rest.strip()
    if word == "skip":
        reason = re.fullmatch(r"\((.+)\)", rest)
        if not reason:
            raise DocError(f"{where}: 'doc-test: skip' needs a reason in parentheses, "
                           f"e.g. <!-- doc-test: skip (runs the full benchmark) -->")
        block_args["skip"] = reason.group(1)
    elif word == "cwd":
        if not rest or rest.startswith("/") or ".." in Path(rest).parts:
            raise DocError(f"{where}: 'doc-test: cwd' needs a folder relative to the repository "
                           f"root, got '{rest}'")
        block_args["cwd"] = rest
    elif word == "exit":
        m = re.fullmatch(r"([0-9]+)\s*\((.+)\)", rest)
        if not m:
            raise DocError(f"{where}: 'doc-test: exit' needs a status and a reason, "
                           f"e.g. <!-- doc-test: exit 1 (the skeleton is not yet done) -->")
        block_args["exit_status"], block_args["exit_reason"] = int(m.group(1)), m.group(2)
    elif word == "expect":
        m = re.fullmatch(r"\((.+)\)", rest)
        if not m:
            raise DocError(f"{where}: 'doc-test: expect' needs a regex in parentheses, "
                           f"e.g. <!-- doc-test: expect (properties pass: DONE) -->")
        try:
            re.compile(m.group(1))
        except re.error as e:
            raise DocError(f"{where}: 'doc-test: expect ({m.group(1)})': not a regex: {e}")
        block_args["expect"] = m.group(1)
    elif word == "needs":
        if not rest:
            raise DocError(f"{where}: 'doc-test: needs' needs the programs it needs")
        block_args["needs"] = rest.split()
    elif word == "timeout":
        if not rest.isdigit() or int(rest) <= 0:
            raise DocError(f"{where}: 'doc-test: timeout' needs a number of seconds, got '{rest}'")
        block_args["timeout"] = int(rest)
    else:
        raise DocError(f"{where}: unknown directive 'doc-test: {text}'; expected skip (reason), "
                       f"cwd FOLDER, exit N (reason), expect (REGEX), needs PROGRAM..., or "
                       f"timeout SECONDS")


def parse(root: Path, doc: str):
    """The shell blocks of one document; raises DocError on an untagged fence or a bad directive."""
    lines = (root / doc).read_text(encoding="utf-8").splitlines()
    blocks = []
    pending = {}  # directives waiting for their block
    pending_line = 0
    i = 0
    while i < len(lines):
        text = lines[i]
        directive = DIRECTIVE.match(text)
        if directive:
            if not pending:
                pending_line = i + 1
            parse_directive(directive.group(1), f"{doc}:{i + 1}", pending)
            i += 1
            continue
        fence = FENCE.match(text)
        if fence:
            indent, marker, language = fence.groups()
            start = i + 1
            body = []
            i += 1
            while i < len(lines):
                close = FENCE.match(lines[i])
                if close and close.group(2)[0] == marker[0] and len(close.group(2)) >= len(marker) \
                        and not close.group(3):
                    break
                line = lines[i]
                body.append(line[len(indent):] if line.startswith(indent) else line.lstrip())
                i += 1
            else:
                raise DocError(f"{doc}:{start}: this fence is never closed")
            if not language:
                raise DocError(f"{doc}:{start}: a fenced block without a language; tag it "
                               f"(```sh for commands to run, ```text for output)")
            if language in SHELL_LANGUAGES:
                blocks.append(Block(doc=doc, line=start, code="\n".join(body) + "\n", **pending))
            elif pending:
                raise DocError(f"{doc}:{pending_line}: a doc-test directive before a "
                               f"```{language} block; directives apply to shell blocks only")
            pending = {}
            i += 1
            continue
        if pending and text.strip():
            raise DocError(f"{doc}:{pending_line}: a doc-test directive must come right before "
                           f"its shell block (only blank lines between)")
        i += 1
    if pending:
        raise DocError(f"{doc}:{pending_line}: a doc-test directive with no shell block after it")
    return blocks


def all_blocks(root: Path):
    blocks = []
    for doc in documents(root):
        blocks += parse(root, doc)
    for b in blocks:
        if not (root / b.cwd).is_dir():
            raise DocError(f"{b.where()}: doc-test: cwd {b.cwd} is not a folder of the repository")
    return blocks


def describe(b: Block):
    how = f"skip ({b.skip})" if b.skip else f"cwd {b.cwd}"
    if b.exit_status:
        how += f", expect exit {b.exit_status} ({b.exit_reason})"
    if b.expect:
        how += f", output matches ({b.expect})"
    if b.needs:
        how += f", needs {' '.join(b.needs)}"
    return f"{b.where()}: {how}"


def copy_repository(root: Path, dest: Path):
    """Copies the files git lists (tracked, and untracked but not ignored) into dest, and makes
    dest a git repository holding them as one commit."""
    listed = subprocess.run(["git", "-C", str(root), "ls-files", "-z", "--cached", "--others",
                             "--exclude-standard"], check=True, capture_output=True).stdout
    count = 0
    for name in sorted(set(listed.decode().split("\0")) - {""}):
        source = root / name
        if not source.is_file():  # deleted in the work tree but not yet staged
            continue
        target = dest / name
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(source, target)
        count += 1
    git = ["git", "-C", str(dest), "-c", "user.name=doc test", "-c", "user.email=doc-test@localhost"]
    for command in (["init", "-q"], ["add", "-A"], ["commit", "-q", "-m", "fresh copy"]):
        subprocess.run(git + command, check=True, capture_output=True)
    return count


def student_environment(home: Path):
    env = dict(os.environ)
    keep_cache = env.get("PHYSPLAN_DOC_TEST_CACHE") == "1"  # .ci/run: same objects, found sooner
    for name in list(env):
        if (name.endswith("_COMPILER_LAUNCHER") or name.startswith("CCACHE")) and not keep_cache:
            del env[name]  # a student's first build has no cache
    env["HOME"] = str(home)
    return env


def tail(text, lines=60):
    kept = text.splitlines()[-lines:]
    return "\n".join("    | " + line for line in kept)


def run(root: Path, work: Path, stop_after: str = "", start_at: str = ""):
    blocks = all_blocks(root)
    if start_at and start_at not in [b.where() for b in blocks]:
        raise DocError(f"--from {start_at}: no shell block starts there; 'list' shows them")
    if work.exists() and not start_at:
        shutil.rmtree(work)
    checkout, home, logs = work / "checkout", work / "home", work / "log"
    for d in (checkout, home, logs):
        d.mkdir(parents=True, exist_ok=True)
    if start_at and (checkout / ".git").exists():
        shutil.rmtree(checkout / ".git")  # the copy is refreshed below; its build folders stay
    started = time.monotonic()
    files = copy_repository(root, checkout)
    print(f"[doc-test] copied {files} files of {root} into {checkout}; HOME={home}", flush=True)
    env = student_environment(home)
    ci = os.environ.get("CI") == "true"
    passed = skipped = 0
    for n, b in enumerate(blocks, 1):
        label = f"[doc-test] {n:2}/{len(blocks)} {b.where()}"
        if start_at:
            if b.where() != start_at:
                continue
            start_at = ""
        if b.skip:
            print(f"{label}: skipped ({b.skip})", flush=True)
            skipped += 1
            continue
        missing = [p for p in b.needs if shutil.which(p, path=env.get("PATH")) is None]
        if missing:
            if ci:
                print(f"{label}: FAILED: needs {' '.join(missing)}, which CI must install "
                      f"(bash scripts/install-deps.sh --with-ompl)", flush=True)
                print(f"{passed} passed, 1 failed, {skipped} skipped")
                return 1
            print(f"{label}: skipped here, {' '.join(missing)} not installed", flush=True)
            skipped += 1
            continue
        log = logs / f"{n:02}_{b.doc.replace('/', '_')}_{b.line}.txt"
        t0 = time.monotonic()
        # A session of its own, so that a timeout ends the whole block (make, ninja, compilers).
        process = subprocess.Popen(["bash", "-e", "-o", "pipefail", "-c", b.code],
                                   cwd=checkout / b.cwd, env=env, stdin=subprocess.DEVNULL,
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                   start_new_session=True)
        try:
            out, _ = process.communicate(timeout=b.timeout)
            output, status = out.decode(errors="replace"), process.returncode
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            out, _ = process.communicate()
            output, status = out.decode(errors="replace"), f"timeout after {b.timeout} s"
        log.write_text(output)
        seconds = time.monotonic() - t0
        if status == b.exit_status and b.expect and not re.search(b.expect, output, re.MULTILINE):
            status = f"exit {status} but no output matching ({b.expect})"
        if status != b.exit_status:
            expected = f"exit {b.exit_status}" + (f" ({b.exit_reason})" if b.exit_reason else "")
            if b.expect:
                expected += f" with output matching ({b.expect})"
            print(f"{label}: FAILED after {seconds:.0f} s: got {status if isinstance(status, str) else 'exit ' + str(status)}, "
                  f"expected {expected}\n  cwd: {b.cwd}\n  the block:\n"
                  + "\n".join("    $ " + line for line in b.code.rstrip().splitlines())
                  + f"\n  the end of its output (all of it: {log}):\n{tail(output)}", flush=True)
            print(f"{passed} passed, 1 failed, {skipped} skipped")
            return 1
        passed += 1
        print(f"{label}: ok in {seconds:.0f} s", flush=True)
        if stop_after and b.where() == stop_after:
            break
    print(f"[doc-test] all blocks ran as written in {time.monotonic() - started:.0f} s")
    print(f"{passed} passed, 0 failed, {skipped} skipped")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("command", choices=["check", "list", "run"])
    parser.add_argument("root", type=Path, help="the repository root")
    parser.add_argument("--work", type=Path, help="run: scratch folder (emptied first)")
    parser.add_argument("--stop-after", default="", help="run: stop after the block at DOC:LINE")
    parser.add_argument("--from", dest="start_at", default="",
                        help="run: keep DIR (refresh the copy, keep its builds) and start at the "
                             "block at DOC:LINE, for going on after fixing a failed block")
    args = parser.parse_args()
    root = args.root.resolve()
    try:
        if args.command == "check":
            blocks = all_blocks(root)
            skips = [b for b in blocks if b.skip]
            print(f"{len(documents(root))} documents, {len(blocks)} shell blocks, "
                  f"{len(skips)} marked skip:")
            for b in skips:
                print(f"  {describe(b)}")
            return 0
        if args.command == "list":
            for b in all_blocks(root):
                print(describe(b))
                print("".join("    " + line + "\n" for line in b.code.rstrip().splitlines()))
            return 0
        if not args.work:
            parser.error("run needs --work DIR")
        return run(root, args.work.resolve(), args.stop_after, args.start_at)
    except DocError as e:
        print(f"doc_commands: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
