#!/usr/bin/python3
"""report/plots.py: every vbrl figure, drawn with matplotlib (Agg backend, no display) from a
CSV file that a C++ tool wrote. One function per figure:

  series          curves over several seeds: mean line and min-max band per series, one axes
                  box per panel (deploy/reproduce.sh's exp1 and exp2 figures)
  learning-curve  a store's moving success rate and curriculum stage (build/bin/learning_curve)
  paths           top-down episodes of a sim_agent trace, the paper's Fig. 5 (build/bin/draw_paths)

Run as `/usr/bin/python3 plots.py FIGURE --csv IN --out OUT.png [options]`; `--help` after a figure
lists its options. The PNG is exactly --width x --height pixels (100 dots per inch). Exit 1 with
the reason on stderr for a missing file, a missing column or a value that is not a number; the
PNG is then not written.

Installed to <prefix>/share/vbrl/plots.py (cmake/vbrl_install.cmake) and copied to
build/share/vbrl/ by the build, where the C++ tools look for it beside their bin/ folder.
"""
import argparse
import csv
import math
import sys

try:
    import matplotlib
except ImportError:
    sys.exit("plots.py: no matplotlib for this python3; install Debian's python3-matplotlib (deploy/setup.sh does)")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend is chosen first)
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch, Polygon, Rectangle  # noqa: E402

DPI = 100  # dots per inch: a figure of W x H inches is 100 W x 100 H pixels
# Okabe-Ito, safe for colour-blind readers: blue, vermillion, bluish green, orange, reddish
# purple, sky blue, yellow.
PALETTE = ["#0072B2", "#D55E00", "#009E73", "#E69F00", "#CC79A7", "#56B4E9", "#F0E442"]


class InputError(Exception):
    """A CSV file that cannot be read, lacks a column or holds a value that is not a number."""


def read_rows(path, required):
    """The rows of the CSV file at path as dicts; every name in required must be a column."""
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            if reader.fieldnames is None:
                raise InputError(f"{path}: empty file")
            missing = [c for c in required if c not in reader.fieldnames]
            if missing:
                raise InputError(f"{path}:1: no column {', '.join(missing)} in header "
                                 f"'{','.join(reader.fieldnames)}' (need {', '.join(required)})")
            rows = [r for r in reader if any(v for v in r.values() if v)]
    except OSError as e:
        raise InputError(f"cannot read CSV file {path}: {e.strerror}") from e
    if not rows:
        raise InputError(f"{path}: no data rows after the header")
    return rows


def number(row, column, path, line):
    """The finite number in row[column]; line is the row's line in the file, for the message."""
    try:
        value = float(row[column])
    except (TypeError, ValueError):
        raise InputError(f"{path}:{line}: {column} '{row[column]}' is not a number") from None
    if not math.isfinite(value):
        raise InputError(f"{path}:{line}: {column} is not finite")
    return value


def new_figure(width_px, height_px):
    return plt.figure(figsize=(width_px / DPI, height_px / DPI), dpi=DPI, layout="constrained")


def with_legend_row(figure, legend_px):
    """The figure split into a subfigure for the axes and one legend_px high below it for a
    legend shared by all the axes."""
    height_px = figure.get_figheight() * DPI
    return figure.subfigures(2, 1, height_ratios=[height_px - legend_px, legend_px])


def save(figure, path):
    try:
        figure.savefig(path, dpi=DPI, format="png")
    except OSError as e:
        raise InputError(f"cannot write PNG {path}: {e.strerror}") from e
    finally:
        plt.close(figure)


# ---- series ------------------------------------------------------------------------------------

def interpolate(curve, x):
    """curve: [(x, y)] sorted by x; y at x, linear between points, constant beyond the ends."""
    if x <= curve[0][0]:
        return curve[0][1]
    if x >= curve[-1][0]:
        return curve[-1][1]
    for (xa, ya), (xb, yb) in zip(curve, curve[1:]):
        if xa <= x <= xb:
            return yb if xb == xa else ya + (yb - ya) * (x - xa) / (xb - xa)
    return curve[-1][1]


