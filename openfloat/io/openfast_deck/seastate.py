"""SeaState input file (or the WAVES/CURRENT part of a v3 HydroDyn file) -> ``environment.sea_state``.

OpenFAST v4/v5 keep the sea state in its own SeaState file; OpenFAST v3 (HydroDyn v2) had the same keys
in the HydroDyn file itself, so :func:`map_seastate` reads either (it reads by key, never by line).

Mapping (OpenFAST -> deck):

* WaveMod 0 still, 1 regular (WaveHs = height, WaveTp = period; ``1P#``: phase # deg), 2 irregular
  JONSWAP (WavePkShp DEFAULT = the IEC 61400-3 gamma from Hs, Tp; a number = gamma, 1 = Pierson-Moskowitz),
  3 white noise (a ``table`` spectrum, S = Hs^2 / (16 (WvHiCOff - WvLowCOff)) between the cut-offs);
* WaveTMax -> duration (repeat period, d omega = 2 pi / WaveTMax as OpenFAST's IFFT);
  WvHiCOff / pi / WaveDT (the IFFT's Nyquist frequency), whichever is lower -> omega_max; WvLowCOff -> omega_min;
* WaveDir -> heading_deg; WaveDirMod 1 (COS2S: cos^(2s)(theta - WaveDir) over WaveDirRange = 180 deg)
  -> spreading cosn with n = 2 WaveDirSpread, WaveNDir equal-energy directions;
* WaveNDAmp -> random_amplitudes; WaveSeed(1) -> seed (OpenFAST's RANLUX/intrinsic phases cannot be
  reproduced: the imported sea has the same spectrum but other phases, compare statistics, not time series);
* WaveStMod 0..3 -> stretching none/vertical/extrapolation/wheeler;
* CurrMod 1: CurrSSV0/CurrSSDir (DEFAULT = WaveDir), CurrNSRef/CurrNSV0/CurrNSDir, CurrDIV/CurrDIDir -> current
  (sub-surface power law with exponent 1/7 as HydroDyn);
* NWaveElev, WaveElevxi/yi -> elevation_points.
"""

from __future__ import annotations

import math

from openfloat.core.errors import DataFileError, DeckError

from .context import FstContext, ModuleFile

SS = "environment.sea_state"
_STRETCH = {0: "none", 1: "vertical", 2: "extrapolation", 3: "wheeler"}


def _list(mf: ModuleFile, key: str, n: int) -> list[float]:
    vals = mf.get(key, list) if mf.has(key) else []
    nums = []
    for v in vals:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            break
        nums.append(float(v))
    if len(nums) < n:
        raise DataFileError(f"{key} lists {len(nums)} of {n} coordinates", file=str(mf.path), key=key,
                            line=mf.keys.line_of(key), value=vals, expected=f"{n} numbers (NWaveElev)")
    return nums[:n]


def use_file_environment(ctx: FstContext, mf: ModuleFile, deck: dict) -> None:
    """WtrDens/WtrDpth/MSL2SWL written as numbers in a module file (v3 HydroDyn, or a number instead of
    DEFAULT in a SeaState file): checked against the .fst when it has them, else used (environment)."""
    for key, attr, deck_key in (("WtrDens", "water_density", "water_density"),
                                ("WtrDpth", "water_depth", "water_depth"),
                                ("MSL2SWL", "msl2swl", None)):
        v = mf.number(key)
        if v is None:
            continue
        src = mf.src(key)
        fst_v = ctx.fst.number(key) if ctx.fst is not None and ctx.fst.has(key) else None
        if fst_v is not None and (deck_key is None or fst_v > 0):  # v3 .fst files write 0 for "in the module file"
            check_depth_consistency(key, v, fst_v, src)
            continue
        if deck_key is None:
            if abs(v) > 0.0:
                raise mf.unsupported(key, v, "0 (openfloat's still-water level is the mean sea level; HydroDyn "
                                     "requires MSL2SWL = 0 with potential flow)")
            continue
        setattr(ctx, attr, float(v))
        ctx.record.put(deck, f"environment.{deck_key}", float(v), src)


