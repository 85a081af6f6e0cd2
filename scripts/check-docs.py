#!/usr/bin/env python3
"""Run every documented shell command of README.md and docs/*.md as written.

What counts as a command: every line of a ```sh or ```bash block (a block runs as one bash
script, `set -e`, so its commands share variables and run in order), and in a plain ```
block every line that starts with "$ " (the rest of such a block is the output shown).
The blocks run in the order of the files (README.md, then docs/*.md by name) in a scratch
clone of HEAD (`git clone --shared` into a temporary folder), with `fr9dof` on PATH, and
the script fails on the first block that exits non-zero. Afterwards the clone must have
no untracked file (`git status --porcelain`): outputs go under out/ or build folders.

Markers, in an HTML comment on one of the two lines above a block's fence:
  <!-- check-docs: skip REASON -->   never run here (a Slurm cluster, a remote scheduler)
  <!-- check-docs: needs PROGRAM --> run only where PROGRAM is on PATH (else skipped, said)
  <!-- check-docs: builds -->        configures or builds a preset of its own (minutes of
                                      CPU): run only with --builds
Without --builds the clone reuses the build given with --build (the ctest `docs_commands`):
build/, build-quick/ and build-release/ of the clone point at it, so the commands that use
those programs run the build under test. `cmake --install` goes to $DESTDIR (a folder of
the clone, never the system).

    scripts/check-docs.py --build build            # what ctest runs (label docs)
    scripts/check-docs.py --builds                 # everything but skip: fresh builds
    scripts/check-docs.py --list                   # the commands and their markers
    scripts/check-docs.py --build build --worktree # before committing: the working tree
    scripts/check-docs.py --builds --only docs/reliability.md:332   # one block (its fence line
                                                   # as --list prints it; a block that needs
                                                   # an earlier block's build fails alone)
"""
import argparse
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

MARKER = re.compile(r"<!--\s*check-docs:\s*(skip|needs|builds)\b\s*(.*?)\s*-->")
REUSED_BUILDS = ("build", "build-quick", "build-release")


class Block:
    def __init__(self, path, line, lang, commands, marker, argument):
        self.path, self.line, self.lang = path, line, lang
        self.commands = commands  # [(doc line, text)]
        self.marker, self.argument = marker, argument

    def where(self):
        return f"{self.path}:{self.line}"

    def script(self):
        return "\n".join(text for _, text in self.commands) + "\n"


def extract(root):
    """Every command block of README.md and docs/*.md, in order."""
    files = [root / "README.md"] + sorted((root / "docs").glob("*.md"))
    blocks = []
    for path in files:
        lines = path.read_text(encoding="utf-8").split("\n")
        i = 0
        while i < len(lines):
            m = re.match(r"^```(\S*)\s*$", lines[i])
            if not m:
                i += 1
                continue
            lang, start = m.group(1), i
            j = i + 1
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            body = [(k + 1, lines[k]) for k in range(start + 1, j)]
            if lang in ("sh", "bash"):
                commands = body
            elif lang == "" and any(text.startswith("$ ") for _, text in body):
                commands = [(n, text[2:]) for n, text in body if text.startswith("$ ")]
            else:
                commands = []
            marker = argument = None
            for k in (start - 1, start - 2):
                mm = MARKER.search(lines[k]) if k >= 0 else None
                if mm:
                    marker, argument = mm.group(1), mm.group(2)
                    break
            if commands:
                rel = path.relative_to(root)
                blocks.append(Block(rel, start + 1, lang, commands, marker, argument))
            i = j + 1
    return blocks


def scratch_clone(root, into, worktree=False):
    if not worktree:
        subprocess.run(["git", "clone", "--quiet", "--shared", str(root), str(into)], check=True)
        return
    # The working tree as it is (tracked and untracked files, not the ignored ones), as the
    # one commit of a fresh repository: for checking documents before committing them.
    files = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                           cwd=root, stdout=subprocess.PIPE, check=True).stdout.split(b"\0")
    into.mkdir(parents=True)
    for name in filter(None, files):
        src, dst = root / os.fsdecode(name), into / os.fsdecode(name)
        if src.is_file():
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dst)
    git = ["git", "-c", "user.name=check-docs", "-c", "user.email=check-docs@localhost"]
    subprocess.run(git + ["init", "--quiet"], cwd=into, check=True)
    subprocess.run(git + ["add", "-A"], cwd=into, check=True)
    subprocess.run(git + ["commit", "--quiet", "-m", "working tree"], cwd=into, check=True)


