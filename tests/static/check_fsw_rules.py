#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""The Power-of-Ten rules of docs/style.md that a script can check in the FSW partition
(fsw/ except fsw/app/): rule 1 (no goto, setjmp or longjmp, no recursion: no cycle in the
calls between the partition's functions), rule 4 (a function body fits in
FUNCTION_LINES_MAX lines), rule 6 (no file-scope or function-static variable that is not const).
Usage: check_fsw_rules.py REPO_ROOT. Prints every violation as file:line: what; exit 1 if any."""
import os
import re
import sys

FUNCTION_LINES_MAX = 60
PARTITION = ["fsw/lib", "fsw/core", "fsw/nav", "fsw/guidance", "fsw/control"]
LOCAL_STATIC = re.compile(r"^\s+static\s+(?!const\b)")
BANNED = re.compile(r"\b(goto|setjmp|longjmp)\b")
FILE_SCOPE_VAR = re.compile(r"^(static\s+)?(?!typedef|extern|static\s+inline|return)"
                            r"(?!.*\bconst\b)[A-Za-z_][\w\s\*]*\b\w+(\[[^\]]*\])*\s*(=[^;]*)?;\s*$")


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


CALL = re.compile(r"\b([A-Za-z_]\w*)\s*\(")


def check(path, rel, calls):
    problems = []
    lines = strip_comments(open(path, encoding="utf-8").read()).split("\n")
    depth, start, name = 0, None, None
    for i, line in enumerate(lines, 1):
        if BANNED.search(line):
            problems.append(f"{rel}:{i}: {BANNED.search(line).group(1)} (rule 1)")
        if depth == 0 and FILE_SCOPE_VAR.match(line) and "(" not in line:
            problems.append(f"{rel}:{i}: file-scope variable that is not static const (rule 6)")
        if depth > 0 and LOCAL_STATIC.match(line):
            problems.append(f"{rel}:{i}: static variable inside a function that is not const "
                            "(rule 6)")
        if depth == 0 and line.startswith("{"):
            start = i
            sig = [l for l in lines[max(0, i - 4):i - 1] if "(" in l]
            name = re.search(r"(\w+)\s*\(", sig[-1]).group(1) if sig else "?"
        depth += line.count("{") - line.count("}")
        if start is not None and i > start:
            calls.setdefault(name, (f"{rel}:{start}", set()))[1].update(CALL.findall(line))
        if depth == 0 and start is not None and line.startswith("}"):
            body = i - start - 1
            if body > FUNCTION_LINES_MAX:
                problems.append(f"{rel}:{start}: {name} has {body} lines (rule 4: at most "
                                f"{FUNCTION_LINES_MAX})")
            start = None
    return problems


def cycles(calls):
    """One call cycle through each function on one (rule 1), as 'a -> b -> a'."""
    found, state = [], {}

    def visit(f, path):
        state[f] = 1
        for g in sorted(calls[f][1]):
            if g not in calls:
                continue
            if state.get(g) == 1:
                found.append((calls[g][0], " -> ".join(path[path.index(g):] + [g])))
            elif g not in state:
                visit(g, path + [g])
        state[f] = 2

    for f in sorted(calls):
        if f not in state:
            visit(f, [f])
    return [f"{where}: recursion {cycle} (rule 1)" for where, cycle in found]


def main():
    root = sys.argv[1]
    problems, calls = [], {}
    for d in PARTITION:
        for dirpath, _, files in os.walk(os.path.join(root, d)):
            for f in sorted(files):
                if f.endswith((".c", ".h")):
                    p = os.path.join(dirpath, f)
                    problems += check(p, os.path.relpath(p, root), calls)
    problems += cycles(calls)
    for p in problems:
        print(p)
    print(f"check_fsw_rules: {len(problems)} violation(s)" if problems else "check_fsw_rules: ok")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
