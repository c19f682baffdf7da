"""The ``parksim keys`` table: every knob's key, kind, default, meaning and bounds."""

from __future__ import annotations

from parksim.scenario.schema import SCHEMA


def keys_table() -> str:
    """The schema as a readable table (``parksim keys``)."""
    lines = []
    for section, keys in SCHEMA.items():
        lines.append(f"[{section}]" if section else "(top level)")
        for key, spec in keys.items():
            default = "required" if spec.required else f"default {spec.default!r}"
            ruled = spec.kind in ("int", "float", "rate") or spec.choices
            rule = f" Must be {spec.expected()}." if ruled else ""
            lines.append(f"  {key:<28} {spec.kind:<11} {default}. {spec.doc}{rule}")
        lines.append("")
    return "\n".join(lines)
