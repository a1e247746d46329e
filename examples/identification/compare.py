#!/usr/bin/python3
"""Recovered against true Rayleigh coefficients of the synthetic example.

Usage: /usr/bin/python3 compare.py RESULTS_DIR [TRUTH_CSV]
Prints a Markdown table per point and passage (true, recovered, error) and the per-point means.
"""
import csv
import os
import sys


def rows(path):
    with open(path) as f:
        return [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]


def main():
    results = sys.argv[1]
    truth_path = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "truth.csv")
    truth = {(r["wire"], r["point"], r["passage"]): r for r in rows(truth_path)}
    found = {(r["wire"], r["point"], r["passage"]): r for r in rows(os.path.join(results, "rayleigh.csv"))}
    print("| wire | point | passage | α true | α found ± 95 % | error | β true | β found ± 95 % | error | modes |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    means = {}
    for key, t in truth.items():
        r = found.get(key)
        a, b = float(t["alpha_per_s"]), float(t["beta_s"])
        m = means.setdefault(key[:2], [[], [], [], []])
        m[0].append(a)
        m[2].append(b)
        if r is None:
            print(f"| {key[0]} | {key[1]} | {key[2]} | {a:.4f} | (no fit) | | {b:.3e} | (no fit) | | |")
            continue
        fa, fb = float(r["alpha_per_s"]), float(r["beta_s"])
        m[1].append(fa)
        m[3].append(fb)
        ca = f" ± {float(r['alpha_ci95_per_s']):.4f}" if r["alpha_ci95_per_s"] else ""
        cb = f" ± {float(r['beta_ci95_s']):.2e}" if r["beta_ci95_s"] else ""
        print(f"| {key[0]} | {key[1]} | {key[2]} | {a:.4f} | {fa:.4f}{ca} | {100 * (fa / a - 1):+.1f} % | "
              f"{b:.3e} | {fb:.3e}{cb} | {100 * (fb / b - 1):+.1f} % | {r['modes']} |")
    print()
    print("| wire | point | mean α true | mean α found | error | mean β true | mean β found | error |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for (wire, point), (ta, fa, tb, fb) in means.items():
        if not fa:
            continue
        mta, mfa, mtb, mfb = (sum(v) / len(v) for v in (ta, fa, tb, fb))
        print(f"| {wire} | {point} | {mta:.4f} | {mfa:.4f} | {100 * (mfa / mta - 1):+.1f} % | {mtb:.3e} | "
              f"{mfb:.3e} | {100 * (mfb / mtb - 1):+.1f} % |")


if __name__ == "__main__":
    main()
