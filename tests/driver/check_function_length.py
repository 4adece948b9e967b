#!/usr/bin/env python3
"""Fails if a function body in a C++ source file is longer than a limit (default 60 lines).

  check_function_length.py FILE [MAX_LINES]

A function body is a brace block at namespace or class level whose opening brace follows a
closing parenthesis (a parameter list, possibly followed by const, noexcept, override, a
constructor's initializer list or a trailing return type); its length counts the lines from the
opening to the closing brace. Lambdas and blocks inside a function count towards it. Braces in
comments, string and character literals (raw strings too) are skipped.
"""
import re
import sys

CONTROL = re.compile(r"\b(if|for|while|switch|catch|do|else|try)\s*(\(.*\))?\s*$", re.S)


def code_only(text):
    """text with comments and literals replaced by spaces (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i)); i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j])); i = j
        elif c == "R" and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            k = text.find("(", i)
            delim = ")" + text[i + 2:k] + '"'
            j = text.find(delim, k)
            j = n if j < 0 else j + len(delim)
            out.append(re.sub(r"[^\n]", " ", text[i:j])); i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(" " * (j - i)); i = j
        else:
            out.append(c); i += 1
    return "".join(out)


def function_lengths(text):
    code = code_only(text)
    stack = []  # per open brace: (is_function_body, line)
    results = []
    last_stmt_end = 0
    for i, c in enumerate(code):
        if c == "{":
            inside_function = any(entry[0] for entry in stack)
            head = code[last_stmt_end:i].strip()
            is_function = False
            if not inside_function and head:
                # The text before the brace: ") const", ") : a_(x), b_(y)", ") -> T", ...
                if re.search(r"\)\s*(const\s*)?(noexcept\s*)?(override\s*)?(final\s*)?(->\s*[\w:<>,\s*&]+)?$", head) \
                        or re.search(r"\)\s*:\s*.*\)\s*$", head, re.S):
                    is_function = not CONTROL.search(head.split(";")[-1]) and not re.match(
                        r"^(namespace|struct|class|enum|union)\b", head)
            stack.append((is_function, code.count("\n", 0, i) + 1, head))
            last_stmt_end = i + 1
        elif c == "}":
            if stack:
                is_function, line, head = stack.pop()
                if is_function:
                    end = code.count("\n", 0, i) + 1
                    name = re.sub(r"\s+", " ", head.split("(")[0]).split(" ")[-1]
                    results.append((name, line, end - line + 1))
            last_stmt_end = i + 1
        elif c == ";":
            last_stmt_end = i + 1
    return results


def main():
    path = sys.argv[1]
    limit = int(sys.argv[2]) if len(sys.argv) > 2 else 60
    with open(path) as f:
        lengths = function_lengths(f.read())
    if not lengths:
        print(f"FAIL: found no function in {path}")
        sys.exit(1)
    too_long = [(n, l, k) for n, l, k in lengths if k > limit]
    for name, line, count in sorted(lengths, key=lambda r: -r[2])[:5]:
        print(f"  {name} (line {line}): {count} lines")
    for name, line, count in too_long:
        print(f"FAIL: {path}:{line}: {name} has {count} lines, more than {limit}")
    if too_long:
        sys.exit(1)
    print(f"PASS: {len(lengths)} functions, none over {limit} lines")


if __name__ == "__main__":
    main()
