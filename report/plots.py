"""The report's figures, drawn by matplotlib (Agg, off-screen), returned as
PNG bytes. Each takes plain data read from a run's files."""
import io
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402
from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar  # noqa: E402

PASSED_COLOUR = "#1a9e1a"
FAILED_COLOUR = "#e01010"
PATH_COLOURS = ["#ffb000", "#0072b2", "#cc79a7", "#009e73", "#56b4e9", "#d55e00", "#000000", "#e69f00"]


def png_of(fig):
    buf = io.BytesIO()
    # No timestamp or software tag: the same data gives the same bytes.
    fig.savefig(buf, format="png", dpi=100, metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()


def _draw_figure(ax, fig_data, colour, footprints, style):
    """One assertion's geometry (summary.json 'figure')."""
    drawn = False
    for ring in fig_data.get("regions_m", []):
        ax.add_patch(Polygon(ring, closed=True, fill=False, edgecolor=colour, linewidth=2, linestyle=style))
        drawn = True
    for a, b in fig_data.get("segments_m", []):
        ax.plot([a[0], b[0]], [a[1], b[1]], color=colour, linewidth=2.5, linestyle=style)
        drawn = True
    for c in fig_data.get("circles", []):
        x, y = c["centre_m"]
        ax.add_patch(Circle((x, y), c["radius_m"], fill=False, edgecolor=colour, linewidth=2, linestyle=style))
        if "yaw_rad" in c:
            length = max(0.3, c["radius_m"])
            ax.annotate("", xy=(x + length * math.cos(c["yaw_rad"]), y + length * math.sin(c["yaw_rad"])), xytext=(x, y),
                        arrowprops={"arrowstyle": "->", "color": colour, "linewidth": 2})
        drawn = True
    for body in fig_data.get("bodies", []):
        for f in footprints:
            if f["body"] == body:
                ax.add_patch(Polygon(f["hull_m"], closed=True, fill=False, edgecolor=colour, linewidth=2, linestyle=style))
                drawn = True
    return drawn


def plan_figure(plan, paths, assertions, title):
    """The top-down view: footprints, the driven path(s), every assertion's
    geometry (held dashed green, failed solid red), a scale bar and a legend.
    paths: [(label, xs, ys)]; assertions: summary.json assertion dicts."""
    (x0, y0), (x1, y1) = plan["focus_m"]
    width = 8.0
    height = max(3.0, min(10.0, width * (y1 - y0) / max(x1 - x0, 1e-6)))
    fig, ax = plt.subplots(figsize=(width, height))
    ax.set_facecolor("#1e1e1e")
    footprints = [f for f in plan["footprints"] if f["body"] != plan.get("robot_body")]
    for f in plan["footprints"]:
        if len(f["hull_m"]) >= 3:
            ax.add_patch(Polygon(f["hull_m"], closed=True, facecolor=f["rgb"], edgecolor="none"))
    handles = []
    for i, (label, xs, ys) in enumerate(paths):
        colour = PATH_COLOURS[i % len(PATH_COLOURS)]
        (line,) = ax.plot(xs, ys, color=colour, linewidth=2, label=label)
        handles.append(line)
        if xs:
            ax.plot(xs[0], ys[0], marker="o", color=colour, markersize=7, markeredgecolor="black")
            ax.plot(xs[-1], ys[-1], marker="s", color=colour, markersize=7, markeredgecolor="black")
    shown = {"held": False, "failed": False}
    for a in assertions:
        if "figure" not in a:
            continue
        passed = a["passed"]
        if _draw_figure(ax, a["figure"], PASSED_COLOUR if passed else FAILED_COLOUR, footprints, "--" if passed else "-"):
            shown["held" if passed else "failed"] = True
    from matplotlib.lines import Line2D

    handles.append(Line2D([], [], marker="o", linestyle="none", color="white", markeredgecolor="black", label="start"))
    handles.append(Line2D([], [], marker="s", linestyle="none", color="white", markeredgecolor="black", label="end"))
    if shown["held"]:
        handles.append(Line2D([], [], color=PASSED_COLOUR, linestyle="--", linewidth=2, label="assertion held"))
    if shown["failed"]:
        handles.append(Line2D([], [], color=FAILED_COLOUR, linewidth=2, label="assertion failed"))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, world)")
    ax.set_ylabel("y (m, world)")
    ax.set_title(title)
    ax.add_artist(AnchoredSizeBar(ax.transData, 1.0, "1 m", "lower right", pad=0.4, color="white", frameon=False, size_vertical=0.03))
    ax.legend(handles=handles, loc="upper left", fontsize=8, framealpha=0.85)
    fig.tight_layout()
    return png_of(fig)


