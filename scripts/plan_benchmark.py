#!/usr/bin/env python3
"""The floor-plan integration benchmark: every config of a suite (the full pipeline, its no-plan baseline
and the ablations) on every scenario, clipped, threaded as shipped; Localization (2D, plan frame) and SLAM
(3D, aligned) APE, Hilti scores, coverage, wall matching, corrections and speed. Writes a JSON and a
markdown table; finished runs are kept, so an interrupted benchmark resumes.

  python3 scripts/plan_benchmark.py [--suite benchmarks/suites/plan_replays.yaml] [--configs full,no_plan]
      [--scenarios a,b] [--build build] [--cache ~/.cache/mvp-slam/vio] [--out benchmarks/results/plan_replays]
      [--deterministic] [--seeds 1,2,3] [--perturb-pixel-sigma 0.999,1.001]

--deterministic runs single-threaded (pipeline.threads 0): repeatable, and independent of what else the
machine runs (threaded runs on a loaded machine map less); run folders get a __deterministic suffix.
--seeds renders each scenario with each simulator seed (appearance, as-built deviations, sensor noise);
seed 1 is the scenarios' own, the others are rendered into <scenario>__seed<N> and their runs named so.
--perturb-pixel-sigma runs every config again with the local BA's pixel sigma at each value (the configs
leave it at 1 px; run folders get a __px<value> suffix): replicates a thousandth apart are the same
estimator, so their spread is the run-to-run noise a difference between configs has to exceed (a tour's
SLAM-task APE moves by centimetres between them).
"""
import argparse
import json
import pathlib
import sys

from benchmark_support import DEFAULT_CACHE, ROOT, dataset, done_on, fmt, load_suite, run, write_results


PIXEL_SIGMA_KEY = "modules.slam.params.slam.local_ba.pixel_sigma"


def run_and_score(binary, config, data, run_dir, clip_s, mode):
    if not done_on(run_dir / "report.json", data):
        run([binary, "run", "--config", config, "--dataset", data, "--out", run_dir, "--no-progress",
             "--set", f"modules.source.params.duration_s={clip_s}", *mode])
        run([binary, "eval", "--dataset", data, "--run", run_dir, "--out", run_dir / "report.json"])
    report = json.loads((run_dir / "report.json").read_text())
    run_json = json.loads((run_dir / "run.json").read_text())
    plan = run_json["modules"].get("plan", {})
    matching = report.get("wall_matching", {})
    return {"coverage": report["coverage"], "ape_2d_rmse_m": report["ape_2d_rmse_m"],
            "ape_3d_rmse_m": report["ape_3d_rmse_m"], "score_localization": report["score_localization"],
            "score_slam": report["score_slam"], "matching_precision": matching.get("precision"),
            "matching_recall": matching.get("recall"), "committed": plan.get("committed", 0),
            "keyframes_moved": plan.get("keyframes_moved", 0), "plan_time_s": plan.get("time_s", 0.0),
            "realtime_factor": run_json["realtime_factor"], "maps": run_json.get("maps")}


def rendered(data):
    """What the dataset was rendered as (its scenario.json): a render of another duration cuts other doors
    along its path, so it is another site, and its runs are not comparable."""
    path = pathlib.Path(data) / "scenario.json"
    if not path.exists():
        return None
    scenario = json.loads(path.read_text())
    return {key: scenario.get(key) for key in ("seed", "duration_s", "frames", "doors_cut", "triangles")}


def spread_table(rows, configs):
    """Per scenario, seed and config: the lowest and highest APE over the pixel-sigma replicates."""
    lines = ["", "Spread over the replicates, APE 2D plan min-max / APE 3D min-max (m):", "",
             "| scenario | seed | " + " | ".join(configs) + " |", "|---|---:|" + "---:|" * len(configs)]
    for scenario, seed in dict.fromkeys((r["scenario"], r["seed"]) for r in rows):
        cells = []
        for name in configs:
            chosen = [r for r in rows if (r["scenario"], r["seed"], r["config"]) == (scenario, seed, name)]
            e2, e3 = ([r[key] for r in chosen] for key in ("ape_2d_rmse_m", "ape_3d_rmse_m"))
            cells.append(f"{fmt(min(e2))}-{fmt(max(e2))} / {fmt(min(e3))}-{fmt(max(e3))}")
        lines.append(f"| {scenario} | {seed} | " + " | ".join(cells) + " |")
    return lines


