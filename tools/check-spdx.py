#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Every source file of the project (C++, shaders, CMake, shell and Python) names its licence in an
# SPDX line near its top. Prints the files that do not and exits non-zero; with --fix, adds the
# line to them (after a #! or #version line, which must stay first).
import os
import sys

LINE = "SPDX-License-Identifier: GPL-3.0-or-later"
FOLDERS = ["app", "simcore", "renderer", "tests", "tools", "packaging", "resources/shaders", ".ci"]
SKIP = {"build", "build-asan"}


def comment_of(name):
    if name.endswith((".cpp", ".h", ".frag", ".vert")):
        return "//"
    if name == "CMakeLists.txt" or name.endswith((".cmake", ".sh", ".py")) or name == "run":
        return "#"
    return None


def sources(root):
    yield os.path.join(root, "CMakeLists.txt")
    for folder in FOLDERS:
        for path, dirs, files in os.walk(os.path.join(root, folder)):
            dirs[:] = [d for d in dirs if d not in SKIP and not d.startswith(".") or d == ".ci"]
            for f in files:
                if comment_of(f) and not (folder == ".ci" and f != "run"):
                    yield os.path.join(path, f)


def main():
    root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    fix = "--fix" in sys.argv[1:]
    missing = []
    for path in sorted(set(sources(root))):
        if not os.path.isfile(path):
            continue
        with open(path, encoding="utf-8") as f:
            text = f.read()
        if LINE in "\n".join(text.split("\n")[:3]):
            continue
        missing.append(os.path.relpath(path, root))
        if fix:
            lines = text.split("\n")
            at = 1 if lines and lines[0].startswith(("#!", "#version")) else 0
            lines.insert(at, comment_of(os.path.basename(path)) + " " + LINE)
            with open(path, "w", encoding="utf-8") as f:
                f.write("\n".join(lines))
    for m in missing:
        print(("added the SPDX line to " if fix else "no SPDX line in its first 3 lines: ") + m)
    if missing and not fix:
        print(f"{len(missing)} file(s) without '{LINE}'; tools/check-spdx.py --fix adds it")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
