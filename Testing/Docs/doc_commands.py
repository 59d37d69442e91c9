# SPDX-License-Identifier: BSD-3-Clause
"""Runs the command lines of documentation pages as written, and checks what they print.

Every fenced block without an info string (or tagged sh, shell, bash) is a list of commands;
output shown on a page goes in a block tagged `text`. Each command block is followed by a
comment that says what its commands must do, a line a check, numbered by command (assignment
lines such as `K=../shared/data/...` are not commands: they prefix the page's later ones):

    <!-- expect
    1 stdout "Usage: mocap"
    2 file walk.csv
    2 stderr "wrote 3 frames"
    3 exit 2
    3 stderr "did you mean"
    4 skip "builds this tree and runs its tests: the test suite itself"
    -->

Checks: `exit N` (default 0), `stdout TEXT` and `stderr TEXT` (TEXT occurs in it; `\\n` and
`\\t` in TEXT are a line end and a tab), `file PATH [TEXT]` (written, not empty, and holding
TEXT if given), `skip REASON` (not run, and said so). A command needs at least one check
of what it printed or wrote: an exit status alone is no test of output. Placeholders (`FILE`,
`<name>`, `...`) are refused: a documented command runs as written or it is no example.

A page runs in a fresh folder laid out as the repository root: `build` (the build tree),
`Documentation` and `Data` (the source's) and `../shared/data` (the recordings), with
`build/bin` on PATH, so `mocap ...` and `build/bin/mocap ...` both run, and HOME in the folder.
"""

import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
from dataclasses import dataclass, field

COMMAND_FENCES = {"", "sh", "shell", "bash"}
CHECK_KINDS = {"exit", "stdout", "stderr", "file", "skip"}
ASSIGNMENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*=\S*")
# <name>, "...", FILE or DB.mocapidx (capitals, with an extension or not), FILE:START-END.
PLACEHOLDER = re.compile(r"<[A-Za-z_ -]+>|.*\.\.\.|[A-Z][A-Z_]+(\.[a-z]+)?|.*:[A-Z]+-[A-Z]*")


class PageError(Exception):
    """A page the runner cannot run: the place and what was expected."""


@dataclass
class Command:
    page: str
    line: int
    text: str
    prefix: str = ""
    checks: list = field(default_factory=list)


def _open_quote(text):
    """True when `text` ends inside a quoted string (a command spanning lines)."""
    try:
        shlex.split(text, comments=True)
        return False
    except ValueError:
        return True


def _split_commands(page, first_line, lines, prefix):
    """The block's commands (continuations and multi-line quotes joined) and the page's
    assignments so far."""
    commands = []
    pending, start = "", None
    for offset, raw in enumerate(lines):
        if start is None:
            start = first_line + offset
        if pending and _open_quote(pending):
            pending += "\n" + raw
        else:
            stripped = raw.strip()
            if stripped.endswith("\\"):
                pending += stripped[:-1].rstrip() + " "
                continue
            pending += stripped
        if _open_quote(pending):
            continue
        text, line = pending.strip(), start
        pending, start = "", None
        if not text or text.startswith("#"):
            continue
        if ASSIGNMENT.fullmatch(text):
            prefix += text + "; "
            continue
        commands.append(Command(page, line, text, prefix))
    if pending.strip():
        raise PageError(f"{page}:{start}: expected the command to end (a closing quote or a line "
                        "after the last '\\'), found the block's end")
    return commands, prefix


