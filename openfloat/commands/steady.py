"""``openfloat steady DECK --wind 5,8,11.4,15,18,25 [--rpm R --pitch P] [--json]``: the CLI wrapper of
:mod:`openfloat.analysis.steady_operating_point` (the solver, its equations and the output columns)."""

from __future__ import annotations

import json

from openfloat.analysis.steady_operating_point import (COLUMNS, RPM, UNITS, Controller,  # noqa: F401 (re-exported)
                                                       SteadySolver, controller_from_deck, steady_table)
from openfloat.core.errors import DeckError

__all__ = ["COLUMNS", "RPM", "UNITS", "Controller", "SteadySolver", "controller_from_deck", "steady_table",
           "cmd_steady", "register"]


def _parse_winds(text: str) -> list[float]:
    try:
        return [float(s) for s in text.split(",") if s.strip()]
    except ValueError:
        raise DeckError("--wind must be comma-separated numbers", key="--wind", value=text,
                        expected="e.g. 5,8,11.4,15") from None


def cmd_steady(args) -> int:
    rows = steady_table(args.deck, _parse_winds(args.wind), rpm=args.rpm, pitch=args.pitch)
    if args.json:
        out = {k: [r[k] for r in rows] for k in COLUMNS}
        out["units"] = UNITS
        print(json.dumps(out, indent=1, default=lambda v: None if v != v else v))
        return 0
    head = ("wind", "RotSpeed", "BldPitch1", "GenPwr", "RotThrust", "RotTorq", "RotPwr", "RtAeroCp", "RtTSR")
    print("  ".join(f"{h:>10s}" for h in head) + "  Region")
    print("  ".join(f"{'(' + UNITS[h] + ')':>10s}" for h in head))
    for r in rows:
        print("  ".join(f"{r[h]:10.4g}" for h in head) + f"  {r['Region']}")
    return 0


def register(subparsers) -> None:
    """Add ``openfloat steady`` to an argparse subparsers object."""
    p = subparsers.add_parser("steady", help="steady rotor operating points (rigid rotor, uniform wind)")
    p.add_argument("deck")
    p.add_argument("--wind", default="5,8,11.4,15,18,25", help="comma-separated hub wind speeds [m/s]")
    p.add_argument("--rpm", type=float, default=None, help="prescribed rotor speed [rpm] (no controller)")
    p.add_argument("--pitch", type=float, default=None, help="prescribed blade pitch [deg] (with --rpm)")
    p.add_argument("--json", action="store_true", help="print JSON columns " + ", ".join(COLUMNS))
    p.set_defaults(func=cmd_steady)