def run_block(block, clone, env, timeout):
    # An ERR trap names the failing command and its line in the document.
    first = block.commands[0][0]
    header = (
        "set -eo pipefail\n"
        f"trap 'echo \"check-docs: {block.path}:$(( LINENO - 4 + {first} )) exited $?: "
        "$BASH_COMMAND\" >&2' ERR\n"
        "cd \"$CHECK_DOCS_CLONE\"\n"
    )
    started = time.monotonic()
    try:
        r = subprocess.run(["bash", "-c", header + block.script()], cwd=clone, env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                           timeout=timeout)
        return r.returncode, r.stdout, time.monotonic() - started
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        return 124, out + f"\ncheck-docs: timed out after {timeout} s\n", timeout


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--build", help="the build to reuse (its bin/ on PATH; build/ of the clone)")
    p.add_argument("--builds", action="store_true",
                   help="also run the blocks marked builds (fresh builds in the clone)")
    p.add_argument("--list", action="store_true", help="list the blocks and exit")
    p.add_argument("--keep", action="store_true", help="keep the scratch clone")
    p.add_argument("--worktree", action="store_true",
                   help="copy the working tree (uncommitted changes too) instead of cloning HEAD")
    p.add_argument("--timeout", type=int, default=900, help="seconds per block (900)")
    p.add_argument("--only", action="append", default=[], metavar="FILE:LINE",
                   help="run only this block (as --list names it); repeatable")
    args = p.parse_args(argv)

    root = pathlib.Path(__file__).resolve().parent.parent
    blocks = extract(root)
    unknown = sorted(set(args.only) - {b.where() for b in blocks})
    if unknown:
        p.error(f"--only {unknown[0]}: no such block (--list names them)")
    if args.list:
        for b in blocks:
            tag = f"[{b.marker}{' ' + b.argument if b.argument else ''}]" if b.marker else ""
            print(f"{b.where()} {tag}")
            for n, text in b.commands:
                print(f"  {n}: {text}")
        return 0
    if os.environ.get("FR9DOF_CHECK_DOCS_RUNNING"):
        print("check-docs: skipped inside a check-docs run (scripts/test.sh of a block)")
        return 0
    if not args.builds and not args.build:
        p.error("give --build DIR (the build to reuse) or --builds")
    if not (root / ".git").exists() or shutil.which("git") is None:
        print("check-docs: skipped: not a git checkout (the commands run in a clone of HEAD)")
        return 77

    tmp = pathlib.Path(tempfile.mkdtemp(prefix="fr9dof-check-docs-"))
    clone = tmp / "fr9dof"
    status = 0
    try:
        scratch_clone(root, clone, args.worktree)
        env = dict(os.environ)
        env["FR9DOF_CHECK_DOCS_RUNNING"] = "1"
        env["CHECK_DOCS_CLONE"] = str(clone)
        env["DESTDIR"] = str(clone / "out" / "destdir")
        if args.build and not args.builds:
            build = pathlib.Path(args.build).resolve()
            exclude = clone / ".git" / "info" / "exclude"
            with open(exclude, "a") as f:
                for name in REUSED_BUILDS:
                    (clone / name).symlink_to(build, target_is_directory=True)
                    f.write(f"/{name}\n")
            env["PATH"] = f"{build / 'bin'}{os.pathsep}{env['PATH']}"
        else:
            env["PATH"] = f"{clone / 'build-quick' / 'bin'}{os.pathsep}{env['PATH']}"
        ran = skipped = 0
        for b in blocks:
            reason = None
            if args.only and b.where() not in args.only:
                continue
            if b.marker == "skip":
                reason = f"marked skip: {b.argument}"
            elif b.marker == "needs" and shutil.which(b.argument, path=env["PATH"]) is None:
                reason = f"needs {b.argument}, not installed"
            elif b.marker == "builds" and not args.builds:
                reason = "builds a preset of its own (--builds runs it)"
            elif ("PYTHONPATH=build/python" in b.script() and
                  not list((clone / "build" / "python").glob("fr9dof*.so"))):
                reason = "the build has no Python module (FR9DOF_PYTHON off or not built)"
            if reason:
                print(f"check-docs: {b.where()}: skipped ({reason})")
                skipped += 1
                continue
            code, output, seconds = run_block(b, clone, env, args.timeout)
            ran += 1
            print(f"check-docs: {b.where()}: {len(b.commands)} command(s), exit {code}, "
                  f"{seconds:.1f} s")
            if code != 0:
                print(output[-6000:])
                print(f"check-docs: FAILED: {b.where()} exited {code}")
                status = 1
                break
        if status == 0:
            untracked = subprocess.run(["git", "status", "--porcelain", "--untracked-files=all"],
                                       cwd=clone, stdout=subprocess.PIPE, text=True,
                                       check=True).stdout
            if untracked.strip():
                print("check-docs: FAILED: the documented commands left files in the "
                      "repository that are neither tracked nor ignored:\n" + untracked)
                status = 1
        print(f"check-docs: {ran} blocks run, {skipped} skipped, "
              f"{'ok' if status == 0 else 'FAILED'}")
    finally:
        if args.keep:
            print(f"check-docs: scratch clone kept in {clone}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    return status


if __name__ == "__main__":
    sys.exit(main())
