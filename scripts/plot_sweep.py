#!/usr/bin/python3
"""Figures of a forcebench sweep folder (OUT/<sweep>/summary.json), with Debian's matplotlib.

    scripts/plot_sweep.py SWEEP_DIR OUT.png [--metric NAME] [--eq42] [--mark BASE_GLOB:X,Y]...
                          [--pareto]

The kind follows the sweep: random samples give box plots of every metric per base run (with
the share of unstable runs); one axis gives curves of the metric per base run; two or more
axes give heat maps of the metric over the first two axes, one panel per base run and value
of the further axes. Unstable or failed tasks are crossed out; stable points whose "verdict"
metric is "oscillating" are ringed. --eq42 draws the paper's
bound sigma = b_d T/(m_d + b_d T) and the discrete-time bound sigma = b_d T/m_d on sigma x b_d
maps (m_d from the scenario); --mark puts a star at (X, Y) on the panels of matching base runs;
--pareto circles the points on each base run's Pareto front of the sweep's objectives.
"""
import argparse
import fnmatch
import json
import math
import os
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def load(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(folder, "sweep.json")) as f:
        sweep = json.load(f)["sweep"]
    return s, sweep


def is_log(values):
    v = sorted(set(values))
    if len(v) < 3 or v[0] <= 0:
        return False
    r = [v[i + 1] / v[i] for i in range(len(v) - 1)]
    return max(r) / min(r) < 1.01 and r[0] > 1.5


def edges(values, log):
    v = sorted(set(values))
    if len(v) == 1:
        return [v[0] * 0.9, v[0] * 1.1] if log else [v[0] - 0.5, v[0] + 0.5]
    f = (lambda x: math.log(x)) if log else (lambda x: x)
    g = (lambda x: math.exp(x)) if log else (lambda x: x)
    t = [f(x) for x in v]
    mids = [(t[i] + t[i + 1]) / 2 for i in range(len(t) - 1)]
    return [g(2 * t[0] - mids[0])] + [g(m) for m in mids] + [g(2 * t[-1] - mids[-1])]


def pareto(rows, objectives):
    pts = []
    for r in rows:
        v = [r["metrics"].get(o["metric"]) for o in objectives]
        if r["outcome"] != "completed" or any(x is None for x in v):
            continue
        pts.append(([x if o["goal"] == "min" else -x for x, o in zip(v, objectives)], r))
    front = []
    for v, r in pts:
        if not any(all(a <= b for a, b in zip(w, v)) and any(a < b for a, b in zip(w, v))
                   for w, _ in pts):
            front.append(r)
    return front


def bad(r):
    return r["outcome"] != "completed" or r["stable"] is False


