#!/usr/bin/python3
"""Score gains files on a tuning job's training and held-out validation sets, as `tune` scores its own.

A thin wrapper of `auvtune evaluate --job JOB GAINS...` (which scores them with the job's own
normalizers, constraints and divergence penalty, the job's start gains beside them) that adds two
things the command does not do: gains read from git, and the actuator bounds switched on. With
--saturate, every gains file (not the start gains) runs with `"saturate": true` (|tau1| <= tau1_max,
|tau2,3| <= tau23_max).

    scripts/held-out-gains.py configs/tune/gappc.nominal.json results/tuned/gappc_nominal.gains.json
    scripts/held-out-gains.py configs/tune/gappc.nominal.json results/tuned/gappc_nominal.gains.json \\
        b2e7a64:results/tuned/gappc_nominal.gains.json --saturate --out results/tuned/efficiency/bounded.md

A gains argument REV:PATH that is not a file is read from git (`git show REV:PATH`). Prints a
Markdown table (and writes it to --out, through a temporary file): per gains file, the training and
held-out objectives and constraints and the held-out scenarios on which it diverged.
`score_gains` is also what scripts/tuner-efficiency.py scores TPE's best point with.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def score_gains(auvtune, job_path, gains_list, threads=0):
    """The `auvtune evaluate` report (a JSON object) of each gains object of `gains_list` on the job:
    report["gains"][0] is the job's start gains, report["gains"][1 + i] gains_list[i], each with its
    "training" and "validation" objective, constraints and diverged scenarios."""
    tmp = tempfile.mkdtemp(prefix="auvtune-held-out-")
    try:
        paths = []
        for i, gains in enumerate(gains_list):
            paths.append(os.path.join(tmp, f"gains{i}.json"))
            with open(paths[-1], "w") as f:
                json.dump(gains, f, indent=1)
        report = os.path.join(tmp, "report.json")
        # exit 3: some gains diverged somewhere, which is a result here, not a failure
        r = subprocess.run([auvtune, "evaluate", "--job", job_path, *paths, "--report", report, "-q",
                            "--jobs", str(threads)], stdout=subprocess.DEVNULL)
        if r.returncode not in (0, 3):
            raise RuntimeError(f"auvtune evaluate exited {r.returncode}")
        with open(report) as f:
            return json.load(f)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("job", help="tuning job JSON file")
    ap.add_argument("gains", nargs="+", help="gains JSON files of the job's controller")
    ap.add_argument("--saturate", action="store_true", help="run the gains files with the actuator bounds on")
    ap.add_argument("--out", help="also write the table to this Markdown file")
    ap.add_argument("--auvtune", default=os.path.join(ROOT, "build", "app", "auvtune"))
    a = ap.parse_args()

    job_path = os.path.abspath(a.job)
    gains_list = []
    for g in a.gains:
        if not os.path.exists(g) and ":" in g:
            gains = json.loads(subprocess.run(["git", "-C", ROOT, "show", g], check=True, capture_output=True,
                                              text=True).stdout)
        else:
            with open(g) as f:
                gains = json.load(f)
        if a.saturate:
            gains["saturate"] = True
        gains_list.append(gains)
    rep = score_gains(a.auvtune, job_path, gains_list)

    md = [f"# Gains on the training and held-out sets of `{os.path.relpath(job_path, ROOT)}`"
          f"{' with the actuator bounds on' if a.saturate else ''}", "",
          f"Regenerate: `scripts/held-out-gains.py {' '.join(sys.argv[1:])}`", "",
          "Scored as `tune` scores its tuned gains (the job's normalizers, constraints and divergence penalty); "
          "objective: lower is better; constraint: the largest of the job's, met at <= 0."
          + (" The start gains run as the job states them; the gains files with `\"saturate\": true`." if a.saturate
             else ""), "",
          "| gains | training | constraint | held out | constraint | diverged (held out) |",
          "|---|---:|---:|---:|---:|---|"]
    names = ["start (the job's gains)"] + a.gains
    for name, g in zip(names, rep["gains"]):
        t, v = g["training"], g["validation"]
        div = v["diverged"]
        md.append(f"| {name} | {t['objective']:.4g} | {max(t['constraints'], default=0):.3g} | "
                  f"{v['objective']:.4g} | {max(v['constraints'], default=0):.3g} | "
                  f"{', '.join(div) if div else 'none'} of {len(rep['validation'])} |")
    text = "\n".join(md) + "\n"
    print(text, end="")
    if a.out:
        with open(a.out + ".tmp", "w") as f:
            f.write(text)
        os.replace(a.out + ".tmp", a.out)


if __name__ == "__main__":
    main()