def map_seastate(ctx: FstContext, ss: ModuleFile, deck: dict) -> None:
    """Fill ``deck["environment"]["sea_state"]`` from a SeaState file or a v3 HydroDyn file."""
    rec = ctx.record
    if rec.sources.get(f"{SS}.waves") is not None and rec.sources[f"{SS}.waves"].file == ss.path:
        return  # this file's sea state is already mapped (v3 HydroDyn mapped through map_hydrodyn)
    use_file_environment(ctx, ss, deck)
    env = deck.setdefault("environment", {})
    env.setdefault("sea_state", {})

    def put(key, value, okey):
        rec.put(deck, f"{SS}.{key}", value, ss.src(okey))

    def unsupported(key, supported, message="not supported"):
        return ss.unsupported(key, ss.raw(key), supported, message)

    raw_mod = ss.raw("WaveMod")
    phase_deg = None
    if isinstance(raw_mod, str) and raw_mod.upper().startswith("1P"):
        try:
            phase_deg = float(raw_mod[2:])
        except ValueError:
            raise unsupported("WaveMod", "0, 1, 1P<phase deg>, 2 or 3") from None
        wave_mod = 1
    else:
        wave_mod = ss.get("WaveMod", int)
    if wave_mod not in (0, 1, 2, 3):
        raise unsupported("WaveMod", "0 (still water), 1 (regular), 1P# (regular, phase #), 2 (JONSWAP/PM) or "
                          "3 (white noise)")
    wave_dir = ss.number("WaveDir", 0.0)
    if wave_mod == 0:
        put("waves", "still", "WaveMod")
    else:
        _map_waves(ctx, ss, put, unsupported, wave_mod, phase_deg, wave_dir)
    # ---- stretching (Morison kinematics above the MWL)
    st = ss.get("WaveStMod", int, 0) if ss.has("WaveStMod") else 0
    if st not in _STRETCH:
        raise unsupported("WaveStMod", "0 (none), 1 (vertical), 2 (extrapolation) or 3 (Wheeler)")
    put("stretching", _STRETCH[st], "WaveStMod")
    _map_current(ctx, ss, put, unsupported, wave_dir, wave_mod)
    _map_probes(ctx, ss, put)
    _drop_rest(ctx, ss, unsupported, wave_mod)