def heatmaps(s, sweep, metric, args, out):
    axes = [a["name"] for a in s["axes"]]
    ax_x, ax_y, rest = axes[0], axes[1], axes[2:]
    # sigma maps read best with sigma along x
    if "sigma" in axes and ax_x != "sigma":
        ax_x, ax_y = "sigma", [a for a in axes if a != "sigma"][-1]
        rest = [a for a in axes if a not in (ax_x, ax_y)]
    panels = OrderedDict()
    for r in s["tasks"]:
        key = (r["base"],) + tuple(r["axes"][a] for a in rest)
        panels.setdefault(key, []).append(r)
    n = len(panels)
    cols = min(n, 3 if n % 3 == 0 else 2)
    rows_n = math.ceil(n / cols)
    fig, grid = plt.subplots(rows_n, cols, figsize=(5.2 * cols, 4.2 * rows_n), squeeze=False,
                             constrained_layout=True)
    vals = [r["metrics"][metric] for r in s["tasks"] if r["metrics"].get(metric) is not None
            and r["outcome"] == "completed"]
    pos = [v for v in vals if v > 0]
    norm = mcolors.LogNorm(min(pos), max(pos)) if pos and max(pos) / min(pos) > 20 else None
    mesh = None
    for i, (key, rows) in enumerate(panels.items()):
        ax = grid[i // cols][i % cols]
        xs = sorted(set(r["axes"][ax_x] for r in rows))
        ys = sorted(set(r["axes"][ax_y] for r in rows))
        lx, ly = is_log(xs), is_log(ys)
        z = [[float("nan")] * len(xs) for _ in ys]
        for r in rows:
            v = r["metrics"].get(metric)
            if v is not None and r["outcome"] == "completed":
                z[ys.index(r["axes"][ax_y])][xs.index(r["axes"][ax_x])] = v
        mesh = ax.pcolormesh(edges(xs, lx), edges(ys, ly), z, cmap="viridis", norm=norm,
                             shading="flat")
        bx = [r["axes"][ax_x] for r in rows if bad(r)]
        by = [r["axes"][ax_y] for r in rows if bad(r)]
        ax.scatter(bx, by, marker="x", color="red", s=28, label="unstable / failed")
        # a stable point whose stability verdict (a "verdict" metric) is a sustained oscillation
        osc = [r for r in rows if not bad(r) and r["metrics"].get("verdict") == "oscillating"]
        if osc:
            ax.scatter([r["axes"][ax_x] for r in osc], [r["axes"][ax_y] for r in osc],
                       marker="o", facecolors="none", edgecolors="white", s=30,
                       label="oscillating (not growing)")
        if lx:
            ax.set_xscale("log")
        if ly:
            ax.set_yscale("log")
        if args.eq42 and ax_x == "sigma":
            period = dict(zip(rest, key[1:])).get("T", rows[0].get("T", 0.004))
            m_d = 1.0
            yy = [ys[0] + (ys[-1] - ys[0]) * k / 100 for k in range(101)]
            ax.plot([b * period / (m_d + b * period) for b in yy], yy, "w--", lw=2,
                    label="eq. 42: b_d T/(m_d + b_d T)")
            ax.plot([min(b * period / m_d, 2) for b in yy], yy, color="orange", lw=2,
                    label="discrete loop: b_d T/m_d")
            ax.set_xlim(edges(xs, lx)[0], edges(xs, lx)[-1])
        for spec in args.mark:
            pat, xy = spec.split(":")
            if fnmatch.fnmatch(key[0], pat):
                x, y = (float(t) for t in xy.split(","))
                ax.scatter([x], [y], marker="*", s=220, color="white", edgecolor="black",
                           zorder=5, label="preset")
        if args.pareto and s["objectives"]:
            front = pareto(rows, s["objectives"])
            ax.scatter([r["axes"][ax_x] for r in front], [r["axes"][ax_y] for r in front],
                       facecolors="none", edgecolors="magenta", s=90, lw=1.8, zorder=4,
                       label="Pareto front (%s)" % ", ".join(o["metric"] for o in s["objectives"]))
        title = key[0] + "".join(", %s = %g" % (a, v) for a, v in zip(rest, key[1:]))
        ax.set_title(title, fontsize=9)
        ax.set_xlabel(ax_x)
        ax.set_ylabel(ax_y)
        if i == 0:
            ax.legend(fontsize=7, loc="lower left", framealpha=0.8)
    for j in range(n, rows_n * cols):
        grid[j // cols][j % cols].axis("off")
    fig.colorbar(mesh, ax=grid.ravel().tolist(), label=metric, shrink=0.8)
    fig.suptitle("%s: %s" % (s["sweep"], metric))
    fig.savefig(out, dpi=90)


def curves(s, sweep, metric, args, out):
    ax_x = s["axes"][0]["name"]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    bases = OrderedDict()
    for r in s["tasks"]:
        bases.setdefault(r["base"], []).append(r)
    for b, rows in bases.items():
        rows = sorted(rows, key=lambda r: r["axes"][ax_x])
        ok = [r for r in rows if r["metrics"].get(metric) is not None]
        ax.plot([r["axes"][ax_x] for r in ok], [r["metrics"][metric] for r in ok], "o-", label=b)
    if is_log([r["axes"][ax_x] for r in s["tasks"]]):
        ax.set_xscale("log")
    ax.set_xlabel(ax_x)
    ax.set_ylabel(metric)
    ax.set_title(s["sweep"])
    ax.legend(fontsize=8)
    fig.savefig(out, dpi=90)


def boxes(s, sweep, args, out):
    metrics = [m["name"] for m in s["metrics"]][:2]
    bases = OrderedDict()
    for r in s["tasks"]:
        bases.setdefault(r["base"], []).append(r)
    fig, axs = plt.subplots(1, len(metrics), figsize=(6 * len(metrics), 5), squeeze=False)
    labels = [b.split("-", 3)[-1] for b in bases]
    for ax, m in zip(axs[0], metrics):
        data = [[r["metrics"][m] for r in rows if r["metrics"].get(m) is not None and not bad(r)]
                for rows in bases.values()]
        ax.boxplot(data, labels=labels, whis=(5, 95), showfliers=True)
        ax.set_ylabel(m + " (stable runs; whiskers 5-95 %)")
        if all(v > 0 for d in data for v in d) and max(max(d) for d in data) > 50 * min(
                min(d) for d in data):
            ax.set_yscale("log")
        for k, rows in enumerate(bases.values()):
            share = 100.0 * sum(1 for r in rows if bad(r)) / len(rows)
            ax.annotate("%.1f %% unstable" % share, (k + 1, 1.0), xycoords=("data", "axes fraction"),
                        xytext=(0, 4), textcoords="offset points", ha="center", fontsize=8)
        ax.tick_params(axis="x", labelsize=8)
    fig.suptitle("%s: %d samples per controller" % (s["sweep"], len(next(iter(bases.values())))))
    fig.tight_layout()
    fig.savefig(out, dpi=90)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("sweep_dir")
    p.add_argument("out")
    p.add_argument("--metric", help="metric to map (default: the first)")
    p.add_argument("--eq42", action="store_true")
    p.add_argument("--pareto", action="store_true")
    p.add_argument("--mark", action="append", default=[], metavar="BASE_GLOB:X,Y")
    args = p.parse_args()
    s, sweep = load(args.sweep_dir)
    metric = args.metric or s["metrics"][0]["name"]
    if sweep.get("combine") == "random":
        boxes(s, sweep, args, args.out)
    elif len(s["axes"]) == 1:
        curves(s, sweep, metric, args, args.out)
    else:
        heatmaps(s, sweep, metric, args, args.out)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
