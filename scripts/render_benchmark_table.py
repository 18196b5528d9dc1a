#!/usr/bin/env python3
"""Records the machine load in the render benchmark's JSON and prints benchmarks/results/render.md.

Usage: render_benchmark_table.py render.json "LOAD_BEFORE" "LOAD_AFTER"  (the `uptime` load averages)
"""
import json
import sys

HEADER = """# Simulator rendering throughput

`benchmarks/render_bench.cpp` (`mvp_bench --benchmark_filter=Render`, run from the project root by
`scripts/run_benchmarks.sh`): the demo site, default appearance (textures, labels with label noise, no motion
blur, no supersampling), both cameras at 736x720 (`resolution_scale` 0.5), all cores; one item = one image
pair. CPU is the whole process (all threads). Targets (issue #6): >= 10 pairs/s rendering, >= 5 with PNGs.
The machine is shared, so the load average is part of the result: on 2 cores a load of 4 halves the
throughput; CPU per pair is the load-independent number (2 cores / CPU per pair bounds the unloaded rate).
Before the packet renderer (one rtcIntersect1 ray per pixel, full texture octaves everywhere, serial label
noise; 2026-12-13, load 7-9): 1.36 pairs/s rendering, 1.33 with PNGs.
"""


def main(path, load_before, load_after):
    with open(path) as f:
        data = json.load(f)
    context = data.setdefault("context", {})
    context["load_average_before"] = load_before
    context["load_average_after"] = load_after
    with open(path, "w") as f:
        json.dump(data, f, indent=2)
    print(HEADER)
    print(f"Recorded {context.get('date', '?')} on {context.get('num_cpus', '?')} CPUs; load average (1, 5, 15 min) "
          f"{load_before} before, {load_after} after.\n")
    print("| benchmark | wall per pair | CPU per pair | pairs/s |")
    print("|---|---:|---:|---:|")
    for b in data.get("benchmarks", []):
        name = b.get("run_name", b["name"]).split("/")[0]
        print(f"| {name} | {b['real_time']:.0f} {b['time_unit']} | {b['cpu_time']:.0f} {b['time_unit']} "
              f"| {b['items_per_second']:.2f} |")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3])