def time_plots(series, failures, events):
    """Speed, clearance to the nearest body and the laser's pitch over sim
    time; failed assertions as red lines, scripted events as grey ones.
    series: [(label, rows)] with rows dicts of floats (NaN: missing)."""
    fig, axes = plt.subplots(3, 1, figsize=(9, 7.2), sharex=True)
    for i, (label, rows) in enumerate(series):
        colour = PATH_COLOURS[i % len(PATH_COLOURS)]
        t = [r["t_s"] for r in rows]
        axes[0].plot(t, [math.hypot(r["vx_mps"], r["vy_mps"]) for r in rows], color=colour, label=label, linewidth=1.2)
        axes[1].plot(t, [r.get("clearance_m", math.nan) for r in rows], color=colour, linewidth=1.2)
        axes[2].plot(t, [math.degrees(r.get("laser_pitch_rad", math.nan)) for r in rows], color=colour, linewidth=1.0)
    axes[0].set_ylabel("speed (m/s)")
    axes[1].set_ylabel("clearance (m)\nto nearest body")
    axes[1].set_ylim(bottom=0.0)
    axes[2].set_ylabel("laser pitch (deg)")
    axes[2].set_xlabel("sim time (s)")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        for t, _ in events:
            ax.axvline(t, color="#888888", linewidth=0.8, linestyle=":")
        for t, _ in failures:
            ax.axvline(t, color=FAILED_COLOUR, linewidth=1.2)
    if len(series) > 1:
        axes[0].legend(fontsize=8, ncol=min(5, len(series)))
    fig.tight_layout()
    return png_of(fig)


def timeline(events, failures, duration_s):
    """The run's events and failures on one axis of sim time."""
    items = [(t, text, "#555555") for t, text in events] + [(t, text, FAILED_COLOUR) for t, text in failures]
    items.sort(key=lambda x: x[0])
    rows = max(1, len(items))
    fig, ax = plt.subplots(figsize=(9, 0.5 + 0.32 * rows))
    for i, (t, text, colour) in enumerate(items):
        y = rows - i
        ax.plot([t], [y], marker="o", color=colour)
        ax.text(t, y, "  %.2f s  %s" % (t, text[:110]), va="center", fontsize=8, color=colour)
    ax.set_xlim(0, max(duration_s, max([t for t, _, _ in items], default=0.0)) * 1.02 + 1e-3)
    ax.set_ylim(0.3, rows + 0.7)
    ax.set_yticks([])
    ax.set_xlabel("sim time (s)")
    ax.grid(True, axis="x", alpha=0.3)
    fig.tight_layout()
    return png_of(fig)


def rate_plot(parameter, series):
    """Success rate against one swept parameter, a line per outcome.
    series: [(label, xs, rates, lows, highs, numeric)]."""
    fig, ax = plt.subplots(figsize=(7, 4.4))
    markers = ["o", "s", "^", "D", "v", "P", "X", "*"]
    styles = ["-", "--", ":", "-.", (0, (5, 1)), (0, (1, 1)), "-", "--"]
    for i, (label, xs, rates, lows, highs, numeric) in enumerate(series):
        colour = PATH_COLOURS[(i + 1) % len(PATH_COLOURS)]
        positions = xs if numeric else list(range(len(xs)))
        err = [[r - lo for r, lo in zip(rates, lows)], [hi - r for r, hi in zip(rates, highs)]]
        # Series often coincide (a collision fails every assertion at once):
        # each its own marker and dash, wider ones under narrower, so all show.
        ax.errorbar(positions, rates, yerr=err, marker=markers[i % len(markers)], markersize=9 - i, capsize=4, color=colour,
                    label=label, linestyle=styles[i % len(styles)], linewidth=max(1.0, 3.2 - 0.4 * i), alpha=0.9)
        if not numeric:
            ax.set_xticks(positions)
            ax.set_xticklabels([str(x) for x in xs], rotation=30, ha="right")
    ax.set_ylim(-0.05, 1.05)
    ax.set_xlabel(parameter)
    ax.set_ylabel("success rate")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.18), ncol=2)
    fig.tight_layout()
    return png_of(fig)


def heat_map(x_name, y_name, x_values, y_values, grid, counts, title):
    """Success rate over two parameters; each cell annotated with rate and n."""
    fig, ax = plt.subplots(figsize=(1.6 + 1.1 * len(x_values), 1.4 + 0.7 * len(y_values)))
    image = ax.imshow(grid, origin="lower", cmap="RdYlGn", vmin=0.0, vmax=1.0, aspect="auto")
    ax.set_xticks(range(len(x_values)))
    ax.set_xticklabels(x_values, rotation=30, ha="right")
    ax.set_yticks(range(len(y_values)))
    ax.set_yticklabels(y_values)
    for yi in range(len(y_values)):
        for xi in range(len(x_values)):
            if counts[yi][xi]:
                ax.text(xi, yi, "%.2f\nn=%d" % (grid[yi][xi], counts[yi][xi]), ha="center", va="center", fontsize=7)
    ax.set_xlabel(x_name)
    ax.set_ylabel(y_name)
    ax.set_title(title, fontsize=10)
    fig.colorbar(image, ax=ax, label="rate")
    fig.tight_layout()
    return png_of(fig)
