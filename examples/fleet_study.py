"""A fleet study on a Dask cluster: 500 wheel flats × 20 speeds × 3 loads (30 000 runs).

    pip install "./crates/railnoise-py[distributed]"
    python examples/fleet_study.py [--flats 500] [--scheduler tcp://host:8786] [--out fleet.csv]

The fleet is synthetic, drawn with a fixed seed from stated distributions, standing in for
the flats a network's wheel-impact detectors report:

* depth d: log-normal with median 0.8 mm and shape σ = 0.5 (most flats shallow, a few deep),
  clipped to 0.1–2.5 mm;
* length: that of a new flat of the same depth, √(8 r d) with the wheel radius r = 0.46 m,
  times a rounding factor drawn uniformly from 1.0–1.5, since wear rounds a flat and
  lengthens it (the paper's 2 mm rounded flat is 121 mm long, 1.41 times the 85.8 mm of the
  new one); every flat is a rounded flat.

Each flat runs on the wheel, contact and track of scenarios/flats-fig13.toml at 10–200 km/h
and 25, 50 and 100 kN. Without --scheduler the study runs on a LocalCluster of two worker
processes on this machine; with it, on that cluster (every worker needs railnoise installed).
The table is written to --out and the worst cases printed.
"""

import argparse
import math
import random
import time
from pathlib import Path

import railnoise
import railnoise.distributed

REPO = Path(__file__).resolve().parents[1]
RADIUS_M = 0.46


def fleet(count: int, seed: int = 2002) -> list:
    """`count` rounded flats drawn as the module's docstring states."""
    draw = random.Random(seed)
    flats = []
    for number in range(count):
        depth_mm = round(min(max(draw.lognormvariate(math.log(0.8), 0.5), 0.1), 2.5), 3)
        new_length_mm = math.sqrt(8 * RADIUS_M * depth_mm * 1e-3) * 1e3
        # Rounded up to 0.1 mm, so that the flat is never shorter than the new one.
        length_mm = math.ceil(new_length_mm * draw.uniform(1.0, 1.5) * 10) / 10
        flats.append({
            "kind": "rounded-flat",
            "depth_mm": depth_mm,
            "length_mm": length_mm,
            "name": f"wheel {number:04d}",
        })
    return flats


def main():
    parser = argparse.ArgumentParser(description="A fleet study on a Dask cluster.")
    parser.add_argument("--flats", type=int, default=500)
    parser.add_argument("--scheduler", help="address of a running Dask scheduler")
    parser.add_argument("--out", default="fleet.csv")
    args = parser.parse_args()
    from dask.distributed import Client, LocalCluster

    cluster = None if args.scheduler else LocalCluster(n_workers=2, threads_per_worker=1)
    client = Client(args.scheduler or cluster)
    print(f"cluster: {client}")
    scenario = railnoise.Scenario.from_toml(REPO / "scenarios" / "flats-fig13.toml")
    speeds = list(range(10, 210, 10))
    loads = [25.0, 50.0, 100.0]
    start = time.perf_counter()
    table = railnoise.distributed.sweep(client, scenario, speeds, loads, defects=fleet(args.flats))
    seconds = time.perf_counter() - start
    table.to_csv(args.out, index=False)
    print(f"{len(table)} runs in {seconds:.1f} s; wrote {args.out}")
    worst = table.sort_values("peak_force_kn", ascending=False).head(5)
    print(worst[["defect", "speed_kmh", "load_kn", "peak_force_kn", "peak_ratio"]].to_string(index=False))
    client.close()
    if cluster is not None:
        cluster.close()


if __name__ == "__main__":
    main()