def aggregate(by_seed):
    """Mean and min-max over the seeds' curves, on the union of their x values within the
    range all the seeds cover (seeds need not share x values, e.g. wall time)."""
    low_x = max(c[0][0] for c in by_seed.values())
    high_x = min(c[-1][0] for c in by_seed.values())
    grid = sorted({x for c in by_seed.values() for x, _ in c if low_x <= x <= high_x})
    xs, mean, low, high = [], [], [], []
    for x in grid:
        ys = [interpolate(c, x) for c in by_seed.values()]
        xs.append(x)
        mean.append(sum(ys) / len(ys))
        low.append(min(ys))
        high.append(max(ys))
    return xs, mean, low, high


def read_series(path):
    """{panel: {series: {seed: [(x, y)] sorted by x}}} and the panels and series in order of
    first appearance; panel is "" when the file has no panel column."""
    rows = read_rows(path, ["x", "series", "seed", "y"])
    curves, panels, series = {}, [], []
    for line, r in enumerate(rows, start=2):
        x, y = number(r, "x", path, line), number(r, "y", path, line)
        panel = r.get("panel") or ""
        if panel not in panels:
            panels.append(panel)
        if r["series"] not in series:
            series.append(r["series"])
        curves.setdefault(panel, {}).setdefault(r["series"], {}).setdefault(r["seed"], []).append((x, y))
    for by_series in curves.values():
        for by_seed in by_series.values():
            for curve in by_seed.values():
                curve.sort(key=lambda p: p[0])
    return curves, panels, series


