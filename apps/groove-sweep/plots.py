#!/usr/bin/python3
"""groove-sweep-plots: the heat maps and envelope.html of a groove sweep.

Reads DIR/envelope.json (written by groove-sweep; apps/groove-sweep/README.md documents it) and
writes into DIR:

  heatmap_<key A>__<key B>.png  one per pair of axes (one axis: heatmap_<key>.png, a single row):
                                cell colour = the outcome (walked with every limit / stopped safely /
                                slipped / fell / error), annotated with the distance and the worst
                                slip. With more than two axes, a map cell aggregates the cells of
                                every value of the other axes: the worst outcome (walked < stopped <
                                slipped < fell < error), the smallest distance, the largest slip.
  envelope.html                 the table of every cell and the maps, self-contained (images inline)
  envelope.md                   the table of every cell as Markdown (for the docs)

Runs with Debian's python3 and python3-matplotlib (deploy/install-deps.sh installs it).
"""

import argparse
import base64
import html
import itertools
import json
import os
import re
import sys

OUTCOMES = ("walked", "stopped", "slipped", "fell", "error")  # worst last
COLOURS = {"walked": "#4caf50", "stopped": "#ffc107", "slipped": "#ff7043", "fell": "#b71c1c",
           "error": "#9e9e9e", "not run": "#ffffff"}
LABELS = {"walked": "walked, every limit", "stopped": "stopped safely", "slipped": "slipped (limits violated)",
          "fell": "fell", "error": "error (not judged)", "not run": "not run"}


def file_name(keys):
    return "heatmap_" + "__".join(re.sub(r"[^A-Za-z0-9_.-]", "_", k) for k in keys) + ".png"


def aggregate(cells):
    """The worst outcome, the smallest distance and the largest worst slip of `cells`."""
    if not cells:
        return "not run", None, None
    outcome = max((c["outcome"] for c in cells), key=OUTCOMES.index)
    distances = [c["distance_m"] for c in cells if c["distance_m"] is not None]
    slips = [c["worst_slip_m"] for c in cells if c["worst_slip_m"] is not None]
    return outcome, min(distances) if distances else None, max(slips) if slips else None


