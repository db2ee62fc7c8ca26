"""AeroDyn 15 main file -> the deck's ``aero`` section (model ``bem``).

The rotor reads the AeroDyn main, blade and airfoil files itself (:func:`openfloat.io.aerodyn.read_aerodyn`,
which also reads the AeroDyn <= v3 switch names in their own meaning). What maps to what:

| AeroDyn | openfloat |
|---|---|
| Wake_Mod (v3 WakeMod) 0 / 1 | aero.induction false / true (BEM with the file's TipLoss, HubLoss, TanInd, AIDrag, TIDrag) |
| Wake_Mod 3 (OLAF) | refused: no free-vortex wake |
| DBEMT_Mod (v3 WakeMod 2) | not modelled: quasi-steady induction (listed as dropped, printed at the run) |
| Skew_Mod (v3 SkewMod) | aero.skew (Pitt/Peters skewed-wake correction) |
| UA_Mod (v3 AFAeroMod/UAMod) | aero.unsteady 'file' (2 -> B-L steady state, 3 -> its steady state; docs/theory/aero.md) |
| TwrPotent 0/1/2 | aero.tower_influence 'file' (none / potential / potential with Bak) |
| TwrShadow 1/2 | not modelled (listed as dropped) |
| TwrAero | aero.tower_drag 'file' |
| AirDens ("default" in v5: the .fst AirDens) | aero.air_density |
"""

from __future__ import annotations

from .context import FstContext, ModuleFile

_IGNORED = {
    "Echo": "echo files are not written",
    "DTAero": "AeroDyn's own step: the rotor is evaluated at every coupling evaluation",
    "CompAA": "no aeroacoustics", "AA_InputFile": "no aeroacoustics",
    "FrozenWake": "linearisation option (openfloat linearize)",
    "CavitCheck": "no cavitation check (MHK only)",
    "SumPrint": "no .sum file", "NBlOuts": "blade-node gage channels: aero.node_channels",
    "BldNd_BladesOut": "no AeroDyn nodal outputs (aero.node_channels gives per-node channels)",
    "IndToler": "openfloat's BEM solves the residual to machine precision",
    "MaxIter": "openfloat's BEM uses a bracketed root solve",
    "SectAvg": "no sector averaging of the inflow", "SectAvgWeighting": "no sector averaging",
    "SectAvgNPsi": "no sector averaging", "SectAvgPsiBwd": "no sector averaging", "SectAvgPsiFwd": "no sector averaging",
    "SkewMomCorr": "no skewed momentum correction (Pitt/Peters on the induction only)",
    "SkewRedistr_Mod": "Pitt/Peters redistribution with the default factor",
    "SkewRedistrFactor": "Pitt/Peters redistribution with the default factor 15 pi / 32",
    "SkewModFactor": "Pitt/Peters with the default factor 15 pi / 32",
    "UAStartRad": "UA on the whole blade", "UAEndRad": "UA on the whole blade",
}


def _int(mf: ModuleFile, *keys, default=None):
    for k in keys:
        if mf.has(k):
            v = mf.raw(k)
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                return int(v), k
    return default, None


def map_aerodyn(ctx: FstContext, ad: ModuleFile, ed: ModuleFile, deck: dict) -> None:
    rec = ctx.record
    rec.put(deck, "aero.model", "bem", None)
    rec.put(deck, "aero.aerodyn", str(ad.path), ctx.fst.src("AeroFile"))
    rec.put(deck, "aero.elastodyn", str(ed.path), ctx.fst.src("EDFile"))
    wake, wkey = _int(ad, "Wake_Mod", "WakeMod", default=1)
    if wake == 3:
        raise ad.unsupported(wkey, 3, "0 (no induction) or 1 (BEMT); OLAF free-vortex wakes are not available")
    if wake not in (0, 1, 2):
        raise ad.unsupported(wkey, wake, "0 or 1")
    dbemt, dkey = _int(ad, "DBEMT_Mod", default=0)
    if wkey == "WakeMod" and wake == 2:      # AeroDyn <= v3: WakeMod 2 = DBEMT
        rec.drop(ad.src(wkey), 2, "dynamic BEMT (DBEMT) is not modelled: openfloat's BEM has quasi-steady "
                                  "induction (an induction lag of the order of D/U is missing)")
    elif wkey != "WakeMod" and wake == 1 and dbemt not in (0, None):
        rec.drop(ad.src(dkey), dbemt, "dynamic BEMT (DBEMT) is not modelled: openfloat's BEM has quasi-steady "
                                      "induction (an induction lag of the order of D/U is missing)")
    shadow, skey = _int(ad, "TwrShadow", default=0)
    if shadow:
        rec.drop(ad.src(skey), shadow, "tower shadow downstream of the tower (Powles/Eames) is not modelled; "
                                       "only the potential-flow dam upstream (TwrPotent)")
    bem_mod, bkey = _int(ad, "BEM_Mod", default=None)
    if bem_mod not in (None, 1):
        raise ad.unsupported(bkey, bem_mod, "1 (BEM in the rotor-disk / polar coordinate system)")
    air = ad.raw("AirDens")
    if isinstance(air, (int, float)) and not isinstance(air, bool) and air > 0:
        rec.put(deck, "aero.air_density", float(air), ad.src("AirDens"))
        rec.put(deck, "environment.air_density", float(air), ad.src("AirDens"))
    else:
        rec.put(deck, "aero.air_density", ctx.air_density, ctx.fst.src("AirDens"))
    for key, reason in _IGNORED.items():
        if ad.has(key):
            rec.drop(ad.src(key), ad.raw(key), reason, significant=False)
