#!/usr/bin/python3
"""Plot the true force (and σ, when recorded) of one or more forcebench result folders.

usage: scripts/plot_runs.py OUT.png RUN_DIR... [--title TITLE] [--t0 S] [--t1 S]
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(run_dir):
    with open(os.path.join(run_dir, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    cols = {k: [float(r[k]) for r in rows] for k in rows[0]}
    return cols


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--title", default="")
    ap.add_argument("--t0", type=float, default=None)
    ap.add_argument("--t1", type=float, default=None)
    a = ap.parse_args()
    fig, (ax_f, ax_s) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True,
                                     gridspec_kw={"height_ratios": [3, 1]})
    for run in a.runs:
        c = read(run)
        label = os.path.basename(os.path.normpath(run))
        ax_f.plot(c["t_s"], c["f_true_N"], lw=1.0, label=label)
        if "sigma" in c:
            ax_s.plot(c["t_s"], c["sigma"], lw=1.0, label=label)
    c = read(a.runs[0])
    ax_f.plot(c["t_s"], c["f_d_N"], "k--", lw=0.8, label="f_d")
    ax_f.set_ylabel("true normal force [N]")
    ax_s.set_ylabel("σ")
    ax_s.set_xlabel("t [s]")
    if a.t0 is not None or a.t1 is not None:
        ax_f.set_xlim(a.t0, a.t1)
    ax_f.legend(fontsize=7)
    ax_f.grid(alpha=0.3)
    ax_s.grid(alpha=0.3)
    ax_f.set_title(a.title)
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)


if __name__ == "__main__":
    main()
