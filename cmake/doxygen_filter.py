#!/usr/bin/env python3
"""Doxygen INPUT_FILTER: the headers' plain `//` contract comments as documentation.

intervote's headers document each declaration with a block of `//` lines directly above it, and
members with a trailing `// ...` after them. Doxygen reads neither, so this filter rewrites, in
the text it hands to Doxygen (never in the files):

- a block of `//` comment lines directly above a declaration at namespace, class or enum scope
  into `///` lines (the declaration's documentation; the first sentence is the brief);
- a trailing `// ...` after a member or enumerator (a line ending in `;` or `,`) into `///< ...`,
  and comment lines aligned under it into its continuation.

Comments followed by a blank line, a preprocessor line, an access specifier, a namespace or a
closing brace, and comments inside function bodies stay plain. The comments are prose, not
Doxygen markup: outside `code spans` and "quotations" the characters Doxygen or its HTML would read as commands
(backslash, @, <, >, &, #, %, $) are escaped, and indented lines that are not a list (a formula,
an example) are kept verbatim. Lines keep their numbers, so Doxygen's warnings
point at the right line of the header.

Usage (Doxygen calls it so): doxygen_filter.py FILE  -> the filtered text on standard output.
"""

import re
import sys

COMMENT = re.compile(r"^(\s*)//(?![/!])(.*)$")
DECL_SCOPE = re.compile(r"\b(namespace|class|struct|union|enum)\b")
NOT_A_DECLARATION = re.compile(
    r"^\s*(#|}|namespace\b|public:|private:|protected:|extern\s+\"C\"\s*\{?\s*$)")
ESCAPE = re.compile(r"([\\@<>&#%$])")


def escape_prose(text):
    """Escapes Doxygen's command characters outside "quoted text" (Doxygen shows a quotation as
    written, escapes included), when the line's quotes pair up."""
    parts = text.split('"')
    if len(parts) % 2 == 0:  # an unmatched quote: everything is prose
        return ESCAPE.sub(r"\\\1", text)
    for i in range(0, len(parts), 2):  # even parts lie outside quotes
        parts[i] = ESCAPE.sub(r"\\\1", parts[i])
    return '"'.join(parts)


def escape(text):
    """Escapes Doxygen's command characters outside `code spans` and quotations."""
    parts = text.split("`")
    for i in range(0, len(parts), 2):  # even parts lie outside backticks
        parts[i] = escape_prose(parts[i])
    if len(parts) % 2 == 0:  # an unmatched backtick: escape the rest too
        parts[-1] = escape_prose(parts[-1])
    return "`".join(parts)


def code_and_comment(line):
    """Splits a code line at a trailing `//` outside string and character literals."""
    quote = None
    i = 0
    while i < len(line):
        c = line[i]
        if quote:
            if c == "\\":
                i += 2
                continue
            if c == quote:
                quote = None
        elif c in "\"'":
            # A digit separator (1'000) is not a character literal.
            if c == "'" and i > 0 and line[i - 1].isalnum() and i + 1 < len(line) \
                    and line[i + 1].isalnum():
                pass
            else:
                quote = c
        elif line.startswith("//", i):
            return line[:i], i, line[i + 2:]
        elif line.startswith("/*", i):
            return line, -1, None
        i += 1
    return line, -1, None


class Scopes:
    """Which braces are open: declarative scopes (namespace, class, enum) or anything else."""

    def __init__(self):
        self.stack = []
        self.statement = ""

    def declarative(self):
        return all(self.stack)

    def feed(self, code):
        for c in code:
            if c == "{":
                s = self.statement
                self.stack.append(bool(DECL_SCOPE.search(s)) and "(" not in s and "=" not in s)
                self.statement = ""
            elif c == "}":
                if self.stack:
                    self.stack.pop()
                self.statement = ""
            elif c == ";":
                self.statement = ""
            else:
                self.statement += c


def strip_literals(code):
    """The code with string and character literals blanked (braces inside them do not count)."""
    return re.sub(r"\"(\\.|[^\"\\])*\"|'(\\.|[^'\\])'", '""', code)


def preformatted(text):
    """A comment line indented past the usual one space: a formula or an example."""
    return text.startswith("   ") and text.strip() != ""


def list_item(text):
    return re.match(r"^\s*([-*]|\d+\.)\s", text) is not None


def convert_block(lines, out, begin, end):
    """Turns comment lines [begin, end) into ///; runs of indented lines that are not a list's
    continuation become verbatim (the markers go on the run's first and last lines, so line
    numbers do not change)."""
    texts = [COMMENT.match(lines[k]).group(2) for k in range(begin, end)]
    k = 0
    while k < len(texts):
        indent = COMMENT.match(lines[begin + k]).group(1)
        if preformatted(texts[k]) and not list_item(texts[k]) and \
                (k == 0 or not (list_item(texts[k - 1]) or preformatted(texts[k - 1]))):
            r = k
            while r + 1 < len(texts) and preformatted(texts[r + 1]):
                r += 1
            for q in range(k, r + 1):
                out[begin + q] = COMMENT.match(lines[begin + q]).group(1) + "///" + texts[q]
            out[begin + k] = indent + "/// \\verbatim" + texts[k]
            out[begin + r] += " \\endverbatim"
            k = r + 1
            continue
        out[begin + k] = indent + "///" + escape(texts[k])
        k += 1


def filter_lines(lines):
    out = list(lines)
    scopes = Scopes()
    trailing_column = -1  # column of the `//` of the previous line's trailing comment
    i = 0
    n = len(lines)
    while i < n:
        m = COMMENT.match(lines[i])
        if m:
            column = len(m.group(1))
            if column == trailing_column and trailing_column > 0:
                out[i] = m.group(1) + "///<" + escape(m.group(2))  # continues a member's comment
                i += 1
                continue
            trailing_column = -1
            j = i
            while j < n and COMMENT.match(lines[j]):
                j += 1
            following = lines[j] if j < n else ""
            if scopes.declarative() and following.strip() and not NOT_A_DECLARATION.match(
                    following):
                convert_block(lines, out, i, j)
            i = j
            continue
        code, at, comment = code_and_comment(lines[i])
        trailing_column = -1
        if at >= 0 and code.strip() and scopes.declarative() and \
                code.rstrip().endswith((";", ",")) and not code.lstrip().startswith("#"):
            out[i] = code + "///<" + escape(comment)
            trailing_column = at
        if not code.lstrip().startswith("#"):
            scopes.feed(strip_literals(code))
        i += 1
    return out


def main():
    with open(sys.argv[1], encoding="utf-8") as f:
        lines = f.read().split("\n")
    sys.stdout.write("\n".join(filter_lines(lines)))


if __name__ == "__main__":
    main()
