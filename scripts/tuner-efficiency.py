#!/usr/bin/python3
"""Tuner-efficiency benchmark: the best feasible objective each search finds per evaluation.

Runs every shipped tuning job (configs/tune/*.json, configs/tune/equal/*.json) at its own budget
over several seeds, once per search configuration (SEARCHES below, applied as the job's "search"
object), and optionally Optuna's TPE sampler on the same jobs, seeds and budgets as an external
anchor. TPE scores its points through `auvtune tune JOB --score`, which is the search's own
objective (the same normalizers, constraints and divergence penalty), so the numbers compare.

For each job and search it reports the median and the worst best-feasible objective over the
seeds, the fraction of evaluations spent on diverged or infeasible gains, the wall time per
evaluation, the tuned gains' objective on the job's held-out validation set (and on how many of its
scenarios they diverged; for TPE, of its best feasible point), and draws the median best-so-far curve (gnuplot).

    scripts/tuner-efficiency.py                          # every job, seeds 1-5, the default search and TPE
    scripts/tuner-efficiency.py --jobs gappc.nominal --searches today,default --seeds 1-3 --no-tpe

Optuna is optional and only for this comparison: with --install-tpe the script installs Debian's
python3-optuna (apt); without it, TPE is skipped when Optuna is missing. Writes
OUT/efficiency.json, OUT/efficiency.md and OUT/figures/ (default OUT: results/tuned/efficiency).
Everything is deterministic but the wall times: the same seeds give the same objectives.
"""

import argparse
import concurrent.futures
import copy
import importlib.util
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# scores gains files with `auvtune evaluate --job` (TPE's best point on the held-out set)
_spec = importlib.util.spec_from_file_location("held_out_gains", os.path.join(ROOT, "scripts", "held-out-gains.py"))
_HELD_OUT_GAINS = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_HELD_OUT_GAINS)

# Search configurations (the job's "search" object, seed and budget set per run). "today" is the
# search the shipped jobs used before this benchmark; "default" is what `tune` now uses when a job
# names no search (tuner/include/auv/tuner/optimizer.hpp, SearchOptions).
# the search the polish variants below start from (the default of `tune` before polish_share)
_SPREAD25_MARGIN = {"global": "", "local": "LN_COBYLA", "starts": 3, "start_points": "lds", "abandon_after": -1,
                    "spread_initial_step": 0.25, "screen": 24, "constraint_margin": 0.01}

