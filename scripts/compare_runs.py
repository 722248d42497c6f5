#!/usr/bin/env python3
"""Compare two sets of forcebench runs as a Markdown table (true-force headline metrics).

usage: scripts/compare_runs.py RESULTS_DIR PREFIX_A PREFIX_B
  Pairs run folders RESULTS_DIR/<PREFIX_A><rest> with RESULTS_DIR/<PREFIX_B><rest>, e.g.
  scripts/compare_runs.py results sim-arm- sim-slider-
"""
import json
import os
import sys


def metrics(path):
    with open(os.path.join(path, "metrics.json")) as f:
        return json.load(f)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    root, a, b = sys.argv[1:]
    rows = []
    for name in sorted(os.listdir(root)):
        if not name.startswith(a):
            continue
        rest = name[len(a):]
        other = os.path.join(root, b + rest)
        if not os.path.exists(os.path.join(other, "metrics.json")):
            continue
        ma, mb = metrics(os.path.join(root, name)), metrics(other)
        ta, tb = ma["force_true"], mb["force_true"]
        ea, eb = ta["tracking"]["rmse_N"], tb["tracking"]["rmse_N"]
        rows.append("| %s | %.2f / %.2f | %.4f / %.4f (%+.1f %%) | %.3f / %.3f |" % (
            rest, ta["contact"]["overshoot_pct"], tb["contact"]["overshoot_pct"], ea, eb,
            100.0 * (ea / eb - 1.0), ta["tracking"]["max_abs_err_N"],
            tb["tracking"]["max_abs_err_N"]))
    a_name, b_name = a.strip("-"), b.strip("-")
    print("| run | overshoot %% %s / %s | RMSE N %s / %s | max error N %s / %s |" %
          ((a_name, b_name) * 3))
    print("|---|---|---|---|")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
