#!/usr/bin/python3
"""Held-out validation of the tuned gains against those of an earlier revision.

For every tuning report in results/tuned/ (written by scripts/tune-all.sh), reads the tuned gains'
objective and constraints on the job's training and held-out validation sets (the report's
"summary"), and the same report as committed at git revision BASE, and writes a Markdown table of
both side by side (lower objective is better; a constraint is met at <= 0).

    scripts/validation-compare.py --base b2e7a64 --out results/tuned/efficiency/validation.md
"""

import argparse
import glob
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def summary(report):
    s = report["summary"]["tuned"]
    return {
        "training": s["training"]["objective"],
        "validation": s["validation"]["objective"],
        "validation_constraint": max(s["validation"]["constraints"], default=float("nan")),
        "diverged": sum(1 for v in report["validation"] if v["tuned"]["diverged"]),
        "held_out": len(report["validation"]),
        "training_set": [t.get("origin", t["scenario"]) for t in report["training"]],
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--base", required=True, help="git revision holding the earlier results/tuned/")
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "tuned", "efficiency", "validation.md"))
    args = ap.parse_args()
    rows = []
    for path in sorted(glob.glob(os.path.join(ROOT, "results", "tuned", "*.report.json"))):
        rel = os.path.relpath(path, ROOT)
        with open(path) as f:
            now = summary(json.load(f))
        old = subprocess.run(["git", "-C", ROOT, "show", f"{args.base}:{rel}"], capture_output=True, text=True)
        if old.returncode != 0:
            print(f"{rel}: not at {args.base}, skipped", file=sys.stderr)
            continue
        before = summary(json.loads(old.stdout))
        rows.append((os.path.basename(path).replace(".report.json", ""), before, now))
    lines = [
        "# Tuned gains on the held-out validation sets: this revision against an earlier one",
        "",
        f"Regenerate: `scripts/tune-all.sh && scripts/validation-compare.py --base {args.base}`",
        "",
        f"Objectives of the tuned gains (lower is better); the validation constraint is the largest of the "
        f"job's constraints on the validation set (met at <= 0); diverged: held-out scenarios on which the tuned "
        f"gains diverged. \"before\": results/tuned/ at {args.base}. A job marked * trains on another set than "
        f"it did then (its training objectives are not comparable; its held-out set is the same).",
        "",
        "| job | training before | training now | validation before | validation now | diverged before | now "
        "| validation constraint before | now |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for name, b, n in rows:
        mark = " *" if b["training_set"] != n["training_set"] else ""
        lines.append(f"| {name}{mark} | {b['training']:.4g} | {n['training']:.4g} | {b['validation']:.4g} | "
                     f"{n['validation']:.4g} | {b['diverged']} of {b['held_out']} | {n['diverged']} of {n['held_out']} "
                     f"| {b['validation_constraint']:.3g} | {n['validation_constraint']:.3g} |")
    tmp = args.out + ".tmp"
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, args.out)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