SEARCHES = {
    "today": {"global": "GN_ISRES", "local": "LN_COBYLA", "starts": 2, "global_share": 0.6},
    "isres4_lds_polish3": {"global": "GN_ISRES", "local": "LN_COBYLA", "starts": 4, "start_points": "lds",
                           "global_share": 0.5, "polish_from": 3},
    "isres2_polish3": {"global": "GN_ISRES", "local": "LN_COBYLA", "starts": 2, "global_share": 0.5,
                       "polish_from": 3},
    "cobyla8_lds": {"global": "", "local": "LN_COBYLA", "starts": 8, "start_points": "lds"},
    "cobyla2_lds": {"global": "", "local": "LN_COBYLA", "starts": 2, "start_points": "lds"},
    "cobyla3_lds": {"global": "", "local": "LN_COBYLA", "starts": 3, "start_points": "lds"},
    "cobyla4_lds": {"global": "", "local": "LN_COBYLA", "starts": 4, "start_points": "lds"},
    "cobyla6_lds": {"global": "", "local": "LN_COBYLA", "starts": 6, "start_points": "lds"},
    "cobyla4_lds_ff": {"global": "", "local": "LN_COBYLA", "starts": 4, "start_points": "lds", "abandon_after": -1},
    "cobyla6_lds_ff": {"global": "", "local": "LN_COBYLA", "starts": 6, "start_points": "lds", "abandon_after": -1},
    "crs2_cobyla": {"global": "GN_CRS2_LM", "local": "LN_COBYLA", "starts": 2, "global_share": 0.5,
                    "polish_from": 2},
    "direct_l_cobyla": {"global": "GN_DIRECT_L", "local": "LN_COBYLA", "starts": 1, "global_share": 0.5,
                        "polish_from": 3},
    "isres_bobyqa": {"global": "GN_ISRES", "local": "LN_BOBYQA", "starts": 2, "global_share": 0.5,
                     "polish_from": 2},
    # explored on five jobs (seed 1) after the default above lost to TPE on the DCARC, PPC and
    # LOS-PID jobs (results/tuned/efficiency/explore/): one start with the whole budget, larger
    # initial steps, a constraint margin, a screen of spread points; the last is the new default
    "cobyla1": {"global": "", "local": "LN_COBYLA", "starts": 1},
    "cobyla1_step25": {"global": "", "local": "LN_COBYLA", "starts": 1, "local_initial_step": 0.25},
    "cobyla1_step25_margin": {"global": "", "local": "LN_COBYLA", "starts": 1, "local_initial_step": 0.25,
                              "constraint_margin": 0.01},
    "cobyla2_lds_ff": {"global": "", "local": "LN_COBYLA", "starts": 2, "start_points": "lds", "abandon_after": -1},
    "cobyla2_lds_ff_step25": {"global": "", "local": "LN_COBYLA", "starts": 2, "start_points": "lds",
                              "abandon_after": -1, "local_initial_step": 0.25},
    "cobyla2_lds_ff_step25_margin": {"global": "", "local": "LN_COBYLA", "starts": 2, "start_points": "lds",
                                     "abandon_after": -1, "local_initial_step": 0.25, "constraint_margin": 0.01},
    "cobyla3_screen_step25": {"global": "", "local": "LN_COBYLA", "starts": 3, "start_points": "lds",
                              "abandon_after": -1, "local_initial_step": 0.25, "screen": 24},
    "cobyla3_screen_step25_margin": {"global": "", "local": "LN_COBYLA", "starts": 3, "start_points": "lds",
                                     "abandon_after": -1, "local_initial_step": 0.25, "screen": 24,
                                     "constraint_margin": 0.01},
    "cobyla3_screen_step18_margin": {"global": "", "local": "LN_COBYLA", "starts": 3, "start_points": "lds",
                                     "abandon_after": -1, "local_initial_step": 0.18, "screen": 24,
                                     "constraint_margin": 0.01},
    "cobyla3_screen_margin": {"global": "", "local": "LN_COBYLA", "starts": 3, "start_points": "lds",
                              "abandon_after": -1, "screen": 24, "constraint_margin": 0.01},
    "cobyla3_screen_spread25_margin": _SPREAD25_MARGIN,
    # the search above, keeping 30 % or 50 % of the budget for the polish of the best point (the
    # starts had spent it all, and start 0 was still improving when its share ran out)
    "cobyla3_screen_spread25_margin_polish30": {**_SPREAD25_MARGIN, "polish_share": 0.3},
    "cobyla3_screen_spread25_margin_polish50": {**_SPREAD25_MARGIN, "polish_share": 0.5},
    # the default of `tune` (SearchOptions): the fields a job may leave out (in the 8-parameter
    # shipped jobs, cobyla3_screen_spread25_margin with a bound on the worst training run given to
    # the starts as the max and to the polish once per run)
    "default": {},
    # the default before that: every phase sees the max (the searches below keep this meaning)
    "default_worst": {"worst_constraints": "worst"},
    # every phase sees a bound on the worst training run once per run (the same feasible set without
    # the kinks of the max); measured on every job, not adopted
    "default_each": {"worst_constraints": "each"},
    # the same, but only in the polishes: the starts see the max (the default since it was measured)
    "default_each_polish": {"worst_constraints": "each_polish"},
    # the default with one change each, on the jobs where most evaluations break the effort bound
    # (ppc_equal, dcarc_fitted_tuned): steps kept 3 % inside the bound, or polishes from the best two points
    "default_margin3": {"constraint_margin": 0.03},
    "default_polish2": {"polish_from": 2},
}


# every field the searches above leave out is given its value from before `tune`'s default changed,
# so each keeps the meaning it had when it was measured
for _name, _search in SEARCHES.items():
    if _name != "default":
        _search.setdefault("worst_constraints", "worst")
    if not _name.startswith("default"):
        _search.setdefault("start_points", "random")
        _search.setdefault("abandon_after", 0)
        _search.setdefault("polish_from", 1)
        _search.setdefault("screen", 0)
        _search.setdefault("constraint_margin", 0.0)
        _search.setdefault("spread_initial_step", 0.0)
        _search.setdefault("polish_share", 0.0)


