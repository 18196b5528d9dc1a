#!/usr/bin/env python3
"""Robustness to the initial pose (issue 11): every scenario of a suite with its `init_pose.tum` moved
exactly `--xy` metres in a seeded random direction and turned `--yaw` degrees either way, the rendered
images and IMU unchanged, run deterministically with each config; Localization APE (2D, plan frame)
against the 0.30 m bar. Writes a JSON and a markdown table; finished runs are kept (resumable).

  python3 scripts/init_pose_benchmark.py [--suite benchmarks/suites/plan_replays.yaml]
      [--configs full:configs/full.yaml,...] [--seeds 1] [--xy 0.5] [--yaw 5]
      [--out benchmarks/results/init_pose_robustness]

The perturbed dataset is a folder of links to the rendered one with its own init_pose.tum, so no clip is
rendered again; the error is the simulator's `init_pose_error: {xy_m, yaw_deg}` (docs/scenarios.md),
drawn here instead of at render time.
"""
import argparse
import math
import pathlib
import random
import sys

from benchmark_support import DEFAULT_CACHE, ROOT, dataset, fmt, load_suite, write_results
from plan_benchmark import run_and_score

DEFAULT_CONFIGS = ("full:configs/full.yaml,uncertain_init_pose:configs/ablations/uncertain_init_pose.yaml,"
                   "no_plan:configs/ablations/no_plan.yaml")


def quaternion_product(a, b):
    """Hamilton product of (x, y, z, w) quaternions."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def perturbed_init_pose(text, xy_m, yaw_deg, seed):
    """init_pose.tum's pose moved xy_m in a random horizontal direction and yawed yaw_deg either way."""
    rows = [line for line in text.splitlines() if line.strip() and not line.startswith("#")]
    if len(rows) != 1 or len(rows[0].split()) != 8:
        raise ValueError("init_pose.tum: expected one pose line 't x y z qx qy qz qw'")
    t, x, y, z, *q = rows[0].split()
    rng = random.Random(seed)
    heading = rng.uniform(0.0, 2.0 * math.pi)
    yaw = math.radians(yaw_deg) * rng.choice((-1.0, 1.0))
    turn = (0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))
    q = quaternion_product(turn, tuple(float(v) for v in q))
    x, y = float(x) + xy_m * math.cos(heading), float(y) + xy_m * math.sin(heading)
    return ("# timestamp tx ty tz qx qy qz qw\n" +
            " ".join([t, repr(x), repr(y), z] + [repr(v) for v in q]) + "\n")


def perturbed_dataset(source, folder, xy_m, yaw_deg, seed):
    """A folder of links to the rendered dataset's entries with a perturbed init_pose.tum of its own."""
    folder.mkdir(parents=True, exist_ok=True)
    for entry in source.iterdir():
        link = folder / entry.name
        if entry.name != "init_pose.tum" and not link.exists():
            link.symlink_to(entry.resolve())
    pose = perturbed_init_pose((source / "init_pose.tum").read_text(), xy_m, yaw_deg, seed)
    (folder / "init_pose.tum").write_text(pose)
    return folder


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suite", default=str(ROOT / "benchmarks/suites/plan_replays.yaml"))
    parser.add_argument("--scenarios", default="", help="comma-separated subset of the suite's scenarios")
    parser.add_argument("--configs", default=DEFAULT_CONFIGS, help="comma-separated name:path (relative to the repository)")
    parser.add_argument("--seeds", default="1", help="comma-separated perturbation seeds")
    parser.add_argument("--xy", type=float, default=0.5, help="position error (m)")
    parser.add_argument("--yaw", type=float, default=5.0, help="yaw error (deg)")
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--cache", default=DEFAULT_CACHE)
    parser.add_argument("--out", default=str(ROOT / "benchmarks/results/init_pose_robustness"))
    args = parser.parse_args()

    suite, scenarios = load_suite(pathlib.Path(args.suite).resolve(), args.scenarios)
    configs = dict(item.split(":", 1) for item in args.configs.split(","))
    binary = pathlib.Path(args.build) / "bin" / "mvp_slam"
    cache = pathlib.Path(args.cache)
    tag = f"xy{args.xy:g}_yaw{args.yaw:g}"

    rows = []
    for scenario in scenarios:
        source = dataset(binary, cache, scenario)
        for seed in (int(s) for s in args.seeds.split(",")):
            data = perturbed_dataset(source, cache / "init_error" / f"{scenario}__{tag}_seed{seed}", args.xy, args.yaw, seed)
            for name, config in configs.items():
                run_dir = cache / "runs" / f"{scenario}__{tag}_seed{seed}__{name}_{suite['clip_s']}s__deterministic"
                score = run_and_score(binary, ROOT / config, data, run_dir, suite["clip_s"], ["--set", "pipeline.threads=0"])
                rows.append({"scenario": scenario, "seed": seed, "config": name, **score})

    means = {name: sum(r["ape_2d_rmse_m"] for r in rows if r["config"] == name) / max(1, sum(r["config"] == name for r in rows))
             for name in configs}
    result = {"suite": str(pathlib.Path(args.suite).resolve().relative_to(ROOT)), "clip_s": suite["clip_s"],
              "init_pose_error": {"xy_m": args.xy, "yaw_deg": args.yaw}, "runs": rows, "mean_ape_2d_rmse_m": means}
    lines = [f"Initial pose off by {args.xy:g} m and {args.yaw:g} deg (`init_pose.tum` perturbed, seeds {args.seeds}), "
             f"suite `{result['suite']}`, first {suite['clip_s']} s, deterministic (pipeline.threads 0):", "",
             "| scenario | seed | config | APE 2D plan (m) | APE 3D (m) | matching P / R | committed |",
             "|---|---:|---|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['scenario']} | {r['seed']} | {r['config']} | {fmt(r['ape_2d_rmse_m'])} | {fmt(r['ape_3d_rmse_m'])} | "
                     f"{fmt(r['matching_precision'], 2)} / {fmt(r['matching_recall'], 2)} | {r['committed']} |")
    lines += ["", "| config | mean APE 2D (m) |", "|---|---:|"] + [f"| {n} | {fmt(m)} |" for n, m in means.items()]
    write_results(args.out, result, lines)
    return 0


if __name__ == "__main__":
    sys.exit(main())
