"""DTU 10-MW TLP tendon-inclination study, operating, with the DTU 10-MW rotor (issue 15 item 3).

For every tendon configuration C1-C5 of the study (operating/deck_c<k>.yaml, built on the user's OpenFAST
deck of the DTU 10-MW RWT, see operating/make_operating_decks.py) two runs:

``sea``    the deck as is: steady 15 m/s (ramped from 8 m/s over 100 s) and the study's irregular sea
           (JONSWAP Hs 10.74 m, Tp 12.4 s, gamma 0.9); statistics over t >= T_SKIP: peak surge
           max(PtfmSurge), peak heave max|PtfmHeave|, peak pitch max|PtfmPitch|, the T1 tension-ratio
           range (max T1 - min T1) / T0 with T0 the static pretension (T1 = FAIRTEN1, the tendon at +x,
           downwind: see README), and the share of the pitch and T1 variance near the pitch mode.
``still``  the same wind in still water (the negative-damping case, as validation/negative_damping_tlp):
           surge range max - min of PtfmSurge over the last WINDOW s, BldPitch1 std.

Published (published.yaml dtu10mw_tlp.results, read at run time) beside ours in operating/results_<tag>.json,
operating/report_<tag>.md and the figures operating/<tag>_*.png.

    python validation/dtu10mw_tlp/run_operating_study.py                  # reduced: sea 1000 s, still 800 s
    python validation/dtu10mw_tlp/run_operating_study.py --full           # the study's 3 h sea runs
    python validation/dtu10mw_tlp/run_operating_study.py --configs C1 --sea-tmax 300 --still-tmax 0

Exit status 1 if a run diverged.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
OPER = HERE / "operating"
CONFIGS = ("C1", "C2", "C3", "C4", "C5")
T_SKIP = 200.0           # s: wind ramp (100 s) and wave ramp (30 s) plus about 2.5 surge periods
WINDOW = 400.0           # s: negative-damping evaluation window at the end of the still-water run


def deck_path(cid: str) -> Path:
    return OPER / f"deck_{cid.lower()}.yaml"


def published() -> dict:
    import yaml

    from openfloat.validate import published_file

    return yaml.safe_load(published_file().read_text())["dtu10mw_tlp"]


def pretension(deck) -> float:
    """Static tension of one tendon, EA (L / L0 - 1), from the deck's first tendon."""
    t = deck.data["mooring"]["tendons"][0]
    length = float(np.linalg.norm(np.subtract(t["anchor"], t["fairlead"])))
    return float(t["ea"]) * (length / float(t["unstretched_length"]) - 1.0)


def stiffer_tendons(deck_file: Path, ea_factor: float) -> dict:
    """Sensitivity only (not a deck): the tendon entry with EA x ea_factor and L0 re-derived so that the
    pretension T = EA (L / L0 - 1) is unchanged: raises the pitch (and heave) stiffness, leaves C1's surge
    stiffness T / L as it is."""
    import yaml

    t = dict(yaml.safe_load(deck_file.read_text())["mooring"]["tendons"][0])
    length = float(np.linalg.norm(np.subtract(t["anchor"], t["fairlead"])))
    tension = float(t["ea"]) * (length / float(t["unstretched_length"]) - 1.0)
    t["ea"] = float(t["ea"]) * ea_factor
    t["unstretched_length"] = length / (1.0 + tension / t["ea"])
    return {"mooring": {"tendons": [t]}}


def band_share(t: np.ndarray, x: np.ndarray, f_lo: float, f_hi: float) -> float:
    """Share of the variance of x(t) between f_lo and f_hi [Hz] (Welch PSD, 200 s segments)."""
    from scipy.signal import welch

    fs = 1.0 / float(t[1] - t[0])
    f, p = welch(x - np.mean(x), fs=fs, nperseg=min(len(x), int(200 * fs)))
    tot = np.trapezoid(p, f)
    sel = (f >= f_lo) & (f <= f_hi)
    return float(np.trapezoid(p[sel], f[sel]) / tot) if tot > 0 else 0.0


