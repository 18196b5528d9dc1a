#!/usr/bin/env python3
"""benchmarks/results/factors.json and factors.md from the Google Benchmark JSON of mvp_bench.

Keeps the factor benchmarks (BM_<Factor>_<Analytic|Autodiff>) and the bundle-adjustment solve, takes the
median CPU time of each (CPU time, not wall time, so a busy machine does not skew the ratios), and adds
"speedup_vs_autodiff": autodiff time / analytic time of evaluate-with-Jacobians for the hot factors."""
import json
import sys

HOT_FACTORS = {"reprojection": "Reprojection", "imu_preintegration": "ImuPreintegration"}


def median_runs(data):
    runs = {}
    for b in data.get("benchmarks", []):
        name = b.get("run_name", b["name"])
        if not (name.startswith("BM_") and ("_Analytic" in name or "_Autodiff" in name or "BundleAdjustment" in name)):
            continue
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        runs[name] = {"cpu_time": b["cpu_time"], "real_time": b["real_time"], "time_unit": b["time_unit"]}
    return runs


def main(source, json_out, md_out):
    with open(source) as f:
        data = json.load(f)
    runs = median_runs(data)
    speedups = {}
    for key, stem in HOT_FACTORS.items():
        analytic, autodiff = runs.get(f"BM_{stem}_Analytic"), runs.get(f"BM_{stem}_Autodiff")
        if analytic and autodiff:
            speedups[key] = round(autodiff["cpu_time"] / analytic["cpu_time"], 2)
    result = {"speedup_vs_autodiff": speedups, "context": data.get("context", {}), "benchmarks": runs}
    with open(json_out, "w") as f:
        json.dump(result, f, indent=2)
    with open(md_out, "w") as f:
        f.write("Factor evaluate-with-Jacobians and BA solve (medians; the BA uses 2 threads, so its wall time is the one to read).\n\n")
        f.write("| benchmark | CPU time | wall time | unit |\n|---|---:|---:|---|\n")
        for name, run in runs.items():
            f.write(f"| {name} | {run['cpu_time']:.3f} | {run['real_time']:.3f} | {run['time_unit']} |\n")
        f.write("\n| factor | speed-up of analytic Jacobians vs autodiff |\n|---|---:|\n")
        for key, value in speedups.items():
            f.write(f"| {key} | {value:.2f}x |\n")


if __name__ == "__main__":
    main(*sys.argv[1:4])
