#!/usr/bin/env python3
"""The visual-inertial SLAM benchmark: every scenario of a suite file x every configuration, run as
shipped (threaded), evaluated by the Hilti rules; writes a JSON and a markdown table.

Datasets are rendered once into the cache folder (`mvp_slam simulate`) and reused; runs are redone.
The machine's load average is recorded with the results, as the real-time factor depends on it.

  python3 scripts/vio_benchmark.py [--suite benchmarks/suites/vio_replays.yaml] [--build build]
      [--cache ~/.cache/mvp-slam/vio] [--out benchmarks/results/vio_replays] [--scenarios a,b]
      [--deterministic]

--deterministic runs single-threaded (pipeline.threads 0): repeatable trajectories for ablations, whose
differences would otherwise mix with the threaded mode's run-to-run spread; its real-time factor is not
the shipped one.
"""
import argparse
import json
import os
import pathlib
import sys

from benchmark_support import DEFAULT_CACHE, ROOT, dataset, done_on, load_suite, run


def load_average():
    return os.getloadavg()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", default=str(ROOT / "benchmarks/suites/vio_replays.yaml"))
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--cache", default=DEFAULT_CACHE)
    parser.add_argument("--out", default=str(ROOT / "benchmarks/results/vio_replays"))
    parser.add_argument("--scenarios", default="", help="comma-separated subset of the suite's scenarios")
    parser.add_argument("--deterministic", action="store_true", help="single-threaded, repeatable runs")
    parser.add_argument("--reuse-runs", action="store_true",
                        help="keep run folders that already hold report.json (finish an interrupted batch)")
    args = parser.parse_args()

    suite_path = pathlib.Path(args.suite).resolve()
    suite, scenarios = load_suite(suite_path, args.scenarios)
    configs = [(suite_path.parent / c).resolve() for c in suite["configs"]]
    binary = str(pathlib.Path(args.build) / "bin" / "mvp_slam")
    cache = pathlib.Path(args.cache)
    cache.mkdir(parents=True, exist_ok=True)

    rows = []
    for scenario in scenarios:
        data = dataset(binary, cache, scenario)
        for config in configs:
            run_dir = cache / "runs" / (f"{scenario}__{config.stem}" + ("__deterministic" if args.deterministic else ""))
            load_before = load_average()
            if not (args.reuse_runs and done_on(run_dir / "report.json", data)):
                mode = ["--set", "pipeline.threads=0"] if args.deterministic else []
                run([binary, "run", "--config", config, "--dataset", data, "--out", run_dir, "--no-progress", *mode])
                run([binary, "eval", "--dataset", data, "--run", run_dir, "--out", run_dir / "report.json"])
            report = json.loads((run_dir / "report.json").read_text())
            run_json = json.loads((run_dir / "run.json").read_text())
            slam = run_json["modules"].get("slam", {})
            rows.append({
                "scenario": scenario,
                "config": config.stem,
                "frames": run_json["frames"],
                "sequence_s": run_json["sequence_duration_s"],
                "coverage": report["coverage"],
                "ape_3d_mean_m": report["ape_3d"]["mean_m"],
                "ape_3d_rmse_m": report["ape_3d"]["rmse_m"],
                "ape_3d_max_m": report["ape_3d"]["max_m"],
                "ape_2d_mean_m": report["ape_2d"]["mean_m"],
                "score_slam": report["score_slam"],
                "score_localization": report["score_localization"],
                "realtime_factor": run_json["realtime_factor"],
                "peak_rss_mb": run_json["peak_rss_mb"],
                "threads": run_json["threads"],
                "time_to_metric_scale_s": run_json.get("time_to_metric_scale_s"),
                "module_time_s": {name: m.get("time_s") for name, m in run_json["modules"].items()},
                "slam_time_s": {k: v for k, v in slam.items() if k.startswith("time_") and k.endswith("_s")},
                "map_resets": slam.get("map_resets"),
                "frames_lost": slam.get("frames_lost"),
                "keyframes": run_json.get("keyframes"),
                "load_average_before": load_before,
                "load_average_after": load_average(),
            })

    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.with_suffix(".json").write_text(json.dumps({"suite": str(suite_path.relative_to(ROOT)), "runs": rows}, indent=1) + "\n")
    lines = ["| scenario | config | coverage | APE 3D mean / max (m) | APE 2D mean (m) | SLAM score | RTF | peak RSS (MB) | map resets |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['scenario']} | {r['config']} | {100 * r['coverage']:.2f} % | {r['ape_3d_mean_m']:.3f} / {r['ape_3d_max_m']:.3f} "
                     f"| {r['ape_2d_mean_m']:.3f} | {r['score_slam']:.1f} | {r['realtime_factor']:.3f} | {r['peak_rss_mb']:.0f} | {r['map_resets']} |")
    for config in sorted({r["config"] for r in rows}):
        mine = [r for r in rows if r["config"] == config]
        lines.append(f"| **mean** | {config} | {100 * sum(r['coverage'] for r in mine) / len(mine):.2f} % "
                     f"| {sum(r['ape_3d_mean_m'] for r in mine) / len(mine):.3f} / {max(r['ape_3d_max_m'] for r in mine):.3f} "
                     f"| {sum(r['ape_2d_mean_m'] for r in mine) / len(mine):.3f} | {sum(r['score_slam'] for r in mine) / len(mine):.1f} "
                     f"| {max(r['realtime_factor'] for r in mine):.3f} (max) | {max(r['peak_rss_mb'] for r in mine):.0f} (max) | |")
    lines.append("")
    if args.deterministic:
        lines.append("Deterministic mode (pipeline.threads 0): the real-time factor is one thread's, not the shipped one.")
    lines.append(f"Load average (1, 5, 15 min) before the first and after the last run: {rows[0]['load_average_before']} / "
                 f"{rows[-1]['load_average_after']}." if rows else "No runs.")
    out.with_suffix(".md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
