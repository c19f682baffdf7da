"""SUMO's own outputs of an episode (tripinfo, stops, fcd, emissions) and further SUMO options.

``--sumo-output tripinfo,stops,fcd,emissions`` asks SUMO to write its XML outputs; each episode
names its files with SUMO's ``--output-prefix``: ``<folder>/<scenario>_<strategy>_<occupancy>_
<seed>.tripinfo.xml``. ``--sumo-args "..."`` passes further options to SUMO, except those parksim
sets itself (the net, the additional files, the step, the seed, ...), which are refused.
"""

from __future__ import annotations

import shlex
import subprocess
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from parksim.errors import InputError

# kind -> the SUMO options that write it (file names relative to the episode's prefix)
OUTPUT_OPTIONS: dict[str, tuple[str, ...]] = {
    "tripinfo": (
        "--tripinfo-output",
        "tripinfo.xml",
        # the episode ends with cars still parked: write them too
        "--tripinfo-output.write-unfinished",
        "true",
        "--device.emissions.probability",
        "1",
    ),
    "stops": ("--stop-output", "stops.xml", "--stop-output.write-unfinished", "true"),
    "fcd": ("--fcd-output", "fcd.xml"),
    "emissions": ("--emission-output", "emissions.xml"),
    "vehroutes": (
        "--vehroute-output",
        "vehroutes.xml",
        "--vehroute-output.write-unfinished",
        "true",
    ),
}
OUTPUT_KINDS: tuple[str, ...] = tuple(OUTPUT_OPTIONS)

# options parksim sets for every episode (long names; short aliases below)
CONTROLLED = frozenset(
    {
        "net-file",
        "additional-files",
        "route-files",
        "configuration-file",
        "step-length",
        "seed",
        "random",
        "begin",
        "end",
        "time-to-teleport",
        "output-prefix",
        "remote-port",
        "num-clients",
        "start",
        "quit-on-end",
        "load-state",
        "save-configuration",
        "save-template",
    }
)
SHORT = {
    "-n": "net-file",
    "-a": "additional-files",
    "-r": "route-files",
    "-c": "configuration-file",
    "-b": "begin",
    "-e": "end",
}


class SumoOutputError(InputError):
    """SUMO outputs or options that cannot be used as asked (the message says which)."""


def parse_kinds(text: str | Sequence[str], where: str = "--sumo-output") -> tuple[str, ...]:
    """'tripinfo,stops' (or a sequence) -> the output kinds, each once, in the order given."""
    items = [p.strip() for p in text.split(",")] if isinstance(text, str) else list(text)
    items = [p for p in items if p]
    if not items:
        raise SumoOutputError(f"{where}: expected some of {', '.join(OUTPUT_KINDS)}")
    for item in items:
        if item not in OUTPUT_OPTIONS:
            raise SumoOutputError(
                f"{where}: unknown output {item!r}; choose from {', '.join(OUTPUT_KINDS)}"
            )
    return tuple(dict.fromkeys(items))


def _option_name(token: str) -> str | None:
    if token in SHORT:
        return SHORT[token]
    if token.startswith("--"):
        return token[2:].split("=", 1)[0]
    return None


def parse_sumo_args(text: str | Sequence[str], where: str = "--sumo-args") -> tuple[str, ...]:
    """Further SUMO options, split as a shell would; refuses those parksim sets itself and
    the outputs ``--sumo-output`` names."""
    try:
        tokens = shlex.split(text) if isinstance(text, str) else [str(t) for t in text]
    except ValueError as err:
        raise SumoOutputError(f"{where}: cannot split {text!r} ({err})") from None
    if tokens and not tokens[0].startswith("-"):
        raise SumoOutputError(f"{where}: expected SUMO options (--name value), got {tokens[0]!r}")
    for token in tokens:
        name = _option_name(token)
        if name in CONTROLLED:
            raise SumoOutputError(
                f"{where}: --{name} is set by parksim for every episode; leave it out"
            )
    return tuple(tokens)


@dataclass(frozen=True)
class SumoOutputs:
    """What SUMO writes for each episode, where, and the further options it runs with."""

    folder: Path
    kinds: tuple[str, ...] = ()
    extra_args: tuple[str, ...] = ()

    def args(self, label: str) -> list[str]:
        """The SUMO options of one episode (its files named by ``label``)."""
        out: list[str] = []
        if self.kinds:
            out += ["--output-prefix", f"{self.folder / label}."]
            for kind in self.kinds:
                out += OUTPUT_OPTIONS[kind]
        return out + list(self.extra_args)

    def files(self, label: str) -> list[Path]:
        """The files one episode writes."""
        return [self.folder / f"{label}.{OUTPUT_OPTIONS[k][1]}" for k in self.kinds]

    def check(self, net: Path) -> None:
        """Ask SUMO once whether it accepts the options (an empty run on ``net``), so a typo is
        one line now, not an error row per episode."""
        if not self.extra_args:
            return
        import sumolib

        done = subprocess.run(
            [
                sumolib.checkBinary("sumo"),
                "-n",
                str(net),
                *self.extra_args,
                "--end",
                "0",
                "--no-step-log",
                "true",
            ],
            capture_output=True,
            text=True,
            timeout=60,
        )
        errors = [ln.strip() for ln in done.stderr.splitlines() if ln.strip()]
        if done.returncode != 0:
            detail = " ".join(errors[:2]) if errors else f"exit code {done.returncode}"
            raise SumoOutputError(f"--sumo-args: SUMO refuses them: {detail}")


def sumo_outputs(
    folder: str | Path, kinds: str | Sequence[str] = (), sumo_args: str | Sequence[str] = ()
) -> SumoOutputs:
    """The outputs and options of ``--sumo-output`` and ``--sumo-args``, checked."""
    chosen = parse_kinds(kinds) if kinds else ()
    extra = parse_sumo_args(sumo_args) if sumo_args else ()
    named = {OUTPUT_OPTIONS[k][0][2:] for k in chosen}
    for token in extra:
        if _option_name(token) in named:
            raise SumoOutputError(
                f"--sumo-args: {token.split('=', 1)[0]} is what --sumo-output writes; name it once"
            )
    return SumoOutputs(Path(folder), chosen, extra)


def episode_label(scenario, strategies: Sequence[str], seed: int) -> str:
    """The file prefix of an episode: scenario, strategy, occupancy (when swept), seed."""
    parts = [scenario.name, "+".join(strategies)]
    spec = scenario.occupancy
    if getattr(spec, "mode", "") == "random" and getattr(spec, "free_fraction", None) is not None:
        parts.append(f"occ{1.0 - spec.free_fraction:g}")
    parts.append(f"seed{int(seed)}")
    return "_".join(parts)