def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", default=str(ROOT / "benchmarks/suites/plan_replays.yaml"))
    parser.add_argument("--configs", default="", help="comma-separated subset of the suite's configs")
    parser.add_argument("--scenarios", default="", help="comma-separated subset of the suite's scenarios")
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--cache", default=DEFAULT_CACHE)
    parser.add_argument("--out", default=str(ROOT / "benchmarks/results/plan_replays"))
    parser.add_argument("--deterministic", action="store_true", help="single-threaded, repeatable runs")
    parser.add_argument("--seeds", default="1", help="comma-separated simulator seeds (1: the scenarios' own)")
    parser.add_argument("--perturb-pixel-sigma", default="",
                        help="comma-separated local-BA pixel sigmas to replicate every run with (noise floor)")
    args = parser.parse_args()

    suite_path = pathlib.Path(args.suite).resolve()
    suite, scenarios = load_suite(suite_path, args.scenarios)
    configs = {name: (suite_path.parent / path).resolve() for name, path in suite["configs"].items()
               if not args.configs or name in args.configs.split(",")}
    binary = pathlib.Path(args.build) / "bin" / "mvp_slam"
    cache = pathlib.Path(args.cache)
    mode = ["--set", "pipeline.threads=0"] if args.deterministic else []
    suffix = "__deterministic" if args.deterministic else ""

    seeds = [int(s) for s in args.seeds.split(",")]
    pixel_sigmas = [None] + [float(v) for v in args.perturb_pixel_sigma.split(",") if v]
    rows = []
    for seed in seeds:
        for scenario in scenarios:
            data = dataset(binary, cache, scenario, None if seed == 1 else seed)
            seeded = scenario if seed == 1 else f"{scenario}__seed{seed}"
            for name, config in configs.items():
                for sigma in pixel_sigmas:
                    replicate = "" if sigma is None else f"__px{sigma:g}"
                    perturb = [] if sigma is None else ["--set", f"{PIXEL_SIGMA_KEY}={sigma:g}"]
                    run_dir = cache / "runs" / f"{seeded}__plan_{name}_{suite['clip_s']}s{suffix}{replicate}"
                    rows.append({"scenario": scenario, "seed": seed, "config": name, "pixel_sigma": sigma,
                                 "dataset": rendered(data),
                                 **run_and_score(binary, config, data, run_dir, suite["clip_s"], mode + perturb)})

    keys = ("ape_2d_rmse_m", "ape_3d_rmse_m", "score_localization", "score_slam", "coverage")
    def means(**where):
        """Each key's mean over the runs whose fields equal `where`."""
        chosen = [r for r in rows if all(r[field] == value for field, value in where.items())]
        return {key: mean([r[key] for r in chosen]) for key in keys}

    summary = {name: means(config=name) for name in configs}
    per_seed = {seed: {name: means(config=name, seed=seed) for name in configs} for seed in seeds}
    # Per scenario over its seeds: the issue judges the SLAM task per sequence type.
    per_scenario = {scenario: {name: means(config=name, scenario=scenario) for name in configs} for scenario in scenarios}
    result = {"suite": str(suite_path.relative_to(ROOT)), "clip_s": suite["clip_s"], "deterministic": args.deterministic,
              "seeds": seeds, "pixel_sigmas": pixel_sigmas, "runs": rows, "mean": summary, "mean_per_seed": per_seed, "mean_per_scenario": per_scenario}
    lines = [f"Suite `{result['suite']}`, first {suite['clip_s']} s of each scenario, "
             f"{'deterministic (pipeline.threads 0)' if args.deterministic else 'threaded (as shipped)'}, "
             f"simulator seed{'s' if len(seeds) > 1 else ''} {', '.join(map(str, seeds))}, "
             + ("one run each:" if len(pixel_sigmas) == 1 else
                f"{len(pixel_sigmas)} runs each (local-BA pixel sigma as configured, "
                + ", ".join(f"{v:g}" for v in pixel_sigmas[1:]) + " px):"), "",
             "| scenario | seed | config | coverage | APE 2D plan (m) | Loc. score | APE 3D (m) | SLAM score | matching P / R | committed | KF moved | RTF |",
             "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        config_label = r["config"] if r["pixel_sigma"] is None else f"{r['config']} px {r['pixel_sigma']:g}"
        lines.append(f"| {r['scenario']} | {r['seed']} | {config_label} | {100 * r['coverage']:.1f} % | {fmt(r['ape_2d_rmse_m'])} | "
                     f"{fmt(r['score_localization'], 1)} | {fmt(r['ape_3d_rmse_m'])} | {fmt(r['score_slam'], 1)} | "
                     f"{fmt(r['matching_precision'], 2)} / {fmt(r['matching_recall'], 2)} | {r['committed']} | "
                     f"{r['keyframes_moved']} | {r['realtime_factor']:.2f} |")
    lines += ["", "Mean over the scenarios (and seeds):", "", "| config | seed | APE 2D plan (m) | Loc. score | APE 3D (m) | SLAM score |",
              "|---|---|---:|---:|---:|---:|"]
    means = [(name, str(seed), per_seed[seed][name]) for name in configs for seed in seeds] if len(seeds) > 1 else []
    for name, seed, s in means + [(name, "all", summary[name]) for name in configs]:
        lines.append(f"| {name} | {seed} | {fmt(s['ape_2d_rmse_m'])} | {fmt(s['score_localization'], 1)} | {fmt(s['ape_3d_rmse_m'])} | "
                     f"{fmt(s['score_slam'], 1)} |")
    if len(seeds) > 1:
        lines += ["", f"Mean over seeds {', '.join(map(str, seeds))} per scenario, APE 2D plan / APE 3D (m):", "",
                  "| scenario | " + " | ".join(configs) + " |", "|---|" + "---:|" * len(configs)]
        for scenario, by_config in per_scenario.items():
            lines.append(f"| {scenario} | " + " | ".join(f"{fmt(s['ape_2d_rmse_m'])} / {fmt(s['ape_3d_rmse_m'])}"
                                                       for s in by_config.values()) + " |")
    if len(pixel_sigmas) > 1:
        lines += spread_table(rows, configs)
    write_results(args.out, result, lines)
    return 0


if __name__ == "__main__":
    sys.exit(main())
