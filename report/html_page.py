"""HTML pieces of a report: one self-contained page, every image a data URI,
no network, no script but the table sorter below, so it opens from disk."""
import base64
import html
import os

CSS = """
body { font: 14px/1.45 system-ui, sans-serif; margin: 1.5em auto; max-width: 1200px; color: #222; padding: 0 1em; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; } h2 { margin-top: 1.6em; border-bottom: 1px solid #ddd; }
table { border-collapse: collapse; margin: 0.6em 0; } th, td { border: 1px solid #ccc; padding: 3px 7px; vertical-align: top; }
th { background: #f2f2f2; } th.sortable { cursor: pointer; } th.sortable:after { content: " \\2195"; color: #999; }
.pass { color: #176317; font-weight: 600; } .fail { color: #b00020; font-weight: 600; } .error { color: #8a4b00; font-weight: 600; }
figure { display: inline-block; margin: 0.4em 0.8em 0.8em 0; vertical-align: top; }
.row { display: flex; flex-wrap: wrap; gap: 0.6em; } .row figure { width: 580px; margin: 0; } .row figure img { width: 100%; }
.gallery { display: flex; flex-wrap: wrap; gap: 0.6em; } .gallery figure { width: 210px; margin: 0; } .gallery figcaption { font-size: 0.8em; word-break: break-all; }
figcaption { font-size: 0.9em; color: #555; max-width: 640px; }
img { max-width: 100%; } img.thumb { width: 200px; border: 1px solid #ccc; }
.legend span { display: inline-block; margin-right: 1.2em; } .swatch { display: inline-block; width: 14px; height: 14px; vertical-align: middle; margin-right: 4px; border: 1px solid #888; }
.muted { color: #666; } details { margin: 0.4em 0; } code { background: #f6f6f6; padding: 0 3px; }
"""

# Sorts a table by the clicked column: numbers as numbers, the rest as text.
SORT_SCRIPT = """
document.querySelectorAll('table.sortable').forEach(function (table) {
  table.querySelectorAll('th').forEach(function (th, column) {
    th.classList.add('sortable');
    th.addEventListener('click', function () {
      var body = table.tBodies[0];
      var rows = Array.prototype.slice.call(body.rows);
      var up = th.dataset.order !== 'up';
      th.dataset.order = up ? 'up' : 'down';
      rows.sort(function (a, b) {
        var x = a.cells[column].dataset.sort || a.cells[column].textContent;
        var y = b.cells[column].dataset.sort || b.cells[column].textContent;
        var nx = parseFloat(x), ny = parseFloat(y);
        var c = (!isNaN(nx) && !isNaN(ny)) ? nx - ny : x.localeCompare(y);
        return up ? c : -c;
      });
      rows.forEach(function (r) { body.appendChild(r); });
    });
  });
});
"""

# What the overlay colours in the snapshots mean (apps/stack_overlays.cpp,
# render/overlays.h, apps/framing.cpp).
OVERLAY_LEGEND = [
    ("#ffd100", "driven path"),
    ("#00e64d", "planned path (viewpoint stack)"),
    ("#33cc33", "laser: floor"),
    ("#e62020", "laser: obstacle"),
    ("#3366ff", "laser: structure"),
    ("#ff8c00", "virtual obstacle map"),
    ("#8c59ff", "virtual structure map"),
    ("#ff00ff", "costmap (lethal), goal"),
    ("#00ffff", "detected objects"),
    ("#ff1a1a", "the failed assertion: region, edge, goal tolerance, body"),
]


def esc(text):
    return html.escape(str(text), quote=True)


def data_uri(png_bytes):
    return "data:image/png;base64," + base64.b64encode(png_bytes).decode("ascii")


def img(png_bytes, alt, css_class=""):
    cls = ' class="%s"' % css_class if css_class else ""
    return '<img src="%s" alt="%s"%s>' % (data_uri(png_bytes), esc(alt), cls)


def figure(png_bytes, caption, alt=None):
    return "<figure>%s<figcaption>%s</figcaption></figure>" % (img(png_bytes, alt or caption), caption)


def row(parts, css_class="row"):
    return '<div class="%s">%s</div>' % (css_class, "".join(parts))


def outcome_span(outcome):
    cls = {"passed": "pass", "failed": "fail"}.get(outcome, "error")
    return '<span class="%s">%s</span>' % (cls, esc(outcome))


def legend_html(entries=OVERLAY_LEGEND):
    items = "".join('<span><span class="swatch" style="background:%s"></span>%s</span>' % (c, esc(t)) for c, t in entries)
    return '<p class="legend">%s</p>' % items


def table(headers, rows, sortable=False, sort_keys=None):
    """rows: lists of cell HTML (already escaped); sort_keys: per row, per cell, an optional sort value;
    headers None: a table of facts, without a header row."""
    out = ['<table class="sortable">' if sortable else "<table>"]
    if headers:
        out += ["<thead><tr>"] + ["<th>%s</th>" % esc(h) for h in headers] + ["</tr></thead>"]
    out.append("<tbody>")
    for i, row in enumerate(rows):
        keys = sort_keys[i] if sort_keys else [None] * len(row)
        cells = []
        for cell, key in zip(row, keys):
            attr = ' data-sort="%s"' % esc(key) if key is not None else ""
            cells.append("<td%s>%s</td>" % (attr, cell))
        out.append("<tr>%s</tr>" % "".join(cells))
    out.append("</tbody></table>")
    return "".join(out)


def page(title, body_parts):
    return "\n".join([
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        "<title>%s</title>" % esc(title),
        "<style>%s</style></head><body>" % CSS,
        *body_parts,
        "<script>%s</script>" % SORT_SCRIPT,
        "</body></html>",
    ])


def write_atomically(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)
