#!/usr/bin/python3
"""Score gains files on a tuning job's training and held-out validation sets, as `tune` scores its own.

Each gains file is given to a one-evaluation tune of the job as a reference (`references`), so the
report's summary scores it with the job's own normalizers, constraints and divergence penalty; the
job's start gains are scored beside them. With --saturate, every gains file (not the start gains)
runs with the actuator bounds on (`"saturate": true`: |tau1| <= tau1_max, |tau2,3| <= tau23_max).

    scripts/held-out-gains.py configs/tune/gappc.nominal.json results/tuned/gappc_nominal.gains.json
    scripts/held-out-gains.py configs/tune/gappc.nominal.json results/tuned/gappc_nominal.gains.json \\
        b2e7a64:results/tuned/gappc_nominal.gains.json --saturate --out results/tuned/efficiency/bounded.md

A gains argument REV:PATH that is not a file is read from git (`git show REV:PATH`). Prints a
Markdown table (and writes it to --out, through a temporary file): per gains file, the training and
held-out objectives and constraints and the held-out scenarios on which it diverged. For the run,
the job is rewritten beside itself (a hidden file, so that its relative paths hold; removed after).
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
    """The report of a one-evaluation tune of the job (a JSON file) with each gains object of
    `gains_list` as a reference labelled g0, g1, ...: its summary scores them as `tune` scores its
    tuned gains, on the training and the held-out sets."""
    with open(job_path) as f:
        job = json.load(f)
    tmp = tempfile.mkdtemp(prefix="auvtune-held-out-")
    try:
        refs = []
        for i, gains in enumerate(gains_list):
            path = os.path.join(tmp, f"gains{i}.json")
            with open(path, "w") as f:
                json.dump(gains, f, indent=1)
            refs.append({"label": f"g{i}", "gains": path})
        job["name"] = "held_out_gains"
        job["references"] = refs
        job["search"] = {"global": "", "local": "LN_COBYLA", "starts": 1, "screen": 0, "max_evaluations": 1,
                         "seed": 1, "max_wall_time_s": 1e6}
        # the job is rewritten beside itself so that its relative paths still hold
        fd, variant = tempfile.mkstemp(prefix=".held-out-gains-", suffix=".json", dir=os.path.dirname(job_path))
        try:
            with os.fdopen(fd, "w") as f:
                json.dump(job, f, indent=1)
            subprocess.run([auvtune, "tune", variant, "-q", "--jobs", str(threads), "--out",
                            os.path.join(tmp, "out")], check=True, stdout=subprocess.DEVNULL)
        finally:
            os.remove(variant)
        with open(os.path.join(tmp, "out", "held_out_gains.report.json")) as f:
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
    labels = [f"g{i}" for i in range(len(a.gains))]
    for label, name in [("start", "start (the job's gains)")] + list(zip(labels, a.gains)):
        s = rep["summary"][label]
        div = [v["scenario"] for v in rep["validation"] if v[label]["diverged"]]
        md.append(f"| {name} | {s['training']['objective']:.4g} | {max(s['training']['constraints'], default=0):.3g} | "
                  f"{s['validation']['objective']:.4g} | {max(s['validation']['constraints'], default=0):.3g} | "
                  f"{', '.join(div) if div else 'none'} of {len(rep['validation'])} |")
    text = "\n".join(md) + "\n"
    print(text, end="")
    if a.out:
        with open(a.out + ".tmp", "w") as f:
            f.write(text)
        os.replace(a.out + ".tmp", a.out)


if __name__ == "__main__":
    main()
