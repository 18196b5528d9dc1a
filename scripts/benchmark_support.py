"""What the benchmark scripts share: running a command visibly, reading a suite, rendering its datasets
once into a cache folder."""
import json
import os
import pathlib
import subprocess

import yaml

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEFAULT_CACHE = os.path.expanduser("~/.cache/mvp-slam/vio")


def run(command):
    print("+", " ".join(str(c) for c in command), flush=True)
    subprocess.run([str(c) for c in command], check=True)


def load_suite(path, subset=""):
    """The suite's YAML and its scenarios (optionally only those named in the comma-separated subset)."""
    suite = yaml.safe_load(pathlib.Path(path).read_text())
    scenarios = suite["scenarios"]
    if subset:
        scenarios = [s for s in scenarios if s in subset.split(",")]
    return suite, scenarios


def dataset(binary, cache, scenario, seed=None):
    """The scenario's rendered dataset folder in the cache, rendered when missing: <scenario> with the
    scenario's own seed, <scenario>__seed<N> with seed N."""
    folder = pathlib.Path(cache) / (scenario if seed is None else f"{scenario}__seed{seed}")
    if not (folder / "groundtruth.tum").exists():
        run([binary, "simulate", "--scenario", scenario, "--out", folder, *([] if seed is None else ["--seed", seed])])
    return folder


def fmt(value, digits=3):
    """A number for a markdown table; '-' when missing."""
    return "-" if value is None else f"{value:.{digits}f}"


def write_results(out, result, lines):
    """`result` as <out>.json and the table `lines` as <out>.md (folders made), the table also printed."""
    out = pathlib.Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.with_suffix(".json").write_text(json.dumps(result, indent=1) + "\n")
    out.with_suffix(".md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