def shipped_jobs():
    jobs = []
    for folder in ("configs/tune", "configs/tune/equal"):
        for f in sorted(os.listdir(os.path.join(ROOT, folder))):
            if f.endswith(".json"):
                jobs.append(os.path.join(folder, f))
    return jobs


def seeds_of(text):
    out = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-")
            out.extend(range(int(a), int(b) + 1))
        else:
            out.append(int(part))
    return out


def workspace():
    """A copy of configs/ beside a link to results/, so that the jobs' relative paths still hold."""
    ws = tempfile.mkdtemp(prefix="auvtune-efficiency-")
    shutil.copytree(os.path.join(ROOT, "configs"), os.path.join(ws, "configs"))
    os.symlink(os.path.join(ROOT, "results"), os.path.join(ws, "results"))
    os.mkdir(os.path.join(ws, "out"))
    return ws


def feasible(entry_constraints, tol=1e-9):
    return sum(max(0.0, c) for c in entry_constraints) <= tol


def summarise_curve(objectives, feasibles, failed, known=math.inf):
    """Best feasible objective so far after each evaluation (inf before the first feasible one;
    `known`: a feasible value known before the first evaluation)."""
    best = known
    curve = []
    for o, f in zip(objectives, feasibles):
        if f and o < best:
            best = o
        curve.append(best)
    n = max(1, len(objectives))
    return {
        "best": best,
        "curve": curve,
        "evaluations": len(objectives),
        "diverged_fraction": sum(1 for d in failed if d) / n,
        "infeasible_fraction": sum(1 for f, d in zip(feasibles, failed) if not f and not d) / n,
    }


def run_nlopt(auvtune, ws, job_rel, search_name, seed, threads):
    src = os.path.join(ws, job_rel)
    with open(src) as f:
        job = json.load(f)
    search = dict(copy.deepcopy(SEARCHES[search_name]))  # the default: the job's search without its algorithm fields
    search["seed"] = seed
    search["max_evaluations"] = job["search"]["max_evaluations"]
    search["max_wall_time_s"] = 1e6
    job["search"] = search
    job["name"] = f"{job['name']}__{search_name}__s{seed}"
    variant = os.path.join(os.path.dirname(src), f".{job['name']}.json")
    with open(variant, "w") as f:
        json.dump(job, f, indent=1)
    out = os.path.join(ws, "out")
    t0 = time.monotonic()
    subprocess.run([auvtune, "tune", variant, "-q", "--jobs", str(threads), "--out", out], check=True,
                   stdout=subprocess.DEVNULL)
    wall = time.monotonic() - t0
    with open(os.path.join(out, job["name"] + ".report.json")) as f:
        rep = json.load(f)
    conv = rep["convergence"]
    # the start gains are known to the search before its first evaluation (simulated to fix the
    # normalizers): the best so far begins there
    start = rep["summary"]["start"]["training"]
    r = summarise_curve([c["objective"] for c in conv], [c["feasible"] for c in conv],
                        [c.get("diverged", False) for c in conv],
                        start["objective"] if feasible(start["constraints"]) else math.inf)
    r["wall_s"] = wall
    r["search_wall_s"] = rep["wall_time_s"]
    r["repeated_points"] = rep["search"].get("repeated_points", 0)
    # the tuned gains on the job's held-out validation set (the report's summary): the guard against
    # a search that wins on the training set by overfitting it
    if rep["validation"]:
        r["held_out"] = rep["summary"]["tuned"]["validation"]["objective"]
        r["held_out_diverged"] = sum(1 for v in rep["validation"] if v["tuned"]["diverged"])
        r["held_out_scenarios"] = len(rep["validation"])
    for suffix in (".report.json", ".gains.json", ".md"):
        os.remove(os.path.join(out, job["name"] + suffix))
    os.remove(variant)
    return r


def start_values(job_path, job):
    """The job's parameters at its starting gains ({} when a value is not in the gains file)."""
    with open(os.path.join(os.path.dirname(job_path), job["gains"])) as f:
        gains = json.load(f)
    out = {}
    for p in job["parameters"]:
        name = p["name"]
        field, _, index = name.partition("[")
        v = gains.get(field)
        if index and isinstance(v, list):
            v = v[int(index[:-1])]
        if not isinstance(v, (int, float)) or not p["lower"] <= v <= p["upper"]:
            return {}
        out[name] = float(v)
    return out


