"""AeroDyn 15 main file -> the deck's ``aero`` section (model ``bem``).

The rotor reads the AeroDyn main, blade and airfoil files itself (:func:`openfloat.io.aerodyn.read_aerodyn`,
which also reads the AeroDyn <= v3 switch names in their own meaning). What maps to what:

| AeroDyn | openfloat |
|---|---|
| Wake_Mod (v3 WakeMod) 0 / 1 | aero.induction false / true (BEM with the file's TipLoss, HubLoss, TanInd, AIDrag, TIDrag) |
| Wake_Mod 3 (OLAF) | refused: no free-vortex wake |
| DBEMT_Mod 1 / 3, tau1_const (Wake_Mod 1; v3 WakeMod 2) | aero.dynamic_inflow dbemt_constant, aero.dbemt_tau1 (3, the continuous form of the same filters, integrated exactly) |
| DBEMT_Mod 2 (Wake_Mod 1; v3 WakeMod 2) | aero.dynamic_inflow dbemt (time-dependent tau1) |
| DBEMT_Mod 0 / -1 (frozen wake: linearisation only) | aero.dynamic_inflow none |
| Skew_Mod (v3 SkewMod) | aero.skew (Pitt/Peters skewed-wake correction) |
| UA_Mod (v3 AFAeroMod/UAMod) 3 | aero.unsteady bl (B-L Minnema/Pierce with its dynamics, as AeroDyn runs it; docs/theory/tower_load_spectra.md) |
| UA_Mod, other values | aero.unsteady 'file' (2 -> B-L steady state, 4/5 HGM, 6 Oye; docs/theory/aero.md) |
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


def _map_dbemt(rec, ad: ModuleFile, deck: dict, wake: int, wkey: str | None) -> None:
    """DBEMT_Mod / tau1_const -> aero.dynamic_inflow / aero.dbemt_tau1 (AeroDyn_IO's legacy logic:
    v3 WakeMod 2 = DBEMT with DBEMT_Mod, WakeMod 1 = none; v4+ DBEMT_Mod applies with Wake_Mod 1)."""
    dbemt, dkey = _int(ad, "DBEMT_Mod", default=0)
    if dbemt not in (1, 3) and ad.has("tau1_const"):
        rec.drop(ad.src("tau1_const"), ad.raw("tau1_const"), "tau1_const is used only with DBEMT_Mod 1 or 3 "
                 "(AeroDyn ignores it here too)", significant=False)
    legacy = wkey == "WakeMod"
    active = (wake == 2) if legacy else (wake in (1, 2))
    src = ad.src(dkey) if dkey else ad.src(wkey) if wkey else None
    if legacy and wake == 2 and dbemt is not None and dbemt < 0:
        raise ad.unsupported(dkey, dbemt, "DBEMT_Mod >= 0 with the legacy WakeMod 2 (AeroDyn aborts too)")
    if not active or dbemt in (0, None):
        rec.put(deck, "aero.dynamic_inflow", "none", src)
        return
    if dbemt == -1:
        rec.drop(ad.src(dkey), -1, "DBEMT_Mod -1 (frozen wake) is a linearisation option: quasi-steady "
                                   "induction in time simulations (openfloat linearize freezes the wake itself)")
        rec.put(deck, "aero.dynamic_inflow", "none", src)
        return
    if dbemt == 2:
        rec.put(deck, "aero.dynamic_inflow", "dbemt", src)
        return
    if dbemt not in (1, 3):
        raise ad.unsupported(dkey, dbemt, "-1, 0, 1, 2 or 3")
    rec.put(deck, "aero.dynamic_inflow", "dbemt_constant", src)
    tau = ad.raw("tau1_const") if ad.has("tau1_const") else None
    if not (isinstance(tau, (int, float)) and not isinstance(tau, bool) and tau > 0):
        raise ad.unsupported("tau1_const", tau, "tau1_const > 0 [s] with DBEMT_Mod 1 or 3")
    rec.put(deck, "aero.dbemt_tau1", float(tau), ad.src("tau1_const"))
    if dbemt == 3:
        rec.substitute(f"{ad.path.name}: DBEMT_Mod 3 (continuous DBEMT, ABM4 in AeroDyn) -> the same filters with "
                       "the exact update over each step (aero.dynamic_inflow dbemt_constant)")


def _map_unsteady(rec, ad: ModuleFile, deck: dict) -> None:
    """UA_Mod 3 (v3: AFAeroMod 2 with UAMod 3) -> aero.unsteady bl: the discrete Beddoes-Leishman model
    (Minnema/Pierce) with its dynamics, as AeroDyn runs it (a YAML deck's ``unsteady: file`` keeps the
    steady-state limit for UA_Mod 3). Against OpenFAST v5 on the same decks, 450-600 s of the operating
    MIT/NREL TLP: TwrBsMyt std -22 % -> -3 %, 0.15-0.3 Hz band -25 % -> -3 %, 0.7-2 Hz -37 % -> +5 %; rosco
    land NREL 5-MW, 8 m/s: TwrBsMyt std -7 % -> -1 % (docs/theory/tower_load_spectra.md). Other values stay
    'file' (the module's own mapping)."""
    if ad.has("AFAeroMod") and _int(ad, "AFAeroMod", default=1)[0] == 1:
        return
    ua, ukey = _int(ad, "UA_Mod", "UAMod", default=0)
    if ua == 3:
        rec.put(deck, "aero.unsteady", "bl", ad.src(ukey))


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
    _map_dbemt(rec, ad, deck, wake, wkey)
    _map_unsteady(rec, ad, deck)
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
