# SPDX-License-Identifier: Apache-2.0
"""Self-contained HTML pages for the EDL-HIL reports (mc_report.py, run_report.py).

One file with everything inline: the PNG figures as base64 data URIs (each with the SHA-256
of its bytes), the CSS, and a small script that, once the page has loaded, counts the images
the browser decoded whose bytes match their SHA-256 and writes `<body data-images="good/total">`
(tests/integration/test_reports.sh reads it from headless Chromium's DOM). The page writes no
console message when every image is good, one console error per image that is not. No
network: no external script, style sheet or font.
"""
import base64
import hashlib
import html
import os

_CSS = """
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1150px; color: #222; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; }
h2 { font-size: 1.2em; border-bottom: 1px solid #ccc; margin-top: 1.6em; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: right; }
th { background: #f0f0f0; }
td.text, th.text { text-align: left; }
figure { display: inline-block; margin: 0.4em; vertical-align: top; }
figure img { max-width: 100%; border: 1px solid #eee; }
figcaption { font-size: 0.85em; color: #555; max-width: 1100px; }
p.note { color: #555; font-size: 0.9em; }
"""

# Once loaded: an image counts when the browser decoded it (naturalWidth > 0) and, where the
# page can hash (crypto.subtle: file:// and https), its bytes have the SHA-256 the report
# wrote (a PNG damaged after its header still decodes, partly). Each image that does not
# count is a console error; data-images is written when every check has settled.
_IMAGE_CHECK = """
function reportImageOk(img, index) {
  var fail = function (why) {
    console.error("report: image " + index + " (" + img.alt + ") " + why);
    return false;
  };
  if (!img.complete || img.naturalWidth === 0) { return Promise.resolve(fail("not decoded")); }
  if (!window.crypto || !crypto.subtle) { return Promise.resolve(true); }
  return fetch(img.src).then(function (r) { return r.arrayBuffer(); })
    .then(function (bytes) { return crypto.subtle.digest("SHA-256", bytes); })
    .then(function (digest) {
      var hex = Array.from(new Uint8Array(digest)).map(function (b) {
        return b.toString(16).padStart(2, "0"); }).join("");
      return hex === img.dataset.sha256 || fail("bytes differ from the report's SHA-256");
    }, function (e) { return fail("not hashed: " + e); });
}
window.addEventListener("load", function () {
  var imgs = Array.from(document.images);
  Promise.all(imgs.map(function (img, i) { return reportImageOk(img, i + 1); }))
    .then(function (oks) {
      document.body.dataset.verified = window.crypto && crypto.subtle ? "sha256" : "decode";
      document.body.dataset.images = oks.filter(Boolean).length + "/" + imgs.length;
    });
});
"""


def esc(text):
    """HTML-escaped text."""
    return html.escape(str(text), quote=True)


def figure(png_path, caption):
    """A <figure> with the PNG embedded as a data URI and its caption."""
    with open(png_path, "rb") as f:
        png = f.read()
    data = base64.b64encode(png).decode("ascii")
    name = os.path.basename(png_path)
    return (f'<figure><img src="data:image/png;base64,{data}" alt="{esc(name)}" '
            f'data-sha256="{hashlib.sha256(png).hexdigest()}">'
            f"<figcaption>{esc(caption)}</figcaption></figure>")


def table(headers, rows, text_columns=(0,)):
    """An HTML table; the columns in text_columns are left-aligned, the others numeric."""
    def cell(tag, i, value):
        cls = ' class="text"' if i in text_columns else ""
        return f"<{tag}{cls}>{esc(value)}</{tag}>"
    head = "".join(cell("th", i, h) for i, h in enumerate(headers))
    body = "".join("<tr>" + "".join(cell("td", i, v) for i, v in enumerate(r)) + "</tr>"
                   for r in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def section(title, *parts):
    """An <h2> section with its parts (HTML strings) in order; empty parts are dropped."""
    return f"<h2>{esc(title)}</h2>\n" + "\n".join(p for p in parts if p)


def note(text):
    """A short explanatory paragraph."""
    return f'<p class="note">{esc(text)}</p>'


def write_page(path, title, subtitle, sections):
    """Writes the whole page to path and returns the number of embedded images."""
    body = "\n".join(sections)
    page = (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
            f"<title>{esc(title)}</title><style>{_CSS}</style></head>\n<body>\n"
            f"<h1>{esc(title)}</h1>\n{note(subtitle)}\n{body}\n"
            f"<script>{_IMAGE_CHECK}</script>\n</body></html>\n")
    with open(path, "w", encoding="utf-8") as f:
        f.write(page)
    return body.count("<img ")