def _parse_checks(page, line, body, commands):
    for offset, raw in enumerate(body):
        where = f"{page}:{line + offset}"
        if not raw.strip():
            continue
        try:
            words = shlex.split(raw)
        except ValueError as error:
            raise PageError(f"{where}: expected a check, found {raw.strip()!r} ({error})")
        if len(words) < 2 or not words[0].isdigit() or words[1] not in CHECK_KINDS:
            raise PageError(f"{where}: expected 'N exit|stdout|stderr|file|skip ...', found {raw.strip()!r}")
        number, kind = int(words[0]), words[1]
        unescape = lambda text: text.replace("\\n", "\n").replace("\\t", "\t")
        argument = unescape(" ".join(words[2:]))
        if kind == "file":  # a path, then what the file holds, if anything is said of it
            argument = (words[2] if len(words) > 2 else "", unescape(" ".join(words[3:])))
        if not 1 <= number <= len(commands):
            raise PageError(f"{where}: expected a command number from 1 to {len(commands)}, found {number}")
        if kind == "exit" and not argument.isdigit():
            raise PageError(f"{where}: expected an exit status, found {argument!r}")
        if kind != "exit" and not (argument[0] if kind == "file" else argument):
            raise PageError(f"{where}: expected the text, path or reason of '{kind}', found nothing")
        commands[number - 1].checks.append((kind, argument))
    for command in commands:
        kinds = {kind for kind, _ in command.checks}
        if not kinds & {"stdout", "stderr", "file", "skip"}:
            raise PageError(
                f"{page}:{command.line}: expected a check of what '{command.text}' prints or writes "
                "(stdout, stderr or file) in the expect comment after its block, found "
                + ("only its exit status" if kinds else "none"))


def read_page(path, name=None, lenient=False):
    """The commands of a page, each with its checks; PageError for a page that cannot run.
    `lenient` lets command blocks go without checks (to write them)."""
    name = name or path
    try:
        with open(path, encoding="utf-8") as stream:
            lines = stream.read().split("\n")
    except OSError as error:
        raise PageError(f"{name}: expected a readable page, found {error.strerror.lower()}")
    commands, prefix = [], ""
    index = 0
    while index < len(lines):
        fence = re.fullmatch(r"\s*```\s*(\S*)\s*", lines[index])
        if not fence:
            index += 1
            continue
        opening = index + 1
        close = next((i for i in range(index + 1, len(lines)) if lines[i].strip() == "```"), None)
        if close is None:
            raise PageError(f"{name}:{opening}: expected the block's closing ```, found the page's end")
        index = close + 1
        if fence.group(1) not in COMMAND_FENCES:
            continue
        block, prefix = _split_commands(name, opening + 1, lines[opening:close], prefix)
        while index < len(lines) and not lines[index].strip():
            index += 1
        if lenient and (index >= len(lines) or lines[index].strip() != "<!-- expect"):
            commands.extend(block)
            continue
        if index >= len(lines) or lines[index].strip() != "<!-- expect":
            raise PageError(f"{name}:{opening}: expected '<!-- expect' after the command block, found "
                            + (repr(lines[index].strip()) if index < len(lines) else "the page's end"))
        end = next((i for i in range(index + 1, len(lines)) if lines[i].strip() == "-->"), None)
        if end is None:
            raise PageError(f"{name}:{index + 1}: expected '-->' closing the expect comment, found the page's end")
        _parse_checks(name, index + 2, lines[index + 1:end], block)
        commands.extend(block)
        index = end + 1
    return commands


def placeholders(command):
    """Words of a command that stand for something to fill in."""
    try:
        words = shlex.split(command.text, comments=True)
    except ValueError:
        return []
    return [word for word in words
            if "=" not in word and PLACEHOLDER.fullmatch(word) and not os.path.exists(word)]


def prepare_folder(scratch, build, source, data):
    """A fresh `scratch/main` laid out as the repository root, the recordings beside it."""
    marker = os.path.join(scratch, ".doc-commands")
    if os.path.exists(scratch) and os.listdir(scratch) and not os.path.exists(marker):
        raise PageError(f"{scratch}: expected an empty folder or one of an earlier run, found other files")
    shutil.rmtree(scratch, ignore_errors=True)
    folder = os.path.join(scratch, "main")
    os.makedirs(folder)
    open(marker, "w").close()
    os.symlink(build, os.path.join(folder, "build"))
    for name in ("Documentation", "Data"):
        os.symlink(os.path.join(source, name), os.path.join(folder, name))
    os.makedirs(os.path.join(scratch, "shared"))
    os.symlink(data, os.path.join(scratch, "shared", "data"))
    return folder