def run_tpe(auvtune, ws, job_rel, seed, threads):
    import optuna  # optional: only for the comparison
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    path = os.path.join(ws, job_rel)
    with open(path) as f:
        job = json.load(f)
    budget = job["search"]["max_evaluations"]
    params = job["parameters"]
    proc = subprocess.Popen([auvtune, "tune", path, "--score", "--jobs", str(threads)], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, text=True, bufsize=1)
    objectives, feasibles, failed, points = [], [], [], []

    def objective(trial):
        values = [trial.suggest_float(p["name"], p["lower"], p["upper"], log=p.get("scale") == "log")
                  for p in params]
        proc.stdin.write(json.dumps(values) + "\n")
        proc.stdin.flush()
        res = json.loads(proc.stdout.readline())
        trial.set_user_attr("constraints", res["constraints"])
        objectives.append(res["objective"])
        feasibles.append(res["feasible"])
        failed.append(res["failed"] > 0)
        points.append(values)
        return res["objective"]

    def constraints(trial):
        return trial.user_attrs["constraints"]

    # the start gains first, as the tuner's searches begin there
    start = start_values(path, job)
    sampler = optuna.samplers.TPESampler(seed=seed, constraints_func=constraints if job.get("constraints") else None)
    study = optuna.create_study(sampler=sampler, direction="minimize")
    if start:
        study.enqueue_trial(start)
    t0 = time.monotonic()
    study.optimize(objective, n_trials=budget)
    wall = time.monotonic() - t0
    proc.stdin.close()
    proc.wait()
    r = summarise_curve(objectives, feasibles, failed)
    r["wall_s"] = wall
    r["search_wall_s"] = wall
    r["repeated_points"] = 0
    best = next((x for x, o, f in zip(points, objectives, feasibles) if f and o == r["best"]), None)
    if best is not None and job.get("validation"):
        r.update(tpe_held_out(auvtune, path, job, best, r["best"], threads))
    return r


def tpe_held_out(auvtune, path, job, values, best, threads):
    """TPE's best feasible point on the job's held-out validation set, scored as the tuner scores its
    own tuned gains: the point is written into the job's start gains and scored by `auvtune evaluate
    --job` (scripts/held-out-gains.py), with the job's own normalizers.
    Its training objective there must be the one TPE was given, or the point was not carried over."""
    with open(os.path.join(os.path.dirname(path), job["gains"])) as f:
        gains = json.load(f)
    for p, v in zip(job["parameters"], values):
        field, _, index = p["name"].partition("[")
        if index:
            gains[field][int(index[:-1])] = v
        else:
            gains[field] = v
    rep = _HELD_OUT_GAINS.score_gains(auvtune, path, [gains], threads)
    summary = rep["gains"][1]
    if summary["training"]["objective"] != best:  # the same point, normalizers and scoring: the same bits
        raise RuntimeError(f"{job['name']}: TPE's best point scores {summary['training']['objective']} on the "
                           f"training set, TPE was given {best}")
    return {
        "held_out": summary["validation"]["objective"],
        "held_out_diverged": len(summary["validation"]["diverged"]),
        "held_out_scenarios": len(rep["validation"]),
    }