def _map_waves(ctx, ss, put, unsupported, wave_mod, phase_deg, wave_dir):
    rec = ctx.record
    hs = ss.number("WaveHs")
    tp = ss.number("WaveTp")
    put("heading_deg", float(wave_dir), "WaveDir")
    if wave_mod == 1:
        if hs is None or tp is None or not (hs > 0 and tp > 0):
            raise unsupported("WaveHs", "WaveHs > 0 and WaveTp > 0 (regular wave height and period)",
                              "a regular wave needs its height and period")
        put("waves", "regular", "WaveMod")
        put("height", float(hs), "WaveHs")
        put("period", float(tp), "WaveTp")
        if phase_deg is not None:
            put("phase_deg", phase_deg, "WaveMod")
        else:
            rec.note(f"{ss.src('WaveMod')}: regular wave with phase 0 at the origin at t = 0 (OpenFAST's "
                     "WaveMod 1 phase and its rounding of the frequency to a multiple of 2 pi / WaveTMax are not "
                     "reproduced; WaveMod 1P# fixes the phase)")
        return
    # irregular
    put("waves", "irregular", "WaveMod")
    if hs is None or not hs > 0:
        raise unsupported("WaveHs", "WaveHs > 0", "an irregular sea needs its significant height")
    t_max = ss.number("WaveTMax")
    wave_dt = ss.number("WaveDT")
    if t_max is not None and t_max > 0:
        put("duration", float(t_max), "WaveTMax")
    hi = ss.number("WvHiCOff")
    lo = ss.number("WvLowCOff", 0.0) or 0.0
    nyquist = math.pi / wave_dt if wave_dt and wave_dt > 0 else None
    if hi is None or (nyquist is not None and nyquist < hi):
        if nyquist is None:
            raise unsupported("WvHiCOff", "a high cut-off frequency (rad/s) or WaveDT > 0")
        put("omega_max", nyquist, "WaveDT")
        if hi is not None:
            ctx.record.drop(ss.src("WvHiCOff"), hi, f"above pi / WaveDT = {nyquist:.4g} rad/s, the highest frequency "
                            "of OpenFAST's wave IFFT, which is used as omega_max", significant=False)
    else:
        put("omega_max", float(hi), "WvHiCOff")
        if wave_dt is not None:
            ctx.record.drop(ss.src("WaveDT"), wave_dt, "OpenFAST's wave time grid: openfloat sums the components at "
                            "the simulation time (pi / WaveDT is above WvHiCOff, so it cuts no component)",
                            significant=False)
    if lo > 0:
        put("omega_min", float(lo), "WvLowCOff")
    if wave_mod == 2:
        if tp is None or not tp > 0:
            raise unsupported("WaveTp", "WaveTp > 0", "a JONSWAP/PM sea needs its peak period")
        put("spectrum", "jonswap", "WaveMod")
        put("hs", float(hs), "WaveHs")
        put("tp", float(tp), "WaveTp")
        shp = ss.raw("WavePkShp")
        if not (isinstance(shp, str) and shp.lower() == "default") and shp is not None:
            gamma = ss.get("WavePkShp", float)
            if not 1.0 <= gamma <= 7.0:
                raise unsupported("WavePkShp", "DEFAULT or a peak-shape parameter between 1 and 7 (as HydroDyn)")
            put("gamma", gamma, "WavePkShp")
    else:  # white noise between the cut-offs (HydroDyn WaveMod 3)
        top = float(hi if hi is not None else nyquist)
        if not top > lo:
            raise unsupported("WvHiCOff", "WvHiCOff > WvLowCOff", "a white-noise sea needs a frequency band")
        s0 = hs * hs / (16.0 * (top - lo))
        put("spectrum", "table", "WaveMod")
        put("hs", float(hs), "WaveHs")
        eps = 1e-9 * top
        put("table", [[0.0, 0.0], [max(lo - eps, 0.0), 0.0 if lo > 0 else s0], [lo, s0], [top, s0],
                      [top + eps, 0.0]] if lo > 0 else [[0.0, s0], [top, s0], [top + eps, 0.0]], "WaveHs")
    # spreading
    dmod = ss.get("WaveDirMod", int, 0) if ss.has("WaveDirMod") else 0
    if dmod not in (0, 1):
        raise unsupported("WaveDirMod", "0 (none) or 1 (COS2S)")
    if dmod == 1:
        ndir = ss.get("WaveNDir", int, 1)
        if ndir > 1:
            rng = ss.number("WaveDirRange", 180.0)
            if abs(rng - 180.0) > 1e-9:
                raise unsupported("WaveDirRange", "180 (the full cos^(2s) lobe, WaveDir +/- 90 deg)",
                                  "a truncated spreading range is not supported")
            s = ss.get("WaveDirSpread", float)
            put("spreading", "cosn", "WaveDirMod")
            put("spreading_parameter", 2.0 * s, "WaveDirSpread")
            put("n_directions", int(ndir), "WaveNDir")
            ctx.record.note(f"{ss.src('WaveDirMod')}: HydroDyn COS2S spreading cos^(2s)(theta) = openfloat cosn with "
                            f"n = 2 s = {2.0 * s:g}; {ndir} equal-energy directions")
    # seed and amplitudes
    seed_raw = ss.raw("WaveSeed(1)")
    if isinstance(seed_raw, (int, float)) and not isinstance(seed_raw, bool):
        seed = int(seed_raw) % (2 ** 31)
        put("seed", seed, "WaveSeed(1)")
    ctx.record.note(f"{ss.src('WaveSeed(1)')}: OpenFAST's random wave phases (WaveSeed, RANLUX/intrinsic generator) "
                    "cannot be reproduced; the imported sea has the same spectrum and discretisation but its own "
                    "phases: compare statistics, not time series")
    if ss.has("WaveSeed(2)"):
        ctx.record.drop(ss.src("WaveSeed(2)"), ss.raw("WaveSeed(2)"),
                        "OpenFAST's second seed / generator choice: openfloat uses its own seeded generator (PCG64)",
                        significant=False)
    if ss.has("WaveNDAmp"):
        put("random_amplitudes", bool(ss.get("WaveNDAmp", bool)), "WaveNDAmp")


