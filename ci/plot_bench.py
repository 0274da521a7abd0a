#!/usr/bin/env python3
"""Plots `bricklayer bench --json` results as PNGs (docs/images by default).

usage: ci/plot_bench.py BENCH.json [BENCH.json ...] [--out DIR] [--prefix NAME]

Each input is one `bench --json` object, or {"sweeps": [object, ...]} (ci/device_bench.sh's
bench_large.json). Results of the same device and scene file are one series (so bench.json and
the finer voxel sizes of bench_large.json make one curve); every figure shows every series,
labelled by device (and scene, where there are several), beside the seed's published figures:
  PREFIX_time.png       build, eval and total ms (culled, median) against leaf bricks, log-log
  PREFIX_edits.png      mean edits per leaf brick (culled) against leaf bricks
  PREFIX_vs_seed.png    build and eval ms at the seed's four brick counts, ours beside the seed's
  PREFIX_eval_rate.png  edit evaluations per second of evaluate_bricks against leaf bricks
  PREFIX_memory.png     GPU memory of the culled build (allocated, holding data) against bricks

Needs matplotlib (Debian: apt-get install python3-matplotlib). It is not a CI dependency:
nothing in ci/test.sh runs this script.
"""
import argparse
import json
import math
import os
import sys

# The seed project's published figures: its blog (jambuttenshaw/SDF_D3D12; RTX 5090, its own
# "Drops" scene, 1024 edits, approximate culling), as collected in shared/SEED_FIGURES.md.
# Brick counts are approximate ("~4,100"). Times in ms.
SEED_DEVICE = "seed (RTX 5090, blog)"
SEED = [
    # bricks, build no cull, eval no cull, build cull, eval cull
    (4100, 0.79, 5.63, 0.67, 0.27),
    (19500, 0.87, 25.97, 0.63, 0.94),
    (80000, 1.95, 108.67, 0.94, 3.45),
    (363000, 5.05, 496.16, 1.49, 13.69),
]
# The seed's dissertation (RTX 3070): memory for ~470K bricks, 620 MB in all (pool 475, bricks
# 25, AABBs 21, index lists 44, BLAS 54), same source.
SEED_MEMORY = (470000, 620e6)


def fail(message):
    print("plot_bench.py: " + message, file=sys.stderr)
    sys.exit(2)


def load(paths):
    objects = []
    for path in paths:
        try:
            with open(path) as f:
                j = json.load(f)
        except (OSError, ValueError) as e:
            fail("%s: cannot read a bench --json object: %s" % (path, e))
        for o in (j.get("sweeps", []) if isinstance(j, dict) and "sweeps" in j else [j]):
            if not isinstance(o, dict) or "results" not in o:
                fail("%s: not a `bricklayer bench --json` object (no 'results')" % path)
            objects.append(o)
    series = {}
    for o in objects:
        key = (o.get("device", "?"), os.path.basename(o.get("scene", "?")))
        s = series.setdefault(key, {"device": key[0], "scene": key[1], "culled": []})
        s["culled"] += [r for r in o["results"] if r.get("culled")]
    runs = [s for s in series.values() if s["culled"]]
    if not runs:
        fail("no culled results to plot")
    scenes = {r["scene"] for r in runs}
    for r in runs:
        r["culled"].sort(key=lambda x: x["bricks"])
        r["label"] = r["device"] + (" / " + r["scene"] if len(scenes) > 1 else "")
    return runs


