"""The cost of the Python layer: the 240-case sweep from Python against the command line.

    python crates/railnoise-py/benches/sweep_overhead.py [--runs 10]

Both run in turn, `--runs` times each, in this one process's session; the fastest of each is
reported with their ratio. The command line runs end to end (process start, writing
sweep.csv, sweep_bands.csv and the plots); Python returns both tables as DataFrames. Set
RAILNOISE_CLI to the binary to compare with (default: target/release/railnoise).
"""

import argparse
import os
import subprocess
import tempfile
import time
from pathlib import Path

import railnoise

REPO = Path(__file__).resolve().parents[3]
SCENARIO = REPO / "scenarios" / "flats-fig13.toml"
SPEEDS = list(range(10, 210, 10))
LOADS = [25.0, 50.0, 100.0]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=10)
    runs = parser.parse_args().runs
    cli = os.environ.get("RAILNOISE_CLI", str(REPO / "target" / "release" / "railnoise"))
    command = [cli, "sweep", str(SCENARIO), "--speeds-kmh", "10:200:10", "--loads-kn", "25,50,100"]
    scenario = railnoise.Scenario.from_toml(SCENARIO)
    times = {"command line": [], "python": []}
    with tempfile.TemporaryDirectory() as out:
        for _ in range(runs + 1):
            start = time.perf_counter()
            subprocess.run([*command, "--out", out], check=True, capture_output=True)
            times["command line"].append(time.perf_counter() - start)
            start = time.perf_counter()
            tables = railnoise.sweep_tables(scenario, SPEEDS, LOADS, progress=False)
            times["python"].append(time.perf_counter() - start)
    assert len(tables["sweep.csv"]) == 240
    best = {name: min(values[1:]) for name, values in times.items()}  # the first is a warm-up
    for name, value in best.items():
        print(f"{name:>13}: {value * 1e3:7.1f} ms (fastest of {runs})")
    print(f"python / command line: {best['python'] / best['command line']:.2f}")


if __name__ == "__main__":
    main()
