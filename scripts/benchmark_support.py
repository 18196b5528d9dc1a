"""What the benchmark scripts share: running a command visibly, reading a suite, rendering its datasets
once into a cache folder."""
import json
import os
import pathlib
import shutil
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


def _digest(folder):
    """The simulator's digest a finished render carries in its scenario.json (None when unfinished or
    rendered before renders carried one)."""
    try:
        return json.loads((folder / "scenario.json").read_text()).get("digest")
    except (OSError, ValueError):
        return None


def dataset(binary, cache, scenario, seed=None):
    """The scenario's rendered dataset folder in the cache, rendered when missing: <scenario> with the
    scenario's own seed, <scenario>__seed<N> with seed N. A cached render whose digest (motion, IMU, site and
    a dozen frames' pixels) differs from what the simulator makes now, or that never finished, is stale and
    rendered again."""
    folder = pathlib.Path(cache) / (scenario if seed is None else f"{scenario}__seed{seed}")
    seed_args = [] if seed is None else ["--seed", seed]
    if folder.exists():
        cached = _digest(folder)
        if cached and cached == subprocess.run(
                [str(c) for c in [binary, "-q", "simulate", "--scenario", scenario, "--digest", *seed_args]],
                check=True, capture_output=True, text=True).stdout.strip():
            return folder
        why = "the simulator now makes another one" if cached else "unfinished, or older than render digests"
        print(f"{folder}: stale render ({why}), rendering again", flush=True)
        shutil.rmtree(folder)
    run([binary, "simulate", "--scenario", scenario, "--out", folder, *seed_args])
    return folder


def done_on(run_file, data):
    """Whether a run's output file exists and was written after its dataset was rendered (a run of a
    render since replaced is redone)."""
    run_file = pathlib.Path(run_file)
    return run_file.exists() and run_file.stat().st_mtime >= (pathlib.Path(data) / "groundtruth.tum").stat().st_mtime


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
