#!/usr/bin/env python3
"""Paired tests per family between two methods of one `sfgm evaluate` trials.csv.

Usage: scripts/paired-family-tests.py TRIALS.csv METHOD_A METHOD_B

For each family (the scenario name before its last '_'), the trials of A and B pair one to one
(same scenario, same trial). Success: exact two-sided McNemar test on the discordant pairs.
spl: paired Student-t test of the per-trial difference A - B. Holm-Bonferroni over all
(family x measure) tests at family-wise alpha 0.05. Prints a Markdown table.
"""
import csv
import math
import sys
from collections import defaultdict


def betacf(a, b, x):
    """Continued fraction of the regularised incomplete beta function (Lentz)."""
    tiny = 1e-300
    c, d = 1.0, 1.0 - (a + b) * x / (a + 1.0)
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 400):
        for k, num in ((0, m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m))),
                       (1, -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1)))):
            d = 1.0 + num * d
            d = 1.0 / (d if abs(d) > tiny else tiny)
            c = 1.0 + num / (c if abs(c) > tiny else tiny)
            h *= d * c
        if abs(d * c - 1.0) < 1e-15:
            break
    return h


def incomplete_beta(a, b, x):
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    front = math.exp(math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x))
    if x < (a + 1.0) / (a + b + 2.0):
        return front * betacf(a, b, x) / a
    return 1.0 - front * betacf(b, a, 1.0 - x) / b


def t_two_sided_p(t, df):
    return incomplete_beta(0.5 * df, 0.5, df / (df + t * t))


def mcnemar_p(only_a, only_b):
    n = only_a + only_b
    if n == 0:
        return 1.0
    k = min(only_a, only_b)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2.0 ** n
    return min(1.0, 2.0 * tail)


def paired_t(diffs):
    n = len(diffs)
    mean = sum(diffs) / n
    var = sum((d - mean) ** 2 for d in diffs) / (n - 1)
    if var == 0.0:
        return mean, 1.0 if mean == 0.0 else 0.0
    t = mean / math.sqrt(var / n)
    return mean, t_two_sided_p(t, n - 1)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    path, a, b = sys.argv[1:]
    trials = defaultdict(dict)
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row["method"] in (a, b):
                trials[(row["scenario"], row["trial"])][row["method"]] = row
    families = defaultdict(list)
    for (scenario, _), pair in sorted(trials.items()):
        if a not in pair or b not in pair:
            sys.exit(f"{path}: {scenario} lacks a trial of {a} or {b}")
        families[scenario.rsplit("_", 1)[0]].append(pair)
    tests = []  # (family, measure, text, effect, p)
    for family, pairs in sorted(families.items()):
        sa = [int(p[a]["success"]) for p in pairs]
        sb = [int(p[b]["success"]) for p in pairs]
        only_a = sum(1 for x, y in zip(sa, sb) if x and not y)
        only_b = sum(1 for x, y in zip(sa, sb) if y and not x)
        n = len(pairs)
        tests.append((family, "success", f"{100 * sum(sa) / n:.1f} / {100 * sum(sb) / n:.1f} % ({only_a} / {only_b} only)",
                      only_a - only_b, mcnemar_p(only_a, only_b)))
        diffs = [float(p[a]["spl"]) - float(p[b]["spl"]) for p in pairs]
        mean, p = paired_t(diffs)
        ma = sum(float(p_[a]["spl"]) for p_ in pairs) / n
        mb = sum(float(p_[b]["spl"]) for p_ in pairs) / n
        tests.append((family, "spl", f"{ma:.3f} / {mb:.3f} (diff {mean:+.3f})", mean, p))
    # Holm-Bonferroni
    m = len(tests)
    order = sorted(range(m), key=lambda i: tests[i][4])
    adjusted = [0.0] * m
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (m - rank) * tests[i][4]))
        adjusted[i] = running
    print(f"{a} against {b}, {path}; Holm-Bonferroni over m = {m} tests, family-wise alpha 0.05\n")
    print(f"| family | measure | {a} / {b} | p | adjusted | verdict |")
    print("|---|---|---|---|---|---|")
    better = set()
    worse = set()
    for i, (family, measure, text, effect, p) in enumerate(tests):
        verdict = "-"
        if adjusted[i] < 0.05:
            verdict = "**better**" if effect > 0 else "**worse**"
            (better if effect > 0 else worse).add(family)
        print(f"| {family} | {measure} | {text} | {p:.4f} | {adjusted[i]:.4f} | {verdict} |")
    print(f"\n{a} better in success or spl on {len(better)} of {len(families)} families"
          f" ({', '.join(sorted(better)) or 'none'}); worse on {len(worse)} ({', '.join(sorted(worse)) or 'none'}).")


if __name__ == "__main__":
    main()
