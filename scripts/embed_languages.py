#!/usr/bin/env python3
"""embed_languages.py OUT.cpp LANG.json...: the string tables of src/ui/lang/*.json (one file
per language, named by its code) as one byte string for src/ui/strings.cpp.

The texts of a key sit side by side, key by key (en, es, ...): gzip finds what two languages
share (numbers, format strings, names) within its window, and a key is stored once. Both
languages' JSON files one after the other were 31.8 KB of the wasm's gzip; this is ~25 KB.

Layout (US = 0x1F ends a field, RS = 0x1E marks a text the language lacks):
    code US code US ... US           the languages, in the order given, then an empty field
    key US text US text US ...       one row per key, a text per language (RS US when missing)
A file that is not a JSON object of strings, or a text holding US or RS, stops the build
with the file and key named. Python 3 standard library only."""
import json
import os
import sys

US, RS = "\x1f", "\x1e"


def fail(msg):
    sys.stderr.write("embed_languages: " + msg + "\n")
    sys.exit(1)


def load(path):
    def no_duplicates(pairs):
        seen = {}
        for k, v in pairs:
            if k in seen:
                fail(f"{path}: key \"{k}\" appears twice")
            seen[k] = v
        return seen
    try:
        with open(path, encoding="utf-8-sig") as f:  # a byte order mark is skipped
            table = json.load(f, object_pairs_hook=no_duplicates)
    except (OSError, ValueError) as e:
        fail(f"{path}: {e}")
    if not isinstance(table, dict):
        fail(f"{path}: must be a JSON object of \"key\": \"text\"")
    for k, v in table.items():
        if not isinstance(v, str):
            fail(f"{path}: \"{k}\" must be a string")
        if US in k + v or RS in k + v:
            fail(f"{path}: \"{k}\" holds a control character 0x1E or 0x1F")
        try:
            (k + v).encode("utf-8")
        except UnicodeEncodeError:
            fail(f"{path}: \"{k}\" holds a lone surrogate (a \\u escape that is half a pair)")
    return table


def c_literal(text):
    """text as C++ string literals, a separate one after each hex escape (so that a following
    hex digit is not read into it); UTF-8 kept as it is (the sources are UTF-8)."""
    out, cur = [], []
    for ch in text:
        if ch in (US, RS):
            cur.append("\\x%02x" % ord(ch))
            out.append("".join(cur))
            cur = []
        elif ch == "\\":
            cur.append("\\\\")
        elif ch == '"':
            cur.append('\\"')
        elif ch == "?":
            cur.append("\\?")  # no "??" trigraph warning
        elif ch == "\n":
            cur.append("\\n")
        elif ch == "\t":
            cur.append("\\t")
        elif ord(ch) < 0x20:
            cur.append("\\%03o" % ord(ch))
        else:
            cur.append(ch)
    out.append("".join(cur))
    return "\n".join('    "' + part + '"' for part in out if part)


def main():
    if len(sys.argv) < 3:
        fail("usage: embed_languages.py OUT.cpp LANG.json...")
    out_path, files = sys.argv[1], sorted(sys.argv[2:])
    codes = [os.path.splitext(os.path.basename(f))[0] for f in files]
    tables = [load(f) for f in files]
    keys = []  # every file's keys, in the order the files give them
    seen = set()
    for t in tables:
        for k in t:
            if k not in seen:
                seen.add(k)
                keys.append(k)
    blob = "".join(c + US for c in codes) + US
    for k in keys:
        blob += k + US + "".join((t[k] if k in t else RS) + US for t in tables)
    text = ("// Generated from src/ui/lang/*.json by scripts/embed_languages.py. Do not edit.\n"
            "#include <cstddef>\n\nnamespace fivebar::ui {\n"
            "extern const char kLanguageTable[];\nextern const std::size_t kLanguageTableSize;\n"
            "const char kLanguageTable[] =\n" + c_literal(blob) + ";\n"
            "const std::size_t kLanguageTableSize = sizeof kLanguageTable - 1;\n"
            "}  // namespace fivebar::ui\n")
    old = None
    if os.path.exists(out_path):
        with open(out_path, encoding="utf-8") as f:
            old = f.read()
    if old != text:  # written whole or not at all
        with open(out_path + ".tmp", "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(out_path + ".tmp", out_path)


main()