def run_one(cid: str, kind: str, t_max: float, outdir: Path | None, ea_factor: float = 1.0) -> dict:
    from openfloat.io.deck import load_deck, merge
    from openfloat.simulation import run

    over = {"environment": {"sea_state": {"waves": "still"}}} if kind == "still" else {}
    if ea_factor != 1.0:
        over = merge(over, stiffer_tendons(deck_path(cid), ea_factor))
    deck = load_deck(deck_path(cid), overrides=over or None)
    t0 = time.perf_counter()
    r = run(deck, t_max=t_max, outdir=outdir)
    wall = time.perf_counter() - t0
    if r.diverged is not None:
        raise RuntimeError(f"{cid} {kind} diverged: {r.diverged}")
    t = r.time
    out = {"config": cid, "kind": kind, "ea_factor": ea_factor, "t_max_s": float(t[-1]), "wall_s": round(wall, 1),
           "sim_to_wall": round(float(t[-1]) / wall, 2)}
    if kind == "still":
        sel = t >= t[-1] - min(WINDOW, 0.5 * t[-1])
        s = r.channel("PtfmSurge")[sel]
        out.update(window_s=float(t[sel][-1] - t[sel][0]), surge_range_m=float(np.ptp(s)),
                   surge_mean_m=float(np.mean(s)), surge_std_m=float(np.std(s)),
                   pitch_std_deg=float(np.std(r.channel("BldPitch1")[sel])),
                   rotspeed_std_rpm=float(np.std(r.channel("RotSpeed")[sel])))
        out["_series"] = (t, r.channel("PtfmSurge"))
        return out
    sel = t >= min(T_SKIP, 0.5 * t[-1])
    T0 = pretension(deck)
    ts = t[sel]
    surge, heave, pitch = (r.channel(c)[sel] for c in ("PtfmSurge", "PtfmHeave", "PtfmPitch"))
    tens = [r.channel(f"FAIRTEN{k}")[sel] for k in (1, 2, 3)]
    f_pitch = PITCH_FREQ_HZ
    out.update(
        stats_from_s=float(ts[0]), pretension_N=T0,
        surge_peak_m=float(np.max(surge)), surge_mean_m=float(np.mean(surge)), surge_std_m=float(np.std(surge)),
        heave_peak_m=float(np.max(np.abs(heave))), heave_mean_m=float(np.mean(heave)),
        pitch_peak_deg=float(np.max(np.abs(pitch))), pitch_mean_deg=float(np.mean(pitch)),
        pitch_std_deg=float(np.std(pitch)),
        t1_ratio_range=float(np.ptp(tens[0]) / T0), t1_min_ratio=float(np.min(tens[0]) / T0),
        t1_max_ratio=float(np.max(tens[0]) / T0),
        t23_ratio_range=float(max(np.ptp(tens[1]), np.ptp(tens[2])) / T0),
        slack_t1=bool(np.min(tens[0]) <= 0.0),
        wave_hs_m=float(4.0 * np.std(r.channel("Wave1Elev")[sel])),
        power_mean_kw=float(np.mean(r.channel("GenPwr")[sel])),
        pitch_var_share_near_mode=band_share(ts, pitch, 0.8 * f_pitch, 1.25 * f_pitch),
        t1_var_share_near_mode=band_share(ts, tens[0], 0.8 * f_pitch, 1.25 * f_pitch),
    )
    out["_series"] = (t, r.channel("PtfmSurge"), r.channel("PtfmPitch"), r.channel("FAIRTEN1") / T0)
    return out


PITCH_FREQ_HZ = 0.2      # replaced by the measured parked pitch frequency in main()


