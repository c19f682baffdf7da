"""``parksim build-nets``: regenerate the SUMO network of every scenario (SPEC section 6)."""

from __future__ import annotations

import argparse
from pathlib import Path


def cmd_build_nets(args: argparse.Namespace) -> int:
    from parksim.sumo.netgen import build_all

    for files in build_all(args.scenarios, args.out):
        n_areas = files.additional.read_text().count("<parkingArea ")
        print(f"{files.name:<16} {files.net}  ({n_areas} parking areas)")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    from parksim.sumo.netgen import NETS_DIR, SCENARIOS_DIR

    build = sub.add_parser("build-nets", help="regenerate the SUMO nets of every scenario")
    build.add_argument(
        "--scenarios",
        type=Path,
        default=SCENARIOS_DIR,
        help=f"folder of scenario files (default {SCENARIOS_DIR.name}/)",
    )
    build.add_argument(
        "--out",
        type=Path,
        default=NETS_DIR,
        help=f"output folder, one subfolder per scenario (default {NETS_DIR.name}/)",
    )
    build.set_defaults(func=cmd_build_nets)
