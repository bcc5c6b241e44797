#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Keeps the `unused = true` marks of the module descriptions true, so that `edl validate`
warns about exactly the scenario keys no FSW law reads. A block field (a [[config]] entry
with a key) is read when its C member name appears in the FSW partition's code (fsw/ except
fsw/app/, comments stripped); it must be marked unused if and only if it is not. A host-only
key (an [[extra]] entry) marked unused must feed a block field of the same name that no FSW
code reads. Usage: check_unused_keys.py REPO_ROOT. Prints each disagreement; exit 1 if any."""
import glob
import os
import re
import sys
import tomllib


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def main():
    root = sys.argv[1]
    code = ""
    for path in sorted(glob.glob(os.path.join(root, "fsw", "**", "*.[ch]"), recursive=True)):
        if os.sep + "app" + os.sep not in os.path.relpath(path, root):
            with open(path, encoding="utf-8") as f:
                code += strip_comments(f.read())

    def read(name):
        return re.search(r"\b" + re.escape(name) + r"\b", code) is not None

    problems, marked = [], 0
    for toml in sorted(glob.glob(os.path.join(root, "fsw", "**", "module.toml"), recursive=True)):
        with open(toml, "rb") as f:
            d = tomllib.load(f)
        rel = os.path.relpath(toml, root)
        fields = {c["name"] for c in d.get("config", [])}
        for c in d.get("config", []):
            if "key" not in c:
                continue
            unused = bool(c.get("unused", False))
            marked += unused
            if unused == read(c["name"]):
                problems.append(f"{rel}: {c['name']} (key {c['key']}): " +
                                ("marked unused but the FSW reads it" if unused else
                                 "no FSW code reads it: mark it unused = true"))
        for e in d.get("extra", []):
            if e.get("unused", False):
                marked += 1
                if e["name"] not in fields or read(e["name"]):
                    problems.append(f"{rel}: extra {e['name']}: marked unused but it feeds no "
                                    "unread block field of that name")
    for p in problems:
        print(p)
    print(f"{marked} keys marked unused, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
