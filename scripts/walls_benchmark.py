#!/usr/bin/env python3
"""The wall detection benchmark: precision and recall of the shipped wall module on every scenario of a
suite, pooled over them, with the module's share of the run time; then the ablation, every variant of
configs/ablations/walls_filters.yaml scored on the same maps. Each is scored in the plan frame and with
every wall placed at its reference keyframe's ground-truth pose (`wall_detection_at_keyframes`, the
detection apart from drift). Writes a JSON and a markdown table.

  python3 scripts/walls_benchmark.py [--suite benchmarks/suites/walls_replays.yaml] [--build build]
      [--cache ~/.cache/mvp-slam/vio] [--out benchmarks/results/walls_replays] [--scenarios a,b] [--reuse-runs]
      [--deterministic] [--seeds 1,2,3]

--deterministic runs single-threaded (pipeline.threads 0): the same map on every call, for comparing
variants across ablation configs (run folders get a __deterministic suffix).
--seeds renders each scenario with each simulator seed (seed 1 is the scenario's own; the others are
rendered into <scenario>__seed<N> and their runs named so); the pooled numbers pool every seed's runs.
"""
import argparse
import json
import pathlib
import sys

import yaml

from benchmark_support import DEFAULT_CACHE, ROOT, dataset, done_on, load_suite, run


def wall_scores(report):
    """Plan-frame scores, per-face scores, and the scores with each wall placed at its reference keyframe's
    ground-truth pose (the detection apart from the trajectory's drift; docs/evaluation.md)."""
    d = report["wall_detection"]
    f = report["wall_detection_per_face"]
    k = report["wall_detection_at_keyframes"]
    return {"tp": d["tp"], "fp": d["fp"], "fn": d["fn"], "duplicates": d["duplicates"], "precision": d["precision"],
            "recall": d["recall"], "reference_walls": d["reference_walls"],
            "per_face": {"tp": f["tp"], "fp": f["fp"], "fn": f["fn"]},
            "at_keyframes": {"tp": k["tp"], "fp": k["fp"], "fn": k["fn"], "precision": k["precision"],
                             "recall": k["recall"], "not_placed": k["not_placed"]}}


def pooled(scores):
    tp = sum(s["tp"] for s in scores)
    fp = sum(s["fp"] for s in scores)
    fn = sum(s["fn"] for s in scores)
    return {"tp": tp, "fp": fp, "fn": fn, "precision": tp / (tp + fp) if tp + fp else 0.0,
            "recall": tp / (tp + fn) if tp + fn else 0.0}


def run_once(binary, config, data, run_dir, reuse, mode):
    if not (reuse and done_on(run_dir / "run.json", data)):
        run([binary, "run", "--config", config, "--dataset", data, "--out", run_dir, "--no-progress", *mode])
    return json.loads((run_dir / "run.json").read_text())


def evaluate(binary, data, run_dir, walls_file):
    report_path = run_dir / f"report_{walls_file.stem}.json"
    run([binary, "eval", "--dataset", data, "--run", run_dir, "--walls", run_dir / walls_file.name, "--out", report_path])
    return json.loads(report_path.read_text())


