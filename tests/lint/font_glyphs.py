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

LITERAL = re.compile(r'"((?:[^"\\\n]|\\.)*)"')
LINE_COMMENT = re.compile(r"//.*$")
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


def texts(dirs):
    """(file, line, text) of each string literal and language-table string."""
    for d in dirs:
        for root, _, files in os.walk(d):
            for name in sorted(files):
                path = os.path.join(root, name)
                if name.endswith((".cpp", ".hpp", ".h")):
                    in_block = False
                    for n, line in enumerate(open(path, encoding="utf-8"), 1):
                        if in_block:
                            if "*/" not in line:
                                continue
                            line, in_block = line.split("*/", 1)[1], False
                        if "/*" in line and "*/" not in line.split("/*", 1)[1] and '"' not in line.split("/*", 1)[0]:
                            line, in_block = line.split("/*", 1)[0], True
                        for lit in LITERAL.findall(line):
                            yield path, n, lit
                elif name.endswith(".json") and os.path.basename(root) == "lang":
                    for n, line in enumerate(open(path, encoding="utf-8"), 1):
                        yield path, n, line
                    json.load(open(path, encoding="utf-8"))  # a table that does not parse fails here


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
