#!/usr/bin/env python3
"""Sizes of the C++ functions in FILES as clang-tidy's readability-function-size counts them:
the line of the body's closing brace minus the line of its opening brace. The functions and their
last lines come from universal-ctags (no compilation: a second for the whole tree); the opening
brace is the one the closing brace matches, comments and strings left out.

    function_sizes.py THRESHOLD FILE...   prints FILE:LINE: NAME (N lines) for N > THRESHOLD
"""

import json
import re
import subprocess
import sys

_STRIP = re.compile(r'//.*|/\*.*?\*/|"(?:\\.|[^"\\])*"|\'(?:\\.|[^\'\\])*\'')


def code_lines(lines, first, last):
    """Lines first..last (1-based) with comments, strings and character literals blanked."""
    out, in_block = [], False
    for k in range(first - 1, last):
        text = lines[k]
        if in_block:
            if "*/" not in text:
                out.append("")
                continue
            text, in_block = text[text.index("*/") + 2:], False
        text = _STRIP.sub("", text)
        if "/*" in text:
            text, in_block = text[:text.index("/*")], True
        out.append(text)
    return out


def opening_brace(lines, first, last):
    """1-based line of the '{' that the last '}' of line `last` closes (the body's, whatever
    braces an initializer list or a default argument has before it); None if there is none."""
    code = code_lines(lines, first, last)
    depth = 0
    for k in range(len(code) - 1, -1, -1):
        text = code[k]
        end = text.rfind("}") + 1 if k == len(code) - 1 else len(text)
        for c in reversed(text[:end]):
            if c == "}":
                depth += 1
            elif c == "{":
                depth -= 1
                if depth == 0:
                    return first + k
    return None


def main(threshold, files):
    tags = subprocess.run(
        ["ctags", "--output-format=json", "--fields=+ne", "--kinds-C++=f", "--language-force=C++",
         "-f", "-"] + files, check=True, capture_output=True, text=True).stdout
    sources = {}
    found = []
    for line in tags.splitlines():
        tag = json.loads(line)
        if tag.get("_type") != "tag" or "end" not in tag:
            continue
        path = tag["path"]
        if path not in sources:
            with open(path, encoding="utf-8", errors="replace") as f:
                sources[path] = f.read().split("\n")
        brace = opening_brace(sources[path], tag["line"], tag["end"])
        if brace is None:
            continue
        size = tag["end"] - brace
        if size > threshold:
            name = (tag["scope"] + "::" if "scope" in tag else "") + tag["name"]
            found.append((path, tag["line"], name, size))
    for path, line, name, size in sorted(found):
        print("%s:%d: %s (%d lines)" % (path, line, name, size))
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]), sys.argv[2:]))
