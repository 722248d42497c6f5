#!/usr/bin/env python3
"""Evaluates scenarios/paper-exp/claims.json twice: on the committed baseline's values (the
paper-exp presets) and with the DAHI runs replaced by those in RESULTS (a folder of result
folders, e.g. the suite's DAHI runs with the tuned presets). HI and AHI are not tuned, so their
values come from the baseline unless RESULTS has them too. Prints one line per claim:
baseline verdict, tuned verdict, the claim. Usage: tape_claims.py RESULTS"""
import itertools
import json
import os
import re
import sys

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
claims = json.load(open(os.path.join(root, "scenarios/paper-exp/claims.json")))
base = json.load(open(os.path.join(root, "scenarios/baselines/paper-exp.baseline.json")))
ptrs = claims["metrics"]


def get(m, ptr):
    for k in ptr.strip("/").split("/"):
        m = m[k]
    return m


def value(run, ptr):
    """A metric of a run's metrics.json, or of a baseline entry; None where the run has none
    (the PI runs report no sigma)."""
    try:
        return get(run, ptr) if "force_true" in run else run["metrics"][ptr]
    except KeyError:
        return None


def values(runs):
    return {(n, r): value(runs[r], p) for n, p in ptrs.items() for r in runs}


baseline_runs = base["runs"]
tuned_runs = dict(baseline_runs)
results = sys.argv[1]
for d in sorted(os.listdir(results)):
    f = os.path.join(results, d, "metrics.json")
    if os.path.exists(f):
        tuned_runs[d] = json.load(open(f))


def evaluate(runs, relation):
    vals = values(runs)
    expr = re.sub(r"([a-z_]+)\[([^\]]+)\]", lambda m: repr(vals[(m.group(1), m.group(2))]),
                  relation)
    return eval(expr, {"abs": abs}, dict(claims.get("constants", {})))


held = {"baseline": 0, "tuned": 0}
for c in claims["claims"]:
    fe = c.get("foreach", {})
    keys = list(fe)
    for combo in itertools.product(*[fe[k] for k in keys]) if keys else [()]:
        sub = dict(zip(keys, combo))
        rel = c["relation"]
        text = c["text"]
        for k, v in sub.items():
            rel = rel.replace("${" + k + "}", v)
            text = text.replace("${" + k + "}", v)
        a, b = evaluate(baseline_runs, rel), evaluate(tuned_runs, rel)
        held["baseline"] += a
        held["tuned"] += b
        mark = "" if a == b else "  <- changed"
        print("%-6s %-6s %s%s" % ("holds" if a else "fails", "holds" if b else "fails", text, mark))
print("claims holding: %d with the paper-exp presets, %d with the tuned DAHI runs" %
      (held["baseline"], held["tuned"]))