def variant_files(ablation_config):
    """walls.json and each variant's file, by module name, as the ablation config lists them."""
    modules = yaml.safe_load(ablation_config.read_text())["modules"]
    return {"shipped": "walls.json", **{m["name"]: m["params"]["file"] for m in modules if m.get("type") == "wall_detection"}}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", default=str(ROOT / "benchmarks/suites/walls_replays.yaml"))
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--cache", default=DEFAULT_CACHE)
    parser.add_argument("--out", default=str(ROOT / "benchmarks/results/walls_replays"))
    parser.add_argument("--scenarios", default="", help="comma-separated subset of the suite's scenarios")
    parser.add_argument("--ablation", default="", help="ablation config (default: the suite's)")
    parser.add_argument("--reuse-runs", action="store_true", help="keep run folders that already hold run.json")
    parser.add_argument("--deterministic", action="store_true", help="single-threaded, repeatable runs")
    parser.add_argument("--seeds", default="1", help="comma-separated simulator seeds (1: the scenarios' own)")
    args = parser.parse_args()

    suite_path = pathlib.Path(args.suite).resolve()
    suite, scenarios = load_suite(suite_path, args.scenarios)
    config = (suite_path.parent / suite["config"]).resolve()
    ablation = pathlib.Path(args.ablation).resolve() if args.ablation else (suite_path.parent / suite["ablation"]).resolve()
    variants = variant_files(ablation)
    binary = pathlib.Path(args.build) / "bin" / "mvp_slam"
    cache = pathlib.Path(args.cache)

    mode = ["--set", "pipeline.threads=0"] if args.deterministic else []
    suffix = "__deterministic" if args.deterministic else ""
    shipped, ablated = [], {name: [] for name in variants}
    seeds = [int(s) for s in args.seeds.split(",")]
    runs = [(scenario, seed) for seed in seeds for scenario in scenarios]
    for scenario, seed in runs:
        data = dataset(binary, cache, scenario, None if seed == 1 else seed)
        seeded = scenario if seed == 1 else f"{scenario}__seed{seed}"
        run_dir = cache / "runs" / f"{seeded}__walls{suffix}"
        run_json = run_once(binary, config, data, run_dir, args.reuse_runs, mode)
        report = evaluate(binary, data, run_dir, pathlib.Path("walls.json"))
        walls = run_json["modules"]["walls"]
        shipped.append({"scenario": scenario, "seed": seed, **wall_scores(report), "ape_3d_mean_m": report["ape_3d"]["mean_m"],
                        "wall_module_time_s": walls["time_s"], "run_time_s": run_json["wall_time_s"],
                        "wall_module_share": walls["time_s"] / run_json["wall_time_s"],
                        # CPU shares do not grow with contention: the module's thread CPU over the process's
                        "wall_module_cpu_s": walls["cpu_s"], "run_cpu_s": run_json["cpu_time_s"],
                        "wall_module_cpu_share": walls["cpu_s"] / run_json["cpu_time_s"],
                        "realtime_factor": run_json["realtime_factor"], "keyframes_fitted": walls["keyframes_fitted"]})
        ablation_dir = cache / "runs" / f"{seeded}__{ablation.stem}{suffix}"
        run_once(binary, ablation, data, ablation_dir, args.reuse_runs, mode)
        for name, file in variants.items():
            ablated[name].append({"scenario": scenario, "seed": seed, **wall_scores(evaluate(binary, data, ablation_dir, pathlib.Path(file)))})

    result = {"suite": str(suite_path.relative_to(ROOT)), "seeds": seeds, "shipped": shipped, "shipped_pooled": pooled(shipped),
              "shipped_pooled_per_face": pooled([r["per_face"] for r in shipped]),
              "shipped_pooled_at_keyframes": pooled([r["at_keyframes"] for r in shipped]),
              "ablation": {name: {"runs": rows, "pooled": pooled(rows),
                                  "pooled_at_keyframes": pooled([r["at_keyframes"] for r in rows])}
                           for name, rows in ablated.items()}}
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.with_suffix(".json").write_text(json.dumps(result, indent=1) + "\n")

    lines = [f"Shipped `{config.relative_to(ROOT)}`, {'deterministic' if args.deterministic else 'threaded'}:", "",
             "Plan frame (walls where the estimate put them) and at keyframes (each placed by its reference keyframe's "
             "ground-truth pose: the detection apart from drift).", "",
             "| scenario | seed | TP / FP / FN plan frame | P / R plan frame | TP / FP / FN at keyframes | P / R at keyframes | dup. | wall module time / run time | wall module CPU / run CPU | APE 3D mean (m) |",
             "|---|---:|---|---|---|---|---:|---:|---:|---:|"]
    for r in shipped:
        k = r["at_keyframes"]
        lines.append(f"| {r['scenario']} | {r['seed']} | {r['tp']} / {r['fp']} / {r['fn']} | {r['precision']:.3f} / {r['recall']:.3f} | "
                     f"{k['tp']} / {k['fp']} / {k['fn']} | {k['precision']:.3f} / {k['recall']:.3f} | {r['duplicates']} | "
                     f"{r['wall_module_time_s']:.1f} / {r['run_time_s']:.1f} s ({100 * r['wall_module_share']:.1f} %) | "
                     f"{r['wall_module_cpu_s']:.1f} / {r['run_cpu_s']:.1f} s ({100 * r['wall_module_cpu_share']:.1f} %) | "
                     f"{r['ape_3d_mean_m']:.3f} |")
    p = result["shipped_pooled"]
    f = result["shipped_pooled_per_face"]
    k = result["shipped_pooled_at_keyframes"]
    seed_columns = seeds if len(seeds) > 1 else []  # the ablation table's per-seed totals
    lines += [f"| **pooled** | | {p['tp']} / {p['fp']} / {p['fn']} | **{p['precision']:.3f} / {p['recall']:.3f}** | "
              f"{k['tp']} / {k['fp']} / {k['fn']} | **{k['precision']:.3f} / {k['recall']:.3f}** | | | | |", "",
              f"Every ground-truth face scored as a wall of its own (`wall_detection_per_face`), pooled: TP {f['tp']}, "
              f"FP {f['fp']}, FN {f['fn']}, precision {f['precision']:.3f}, recall {f['recall']:.3f}.", "",
              f"Ablation `{ablation.relative_to(ROOT)}` (all variants on one map per scenario), pooled over the scenarios"
              f"{' and seeds, then per seed (plan frame)' if seed_columns else ''}:", "",
              "| variant | TP / FP / FN plan frame | P / R plan frame | TP / FP / FN at keyframes | P / R at keyframes |"
              + "".join(f" seed {seed} |" for seed in seed_columns),
              "|---|---|---|---|---|" + "---|" * len(seed_columns)]
    for name, entry in result["ablation"].items():
        p, k = entry["pooled"], entry["pooled_at_keyframes"]
        per_seed = [pooled([r for r in entry["runs"] if r["seed"] == seed]) for seed in seed_columns]
        lines.append(f"| {name} | {p['tp']} / {p['fp']} / {p['fn']} | {p['precision']:.3f} / {p['recall']:.3f} | "
                     f"{k['tp']} / {k['fp']} / {k['fn']} | {k['precision']:.3f} / {k['recall']:.3f} |"
                     + "".join(f" {q['tp']} / {q['fp']} / {q['fn']} |" for q in per_seed))
    out.with_suffix(".md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
