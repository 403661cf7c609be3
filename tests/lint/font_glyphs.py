#!/usr/bin/env python3
"""Fails when a text the UI can show has a character the embedded font lacks (ImGui would draw
"?"), or when the font's two glyph lists disagree: the UI's ranges (kGlyphRanges in
src/ui/fonts.cpp) and the subset baked into the binary (FIVEBAR_FONT_UNICODES in
cmake/FivebarFont.cmake). The font holds only what the texts use, plus ASCII and Latin-1 for
what a user types (file names, "práctica 1"): each glyph costs wasm bytes.

Texts: every string literal in the C++ sources under the given directories and every string in
the language tables (src/ui/lang/*.json) found there. Comments are not texts.
Usage: font_glyphs.py REPO_ROOT [SOURCE_DIR ...]  (default: src include)
Exit 1 with a list of file:line: character (U+XXXX) when one is missing.
"""
import json
import os
import re
import sys

HEX_PAIR = re.compile(r"0x([0-9A-Fa-f]{4,5}),\s*0x([0-9A-Fa-f]{4,5})")


def ranges_in_fonts_cpp(path):
    text = open(path, encoding="utf-8").read()
    block = text[text.index("kGlyphRanges[] = {"):]
    block = block[:block.index("};")]
    return {c for a, b in HEX_PAIR.findall(block) for c in range(int(a, 16), int(b, 16) + 1)}


def ranges_in_cmake(path):
    text = open(path, encoding="utf-8").read()
    spec = re.search(r'FIVEBAR_FONT_UNICODES\s*"([^"]+)"', text).group(1)
    out = set()
    for part in spec.split(","):
        a, _, b = part.replace("U+", "").partition("-")
        out.update(range(int(a, 16), int(b or a, 16) + 1))
    return out


def literals(source):
    """(line, text) of each string literal of a C++ source: comments skipped, raw strings and
    escapes (\\n, \\x.., \\u...., octal) decoded; character literals skipped."""
    i, n, line = 0, len(source), 1
    while i < n:
        c = source[i]
        if c == "\n":
            line += 1
            i += 1
        elif source.startswith("//", i):
            i = source.find("\n", i)
            i = n if i < 0 else i
        elif source.startswith("/*", i):
            end = source.find("*/", i + 2)
            end = n if end < 0 else end + 2
            line += source.count("\n", i, end)
            i = end
        elif c == "'" and not (i > 0 and (source[i - 1].isalnum() or source[i - 1] == "_")):  # not 1'000
            j = i + 1
            while j < n and source[j] != "'":
                j += 2 if source[j] == "\\" else 1
            i = j + 1
        elif c == '"':
            start = line
            if i > 0 and source[i - 1] == "R":  # R"delim( ... )delim"
                open_paren = source.index("(", i)
                close = ")" + source[i + 1:open_paren] + '"'
                end = source.index(close, open_paren)
                text = source[open_paren + 1:end]
                line += text.count("\n")
                i = end + len(close)
                yield start, text
                continue
            j, raw = i + 1, bytearray()
            while j < n and source[j] != '"':
                if source[j] == "\\":
                    e = source[j + 1]
                    if e == "x":
                        k = j + 2
                        while k < n and source[k] in "0123456789abcdefABCDEF":
                            k += 1
                        raw.append(int(source[j + 2:k], 16) & 0xFF)
                        j = k
                    elif e in "uU":
                        width = 4 if e == "u" else 8
                        raw += chr(int(source[j + 2:j + 2 + width], 16)).encode()
                        j += 2 + width
                    elif e in "01234567":
                        k = j + 1
                        while k < j + 4 and source[k] in "01234567":
                            k += 1
                        raw.append(int(source[j + 1:k], 8) & 0xFF)
                        j = k
                    else:
                        raw += {"n": b"\n", "t": b"\t", "r": b"\r"}.get(e, e.encode())
                        j += 2
                else:
                    raw += source[j].encode()
                    j += 1
            i = j + 1
            yield start, raw.decode("utf-8", "replace")
        else:
            i += 1


def texts(dirs):
    """(file, line, text) of each string literal and language-table string."""
    for d in dirs:
        for root, _, files in os.walk(d):
            for name in sorted(files):
                path = os.path.join(root, name)
                if name.endswith((".cpp", ".hpp", ".h")):
                    for n, lit in literals(open(path, encoding="utf-8").read()):
                        yield path, n, lit
                elif name.endswith(".json") and os.path.basename(root) == "lang":
                    table = json.load(open(path, encoding="utf-8"))  # a table that does not parse fails here
                    for n, line in enumerate(open(path, encoding="utf-8"), 1):
                        yield path, n, line
                    del table


def main():
    root = sys.argv[1]
    dirs = [os.path.join(root, d) for d in (sys.argv[2:] or ["src", "include"])]
    ui = ranges_in_fonts_cpp(os.path.join(root, "src/ui/fonts.cpp"))
    baked = ranges_in_cmake(os.path.join(root, "cmake/FivebarFont.cmake"))
    bad = 0
    for c in sorted(ui ^ baked):
        print(f"U+{c:04X} is in {'kGlyphRanges' if c in ui else 'FIVEBAR_FONT_UNICODES'} only")
        bad += 1
    for path, n, text in texts(dirs):
        for ch in sorted(set(text)):
            if ord(ch) > 0x7E and ord(ch) not in ui:
                print(f"{os.path.relpath(path, root)}:{n}: {ch} (U+{ord(ch):04X}) is not in the font")
                bad += 1
    if bad:
        print(f"{bad} problem(s): add the characters to both lists (src/ui/fonts.cpp, cmake/FivebarFont.cmake)")
        return 1
    print(f"font: {len(ui)} code points cover every text")
    return 0


if __name__ == "__main__":
    sys.exit(main())