def parked_pitch_decay(cid: str = "C1", ea_factor: float = 1.0) -> dict:
    """Pitch free decay of the operating model (rotor parked, still water, no aero): the pitch period the
    operating runs carry (elastic DTU tower), beside the rigid validation deck's 5.0 s and the basin 4.3 s."""
    import tempfile

    import yaml

    from openfloat.simulation import free_decay

    raw = yaml.safe_load(deck_path(cid).read_text())
    raw.update(inflow=None, aero=None, servo=None)          # removes the imported sections (import_as_base)
    raw["environment"]["sea_state"] = {"waves": "still"}
    raw["outputs"] = {"channels": ["PtfmPitch", "PtfmSurge"], "names": {}}
    if ea_factor != 1.0:
        raw["mooring"]["tendons"] = stiffer_tendons(deck_path(cid), ea_factor)["mooring"]["tendons"]
    raw["structure"].update(dofs={**raw["structure"]["dofs"], "generator": False}, initial={"rotor_speed": 0.0})
    with tempfile.TemporaryDirectory() as tmp:
        p = Path(tmp) / f"parked_{cid.lower()}.yaml"
        p.write_text(yaml.safe_dump(raw))
        r = free_decay(p, "pitch", 0.3, t_max=60.0)
    return {"config": cid, "ea_factor": ea_factor, "period_s": r["period_s"], "damping_ratio": r["damping_ratio"], "method": r["method"]}


def figures(res: dict, pub: dict, tag: str) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = []
    still = {c: r for c, r in res["still"].items()}
    if still:
        fig, ax = plt.subplots(figsize=(8, 4))
        for c, r in still.items():
            t, s = r["_series"]
            ax.plot(t, s, lw=0.8, label=f"{c} (range {r['surge_range_m']:.2f} m)")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("PtfmSurge [m]")
        ax.set_title("Steady 15 m/s, still water: surge (negative-damping case)")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        n = f"{tag}_negative_damping_surge.png"
        fig.tight_layout()
        fig.savefig(OPER / n, dpi=110)
        plt.close(fig)
        names.append(n)
        fig, ax = plt.subplots(figsize=(6, 3.5))
        cs = list(still)
        x = np.arange(len(cs))
        pr = pub["results"]["negative_damping_15mps_surge_range_m"]
        ax.bar(x - 0.2, [pr[c] for c in cs], 0.4, label="published")
        ax.bar(x + 0.2, [still[c]["surge_range_m"] for c in cs], 0.4, label="openfloat")
        ax.set_xticks(x, cs)
        ax.set_ylabel("surge range at 15 m/s [m]")
        ax.legend()
        ax.grid(alpha=0.3, axis="y")
        n = f"{tag}_negative_damping_bars.png"
        fig.tight_layout()
        fig.savefig(OPER / n, dpi=110)
        plt.close(fig)
        names.append(n)
    sea = res["sea"]
    if sea:
        fig, axs = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
        for c, r in sea.items():
            t, s, p, t1 = r["_series"]
            axs[0].plot(t, s, lw=0.6, label=c)
            axs[1].plot(t, p, lw=0.6)
            axs[2].plot(t, t1, lw=0.6)
        axs[0].set_ylabel("PtfmSurge [m]")
        axs[1].set_ylabel("PtfmPitch [deg]")
        axs[2].set_ylabel("T1 / T0 [-]")
        axs[2].set_xlabel("time [s]")
        axs[0].legend(fontsize=8, ncol=5)
        axs[0].set_title("15 m/s, JONSWAP Hs 10.74 m Tp 12.4 s gamma 0.9")
        for a in axs:
            a.grid(alpha=0.3)
        n = f"{tag}_sea_motions_tension.png"
        fig.tight_layout()
        fig.savefig(OPER / n, dpi=110)
        plt.close(fig)
        names.append(n)
    return names