def _map_current(ctx, ss, put, unsupported, wave_dir, wave_mod):
    cmod = ss.get("CurrMod", int, 0) if ss.has("CurrMod") else 0
    if cmod == 0:
        return
    if cmod != 1:
        raise unsupported("CurrMod", "0 (none) or 1 (standard profiles)")
    ssdir = ss.number("CurrSSDir", wave_dir)
    cur = {
        "subsurface_speed": (ss.number("CurrSSV0", 0.0), "CurrSSV0"),
        "subsurface_direction_deg": (ssdir, "CurrSSDir"),
        "near_surface_ref_depth": (ss.number("CurrNSRef", 20.0), "CurrNSRef"),
        "near_surface_speed": (ss.number("CurrNSV0", 0.0), "CurrNSV0"),
        "near_surface_direction_deg": (ss.number("CurrNSDir", 0.0), "CurrNSDir"),
        "uniform_speed": (ss.number("CurrDIV", 0.0), "CurrDIV"),
        "uniform_direction_deg": (ss.number("CurrDIDir", 0.0), "CurrDIDir"),
    }
    for k, (v, okey) in cur.items():
        put(f"current.{k}", float(v), okey)
    if wave_mod != 0 and ss.has("WvCrntMod") and ss.get("WvCrntMod", int, 0) != 0:
        raise unsupported("WvCrntMod", "0 (waves and current superposed)", "wave-current interaction is not supported")


def _map_probes(ctx, ss, put):
    if not ss.has("NWaveElev"):
        return
    n = ss.get("NWaveElev", int)
    if n <= 0:
        ctx.record.drop(ss.src("NWaveElev"), n, "no wave-elevation probe requested; openfloat still writes Wave1Elev "
                        "at (0, 0) when the OutList asks for it", significant=False)
        return
    xs = _list(ss, "WaveElevxi", n)
    ys = _list(ss, "WaveElevyi", n)
    put("elevation_points", [[x, y] for x, y in zip(xs, ys)], "WaveElevxi")


def _drop_rest(ctx, ss, unsupported, wave_mod):
    """Inputs without counterpart: informational ones dropped with the reason, physics ones refused."""
    drop = ctx.record.drop
    grid = {key: ss.raw(key) for key in ("X_HalfWidth", "Y_HalfWidth", "Z_Depth", "NX", "NY", "NZ") if ss.has(key)}
    if grid:
        drop(ss.src(next(iter(grid))), grid, "SeaState's kinematics grid: openfloat evaluates the waves at the strip "
             "nodes themselves, no grid", significant=False)
    if wave_mod and ss.has("ConstWaveMod") and ss.get("ConstWaveMod", int, 0) != 0:
        raise unsupported("ConstWaveMod", "0 (no constrained wave)")
    if wave_mod and ss.has("MCFD") and (ss.number("MCFD", 0.0) or 0.0) > 0:
        raise unsupported("MCFD", "0 (no MacCamy-Fuchs diffraction correction)")
    for key in ("WvDiffQTF", "WvSumQTF"):
        if wave_mod and ss.has(key) and ss.raw(key) is True:
            drop(ss.src(key), True, "second-order wave kinematics (Morison members, wave-elevation channels) are not "
                 "modelled: first-order waves only; second-order platform loads are HydroDyn's DiffQTF/SumQTF")
    if ss.has("NWaveKin") and (ss.get("NWaveKin", int, 0) or 0) > 0:
        drop(ss.src("NWaveKin"), ss.raw("NWaveKin"), "wave-kinematics output points (WaveNVel.. channels) are not "
             "produced", significant=False)


def check_depth_consistency(name: str, file_value: float, fst_value: float, src) -> None:
    """A water property written in a module file must agree with the .fst's (relative 1e-6)."""
    if abs(file_value - fst_value) > 1e-6 * max(1.0, abs(fst_value)):
        raise DeckError(f"{name} differs from the .fst's value {fst_value:g}", file=str(src.file), key=src.key,
                        line=src.line, value=file_value, expected=f"{fst_value:g} (as the .fst) or DEFAULT")