def heat_map(envelope, grid, rows_axis, columns_axis, out_dir):
    """rows_axis/columns_axis: indices into envelope["axes"]; columns_axis None for a single axis."""
    from matplotlib.patches import Patch
    axes = envelope["axes"]
    rows = axes[rows_axis]
    columns = axes[columns_axis] if columns_axis is not None else None
    row_values = rows["values"]
    column_values = columns["values"] if columns else [""]
    others = [a["key"] for i, a in enumerate(axes) if i not in (rows_axis, columns_axis)]
    per_square = 1
    for i, a in enumerate(axes):
        if i not in (rows_axis, columns_axis):
            per_square *= len(a["values"])
    width = max(5.0, 1.3 * len(column_values) + 2.5)
    height = max(2.8, 0.75 * len(row_values) + 2.2)
    fig, ax = plt.subplots(figsize=(width, height))
    seen = set()
    for r, row_value in enumerate(row_values):
        for c, column_value in enumerate(column_values):
            cells = [cell for cell in grid if cell["axes"][rows["key"]] == row_value
                     and (columns is None or cell["axes"][columns["key"]] == column_value)]
            outcome, distance, slip = aggregate(cells)
            seen.add(outcome)
            ax.add_patch(plt.Rectangle((c - 0.5, r - 0.5), 1, 1, facecolor=COLOURS[outcome], edgecolor="#555"))
            if outcome != "not run":
                text = (f"{distance:.2f} m" if distance is not None else "-") + "\n" + \
                       (f"{slip * 1e3:.1f} mm" if slip is not None else "-")
                if len(cells) < per_square:  # an interrupted sweep: the worst of those that ran
                    text += f"\n{len(cells)} of {per_square} run"
                ax.text(c, r, text, ha="center", va="center", fontsize=8,
                        color="white" if outcome in ("fell", "slipped") else "black")
    ax.set_xlim(-0.5, len(column_values) - 0.5)
    ax.set_ylim(-0.5, len(row_values) - 0.5)
    ax.set_yticks(range(len(row_values)), row_values)
    ax.set_ylabel(rows["key"])
    if columns:
        ax.set_xticks(range(len(column_values)), column_values, rotation=30 if len(column_values) > 6 else 0)
        ax.set_xlabel(columns["key"])
    else:
        ax.set_xticks([])
    title = f"{envelope['sweep']}: outcome, distance, worst slip"
    if others:
        title += f"\nworst over {', '.join(others)}"
    ax.set_title(title, fontsize=10)
    ax.legend(handles=[Patch(facecolor=COLOURS[o], edgecolor="#555", label=LABELS[o])
                       for o in (*OUTCOMES, "not run") if o in seen],
              loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    name = file_name([rows["key"]] + ([columns["key"]] if columns else []))
    fig.savefig(os.path.join(out_dir, name), dpi=100, bbox_inches="tight")  # the legend beside the map
    plt.close(fig)
    return name, others


def fmt(value, scale=1.0, digits=3):
    return "" if value is None else f"{value * scale:.{digits}f}"


def write_html(envelope, images, out_dir):
    cells = envelope["cells"]
    counts = {o: sum(1 for c in cells if c["outcome"] == o) for o in OUTCOMES}
    e = html.escape
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        f"<title>groove sweep: {e(envelope['sweep'])}</title>",
        "<style>body{font-family:sans-serif;max-width:1400px;margin:1em auto;color:#222}"
        "table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:2px 6px;vertical-align:top}"
        "th{background:#eee}td.n{text-align:right;font-family:monospace}figure{margin:1.5em 0}img{max-width:100%}"
        "figcaption{font-size:14px;color:#444}code{font-size:13px}</style>",
        "</head><body>",
        f"<h1>groove sweep: {e(envelope['sweep'])}</h1>",
        f"<p>Sweep file <code>{e(envelope['file'])}</code>, launch <code>{e(envelope['launch'])}</code>; "
        f"left out: <code>{e(', '.join(envelope['without']) or 'nothing')}</code>; "
        f"every cell: <code>{e(' '.join(envelope['set']) or '-')}</code>.</p>",
        "<p>" + ", ".join(f"{counts[o]} {o}" for o in OUTCOMES if counts[o]) +
        f" of {len(cells) + len(envelope['not_run'])} cells"
        + (f"; not run: {e(', '.join(envelope['not_run']))}" if envelope["not_run"] else "") + ". "
        f"Stopped safely: the planner halted with a worst slip of at most "
        f"{envelope['stopped_max_slip_m'] * 1e3:.0f} mm; the worst slip is the verdict's stance slip (net per "
        "stance phase after settle_s). The honest figures beside it: the slip from the first touch-down, the "
        "start-up slide, the share of the actual loaded stance forces inside the controller's cone.</p>",
    ]
    if images:
        parts.append("<h2>Maps</h2>")
    for name, others in images:
        with open(os.path.join(out_dir, name), "rb") as f:
            data = base64.b64encode(f.read()).decode("ascii")
        caption = "Colour: outcome; text: distance and worst slip."
        if others:
            caption += f" Each square is the worst outcome over {', '.join(others)}, with the smallest distance " \
                       "and the largest slip of those cells."
        parts.append(f'<figure><img alt="{e(name)}" src="data:image/png;base64,{data}">'
                     f"<figcaption>{e(caption)}</figcaption></figure>")
    parts.append("<h2>Cells</h2><table><tr><th>cell</th><th>settings</th><th>outcome</th><th>reason</th>"
                 "<th>distance m</th><th>worst slip mm</th><th>slip from touch-down mm</th><th>start-up slide mm</th>"
                 "<th>actual forces in the controller's cone %</th><th>max |f_t|/f_n</th><th>max CoM error mm</th>"
                 "<th>wall s</th><th>warnings</th></tr>")
    for c in cells:
        figures = c["figures"]
        parts.append(
            f"<tr><td>{e(c['cell'])}</td><td><code>{e(' '.join(c['assignments']))}</code></td>"
            f'<td style="background:{COLOURS[c["outcome"]]}">{e(c["outcome"])}</td><td>{e(c["reason"])}</td>'
            f'<td class="n">{fmt(c["distance_m"])}</td><td class="n">{fmt(c["worst_slip_m"], 1e3, 2)}</td>'
            f'<td class="n">{fmt(figures.get("max_stance_slip_from_touchdown_m"), 1e3, 2)}</td>'
            f'<td class="n">{fmt(figures.get("settle_slip_m"), 1e3, 2)}</td>'
            f'<td class="n">{fmt(figures.get("actual_grf_in_controller_cone_percent"), 1.0, 1)}</td>'
            f'<td class="n">{fmt(figures.get("max_actual_friction_ratio"), 1.0, 3)}</td>'
            f'<td class="n">{fmt(figures.get("max_com_error_m"), 1e3, 1)}</td>'
            f'<td class="n">{fmt(c["wall_time_s"], 1.0, 1)}</td><td>{e("; ".join(c["warnings"]))}</td></tr>')
    parts.append("</table><p>Every figure of every cell: envelope.csv and envelope.json beside this page; "
                 "each cell's logs and scenario.json: cells/&lt;cell&gt;/.</p></body></html>")
    with open(os.path.join(out_dir, "envelope.html"), "w", encoding="utf-8") as f:
        f.write("\n".join(parts) + "\n")


