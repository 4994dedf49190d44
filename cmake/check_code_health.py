#!/usr/bin/env python3
"""Checks the layout rules of the README's "Layout" section on the source tree.

1. Layering: a file may include only headers of its own layer or of a lower one
   (the LAYERS table below, bottom first).
2. Size: no source file over 600 lines, no function over 120 lines, no layer
   folder with more than 35 % of the project's C++ lines (tests and bench aside).
3. JSON: nlohmann's header is included by src/base/json.h alone (every file,
   tests and benchmarks too, includes "base/json.h", whose checks throw).

Usage: check_code_health.py SOURCE_DIR. Prints every violation; exit 1 if any.
Function bodies are found by brace matching on the code with comments, strings
and character literals blanked out: a body is a '{' at namespace scope (or in a
class body) whose preceding code ends in ')' or in ') const', 'noexcept', an
initialiser list or a trailing return type.
"""
import pathlib
import re
import sys

# Bottom first. A layer's folders; a file in layer i may include layers 0..i.
LAYERS = [
    ("base", ["src/base"]),
    ("kernel", ["src/model", "src/road", "src/control", "src/signal", "src/sim"]),
    ("analysis", ["src/analysis"]),
    ("objectives", ["objectives"]),
    ("study", ["src/study"]),
    ("tuners", ["tuners"]),
    ("engine", ["src/engine"]),
    ("results", ["src/results"]),
    ("parallel", ["src/parallel"]),
    ("commands", ["src/app"]),
    ("api", ["src/api"]),
    ("python", ["python"]),
]
MAX_FILE_LINES = 600
MAX_FUNCTION_LINES = 120
MAX_FOLDER_SHARE = 0.35
SOURCE_SUFFIXES = {".h", ".cc"}
JSON_WRAPPER = "src/base/json.h"


def layer_of(rel):
    for index, (_, folders) in enumerate(LAYERS):
        for folder in folders:
            if rel == folder or rel.startswith(folder + "/"):
                return index
    return None


def blank_non_code(text):
    """Comments, string and char literals replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == 'R' and text.startswith('R"', i) and not (i and (text[i - 1].isalnum() or text[i - 1] == '_')):
            k = text.find("(", i)
            delim = ")" + text[i + 2:k] + '"'
            j = text.find(delim, k)
            j = n if j < 0 else j + len(delim)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            if c == "'" and i and (text[i - 1].isalnum()):  # digit separator 1'000
                out.append(c)
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (min(j + 1, n) - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


BODY_PREFIX = re.compile(
    r"(\)\s*(const|noexcept|override|final|mutable|&|&&|\s)*(->\s*[\w:<>,\s\*&]+)?"
    r"|\)\s*:\s*[\s\S]*\))\s*$")


def long_functions(path, text):
    code = blank_non_code(text)
    found = []
    depth_kinds = []  # for each open brace: "scope" (namespace/class) or "other"
    line = 1
    start = 0  # index after the last ';', '{' or '}' at scope level
    i = 0
    while i < len(code):
        c = code[i]
        if c == "\n":
            line += 1
        elif c == "{":
            in_scope = all(k == "scope" for k in depth_kinds)
            head = code[start:i]
            if in_scope and BODY_PREFIX.search(head) and not re.search(r"\b(namespace|class|struct|enum|union)\b[^()]*$", head):
                # a function body: skip to its matching brace
                depth, j, body_line = 1, i + 1, line
                while j < len(code) and depth:
                    if code[j] == "{":
                        depth += 1
                    elif code[j] == "}":
                        depth -= 1
                    elif code[j] == "\n":
                        line += 1
                    j += 1
                length = line - body_line + 1
                if length > MAX_FUNCTION_LINES:
                    name = re.findall(r"([\w:~<>]+)\s*\(", head)
                    found.append((body_line, name[0] if name else "?", length))
                i = j
                start = j
                continue
            depth_kinds.append("scope" if in_scope and re.search(r"\b(namespace|class|struct|union)\b", head) or (in_scope and head.strip().startswith("extern")) else "other")
            start = i + 1
        elif c == "}":
            if depth_kinds:
                depth_kinds.pop()
            start = i + 1
        elif c == ";" and all(k == "scope" for k in depth_kinds):
            start = i + 1
        i += 1
    return found


def main():
    root = pathlib.Path(sys.argv[1]).resolve()
    problems = []
    folder_lines = {}
    total = 0
    for path in sorted(root.rglob("*")):
        if path.suffix not in SOURCE_SUFFIXES or not path.is_file():
            continue
        rel = path.relative_to(root).as_posix()
        if rel.startswith(("build", "tests/", "bench/", "examples/", ".")):
            continue
        text = path.read_text(encoding="utf-8", errors="replace")
        lines = text.count("\n")
        total += lines
        layer = layer_of(rel)
        folder = str(pathlib.PurePosixPath(rel).parent)
        folder_lines[folder] = folder_lines.get(folder, 0) + lines
        if layer is None:
            problems.append(f"{rel}: not in any layer of the table")
            continue
        if lines > MAX_FILE_LINES:
            problems.append(f"{rel}: {lines} lines, over {MAX_FILE_LINES}")
        for number, name, length in long_functions(path, text):
            problems.append(f"{rel}:{number}: function {name} is {length} lines, over {MAX_FUNCTION_LINES}")
        for number, include in ((n + 1, m.group(1)) for n, l in enumerate(text.splitlines())
                                for m in [re.match(r'\s*#\s*include\s+"([^"]+)"', l)] if m):
            target = layer_of(include) if layer_of(include) is not None else layer_of("src/" + include)
            if target is not None and target > layer:
                problems.append(f"{rel}:{number}: includes \"{include}\" of layer "
                                f"{LAYERS[target][0]}, above its own layer {LAYERS[layer][0]}")
    for path in sorted(root.rglob("*")):
        rel = path.relative_to(root).as_posix()
        if path.suffix not in SOURCE_SUFFIXES or rel.startswith(("build", ".")) or rel == JSON_WRAPPER:
            continue
        for number, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
            if re.match(r"\s*#\s*include\s*<nlohmann/", line):
                problems.append(f"{rel}:{number}: includes nlohmann directly: include \"base/json.h\" "
                                "(its checks throw; see that file)")
    for folder, lines in sorted(folder_lines.items()):
        if total and lines / total > MAX_FOLDER_SHARE:
            problems.append(f"{folder}/: {lines} of {total} lines ({100 * lines / total:.0f} %), over "
                            f"{100 * MAX_FOLDER_SHARE:.0f} %")
    for p in problems:
        print(p)
    print(f"check_code_health: {len(problems)} problem(s) in {total} lines of C++")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
