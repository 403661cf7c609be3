#!/usr/bin/env python3
"""Fails when a call that shows text in src/ui gets a bare English literal instead of a lookup in
the string table (src/ui/strings.hpp): tr("key"), trLabel("key", "id"), trText(message).

Checked calls: ImGui widgets and texts (Text*, Button, Checkbox, Selectable, Begin*, SetTooltip,
sliders, inputs, combos, menus, …), draw-list AddText, and the UI's own drawLabel, numberField,
helpMarker. A literal passes when, outside printf conversions and after the ImGui id part
("##id", "###id"), it has no word of two or more ASCII letters other than the symbols of the
paper and units (det, rad, inv, fx, l1, A1, …). Messages posted to the session (lab_.post) are
English by design: the status line translates them with trText.
Usage: ui_literals.py SRC_UI_DIR  (exit 1 and a list of file:line: literal when any is found)
"""
import os
import re
import sys

CALLS = re.compile(
    r"\b(?:ImGui::(?:Text|TextUnformatted|TextWrapped|TextColored|TextDisabled|LabelText|BulletText|"
    r"Button|SmallButton|Checkbox|RadioButton|Selectable|MenuItem|BeginMenu|BeginTabItem|Begin|"
    r"CollapsingHeader|TreeNode|SetTooltip|Combo|BeginCombo|InputText|InputDouble|InputFloat|InputInt|"
    r"SliderFloat|SliderInt|SliderScalar|DragFloat|DragScalar|DragInt|ProgressBar|OpenPopup|BeginPopupModal)"
    r"|AddText|drawLabel|drawEllipse|numberField|helpMarker|textWrappedF|textWrappedColoredF|textWrappedDisabledF)\s*\(")
LITERAL = re.compile(r'"((?:[^"\\\n]|\\.)*)"')
PRINTF = re.compile(r"%[-+ #0]*[0-9*]*(?:\.[0-9*]+)?(?:hh|h|ll|l|z|j|t|L)?[diouxXeEfFgGaAcsp%]")
WORD = re.compile(r"[A-Za-z]{2,}")
# Symbols and units that are the same in every language (the paper's notation).
ALLOWED = {"det", "rad", "inv", "fx", "fy", "eq", "PI", "CSV", "PNG", "SVG", "JSON", "FPS", "ms", "kg",
           "RRR"}  # the 3-RRR robot's name


def call_args(text, start):
    """The argument text of the call whose '(' is at text[start - 1], to its matching ')'."""
    depth, i, in_str = 1, start, False
    while i < len(text) and depth:
        c = text[i]
        if in_str:
            if c == "\\":
                i += 1
            elif c == '"':
                in_str = False
        elif c == '"':
            in_str = True
        elif c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
        i += 1
    return text[start:i - 1]


LOOKUP = re.compile(r"\b(?:tr|trLabel|trText|lessonText)\s*\(")


def drop_lookups(args):
    """The argument text with every lookup call's own arguments removed: tr(a ? "k1" : "k2")."""
    out, i = "", 0
    while True:
        m = LOOKUP.search(args, i)
        if not m:
            return out + args[i:]
        inner = call_args(args, m.end())
        out += args[i:m.end()] + ")"
        i = m.end() + len(inner) + 1


def bare_words(literal):
    shown = literal.split("##", 1)[0]
    shown = PRINTF.sub(" ", shown)
    shown = re.sub(r"\\[nt]", " ", shown)
    return [w for w in WORD.findall(shown) if w not in ALLOWED and not re.fullmatch(r"[A-Za-z]\d*", w)]


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def main():
    root = sys.argv[1]
    bad = []
    for name in sorted(os.listdir(root)):
        if not name.endswith(".cpp"):
            continue
        text = strip_comments(open(os.path.join(root, name), encoding="utf-8").read())
        for m in CALLS.finditer(text):
            args = call_args(text, m.end())
            scrubbed = drop_lookups(args)  # keys and ids inside lookups are fine
            for lit in LITERAL.finditer(scrubbed):
                words = bare_words(lit.group(1))
                if words:
                    line = text.count("\n", 0, m.start()) + 1
                    bad.append(f"{name}:{line}: \"{lit.group(1)}\" (words: {', '.join(words)})")
    if bad:
        print("UI text without the string table (use tr(\"key\") and add the key to src/ui/lang/*.json):")
        print("\n".join(bad))
        return 1
    print(f"ok: no bare English literal in the text calls of {root}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
