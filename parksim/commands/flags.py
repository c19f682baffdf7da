"""Flags that several subcommands share, declared once."""

from __future__ import annotations

import argparse


def add_output_flags(parser: argparse.ArgumentParser, rows: str) -> None:
    """``--out``, ``--resume``, ``--overwrite``, ``--no-plot``: where a sweep writes, and the
    consent to go on with, or replace, what is there."""
    parser.add_argument("--out", required=True, metavar="NAME.csv", help=rows)
    parser.add_argument(
        "--resume", action="store_true", help="keep the CSV's rows and run only the missing ones"
    )
    parser.add_argument("--overwrite", action="store_true", help="start the files again")
    parser.add_argument("--no-plot", action="store_true", help="skip the pictures")


def add_mix_flags(parser: argparse.ArgumentParser, rest_default: str | None = "meek") -> None:
    """The strategy mixes of a population: a list, or one strategy's share swept."""
    parser.add_argument(
        "--mix", action="append", help="a mix, e.g. guarded=0.2,prudent=0.8 (repeat for more)"
    )
    parser.add_argument(
        "--penetration",
        metavar="NAME=A..B:STEP",
        help="one strategy's share, e.g. guarded=0..1:0.1",
    )
    parser.add_argument(
        "--rest",
        default=rest_default,
        help="with --penetration: who the others are (default "
        + (rest_default or "the scenario's sweep.rest")
        + ")",
    )
    parser.add_argument("--baseline", help="the strategy the paired differences are against")