def run_command(command, folder, environment, timeout, show=False):
    """Failures of one command, as lines; empty when it did all its checks say. With `show`,
    what it printed too (to write a page's checks)."""
    skip = [argument for kind, argument in command.checks if kind == "skip"]
    if skip:
        return None, skip[0]
    named = placeholders(command)
    if named:
        return [f"expected a command that runs as written, found placeholders {', '.join(named)}"], None
    try:
        done = subprocess.run(["bash", "-c", command.prefix + command.text], cwd=folder,
                              env=environment, capture_output=True, text=True, timeout=timeout,
                              errors="replace")
    except subprocess.TimeoutExpired:
        return [f"expected it to finish, found it still running after {timeout} s"], None
    failures = []
    status = next((int(argument) for kind, argument in command.checks if kind == "exit"), 0)
    if done.returncode != status:
        failures.append(f"expected exit status {status}, found {done.returncode}")
    for kind, argument in command.checks:
        if kind in ("stdout", "stderr"):
            text = done.stdout if kind == "stdout" else done.stderr
            if argument not in text:
                failures.append(f"expected {kind} to contain {argument!r}, found it without")
        elif kind == "file":
            name, holds = argument
            # HOME is the folder: "~/x" is folder/x.
            path = os.path.join(folder, name[2:] if name.startswith("~/") else name)
            if not os.path.isfile(path) or os.path.getsize(path) == 0:
                failures.append(f"expected it to write {name}, found " +
                                ("it empty" if os.path.isfile(path) else "no such file"))
            elif holds:
                with open(path, encoding="utf-8", errors="replace") as stream:
                    if holds not in stream.read():
                        failures.append(f"expected {name} to contain {holds!r}, found it without")
    if failures or show:
        if show:
            failures.append(f"exit status {done.returncode}")
        for name, text in (("stdout", done.stdout), ("stderr", done.stderr)):
            tail = text.strip().split("\n")[-8:]
            failures.append(f"{name} ends: " + ("\n    ".join(tail) if text.strip() else "(nothing)"))
    return failures, None


def run_pages(pages, scratch, build, source, data, timeout=900, out=sys.stdout, show=False):
    """Runs every command of the pages in order in `scratch/main`; returns the failures."""
    folder = prepare_folder(scratch, build, source, data)
    environment = dict(os.environ)
    environment["PATH"] = os.path.join(build, "bin") + os.pathsep + environment.get("PATH", "")
    environment["HOME"] = folder
    failed = 0
    for page, name in pages:
        try:
            commands = read_page(page, name, show)
        except PageError as error:
            print(f"FAIL {error}", file=out)
            failed += 1
            continue
        for command in commands:
            failures, skipped = run_command(command, folder, environment, timeout, show)
            where = f"{command.page}:{command.line}"
            shown = command.text.split("\n")[0] + (" ..." if "\n" in command.text else "")
            if skipped:
                print(f"skip {where}: {shown}\n  ({skipped})", file=out)
            elif failures and show:
                print(f"show {where}: {shown}\n  " + "\n  ".join(failures), file=out)
            elif failures:
                failed += 1
                print(f"FAIL {where}: {shown}\n  " + "\n  ".join(failures), file=out)
            else:
                print(f"ok   {where}: {shown}", file=out)
            out.flush()
    return failed


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", required=True, help="the build tree (has bin/mocap)")
    parser.add_argument("--source", required=True, help="the source tree (pages are named from it)")
    parser.add_argument("--data", required=True, help="the shared recordings folder")
    parser.add_argument("--folder", required=True, help="scratch folder: made, or emptied if an earlier run made it")
    parser.add_argument("--show", action="store_true",
                        help="print what every command printed, checks or none (to write them)")
    parser.add_argument("pages", nargs="+", help="pages, relative to --source")
    arguments = parser.parse_args()
    pages = [(os.path.join(arguments.source, page), page) for page in arguments.pages]
    failed = run_pages(pages, os.path.abspath(arguments.folder), os.path.abspath(arguments.build),
                       os.path.abspath(arguments.source), os.path.abspath(arguments.data),
                       show=arguments.show)
    if arguments.show:
        print("shown (checks are not judged with --show)")
    else:
        print(f"{failed} failed" if failed else "every documented command did what its page says")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