def plot_series(a):
    """Curves measured over several seeds. x: a.xlabel (e.g. learning episodes, or training wall
    time in s); y: a.ylabel (e.g. greedy success, a ratio 0..1, or accumulated goals). Per series
    (one colour each, named in the legend with its seed count): the mean over the seeds as a
    line (with markers when it has at most 40 points) and the min-max over the seeds as a
    shaded band. One axes box per panel value (titled a.panel_prefix + value, e.g. "d = 0.3",
    laid out a.columns per row), all on the same axis limits; a.hline values are dashed grey
    reference lines (e.g. 50% and 80% success)."""
    curves, panels, series = read_series(a.csv)
    figure = new_figure(a.width, a.height)
    plots, legend_row = with_legend_row(figure, 30 + 22 * math.ceil(len(series) / 4))
    columns = min(a.columns, len(panels))
    rows = math.ceil(len(panels) / columns)
    axes = plots.subplots(rows, columns, squeeze=False, sharex=True, sharey=True)
    seeds = {}
    for k, panel in enumerate(panels):
        ax = axes[k // columns][k % columns]
        for i, name in enumerate(series):
            by_seed = curves[panel].get(name)
            if not by_seed:
                continue
            seeds[name] = max(seeds.get(name, 0), len(by_seed))
            xs, mean, low, high = aggregate(by_seed)
            colour = PALETTE[i % len(PALETTE)]
            ax.fill_between(xs, low, high, color=colour, alpha=0.25, linewidth=0)
            ax.plot(xs, mean, color=colour, linewidth=2, marker="o" if len(xs) <= 40 else None, markersize=4)
        for y in a.hline:
            ax.axhline(y, color="0.45", linestyle="--", linewidth=1)
        if panel:
            ax.set_title(a.panel_prefix + panel)
        ax.grid(True, color="0.9")
        ax.set_xlabel(a.xlabel)
        ax.set_ylabel(a.ylabel)
        ax.label_outer()
    for k in range(len(panels), rows * columns):
        axes[k // columns][k % columns].set_visible(False)
    x_low = min([0.0] + [x for p in curves.values() for s in p.values() for c in s.values() for x, _ in c])
    y_low = min([0.0] + [y for p in curves.values() for s in p.values() for c in s.values() for _, y in c])
    axes[0][0].set_xlim(left=a.xmin if a.xmin is not None else x_low, right=a.xmax)
    axes[0][0].set_ylim(bottom=a.ymin if a.ymin is not None else y_low, top=a.ymax)
    handles = [(Patch(facecolor=PALETTE[i % len(PALETTE)], alpha=0.25),
                Line2D([], [], color=PALETTE[i % len(PALETTE)], linewidth=2)) for i, _ in enumerate(series)]
    labels = [f"{name} ({seeds.get(name, 0)} seed{'' if seeds.get(name, 0) == 1 else 's'})" for name in series]
    legend_row.legend(handles, labels, loc="center", ncols=min(len(series), 4),
                      title="line: mean over seeds; band: min-max over seeds", frameon=False)
    if a.title:
        figure.suptitle(a.title)
    save(figure, a.out)


# ---- learning-curve ----------------------------------------------------------------------------

def plot_learning_curve(a):
    """A store's learning curve, from curve.csv (server/store_export.h: episode, stage,
    success_rate, goal, ...). x: learning episode (arrival order at the server, over all
    agents, from 1). Left axis (blue line): the success rate over the last a.window learning
    episodes, a ratio 0..1. Right axis (orange step line): the curriculum stage after each
    episode (the highest mission stage so far). The subtitle counts learning episodes, goals and
    a.eval_episodes, the store's evaluation episodes (not plotted)."""
    rows = read_rows(a.csv, ["episode", "stage", "success_rate", "goal"])
    episode = [number(r, "episode", a.csv, n) for n, r in enumerate(rows, start=2)]
    rate = [number(r, "success_rate", a.csv, n) for n, r in enumerate(rows, start=2)]
    stage = [number(r, "stage", a.csv, n) for n, r in enumerate(rows, start=2)]
    goals = sum(int(number(r, "goal", a.csv, n)) for n, r in enumerate(rows, start=2))

    figure = new_figure(a.width, a.height)
    ax = figure.subplots()
    ax.plot(episode, rate, color=PALETTE[0], linewidth=2,
            label=f"success rate, last {a.window} learning episodes (left axis)")
    ax.set_xlim(0, episode[-1])
    ax.set_ylim(0, 1.02)  # a rate of 1 stays in view above the top tick
    ax.set_xlabel("learning episode")
    ax.set_ylabel("success rate (goals / episodes)")
    ax.grid(True, color="0.9")
    right = ax.twinx()
    right.step([0] + episode, [stage[0]] + stage, where="pre", color=PALETTE[3], linewidth=2,
               label="curriculum stage (right axis)")
    right.set_ylim(min(0, min(stage)) - 0.1, max(min(0, min(stage)) + 1, max(stage)) + 0.1)
    right.yaxis.get_major_locator().set_params(integer=True)
    right.set_ylabel("curriculum stage")
    lines = ax.get_lines() + right.get_lines()
    ax.legend(lines, [line.get_label() for line in lines], loc="upper center", bbox_to_anchor=(0.5, -0.1),
              ncols=2, frameon=False)
    figure.suptitle(f"{a.title}\n{len(rows)} learning episodes, {goals} goals; "
                    f"{a.eval_episodes} evaluation episodes in the store")
    save(figure, a.out)


# ---- paths -------------------------------------------------------------------------------------

PATH_COLOURS = {"seen": "#0b2a6e", "lost": "#ff8c00", "ball": "#dc2828", "outline": "0.6",
                "start": "#00a03c", "end": "#a0008c"}


def robot_corners(x, y, heading_deg, length, width):
    """The robot body's corners: a length x width rectangle centred on (x, y), long side along
    the heading (degrees, 0 = +x, counter-clockwise), field units."""
    h = math.radians(heading_deg)
    fx, fy, nx, ny = math.cos(h), math.sin(h), -math.sin(h), math.cos(h)
    return [(x + a * length / 2 * fx + b * width / 2 * nx, y + a * length / 2 * fy + b * width / 2 * ny)
            for a, b in ((1, 1), (1, -1), (-1, -1), (-1, 1))]


def draw_robot(ax, row, a, colour, width):
    """The robot's outline at a trace row, with a tick from its centre to its front edge so the
    heading can be read."""
    x, y, h = row["robot_x"], row["robot_y"], row["robot_heading_deg"]
    ax.add_patch(Polygon(robot_corners(x, y, h, a.robot_length, a.robot_width), closed=True, fill=False,
                         edgecolor=colour, linewidth=width))
    r = math.radians(h)
    ax.plot([x, x + a.robot_length / 2 * math.cos(r)], [y, y + a.robot_length / 2 * math.sin(r)],
            color=colour, linewidth=width)


def draw_field(ax, a):
    """The field [0, side] x [0, side] in field units, goal mouth between the posts on the line
    y = goal_line, drawn 8 units deep behind it."""
    ax.add_patch(Rectangle((0, 0), a.field_side, a.field_side, facecolor="#cdebcd", edgecolor="0.55", linewidth=1))
    ax.add_patch(Rectangle((a.goal_left, a.goal_line), a.goal_right - a.goal_left, 8, facecolor="#bed7f5",
                           edgecolor="#1450c8", linewidth=2, clip_on=False))
    ax.plot([a.goal_left, a.goal_right], [a.goal_line] * 2, "o", color="#1450c8", markersize=5)


def draw_episode(ax, rows, a):
    """One episode's paths: the robot centre (dark blue while the ball is in view, orange while
    it is lost), its outline every a.outline_every primitives, the ball centre in red; start
    outlines green, end purple, the ball's last position filled."""
    for row in rows[::a.outline_every]:
        draw_robot(ax, row, a, PATH_COLOURS["outline"], 0.8)
    for previous, row in zip(rows, rows[1:]):
        ax.plot([previous["robot_x"], row["robot_x"]], [previous["robot_y"], row["robot_y"]], linewidth=2,
                color=PATH_COLOURS["lost" if row["ball_lost"] else "seen"], solid_capstyle="round")
    ax.plot([r["ball_x"] for r in rows], [r["ball_y"] for r in rows], color=PATH_COLOURS["ball"], linewidth=2)
    draw_robot(ax, rows[0], a, PATH_COLOURS["start"], 2)
    draw_robot(ax, rows[-1], a, PATH_COLOURS["end"], 2)
    ball = a.ball_radius
    ax.add_patch(plt.Circle((rows[0]["ball_x"], rows[0]["ball_y"]), ball, fill=False,
                            edgecolor=PATH_COLOURS["start"], linewidth=2))
    ax.add_patch(plt.Circle((rows[-1]["ball_x"], rows[-1]["ball_y"]), ball, facecolor=PATH_COLOURS["ball"],
                            edgecolor=PATH_COLOURS["end"], linewidth=1))


def read_paths(path):
    """{episode id: [row dicts with numbers]} in the file's order, and each episode's caption
    columns (outcome, first_state, seconds)."""
    numeric = ["primitive", "robot_x", "robot_y", "robot_heading_deg", "ball_x", "ball_y", "ball_lost"]
    rows = read_rows(path, ["episode", "outcome", "first_state", "seconds"] + numeric)
    episodes, captions = {}, {}
    for line, r in enumerate(rows, start=2):
        values = {c: number(r, c, path, line) for c in numeric}
        episodes.setdefault(r["episode"], []).append(values)
        captions[r["episode"]] = (r["outcome"], r["first_state"], number(r, "seconds", path, line))
    return episodes, captions


def plot_paths(a):
    """Episodes seen from above, one panel each side by side (the paper's Fig. 5): field, goal,
    robot and ball paths in field units (x across the field, y towards the goal, goal at the
    top), from the CSV draw_paths writes (one row per primitive of each drawn episode). Each
    panel's title: the episode id, its simulated length (s and primitives), its outcome and the
    state its first frame saw."""
    episodes, captions = read_paths(a.csv)
    panel_px = 560
    figure = new_figure(panel_px * len(episodes), panel_px + 130 + (40 if a.title else 0))
    panels, legend_row = with_legend_row(figure, 70)
    axes = panels.subplots(1, len(episodes), squeeze=False)[0]
    for ax, (episode, rows) in zip(axes, episodes.items()):
        draw_field(ax, a)
        draw_episode(ax, rows, a)
        outcome, first_state, seconds = captions[episode]
        ax.set_title(f"episode {episode}: {seconds:.1f} s ({len(rows)} primitives), {outcome}\n"
                     f"first frame: {first_state}", fontsize=10)
        ax.set_xlim(-5, a.field_side + 5)
        ax.set_ylim(-5, a.field_side + 13)
        ax.set_aspect("equal")
        ax.set_xlabel("x, field units")
        ax.set_ylabel("y, field units (goal at the top)")
        ax.label_outer()
    legend = [Line2D([], [], color=PATH_COLOURS["seen"], linewidth=2, label="robot path, ball in view"),
              Line2D([], [], color=PATH_COLOURS["lost"], linewidth=2, label="robot path, ball lost"),
              Line2D([], [], color=PATH_COLOURS["ball"], linewidth=2, label="ball path"),
              Line2D([], [], color=PATH_COLOURS["outline"], label=f"robot every {a.outline_every / 30:.2g} s"),
              Line2D([], [], color=PATH_COLOURS["start"], linewidth=2, label="start"),
              Line2D([], [], color=PATH_COLOURS["end"], linewidth=2, label="end")]
    legend_row.legend(handles=legend, loc="center", ncols=3, frameon=False)
    if a.title:
        figure.suptitle(a.title)
    save(figure, a.out)


# ---- command line ------------------------------------------------------------------------------

def numbers(text):
    """"0.5,0.8" -> [0.5, 0.8]."""
    try:
        return [float(v) for v in text.split(",") if v]
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a comma-separated list of numbers") from None


def pixels(text):
    value = int(text)
    if not 200 <= value <= 4000:
        raise argparse.ArgumentTypeError(f"{value} pixels is outside 200..4000")
    return value


def parser():
    top = argparse.ArgumentParser(description="Draw a vbrl figure from a CSV file into a PNG.")
    figures = top.add_subparsers(dest="figure", required=True)

    s = figures.add_parser("series", help=plot_series.__doc__.split(".")[0])
    s.set_defaults(draw=plot_series)
    s.add_argument("--title", default="")
    s.add_argument("--xlabel", default="x")
    s.add_argument("--ylabel", default="y")
    s.add_argument("--panel-prefix", default="", help="text before each panel value, e.g. 'd = '")
    for limit in ("xmin", "xmax", "ymin", "ymax"):
        s.add_argument(f"--{limit}", type=float, help="axis limit (default: from the data and 0)")
    s.add_argument("--hline", type=numbers, default=[], help="comma-separated y values drawn dashed")
    s.add_argument("--columns", type=int, default=2, choices=range(1, 9), metavar="1..8", help="panels per row")
    s.add_argument("--width", type=pixels, default=1000)
    s.add_argument("--height", type=pixels, default=600)

    c = figures.add_parser("learning-curve", help=plot_learning_curve.__doc__.split(".")[0])
    c.set_defaults(draw=plot_learning_curve)
    c.add_argument("--title", default="learning curve")
    c.add_argument("--window", type=int, required=True, help="learning episodes in the moving success rate")
    c.add_argument("--eval-episodes", type=int, required=True, help="evaluation episodes in the store")
    c.add_argument("--width", type=pixels, default=1000)
    c.add_argument("--height", type=pixels, default=600)

    p = figures.add_parser("paths", help=plot_paths.__doc__.split(".")[0])
    p.set_defaults(draw=plot_paths)
    p.add_argument("--title", default="")
    p.add_argument("--outline-every", type=int, default=15, help="primitives between robot outlines (30 a second)")
    for name in ("field-side", "goal-left", "goal-right", "goal-line", "robot-length", "robot-width", "ball-radius"):
        p.add_argument(f"--{name}", type=float, required=True, help="field units (common/field.h)")

    for figure in (s, c, p):
        figure.add_argument("--csv", required=True, help="input CSV file")
        figure.add_argument("--out", required=True, help="PNG file to write")
    return top


def main():
    arguments = parser().parse_args()
    try:
        arguments.draw(arguments)
    except InputError as e:
        print(f"plots.py {arguments.figure}: {e}", file=sys.stderr)
        return 1
    print(arguments.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
