#!/usr/bin/env python3
"""Markdown table (median times) from a Google Benchmark JSON file."""
import json
import sys


def main(path):
    with open(path) as f:
        data = json.load(f)
    context = data.get("context", {})
    print(f"Recorded {context.get('date', '?')} on {context.get('num_cpus', '?')} CPUs "
          f"({context.get('mhz_per_cpu', '?')} MHz), build {context.get('library_build_type', '?')}.\n")
    print("| benchmark | median time | unit |")
    print("|---|---:|---|")
    for b in data.get("benchmarks", []):
        if b.get("aggregate_name", "median") != "median":
            continue
        name = b.get("run_name", b["name"])
        print(f"| {name} | {b['real_time']:.3f} | {b['time_unit']} |")


if __name__ == "__main__":
    main(sys.argv[1])