def report(res: dict, pub: dict, tag: str, figs: list[str], args) -> str:
    pr = pub["results"]
    L = [f"# DTU 10-MW TLP operating study: results ({tag} run)", "",
         f"Command: `python validation/dtu10mw_tlp/run_operating_study.py {' '.join(args)}`".rstrip(), "",
         f"Parked pitch decay of the operating model (C1, elastic tower): {res['pitch_decay']['period_s']:.3f} s "
         f"(rigid validation deck 5.014 s, basin test 4.3 s); band used for the pitch-mode variance share: "
         f"{0.8 * PITCH_FREQ_HZ:.3f}-{1.25 * PITCH_FREQ_HZ:.3f} Hz.", ""]
    if res["sea"]:
        L += ["## Irregular sea, 15 m/s", "",
              "| config | peak surge [m] | mean surge [m] | peak heave [m] | peak pitch [deg] | T1 range / T0 | "
              "T1 min / T0 | pitch var. near mode | T1 var. near mode | Hs measured [m] | wall [s] |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
        for c, r in res["sea"].items():
            L.append(f"| {c} | {r['surge_peak_m']:.2f} | {r['surge_mean_m']:.2f} | {r['heave_peak_m']:.3f} | "
                     f"{r['pitch_peak_deg']:.2f} | {r['t1_ratio_range']:.3f} | {r['t1_min_ratio']:.3f} | "
                     f"{100 * r['pitch_var_share_near_mode']:.1f} % | {100 * r['t1_var_share_near_mode']:.1f} % | "
                     f"{r['wave_hs_m']:.2f} | {r['wall_s']:.0f} |")
        hp = [r["heave_peak_m"] for r in res["sea"].values()]
        pp = [r["pitch_peak_deg"] for r in res["sea"].values()]
        L += ["", "| quantity | published | openfloat |", "|---|---|---|"]
        if "C1" in res["sea"]:
            L.append(f"| peak surge C1 [m] | {pr['peak_surge_c1_m']} | {res['sea']['C1']['surge_peak_m']:.2f} |")
            L.append(f"| T1 tension-ratio range C1 | {pr['t1_tension_ratio_range_c1']} | "
                     f"{res['sea']['C1']['t1_ratio_range']:.3f} |")
        if "C5" in res["sea"]:
            L.append(f"| peak surge C5 [m] | {pr['peak_surge_c5_m']} | {res['sea']['C5']['surge_peak_m']:.2f} |")
        if "C3" in res["sea"]:
            L.append(f"| T1 tension-ratio range C3 | {pr['t1_tension_ratio_range_c3']} | "
                     f"{res['sea']['C3']['t1_ratio_range']:.3f} |")
        L.append(f"| heave peak over the configurations [m] | {pr['heave_peak_range_m'][0]}-"
                 f"{pr['heave_peak_range_m'][1]} | {min(hp):.3f}-{max(hp):.3f} |")
        L.append(f"| pitch peak over the configurations [deg] | {pr['pitch_peak_range_deg'][0]}-"
                 f"{pr['pitch_peak_range_deg'][1]} | {min(pp):.2f}-{max(pp):.2f} |")
        L.append("")
    if res["still"]:
        nd = pr["negative_damping_15mps_surge_range_m"]
        L += ["## Negative damping: steady 15 m/s, still water", "",
              "| config | published surge range [m] | openfloat surge range [m] | window [s] | mean surge [m] | "
              "BldPitch1 std [deg] | RotSpeed std [rpm] | wall [s] |", "|---|---|---|---|---|---|---|---|"]
        for c, r in res["still"].items():
            L.append(f"| {c} | {nd[c]} | {r['surge_range_m']:.3f} | {r['window_s']:.0f} | {r['surge_mean_m']:.2f} | "
                     f"{r['pitch_std_deg']:.3f} | {r['rotspeed_std_rpm']:.3f} | {r['wall_s']:.0f} |")
        L.append("")
    sens = res.get("sensitivity")
    if sens:
        L += [f"## Pitch-period sensitivity: tendon EA x {sens['ea_factor']} (not a deck)", "",
              f"Parked pitch period {sens['pitch_decay']['period_s']:.3f} s (baseline "
              f"{res['pitch_decay']['period_s']:.3f} s, basin 4.3 s); pretension unchanged.", "",
              "| config | case | peak surge [m] | peak heave [m] | peak pitch [deg] | T1 range / T0 | "
              "still-water surge range [m] | BldPitch1 std [deg] |", "|---|---|---|---|---|---|---|---|"]
        for c in sorted(set(sens["sea"]) | set(sens["still"])):
            for lab, src in (("baseline", res), ("EA x %g" % sens["ea_factor"], sens)):
                sr, st = src["sea"].get(c), src["still"].get(c)
                f = (lambda r, k, fmt: (fmt % r[k]) if r else "-")
                L.append(f"| {c} | {lab} | {f(sr, 'surge_peak_m', '%.2f')} | {f(sr, 'heave_peak_m', '%.3f')} | "
                         f"{f(sr, 'pitch_peak_deg', '%.2f')} | {f(sr, 't1_ratio_range', '%.3f')} | "
                         f"{f(st, 'surge_range_m', '%.3f')} | {f(st, 'pitch_std_deg', '%.3f')} |")
        L.append("")
    L += ["## Figures", ""] + [f"![{f}]({f})" for f in figs] + [""]
    return "\n".join(L)


def main(argv=None) -> int:
    global PITCH_FREQ_HZ
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--configs", nargs="*", default=list(CONFIGS), choices=CONFIGS)
    ap.add_argument("--sea-tmax", type=float, default=1000.0, help="irregular-sea run length [s] (0: skip)")
    ap.add_argument("--still-tmax", type=float, default=800.0, help="still-water run length [s] (0: skip)")
    ap.add_argument("--full", action="store_true", help="the study's 3 h (10800 s) sea runs")
    ap.add_argument("--sensitivity-ea", type=float, default=2.0,
                    help="sensitivity runs with the tendon EA x this (parked pitch period ~4.3 s, the basin's) for "
                    "--sensitivity-configs; 0: none")
    ap.add_argument("--sensitivity-configs", nargs="*", default=["C1"], choices=CONFIGS)
    ap.add_argument("--tag", default=None, help="name of the result files (default reduced / full)")
    ap.add_argument("--outdir", default=None, help="write each run's .out and summary.json below this folder")
    argv = list(sys.argv[1:] if argv is None else argv)
    a = ap.parse_args(argv)
    if a.full:
        a.sea_tmax = 10800.0
    tag = a.tag or ("full" if a.full else "reduced")
    pub = published()
    res = {"sea": {}, "still": {}}
    res["pitch_decay"] = parked_pitch_decay()
    PITCH_FREQ_HZ = 1.0 / res["pitch_decay"]["period_s"]
    print(f"parked pitch period (C1, elastic): {res['pitch_decay']['period_s']:.3f} s", flush=True)
    for c in a.configs:
        for kind, tm in (("sea", a.sea_tmax), ("still", a.still_tmax)):
            if tm <= 0:
                continue
            od = Path(a.outdir) / f"{c.lower()}_{kind}" if a.outdir else None
            r = run_one(c, kind, tm, od)
            res[kind][c] = r
            print(json.dumps({k: v for k, v in r.items() if not k.startswith("_")}), flush=True)
    if a.sensitivity_ea > 0 and a.sensitivity_configs:
        k = a.sensitivity_ea
        res["sensitivity"] = {"ea_factor": k, "pitch_decay": parked_pitch_decay("C1", k), "sea": {}, "still": {}}
        print(f"sensitivity EA x {k}: parked pitch period {res['sensitivity']['pitch_decay']['period_s']:.3f} s",
              flush=True)
        for c in a.sensitivity_configs:
            for kind, tm in (("sea", a.sea_tmax), ("still", a.still_tmax)):
                if tm > 0:
                    r = run_one(c, kind, tm, None, ea_factor=k)
                    res["sensitivity"][kind][c] = r
                    print(json.dumps({kk: v for kk, v in r.items() if not kk.startswith("_")}), flush=True)
    figs = figures(res, pub, tag)
    def strip(v):
        return {c: {kk: vv for kk, vv in r.items() if not kk.startswith("_")} for c, r in v.items()}

    clean = {k: (strip(v) if k in ("sea", "still") else v) for k, v in res.items()}
    if "sensitivity" in res:
        clean["sensitivity"] = {k: (strip(v) if k in ("sea", "still") else v) for k, v in res["sensitivity"].items()}
    clean["published"] = pub["results"]
    (OPER / f"results_{tag}.json").write_text(json.dumps(clean, indent=1))
    (OPER / f"report_{tag}.md").write_text(report(res, pub, tag, figs, argv))
    print(f"wrote {OPER / f'report_{tag}.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
