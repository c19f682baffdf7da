"""``parksim crowd``: populations of searching vehicles swept over mixes, occupancies, seeds."""

from __future__ import annotations

import argparse
import sys

from parksim.episodes.backend import BACKENDS
from parksim.scenario.settings import DAY_S, MAX_ARRIVALS_PER_HOUR, MAX_WORKERS

# The same limits as a scenario's [traffic] keys: one arrival every 0.1 s, a day at most.
MAX_RATE_PER_HOUR = int(MAX_ARRIVALS_PER_HOUR)
MAX_DURATION_S = int(DAY_S)


def cmd_crowd(args: argparse.Namespace) -> int:
    from parksim.crowd.mixes import parse_mix, penetration
    from parksim.crowd.plots import plot_cost_by_share
    from parksim.crowd.summary import read_crowd, summarise_crowd, summary_path
    from parksim.crowd.sweep import CrowdEpisode, run_crowd_sweep, timeline_path
    from parksim.episodes.engine import check_one_rate
    from parksim.errors import BadInput
    from parksim.planners import strategy
    from parksim.scenario import load_scenario, parse_seeds

    if args.resume and args.overwrite:
        raise BadInput("--resume and --overwrite: choose one")
    if bool(args.mix) == bool(args.penetration):
        raise BadInput("give the mixes: one or more --mix, or one --penetration (not both)")
    mixes = (
        [parse_mix(m) for m in args.mix] if args.mix else penetration(args.penetration, args.rest)
    )
    for mix in mixes:
        for name, _ in mix:
            if args.backend not in strategy(name).backends:
                raise BadInput(f"{name} runs on {', '.join(strategy(name).backends)} only")
    scenario = load_scenario(args.scenario)
    check_one_rate(scenario)
    seeds = parse_seeds(args.seeds)
    occupancies = [float(x) for x in args.occupancy.split(",")]
    if any(not 0 <= o < 1 for o in occupancies):
        raise BadInput("--occupancy: fractions in [0, 1)")
    if not 0 < args.rate <= MAX_RATE_PER_HOUR:
        raise BadInput(f"--rate: expected arrivals an hour > 0 and <= {MAX_RATE_PER_HOUR:,}")
    if not 0 < args.duration <= MAX_DURATION_S:
        raise BadInput(f"--duration: expected seconds > 0 and <= {MAX_DURATION_S:,} (a day)")
    if not 1 <= args.workers <= MAX_WORKERS:
        raise BadInput(f"--workers: expected 1 to {MAX_WORKERS}")
    if not 0 <= args.informed <= 1:
        raise BadInput("--informed: a share in [0, 1]")
    del scenario  # loaded to check it before any episode runs
    episodes = [
        CrowdEpisode(
            args.scenario,
            mix,
            occ,
            seed,
            args.rate,
            args.duration,
            args.backend,
            None,
            args.informed,
        )
        for mix in mixes
        for occ in occupancies
        for seed in seeds
    ]
    print(
        f"{len(mixes)} mixes x {len(occupancies)} occupancies x {len(seeds)} seeds ="
        f" {len(episodes)} episodes on the {args.backend} backend, {args.workers} worker(s)",
        file=sys.stderr,
    )
    for done, total in run_crowd_sweep(
        episodes, args.out, args.workers, resume=args.resume, overwrite=args.overwrite
    ):
        print(f"\r{done}/{total} episodes", end="", file=sys.stderr)
    print(file=sys.stderr)
    frame = read_crowd(args.out)
    baseline = args.baseline or (parse_mix(args.rest)[0][0] if args.penetration else None)
    table = summarise_crowd(frame, baseline)
    written = [args.out, str(timeline_path(args.out)), str(summary_path(args.out))]
    table.to_csv(summary_path(args.out), index=False)
    if not args.no_plot and not table.empty:
        written.append(str(plot_cost_by_share(table, args.out)))
    cols = ["mix", "lot_occupancy", "strategy", "vehicles", "parked_share", "cost"]
    if "diff" in table:
        cols += ["diff", "diff_lo", "diff_hi"]
    print(table[cols].to_string(index=False, float_format=lambda v: f"{v:.3g}"))
    print("wrote " + ", ".join(written))
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    crowd = sub.add_parser(
        "crowd",
        help="many searching vehicles: strategy mixes x occupancies x seeds, a row per vehicle",
        description=(
            "Searching cars arrive (Poisson, --rate an hour, for --duration seconds after the"
            " warm-up), each with a strategy drawn from the mix, beside the scenario's"
            " background traffic."
        ),
    )
    crowd.add_argument("scenario", help="scenario file (.toml)")
    crowd.add_argument(
        "--mix", action="append", help="a mix, e.g. guarded=0.2,prudent=0.8 (repeat for more)"
    )
    crowd.add_argument(
        "--penetration",
        metavar="NAME=A..B:STEP",
        help="one strategy's share, e.g. guarded=0..1:0.1",
    )
    crowd.add_argument(
        "--rest", default="meek", help="with --penetration: who the others are (default meek)"
    )
    crowd.add_argument("--baseline", help="the strategy the paired differences are against")
    crowd.add_argument("--rate", type=float, default=300.0, help="searching arrivals an hour")
    crowd.add_argument(
        "--informed",
        type=float,
        default=0.0,
        help="share of the background arrivals that know a free spot (the rest search: meek)",
    )
    crowd.add_argument("--duration", type=float, default=3600.0, help="seconds of arrivals")
    crowd.add_argument("--seeds", default="0..9", help="a count N, A..B or a,b,c")
    crowd.add_argument("--occupancy", default="0.85", help="occupied fractions at the start")
    crowd.add_argument("--backend", choices=BACKENDS, default="graph")
    crowd.add_argument("--workers", type=int, default=1, help="local worker processes")
    crowd.add_argument("--out", required=True, metavar="NAME.csv", help="a row per vehicle")
    crowd.add_argument("--resume", action="store_true", help="run only the missing episodes")
    crowd.add_argument("--overwrite", action="store_true", help="start the files again")
    crowd.add_argument("--no-plot", action="store_true", help="skip the picture")
    crowd.set_defaults(func=cmd_crowd)