def gnuplot_curves(out_dir, job_name, curves, budget):
    """Median best-so-far curve per search for one job."""
    fig = os.path.join(out_dir, "figures")
    os.makedirs(fig, exist_ok=True)
    dat = os.path.join(fig, f"{job_name}.dat")
    names = list(curves)
    with open(dat, "w") as f:
        f.write("# evaluation " + " ".join(names) + "  (median over seeds of the best feasible objective so far)\n")
        for i in range(budget):
            row = []
            for n in names:
                vals = [c[i] if i < len(c) else c[-1] for c in curves[n]]
                m = statistics.median(vals)
                row.append("nan" if math.isinf(m) else f"{m:.6g}")
            f.write(f"{i + 1} " + " ".join(row) + "\n")
    gp = os.path.join(fig, f"{job_name}.gp")
    plots = ", ".join(f"'{job_name}.dat' using 1:{k + 2} with lines lw 2 title '{n}'" for k, n in enumerate(names))
    with open(gp, "w") as f:
        f.write("set terminal pngcairo size 900,560 noenhanced\n")
        f.write(f"set output '{job_name}.png'\n")
        f.write(f"set title '{job_name}: median best feasible objective so far'\n")
        f.write("set xlabel 'evaluation'\nset ylabel 'objective (lower is better)'\nset logscale y\nset grid\n")
        f.write("set key top right\n")
        f.write(f"plot {plots}\n")
    if shutil.which("gnuplot"):
        subprocess.run(["gnuplot", os.path.basename(gp)], cwd=fig, check=False)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--auvtune", default=os.path.join(ROOT, "build", "app", "auvtune"))
    ap.add_argument("--jobs", default="", help="comma-separated job names (file stems, e.g. gappc.nominal,equal/ppc)")
    ap.add_argument("--searches", default="default", help="comma-separated names of SEARCHES")
    ap.add_argument("--seeds", default="1-5")
    ap.add_argument("--no-tpe", action="store_true", help="skip Optuna's TPE")
    ap.add_argument("--install-tpe", action="store_true", help="apt-get install python3-optuna when missing")
    ap.add_argument("--parallel", type=int, default=2, help="runs at once (each on one thread)")
    ap.add_argument("--fresh", action="store_true", help="forget the runs kept in OUT/runs/ by an earlier call")
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "tuned", "efficiency"))
    ap.add_argument("--kept-only", action="store_true",
                    help="run nothing: report the (job, search) pairs whose runs OUT/runs/ holds for every seed")
    a = ap.parse_args()

    jobs = shipped_jobs()
    if a.jobs:
        wanted = a.jobs.split(",")
        jobs = [j for j in jobs if os.path.relpath(j, "configs/tune")[:-5] in wanted]
    searches = [s for s in a.searches.split(",") if s]
    for s in searches:
        if s not in SEARCHES:
            sys.exit(f"unknown search {s}; known: {', '.join(SEARCHES)}")
    tpe = not a.no_tpe
    if tpe:
        try:
            import optuna  # noqa: F401
        except ImportError:
            if a.install_tpe:
                subprocess.run(["apt-get", "install", "-y", "-q", "python3-optuna"], check=True)
            else:
                print("Optuna is missing: TPE skipped (--install-tpe installs Debian's python3-optuna)", file=sys.stderr)
                tpe = False
    seeds = seeds_of(a.seeds)
    ws = workspace()
    tasks = []
    for j in jobs:
        for s in searches:
            for seed in seeds:
                tasks.append((j, s, seed))
        if tpe:
            for seed in seeds:
                tasks.append((j, "tpe", seed))
    # each finished run is kept in OUT/runs/ (a killed benchmark resumes; --fresh starts over)
    runs_dir = os.path.join(a.out, "runs")
    if a.fresh:
        shutil.rmtree(runs_dir, ignore_errors=True)
    os.makedirs(runs_dir, exist_ok=True)

    def kept(j, s, seed):
        return os.path.join(runs_dir, f"{os.path.relpath(j, 'configs/tune')[:-5].replace('/', '_')}__{s}__s{seed}.json")

    results = {}
    for t in list(tasks):
        if os.path.exists(kept(*t)):
            with open(kept(*t)) as f:
                results[t] = json.load(f)
            tasks.remove(t)
    if a.kept_only:
        tasks = []
    t_start = time.monotonic()
    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=a.parallel) as pool:
            futures = {}
            for (j, s, seed) in tasks:
                if s == "tpe":
                    fut = pool.submit(run_tpe, a.auvtune, ws, j, seed, 1)
                else:
                    fut = pool.submit(run_nlopt, a.auvtune, ws, j, s, seed, 1)
                futures[fut] = (j, s, seed)
            done = 0
            for fut in concurrent.futures.as_completed(futures):
                j, s, seed = futures[fut]
                results[(j, s, seed)] = fut.result()
                with open(kept(j, s, seed) + ".tmp", "w") as f:
                    json.dump(results[(j, s, seed)], f)
                os.replace(kept(j, s, seed) + ".tmp", kept(j, s, seed))
                done += 1
                el = time.monotonic() - t_start
                print(f"\r{done}/{len(tasks)} runs, {el:.0f} s, ETA {el / done * (len(tasks) - done):.0f} s   ",
                      end="", file=sys.stderr, flush=True)
        print(file=sys.stderr)
    finally:
        shutil.rmtree(ws, ignore_errors=True)

    os.makedirs(a.out, exist_ok=True)
    names = searches + (["tpe"] if tpe else [])
    report = {"benchmark": "tuner_efficiency", "seeds": seeds, "searches": {n: SEARCHES.get(n, "optuna TPESampler")
                                                                        for n in names}, "jobs": []}
    md = ["# Tuner efficiency: best feasible objective per evaluation", "",
          f"Regenerate: `scripts/tuner-efficiency.py {' '.join(sys.argv[1:])}`".rstrip(), "",
          f"Seeds {a.seeds}; each job at its own budget; lower is better; inf: no feasible point found.", "",
          "| job | budget | search | median | worst | worst / median | diverged | infeasible | s / evaluation "
          "| held-out median | held-out diverged, per seed |",
          "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---|"]
    for j in jobs:
        with open(os.path.join(ROOT, j)) as f:
            job = json.load(f)
        budget = job["search"]["max_evaluations"]
        entry = {"job": job["name"], "file": j, "budget": budget, "searches": {}}
        curves = {}
        for n in names:
            if any((j, n, seed) not in results for seed in seeds):
                continue  # --kept-only: not run
            rs = [results[(j, n, seed)] for seed in seeds]
            best = [r["best"] for r in rs]
            med = statistics.median(best)
            worst = max(best)
            e = {
                "best": best,
                "median": med,
                "worst": worst,
                "worst_over_median": worst / med if med > 0 and math.isfinite(worst) else None,
                "diverged_fraction": statistics.mean(r["diverged_fraction"] for r in rs),
                "infeasible_fraction": statistics.mean(r["infeasible_fraction"] for r in rs),
                "seconds_per_evaluation": statistics.median(r["search_wall_s"] / max(1, r["evaluations"]) for r in rs),
                "evaluations": [r["evaluations"] for r in rs],
                "repeated_points": [r["repeated_points"] for r in rs],
            }
            # held out: runs kept before it was recorded have none
            if all("held_out" in r for r in rs):
                e["held_out"] = [r["held_out"] for r in rs]
                e["held_out_median"] = statistics.median(e["held_out"])
                e["held_out_diverged"] = [r["held_out_diverged"] for r in rs]
                e["held_out_scenarios"] = rs[0]["held_out_scenarios"]
            entry["searches"][n] = {k: (None if isinstance(v, float) and math.isinf(v) else v) for k, v in e.items()}
            entry["searches"][n]["best"] = [None if math.isinf(b) else b for b in best]
            curves[n] = [r["curve"] for r in rs]
            ratio = f"{e['worst_over_median']:.2f}" if e["worst_over_median"] else "-"
            held = "- | -"
            if "held_out" in e:
                held = (f"{e['held_out_median']:.4g} | "
                        f"{' '.join(str(d) for d in e['held_out_diverged'])} of {e['held_out_scenarios']}")
            md.append(f"| {job['name']} | {budget} | {n} | {med:.4g} | {worst:.4g} | {ratio} | "
                      f"{100 * e['diverged_fraction']:.0f} % | {100 * e['infeasible_fraction']:.0f} % | "
                      f"{e['seconds_per_evaluation']:.3f} | {held} |")
        if curves:
            report["jobs"].append(entry)
            gnuplot_curves(a.out, job["name"], curves, budget)
    md += ["", "Diverged: evaluations with at least one training run that diverged. Infeasible: the others that "
           "break a constraint. s / evaluation: search wall time over evaluations, one thread, two runs at once "
           "on the machine (TPE's includes its own sampling). Held-out median: the median over seeds of the tuned "
           "gains' objective on the job's held-out validation set (the tune report's summary; for TPE, its best "
           "feasible point scored there as a reference gains file of the job; -: not recorded); held-out "
           "diverged: the held-out scenarios on which they diverged, seed by seed.", ""]
    with open(os.path.join(a.out, "efficiency.json.tmp"), "w") as f:
        json.dump(report, f, indent=1)
    os.replace(os.path.join(a.out, "efficiency.json.tmp"), os.path.join(a.out, "efficiency.json"))
    with open(os.path.join(a.out, "efficiency.md.tmp"), "w") as f:
        f.write("\n".join(md))
    os.replace(os.path.join(a.out, "efficiency.md.tmp"), os.path.join(a.out, "efficiency.md"))
    print("\n".join(md))


if __name__ == "__main__":
    main()
