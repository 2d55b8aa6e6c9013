#!/usr/bin/env python3
"""Markdown tables for docs/bench/kernel.md from criterion's estimates.

Usage: python3 docs/bench/kernel_table.py [BENCH_STDOUT]
Reads target/criterion/{orient3d,stab}_<class>/<variant>/new/estimates.json (medians) and,
if given, the bench's stdout for the COUNTERS lines.
"""
import json
import os
import re
import sys

ROOT = os.environ.get("CARGO_TARGET_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "target"))
CRIT = os.path.join(ROOT, "criterion")
CLASSES = ["random", "near_degenerate", "degenerate"]
BATCH = {"orient3d": 1000, "stab": 100}
VARIANTS = {
    "orient3d": ["f64", "static_only", "filtered", "filtered_doubles", "point_set", "robust", "exact_rug", "exact_num"],
    "stab": ["f64", "filtered", "exact_rug", "exact_num"],
}


def median_ns(group, cls, var):
    p = os.path.join(CRIT, f"{group}_{cls}", var, "new", "estimates.json")
    if not os.path.exists(p):
        return None
    return json.load(open(p))["median"]["point_estimate"] / BATCH[group]


def fmt_t(ns):
    if ns is None:
        return "—"
    if ns < 1e3:
        return f"{ns:.1f} ns"
    if ns < 1e6:
        return f"{ns / 1e3:.2f} µs"
    return f"{ns / 1e6:.2f} ms"


def table(group):
    vs = VARIANTS[group]
    out = [f"| {group} input | " + " | ".join(vs) + " |", "|---" * (len(vs) + 1) + "|"]
    for cls in CLASSES:
        t = {v: median_ns(group, cls, v) for v in vs}
        base = t["f64"]
        cells = []
        for v in vs:
            if t[v] is None:
                cells.append("—")
            elif v == "f64":
                cells.append(fmt_t(t[v]))
            else:
                cells.append(f"{fmt_t(t[v])} ({t[v] / base:.1f}×)")
        out.append(f"| {cls} | " + " | ".join(cells) + " |")
    if group == "orient3d":
        out.append("")
        out.append("| orient3d input | filtered / robust | filtered_doubles / robust | point_set / robust |")
        out.append("|---|---|---|---|")
        for cls in CLASSES:
            r = median_ns(group, cls, "robust")
            cells = []
            for v in ["filtered", "filtered_doubles", "point_set"]:
                f = median_ns(group, cls, v)
                cells.append(f"{f / r:.2f}×" if f and r else "—")
            out.append(f"| {cls} | " + " | ".join(cells) + " |")
    return "\n".join(out)


print("Median time per call (criterion median of one batch / batch size); in parentheses the")
print("ratio to plain f64 on the same inputs.\n")
print(table("orient3d"))
print()
print(table("stab"))
if len(sys.argv) > 1:
    print("\n| predicate/input | filtered | exact | filtered % |\n|---|---|---|---|")
    for line in open(sys.argv[1]):
        m = re.match(r"COUNTERS (\S+): filtered (\d+) exact (\d+) \(([\d.]+)% filtered\)", line)
        if m:
            print(f"| {m[1]} | {m[2]} | {m[3]} | {m[4]}% |")