def write_markdown(envelope, out_dir):
    """envelope.md: one row per cell, for the project's docs (docs/envelope.md quotes it)."""
    rows = ["| cell | settings | outcome | reason | distance m | stance slip mm | slip from touch-down mm | "
            "start-up slide mm | actual forces in μ_c cone % | max \\|f_t\\|/f_n | wall s |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in envelope["cells"]:
        f = c["figures"]
        reason = c["reason"] if c["outcome"] != "walked" else ""
        rows.append("| " + " | ".join([
            c["cell"], "`" + " ".join(c["assignments"]) + "`", c["outcome"], reason.replace("|", "/"),
            fmt(c["distance_m"]), fmt(c["worst_slip_m"], 1e3, 2), fmt(f.get("max_stance_slip_from_touchdown_m"), 1e3, 2),
            fmt(f.get("settle_slip_m"), 1e3, 2), fmt(f.get("actual_grf_in_controller_cone_percent"), 1.0, 1),
            fmt(f.get("max_actual_friction_ratio"), 1.0, 3), fmt(c["wall_time_s"], 1.0, 1)]) + " |")
    counts = {o: sum(1 for c in envelope["cells"] if c["outcome"] == o) for o in OUTCOMES}
    summary = ", ".join(f"{counts[o]} {o}" for o in OUTCOMES if counts[o])
    with open(os.path.join(out_dir, "envelope.md"), "w", encoding="utf-8") as out:
        out.write(f"Sweep `{envelope['sweep']}` ({envelope['file']}): {summary} of "
                  f"{len(envelope['cells']) + len(envelope['not_run'])} cells.\n\n" + "\n".join(rows) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("dir", help="the sweep's output folder, with envelope.json; the maps and envelope.html go here")
    args = parser.parse_args()

    global plt
    try:
        import matplotlib
    except ImportError as error:
        sys.exit(f"groove-sweep-plots: {error.name} is not available to {sys.executable}: install Debian's "
                 "python3-matplotlib (apt-get install python3-matplotlib; deploy/install-deps.sh installs it)")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with open(os.path.join(args.dir, "envelope.json"), encoding="utf-8") as f:
        envelope = json.load(f)
    grid = [c for c in envelope["cells"] if c["kind"] == "grid"]
    axes = range(len(envelope["axes"]))
    images = []
    if len(envelope["axes"]) == 1:
        images.append(heat_map(envelope, grid, 0, None, args.dir))
    for rows_axis, columns_axis in itertools.combinations(axes, 2):
        images.append(heat_map(envelope, grid, rows_axis, columns_axis, args.dir))
    write_html(envelope, images, args.dir)
    write_markdown(envelope, args.dir)


if __name__ == "__main__":
    main()
