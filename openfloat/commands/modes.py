"""``openfloat modes DECK [--json] [--rpm RPM]``: natural frequencies of the linearised structure
(with hydrostatics, added mass and mooring stiffness when the deck is floating); see
openfloat.analysis.modes. JSON: a list of {frequency_hz, damping_ratio, label, added_mass, iterations};
``--added-mass infinite`` gives the state-space modes with A_inf instead of A(w_n). A spinning rotor
(the deck's initial rotor speed or ``--rpm``) gives the multi-blade-coordinate modes of
``openfloat linearize --wind`` at the deck's steady wind, or a refusal that points there."""

from __future__ import annotations

import json


def cmd_modes(args) -> int:
    from openfloat.analysis.modes import format_table, modes

    result = modes(args.deck, rotor_speed_rpm=args.rpm, n_max=args.n, added_mass=args.added_mass)
    if args.json:
        print(json.dumps([{"frequency_hz": m["frequency_hz"], "damping_ratio": m["damping_ratio"],
                           "label": m["label"], "added_mass": m["added_mass"], "iterations": m["iterations"]}
                          for m in result], indent=1))
    else:
        print(format_table(result))
    return 0


def register(subparsers) -> None:
    p = subparsers.add_parser("modes", help="natural frequencies and mode labels of the linearised structure")
    p.add_argument("deck")
    p.add_argument("--json", action="store_true", help="print a JSON list of {frequency_hz, damping_ratio, label}")
    p.add_argument("--rpm", type=float, default=None,
                   help="rotor speed [rpm] (default: the deck's initial rotor speed; spinning: multi-blade "
                        "coordinates about the operating point, as `openfloat linearize --wind`)")
    p.add_argument("-n", type=int, default=None, help="print only the n lowest modes")
    p.add_argument("--added-mass", choices=("frequency", "infinite"), default="frequency",
                   help="floating decks: A(w_n), B(w_n) iterated at each mode's frequency (default) or the "
                        "infinite-frequency added mass A_inf of the state space")
    p.set_defaults(func=cmd_modes)
