"""What the benchmark scripts share: running a command visibly, reading a suite, rendering its datasets
once into a cache folder."""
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


def dataset(binary, cache, scenario):
    """The scenario's rendered dataset folder in the cache, rendered when missing."""
    folder = pathlib.Path(cache) / scenario
    if not (folder / "groundtruth.tum").exists():
        run([binary, "simulate", "--scenario", scenario, "--out", folder])
    return folder
