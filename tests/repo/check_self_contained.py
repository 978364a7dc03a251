#!/usr/bin/env python3
"""Fails if a tracked file of the repository refers to a path outside it.

A user's clone has nothing beside it, so a test, benchmark, script or doc that reads or points at
`../something` beyond the clone's root, or at a machine's absolute work folders (an absolute path
whose first folder is work, home, root, Users or mnt), works only on the machine it was written on. Checked, in every tracked text
file (`git ls-files`; a plain walk when the tree is not a git checkout):

1. absolute paths whose first folder is one of those five (the pattern ABSOLUTE below);
2. relative paths that start with `../`: each must name something that exists inside the
   repository, resolved either from the file's own folder or from the repository root.

Usage: check_self_contained.py [ROOT]      (default: the repository holding this script)
       check_self_contained.py --self-test (the checker's own tests, on a temporary tree)
Prints one line per violation (file:line: path: reason) and exits 1 if there is any, else 0.
"""

import os
import re
import subprocess
import sys
import tempfile

ABSOLUTE = re.compile(r"(?<![\w.~$}-])/(?:work|home|root|Users|mnt)/[\w.\-/]*")
RELATIVE = re.compile(r"(?<![\w.])(?:\.\./)+[\w.\-]+(?:/[\w.\-]+)*")
SKIP_DIRS = {".git", "build", "build-asan", "out", "node_modules", "__pycache__"}
SELF = os.path.abspath(__file__)


def tracked_files(root):
    """Paths (relative to root) of the files to check."""
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z"], check=True,
                             capture_output=True).stdout
        inside = subprocess.run(["git", "-C", root, "rev-parse", "--show-toplevel"],
                                check=True, capture_output=True, text=True).stdout.strip()
        if os.path.realpath(inside) == os.path.realpath(root):
            return [p for p in out.decode().split("\0") if p]
    except (OSError, subprocess.CalledProcessError):
        pass
    files = []
    for folder, dirs, names in os.walk(root):
        dirs[:] = [d for d in dirs if d not in SKIP_DIRS and not d.startswith("build")]
        for name in names:
            files.append(os.path.relpath(os.path.join(folder, name), root))
    return sorted(files)


def inside_and_exists(root, path):
    real_root = os.path.realpath(root)
    real = os.path.realpath(path)
    return (real == real_root or real.startswith(real_root + os.sep)) and os.path.exists(real)


def violations_in(root, rel):
    full = os.path.join(root, rel)
    if os.path.abspath(full) == SELF or not os.path.isfile(full):
        return []
    with open(full, "rb") as f:
        data = f.read()
    if b"\0" in data[:4096]:
        return []  # binary
    text = data.decode("utf-8", errors="replace")
    found = []
    for number, line in enumerate(text.splitlines(), 1):
        for m in ABSOLUTE.finditer(line):
            found.append(f"{rel}:{number}: {m.group(0)}: absolute path outside the repository")
        for m in RELATIVE.finditer(line):
            token = m.group(0).rstrip(".")
            candidates = [os.path.join(os.path.dirname(full), token), os.path.join(root, token)]
            if not any(inside_and_exists(root, c) for c in candidates):
                found.append(f"{rel}:{number}: {token}: relative path that leaves the repository "
                             "or names nothing in it")
    return found


def check(root):
    found = []
    for rel in tracked_files(root):
        found += violations_in(root, rel)
    return found


def self_test():
    """The checker flags what it must and accepts what it must (exit 0 when it behaves)."""
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        root = os.path.join(tmp, "repo")
        os.makedirs(os.path.join(root, "docs"))
        os.makedirs(os.path.join(root, "common", "qp", "data"))
        open(os.path.join(root, "common", "qp", "data", "a.json"), "w").close()
        sibling = "../" + "shared/qp_problems"
        cases = {
            "docs/bad_sibling.md": (f"see {sibling}/README.md\n", 1),
            "docs/bad_abs.md": ("read /" + "work/shared/paper.txt\n", 1),
            "common/qp/bad.cpp": (f'dir = SRC + "/{sibling}";\n', 1),
            "docs/good_rel.md": ("data in ../common/qp/data/a.json\n", 0),
            "docs/good_root.md": ("run ../common/qp/data from the docs\n", 0),
            "docs/good_sys.md": ("/usr/bin/python3 and /tmp/x and $HOME/.cache\n", 0),
        }
        for rel, (content, _) in cases.items():
            with open(os.path.join(root, rel), "w", encoding="utf-8") as f:
                f.write(content)
        for rel, (_, expected) in cases.items():
            got = len(violations_in(root, rel))
            if got != expected:
                failures.append(f"{rel}: {got} violations, expected {expected}")
        if len(check(root)) != 3:
            failures.append(f"whole tree: {len(check(root))} violations, expected 3")
    for f in failures:
        print("self-test:", f)
    return 1 if failures else 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) > 2 or (len(argv) == 2 and argv[1].startswith("-")):
        print(__doc__.strip().splitlines()[-4], file=sys.stderr)
        return 2
    root = os.path.abspath(argv[1]) if len(argv) == 2 else os.path.dirname(
        os.path.dirname(os.path.dirname(SELF)))
    found = check(root)
    for line in found:
        print(line)
    print(f"{len(tracked_files(root))} files checked, {len(found)} references outside {root}")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