def nearest(culled, bricks):
    """Our result whose brick count is closest (in log scale) to `bricks`, if within 1.5x."""
    r = min(culled, key=lambda r: abs(math.log(r["bricks"] / bricks)))
    return r if abs(math.log(r["bricks"] / bricks)) < math.log(1.5) else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("inputs", nargs="+", help="bench --json files")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                  "..", "docs", "images"),
                    help="output folder (default: docs/images)")
    ap.add_argument("--prefix", default="bench", help="file name prefix (default: bench)")
    args = ap.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        fail("needs matplotlib, which %s cannot import: apt-get install python3-matplotlib "
             "(Debian; it is for /usr/bin/python3: run /usr/bin/python3 ci/plot_bench.py ...), "
             "or pip install matplotlib" % sys.executable)
    runs = load(args.inputs)
    os.makedirs(args.out, exist_ok=True)
    written = []

    def save(fig, name):
        path = os.path.join(args.out, "%s_%s.png" % (args.prefix, name))
        fig.tight_layout()
        fig.savefig(path, dpi=120)
        plt.close(fig)
        written.append(path)

    def against_bricks(fig, ax, name, ylabel, title, logy=True, legend=8):
        # The common frame of the plots against the leaf-brick count, then save.
        ax.set_xscale("log")
        if logy:
            ax.set_yscale("log")
        ax.set_xlabel("leaf bricks")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=legend)
        save(fig, name)

    seed_bricks = [s[0] for s in SEED]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]

    # Time against bricks, log-log: build, eval, total (culled, median; min as a thin line).
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for i, run in enumerate(runs):
        c = colours[i % len(colours)]
        b = [r["bricks"] for r in run["culled"]]
        for key, marker, style in (("build", "s", "--"), ("eval", "o", ":"), ("total", "D", "-")):
            ax.plot(b, [r[key + "_ms_median"] for r in run["culled"]], style, marker=marker,
                    color=c, label="%s: %s" % (run["label"], key))
    grey = "0.45"
    ax.plot(seed_bricks, [s[3] for s in SEED], "--", marker="s", color=grey, mfc="none",
            label=SEED_DEVICE + ": build")
    ax.plot(seed_bricks, [s[4] for s in SEED], ":", marker="o", color=grey, mfc="none",
            label=SEED_DEVICE + ": eval")
    ax.plot(seed_bricks, [s[3] + s[4] for s in SEED], "-", marker="D", color=grey, mfc="none",
            label=SEED_DEVICE + ": total")
    against_bricks(fig, ax, "time", "GPU time per build, ms (median)",
                   "Construction time, culled (build = every pass but evaluate_bricks)", legend=7)

    # Edits per brick against bricks.
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for i, run in enumerate(runs):
        ax.plot([r["bricks"] for r in run["culled"]],
                [r["edits_per_brick"] for r in run["culled"]], "-o",
                color=colours[i % len(colours)], label=run["label"])
    against_bricks(fig, ax, "edits", "edits per leaf brick (mean, culled)",
                   "Edits kept per brick by exact culling", logy=False)

    # Ours against the seed at its four brick counts: grouped bars (log y).
    fig, ax = plt.subplots(figsize=(9, 5))
    series = [(SEED_DEVICE, [(s[0], s[3], s[4]) for s in SEED])]
    for run in runs:
        rows = [nearest(run["culled"], s[0]) for s in SEED]
        if any(rows):
            series.append((run["label"], [(r["bricks"], r["build_ms_median"], r["eval_ms_median"])
                                          if r else (0, float("nan"), float("nan"))
                                          for r in rows]))
    width = 0.8 / (2 * len(series))
    for k, (label, rows) in enumerate(series):
        c = grey if k == 0 else colours[(k - 1) % len(colours)]
        for j, (what, idx, hatch) in enumerate((("build", 1, "//"), ("eval", 2, ""))):
            x = [g + (2 * k + j) * width - 0.4 + width / 2 for g in range(len(SEED))]
            bars = ax.bar(x, [row[idx] for row in rows], width, color=c, hatch=hatch,
                          edgecolor="black", linewidth=0.4, label="%s: %s" % (label, what))
            if j == 1 and k > 0:
                for bar, row in zip(bars, rows):
                    if not row[0]:
                        continue
                    ax.annotate("%s" % format(row[0], ","), (bar.get_x(), bar.get_height()),
                                textcoords="offset points", xytext=(0, 2), fontsize=6,
                                rotation=90, ha="center", va="bottom")
    ax.set_xticks(range(len(SEED)))
    ax.set_xticklabels(["~%s bricks" % format(s[0], ",") for s in SEED])
    ax.set_yscale("log")
    heights = [row[i] for _, rows in series for row in rows for i in (1, 2)
               if not math.isnan(row[i])]
    ax.set_ylim(min(heights) / 2, max(heights) * 10)  # room for the labels above the bars
    ax.set_ylabel("ms (median; culled)")
    ax.set_title("Ours beside the seed's published figures (numbers on bars: our brick counts)")
    ax.grid(True, axis="y", which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    save(fig, "vs_seed")

    # Evaluation throughput against bricks (ours only: the seed published none).
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for i, run in enumerate(runs):
        rows = [r for r in run["culled"] if "eval_rate_median" in r]
        if rows:
            ax.plot([r["bricks"] for r in rows], [r["eval_rate_median"]["g_per_s"] for r in rows],
                    "-o", color=colours[i % len(colours)], label=run["label"])
    against_bricks(fig, ax, "eval_rate", "edit evaluations per second, G/s (median)",
                   "evaluate_bricks throughput, culled")

    # Memory of the culled build against bricks, beside the seed's one published point.
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for i, run in enumerate(runs):
        c = colours[i % len(colours)]
        rows = [r for r in run["culled"] if "memory_total_bytes" in r]
        if not rows:
            continue
        ax.plot([r["bricks"] for r in rows], [r["memory_total_bytes"] / 1e6 for r in rows], "-o",
                color=c, label=run["label"] + ": allocated")
        used = [r for r in rows if r.get("memory_used_total_bytes") is not None]  # null on the CPU
        if used:
            ax.plot([r["bricks"] for r in used], [r["memory_used_total_bytes"] / 1e6 for r in used],
                    "--o", color=c, mfc="none", label=run["label"] + ": holding data")
    ax.plot([SEED_MEMORY[0]], [SEED_MEMORY[1] / 1e6], "s", color=grey,
            label="seed (RTX 3070, dissertation), incl. 54 MB BLAS")
    against_bricks(fig, ax, "memory", "GPU memory of the build, MB (no BLAS/TLAS)",
                   "Construction memory, culled", legend=7)

    for path in written:
        print(path)


if __name__ == "__main__":
    main()
