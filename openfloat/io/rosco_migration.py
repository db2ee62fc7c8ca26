"""DISCON.IN files written for an older ROSCO, brought to the installed ROSCO's input set.

ROSCO changed some inputs between versions; a user's DISCON.IN written for, say, ROSCO 2.6 then stops the
installed ROSCO 2.10 at its first call ("Missing or default values are not allowed for
F_VSRefSpdCornerFreq"). ROSCO's own converter (``rosco.toolbox.tune.update_discon_version``) handles this
with a few rules that need no re-tuning; the same rules are applied here:

1. ``VS_ConstPower`` (split from ``VS_ControlMode`` in 2.9): old VS_ControlMode 0 -> 1 + VS_ConstPower 0,
   1 -> 1 + 1, 2 -> 2 + 0, 3 -> 2 + 1.
2. ``F_NumNotchFilts`` (notch filters as lists, 2.6 -> 2.7): F_NotchType 0 -> no filter; else one filter
   with F_NotchFreqs = F_NotchCornerFreq and F_NotchBetaNum/Den = F_NotchBetaNumDen, applied to the
   generator speed (F_NotchType 1 or 3: F_GenSpdNotch_N 1, F_GenSpdNotch_Ind 1) and/or the tower-top
   motion (2 or 3: F_TwrTopNotch_N 1, F_TwrTopNotch_Ind 1).
3. ``Ind_BldPitch`` became one column per blade: a scalar x -> x x x.
4. ``F_VSRefSpdCornerFreq`` (2.10: the reference speed is filtered, not the wind-speed estimate): the
   old F_WECornerFreq.

Inputs ROSCO has defaults for are left to it (it prints "Using default value" for each). The migrated copy
is a new file (the user's file is never changed); the list of what was changed is returned for the run to
announce.
"""

from __future__ import annotations

import re
from pathlib import Path

from openfloat.io.discon_in import patch_discon_in, read_discon_in

_VERSION = re.compile(r"ROSCO version\s+([0-9]+(?:\.[0-9]+)*)", re.I)


def rosco_file_version(path: str | Path) -> tuple[int, ...] | None:
    """ROSCO version a DISCON.IN says it was written for (its banner), or None."""
    head = "\n".join(Path(path).read_text(errors="replace").splitlines()[:5])
    m = _VERSION.search(head)
    return tuple(int(x) for x in m.group(1).split(".")) if m else None


def installed_rosco_version() -> tuple[int, ...] | None:
    import importlib.metadata

    try:
        return tuple(int(x) for x in re.findall(r"\d+", importlib.metadata.version("rosco"))[:3])
    except importlib.metadata.PackageNotFoundError:
        return None


def migration_updates(params: dict) -> dict:
    """The keys (new or changed) that ROSCO's version-update rules give for the parameters ``params``."""
    new: dict = {}
    if "VS_ConstPower" not in params and "VS_ControlMode" in params:
        mode = int(params["VS_ControlMode"])
        new["VS_ControlMode"], new["VS_ConstPower"] = {0: (1, 0), 1: (1, 1), 2: (2, 0), 3: (2, 1)}.get(mode, (mode, 0))
    if "F_NumNotchFilts" not in params and "F_NotchType" in params:
        kind = int(params["F_NotchType"])
        if kind == 0:
            new["F_NumNotchFilts"] = 0
        else:
            num_den = params.get("F_NotchBetaNumDen", [0.0, 0.25])
            new.update(F_NumNotchFilts=1, F_NotchFreqs=[params.get("F_NotchCornerFreq", 0.0)],
                       F_NotchBetaNum=[num_den[0]], F_NotchBetaDen=[num_den[1]])
            if kind in (1, 3):
                new.update(F_GenSpdNotch_N=1, F_GenSpdNotch_Ind=[1])
            if kind in (2, 3):
                new.update(F_TwrTopNotch_N=1, F_TwrTopNotch_Ind=[1])
    ind = params.get("Ind_BldPitch")
    if ind is not None and not isinstance(ind, (list, tuple)):
        new["Ind_BldPitch"] = [ind] * 3
    if "F_VSRefSpdCornerFreq" not in params and "F_WECornerFreq" in params:
        new["F_VSRefSpdCornerFreq"] = params["F_WECornerFreq"]
    return new


def needs_migration(path: str | Path) -> bool:
    """True when the file says it was written for an older ROSCO than the installed one."""
    written, installed = rosco_file_version(path), installed_rosco_version()
    return written is not None and installed is not None and written < installed


def migrate_discon_in(src: str | Path, dst: str | Path, overrides: dict | None = None) -> tuple[Path, dict]:
    """Write ``dst``: ``src`` with ROSCO's version-update rules applied (and ``overrides`` on top).
    Returns (dst, the keys set by the rules)."""
    params = read_discon_in(src)
    updates = migration_updates(params)
    changed = {k: v for k, v in updates.items() if k in params}
    added = {k: v for k, v in updates.items() if k not in params}
    out = patch_discon_in(src, dst, {**changed, **(overrides or {})}, additions=added)
    return out, updates
