#!/usr/bin/env python3
"""Writes five-bar-lab.html: the whole web site in ONE self-contained HTML file that runs from
file:// (a double-click, a USB stick, an LMS upload) with no server and no network.

    make_single_html.py SITE_DIR OUT.html

Inlined from SITE_DIR (the built site): style.css (<style>), every local script of index.html
(fileio.js, textproxy.js, a11y.js, boot.js, … in their order, each a <script>),
fivebar.js and fivebar.wasm as inert data blocks (<script type="text/plain"> and gzip + base64
in <script type="application/octet-stream">) that boot.js turns into Module.wasmBinary and an
inline script, and icon.svg as a data: URI. The font is already inside the wasm
(cmake/FivebarFont.cmake). No manifest and no service worker: neither works from file://.

The page's CSP allows exactly these scripts and this style by their SHA-256 hashes
(no 'unsafe-inline'), wasm compilation, and images from data: / blob: only; it makes no request
(connect-src 'none'), which tests/browser/single_file.test.mjs checks with the network off.
Python standard library only (scripts/setup.sh installs python3 for the web build).
"""
import base64
import gzip
import hashlib
import re
import sys
from pathlib import Path

MAX_BYTES = 1_572_864  # 1.5 MiB: the bound for the single file (raw, not gzip)


def csp_hash(text: str) -> str:
    return "'sha256-" + base64.b64encode(hashlib.sha256(text.encode("utf-8")).digest()).decode() + "'"


def raw_text_block(text: str, what: str) -> str:
    """Text inside <script>/<style> is raw: only a closing tag (or an HTML comment opener
    followed by <script, which changes the tokenizer state) could end it early. Refuse those
    instead of escaping, so the hash is the hash of the very bytes the browser runs."""
    if "\r" in text:
        sys.exit(f"make_single_html: {what} has a carriage return (HTML parsing drops it: the CSP hash would not match)")
    lowered = text.lower()
    if "</script" in lowered or "</style" in lowered or "<!--" in lowered:
        sys.exit(f"make_single_html: {what} contains '</script', '</style' or '<!--': cannot inline it")
    return text


def main() -> None:
    if len(sys.argv) != 3:
        sys.exit("usage: make_single_html.py SITE_DIR OUT.html")
    site, out = Path(sys.argv[1]), Path(sys.argv[2])
    read = lambda name: (site / name).read_text(encoding="utf-8")
    index = read("index.html")
    style = raw_text_block(read("style.css"), "style.css")
    # The page's own scripts, in its order (boot.js last: it starts the app).
    local = re.findall(r'<script src="([A-Za-z0-9_.-]+\.js)"></script>', index)
    if not local or local[-1] != "boot.js":
        sys.exit(f"make_single_html: web/index.html changed shape (local scripts {local}, boot.js not last)")
    scripts = [raw_text_block(read(name), name) for name in local]
    code = raw_text_block(read("fivebar.js"), "fivebar.js")
    # gzip (mtime 0: the same bytes every build) + base64: the raw wasm in base64 alone is over
    # 1.5 MB; boot.js unpacks it with the browser's DecompressionStream.
    wasm = base64.b64encode(gzip.compress((site / "fivebar.wasm").read_bytes(), 9, mtime=0)).decode("ascii")
    icon = "data:image/svg+xml;base64," + base64.b64encode((site / "icon.svg").read_bytes()).decode("ascii")

    csp = ("default-src 'none'; "
           f"script-src {' '.join(csp_hash(s) for s in scripts)} {csp_hash(code)} 'wasm-unsafe-eval'; "
           f"style-src {csp_hash(style)}; img-src data: blob:; connect-src 'none'; "
           "object-src 'none'; base-uri 'none'; form-action 'none'")

    html = index
    # The site's own CSP (default-src 'self' …) → the single file's, by hashes.
    html, n_csp = re.subn(r'content="default-src[^"]*"', lambda _m: f'content="{csp}"', html)
    html, n_icon = re.subn(r'<link rel="icon"[^>]*>',
                           lambda _m: f'<link rel="icon" href="{icon}" type="image/svg+xml">', html)
    html, n_man = re.subn(r'\s*<link rel="manifest"[^>]*>', "", html)
    html, n_css = re.subn(r'<link rel="stylesheet" href="style.css">',
                          lambda _m: f"<style>{style}</style>", html)
    blocks = (f'<script type="text/plain" id="fivebar-code">{code}</script>\n'
              f'  <script type="application/octet-stream" id="fivebar-wasm" data-encoding="gzip">{wasm}</script>\n' +
              "\n".join(f"  <script>{s}</script>" for s in scripts))
    # The run of local script tags (only whitespace between them) becomes the inline blocks.
    run = r"\s*".join(re.escape(f'<script src="{name}"></script>') for name in local)
    html, n_js = re.subn(run, lambda _m: blocks, html)
    if (n_csp, n_icon, n_man, n_css, n_js) != (1, 1, 1, 1, 1):
        sys.exit("make_single_html: web/index.html changed shape (CSP, icon, manifest, stylesheet "
                 f"or scripts not found once: {(n_csp, n_icon, n_man, n_css, n_js)})")
    data = html.encode("utf-8")
    if len(data) > MAX_BYTES:
        sys.exit(f"make_single_html: {out.name} is {len(data)} bytes, over the {MAX_BYTES}-byte bound")
    out.write_bytes(data)
    print(f"make_single_html: {out} ({len(data)} bytes, wasm gzip+base64 {len(wasm)} chars)")


if __name__ == "__main__":
    main()
