"""Sweep throughput: episodes per second with the exact guarded planner on the paper's 180-spot
lot (scenarios/paper_ivc.toml, 42 free spots), at 1 and 2 local workers, on the graph backend
and (where parksim.sumo is installed) the SUMO backend.

    python bench/sweep.py [--episodes 2000] [--sumo-episodes 40] [--out results/bench/sweep.csv]

Times are wall-clock for a whole sweep into a fresh CSV, pool start-up included; "per worker"
divides by the workers. Writes the table as CSV and prints it.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from parksim import __version__  # noqa: E402
from parksim.experiments import plan_sweep, run_sweep  # noqa: E402
from parksim.experiments.plan import sumo_available  # noqa: E402
from parksim.experiments.store import read_results  # noqa: E402

SCENARIO = ROOT / "scenarios" / "paper_ivc.toml"


def bench(backend: str, workers: int, episodes: int) -> dict:
    plan = plan_sweep(
        SCENARIO,
        strategies=["guarded"],
        seeds=f"0..{episodes - 1}",
        backend=backend,
        workers=workers,
        solver="exact",
    )
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "bench.csv"
        start = time.perf_counter()
        report = run_sweep(plan, out, progress=False)
        wall = time.perf_counter() - start
        frame = read_results(out)
    rate = report.ran / wall
    return dict(
        backend=backend,
        strategy="guarded",
        solver="exact",
        scenario=SCENARIO.name,
        workers=workers,
        episodes=report.ran,
        errors=report.errors,
        wall_s=round(wall, 3),
        episodes_per_s=round(rate, 1),
        per_worker=round(rate / workers, 1),
        planner_ms_mean=round(float(frame["planner_ms_mean"].mean()), 4),
        cycles_mean=round(float(frame["cycles"].mean()), 2),
        cpus=os.cpu_count(),
        python=platform.python_version(),
        parksim_version=__version__,
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=2000, help="graph episodes per run")
    parser.add_argument("--sumo-episodes", type=int, default=40, help="SUMO episodes per run")
    parser.add_argument("--workers", default="1,2", help="worker counts, e.g. 1,2")
    parser.add_argument("--out", default=str(ROOT / "results" / "bench" / "sweep.csv"))
    args = parser.parse_args(argv)
    counts = [int(w) for w in args.workers.split(",")]
    rows = [bench("graph", w, args.episodes) for w in counts]
    if sumo_available():
        rows += [bench("sumo", w, args.sumo_episodes) for w in counts]
    else:
        print("SUMO backend: skipped (parksim.sumo is not installed here)", file=sys.stderr)
    table = pd.DataFrame(rows)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(args.out, index=False)
    print(
        table[
            [
                "backend",
                "workers",
                "episodes",
                "errors",
                "wall_s",
                "episodes_per_s",
                "per_worker",
                "planner_ms_mean",
                "cycles_mean",
            ]
        ].to_string(index=False)
    )
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
