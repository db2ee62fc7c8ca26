"""Figures and tables of benchmarks/slow_drift_spectra.py (issue 17; docs/theory/hydro_second_order.md).

Slow drift: Welch PSDs of PtfmSurge and PtfmPitch for difference: none / newman / full_qtf (same seed), the
natural frequencies of a linearisation marked, and the table of means and low-frequency (< 0.05 Hz) standard
deviations (root of the one-sided power below 0.05 Hz, openfloat.analysis.band_amplitude).

Sum frequency: the sum-frequency part of the time-domain response, (sum run) - (full_qtf run) over the same
window and seed, against the frequency-domain estimate

    S_F,ab(w) = 4 int_0^w S(w1) S(w - w1) Q+_a(w1, w - w1) conj Q+_b(w1, w - w1) dw1     (unidirectional)
    S_y(w)    = H_y(w) S_F(w) H_y(w)^H,   H_y = (C_q + i w C_v) Z(w)^-1 J^T,
    Z(w)      = -w^2 (M0 + J^T A(w) J) + i w (D + J^T B(w) J) + K

(the variance of the ordered double sum F+ = Re sum_j sum_k c_j c_k Q+_jk e^{i(w_j+w_k)t} with
|c_j|^2 = 2 S(w_j) dw; Q+ from the .12s file read by openfloat.io.wamit_qtf, bilinear in (w1, w2), zero outside
its frequencies; the sea's and the deck's sum cut-offs applied). The linear model (M0, D, K, J, C) is the
elastic linearisation of the parked deck with quasi-static lines (openfloat.glue.linearize; the operating
deck's static equilibrium with the MoorDyn lines does not converge), A(w), B(w) from the WAMIT .1.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

FIG_DIR = Path(__file__).resolve().parents[1] / "docs" / "theory" / "figures"
LF_HZ = 0.05
CUT_SUM = (0.314159, 3.2)        # the deck's WvLowCOffS / WvHiCOffS [rad/s]
SEA_BAND = (0.111527, 3.2)       # the deck's WvLowCOff / WvHiCOff [rad/s]


def load(outdir: Path, case: str):
    from openfloat.io.out_file import read_out
    data, names, _ = read_out(outdir / case / f"{case}.out")
    cols = {n.upper(): data[:, i] for i, n in enumerate(names)}       # FAIRTEN1 is written FairTen1
    out = {n: data[:, i] for i, n in enumerate(names)}
    for name, alias in (("FAIRTEN1", "FAIRTEN1"), ("FAIRTEN2", "FAIRTEN2"), ("FAIRTEN3", "FAIRTEN3"),
                        ("TTDspFA", "YAWBRTDXT")):                      # the deck writes TTDspFA as YawBrTDxt
        out.setdefault(name, cols.get(name.upper(), cols.get(alias)))
    return out


def welch(t, x, t0, t1, seg_s):
    from scipy.signal import welch as _w
    sel = (t >= t0) & (t <= t1)
    dt = float(np.median(np.diff(t)))
    f, p = _w(x[sel] - x[sel].mean(), fs=1.0 / dt, nperseg=int(seg_s / dt), detrend="constant")
    return f, p


def linear_model(deck_path: Path, outputs):
    from openfloat.analysis.frequency_domain import deck_hydro_coefficients, linearisation_deck
    from openfloat.analysis.wet_modes import wet_modes_of_linear_model
    from openfloat.glue.linearize import linearize, static_equilibrium
    from openfloat.glue.simulation import Simulation

    lin_deck, base = linearisation_deck(str(deck_path))
    sim = Simulation(lin_deck)
    op = static_equilibrium(sim)
    lin = linearize(sim, op, outputs=list(outputs))
    hc, a_inf_in_mass = deck_hydro_coefficients(sim, base)
    modes = wet_modes_of_linear_model(lin, hc, a_inf_in_mass=a_inf_in_mass)
    return lin, hc, a_inf_in_mass, modes


def sum_force_spectrum(omega, qtf, S):
    """S_F (n_w, 6, 6) [N^2 s, ...] of the unidirectional sum-frequency load (module docstring)."""
    from scipy.interpolate import RegularGridInterpolator
    w_tab = qtf.omega
    Q = qtf.values[:, :, 0, 0, :]
    interp = RegularGridInterpolator((w_tab, w_tab), Q, bounds_error=False, fill_value=0.0)
    out = np.zeros((omega.size, 6, 6), complex)
    for i, w in enumerate(omega):
        if not (CUT_SUM[0] <= w <= CUT_SUM[1]):
            continue
        w1 = np.linspace(0.0, w, 801)
        w2 = w - w1
        s = S(w1) * S(w2)
        s[(w1 < SEA_BAND[0]) | (w1 > SEA_BAND[1]) | (w2 < SEA_BAND[0]) | (w2 > SEA_BAND[1])] = 0.0
        q = interp(np.column_stack([w1, w2]))                 # (801, 6)
        out[i] = 4.0 * np.trapezoid(s[:, None, None] * q[:, :, None] * q[:, None, :].conj(), w1, axis=0)
    return out


def fd_sum_response(lin, hc, a_inf_in_mass, omega, S_F):
    """S_y (n_w, n_y) [unit^2 s/rad] of the linearised outputs under the sum-frequency load spectrum."""
    n = lin.n_dof
    J = lin.J_load if lin.J_load is not None else np.eye(6, n)
    A_inf = np.asarray(hc.A_inf, float) if a_inf_in_mass else np.zeros((6, 6))
    M0 = lin.M_eff - J.T @ A_inf @ J
    K, D = lin.stiffness, lin.damping
    idx = np.flatnonzero(lin.enabled)
    Cq, Cv = lin.C[:, :n], lin.C[:, n:2 * n]
    out = np.zeros((omega.size, Cq.shape[0]))
    for i, w in enumerate(omega):
        A = hc.added_mass(np.array([w]))[0]
        B = hc.damping(np.array([w]))[0]
        Z = -w * w * (M0 + J.T @ A @ J) + 1j * w * (D + J.T @ B @ J) + K
        Hq = np.zeros((n, 6), complex)
        Hq[idx] = np.linalg.solve(Z[np.ix_(idx, idx)], J.T[idx])
        Hy = (Cq + 1j * w * Cv) @ Hq
        out[i] = np.einsum("ya,ab,yb->y", Hy, S_F[i], Hy.conj()).real
    return out


def plot(outdir: Path, t_start: float = 200.0) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from openfloat.analysis.band_amplitude import band_amplitudes

    FIG_DIR.mkdir(parents=True, exist_ok=True)
    res = {}
    # ---------------------------------------------------------------- modes (parked linearisation)
    lin_deck = outdir / "linearisation.yaml"
    lin, hc, a_inf, modes = linear_model(lin_deck, ["PtfmHeave", "PtfmPitch", "TTDspFA"])
    fn = {}
    for m in modes:
        fn.setdefault(m.label, []).append(float(m.frequency_hz))
    res["modes_hz"] = fn
    print("modes [Hz]:", {k: [round(x, 4) for x in v] for k, v in fn.items()})
    f_surge, f_pitch, f_heave = fn["surge"][0], fn["pitch"][0], fn["heave"][0]

    # ---------------------------------------------------------------- slow drift
    cases = [c for c in ("none", "newman", "full_qtf") if (outdir / c / f"{c}.out").is_file()]
    runs = {c: load(outdir, c) for c in cases}
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.2))
    cols = ["PtfmSurge", "PtfmPitch", "PtfmHeave", "FAIRTEN1", "FAIRTEN2", "FAIRTEN3"]
    table = {}
    for c, r in runs.items():
        t = r["Time"]
        t1 = float(t[-1])
        row = {}
        for ch in cols:
            lf = band_amplitudes(t, r[ch], [(0.0, LF_HZ), (LF_HZ, 0.5)], window=(t_start, t1), dt=0.1)
            sel = t >= t_start
            row[ch] = {"mean": float(r[ch][sel].mean()), "std": float(r[ch][sel].std()),
                       "lf_std": float(lf[0]), "wf_std": float(lf[1])}
        table[c] = row
        for ax, ch in zip(axs, ("PtfmSurge", "PtfmPitch")):
            f, p = welch(t, r[ch], t_start, t1, 600.0)
            ax.semilogy(f, p, label=c)
    for ax, ch, unit in zip(axs, ("PtfmSurge", "PtfmPitch"), ("m", "deg")):
        for fv, name in ((f_surge, "surge"), (f_pitch, "pitch"), (f_heave, "heave")):
            ax.axvline(fv, color="k", ls=":", lw=0.8)
            ax.text(fv, 1.0, f" {name}", transform=ax.get_xaxis_transform(), va="top", fontsize=8, rotation=90)
        ax.set_xlim(0, 0.2)
        top = max(line.get_ydata()[line.get_xdata() <= 0.2].max() for line in ax.get_lines()[:len(runs)])
        ax.set_ylim(top * 1e-5, top * 3)
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel(f"PSD {ch} [{unit}$^2$/Hz]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(title="difference:")
    fig.suptitle("IEA-15 VolturnUS-S (rosco deck, 15 m/s), JONSWAP Hs 6 m Tp 10 s, same seed; "
                 f"{t_start:.0f}-{t1:.0f} s, Welch 600 s; dotted: natural frequencies (parked linearisation)")
    fig.tight_layout()
    fig.savefig(FIG_DIR / "iea15_semi_slow_drift_psd.png", dpi=110)
    res["slow_drift"] = table
    print(f"\nlow-frequency (< {LF_HZ} Hz) std / wave-frequency (0.05-0.5 Hz) std / mean, {t_start:.0f}-{t1:.0f} s")
    for ch in cols:
        print(ch, "  ".join(f"{c}: LF {table[c][ch]['lf_std']:.4g} WF {table[c][ch]['wf_std']:.4g} "
                            f"mean {table[c][ch]['mean']:.4g}" for c in table))

    # ---------------------------------------------------------------- sum frequency
    if (outdir / "sum" / "sum.out").is_file() and "full_qtf" in runs:
        from openfloat.io.rosco_data import rosco_test_cases_dir
        from openfloat.io.wamit_qtf import read_wamit_qtf
        from openfloat.modules.hydro.spectra import iec_gamma, jonswap

        root = rosco_test_cases_dir() / "IEA-15-240-RWT" / "IEA-15-240-RWT-UMaineSemi" / "HydroData"
        qtf = read_wamit_qtf(root / "IEA-15-240-RWT-UMaineSemi.12s", rho=1025.0, g=9.80665)
        gamma = iec_gamma(6.0, 10.0)
        S = lambda w: np.where(w > 0, jonswap(np.maximum(w, 1e-6), 6.0, 10.0, gamma), 0.0)  # noqa: E731
        omega = np.linspace(0.32, 3.2, 289)
        S_y = fd_sum_response(lin, hc, a_inf, omega, sum_force_spectrum(omega, qtf, S))
        f_fd = omega / (2 * math.pi)
        names = list(lin.output_names)
        chans = [("PtfmHeave", "m"), ("PtfmPitch", "deg"), ("TTDspFA", "m")]
        pairs = [("operating (15 m/s)", "sum", "full_qtf")]
        if (outdir / "parked_sum" / "parked_sum.out").is_file() and (outdir / "parked" / "parked.out").is_file():
            pairs.append(("parked (no aero)", "parked_sum", "parked"))
        fig, axs = plt.subplots(len(pairs), 3, figsize=(14, 4.2 * len(pairs)), squeeze=False)
        res["sum_frequency"] = {}
        for row, (title, c_s, c_f) in zip(axs, pairs):
            rs = load(outdir, c_s)
            rf = runs[c_f] if c_f in runs else load(outdir, c_f)
            t = rs["Time"]
            n = t.size
            t1 = float(t[-1])
            fe, pe = welch(t, rs["Wave1Elev"], t_start, t1, 100.0)       # the record's own wave spectrum
            S_rec = lambda w: np.interp(w, 2 * math.pi * fe, pe / (2 * math.pi), right=0.0)  # noqa: E731
            S_y_rec = fd_sum_response(lin, hc, a_inf, omega, sum_force_spectrum(omega, qtf, S_rec))
            sel = (t >= t_start) & (t <= t1)
            summary = {"hs_record": float(4.0 * rs["Wave1Elev"][sel].std())}
            for ax, (ch, unit) in zip(row, chans):
                d = rs[ch] - rf[ch][:n]
                f, p_d = welch(t, d, t_start, t1, 200.0)
                _, p_s = welch(t, rs[ch], t_start, t1, 200.0)
                _, p_f = welch(t, rf[ch][:n], t_start, t1, 200.0)
                pfd = 2 * math.pi * S_y[:, names.index(ch)]
                prec = 2 * math.pi * S_y_rec[:, names.index(ch)]
                ax.semilogy(f, p_f, color="0.7", label="full_qtf (difference only)")
                ax.semilogy(f, p_s, color="C0", lw=0.8, label="+ sum: full_qtf")
                ax.semilogy(f, p_d, color="C3", label="difference of the two (sum-frequency part)")
                ax.semilogy(f_fd, pfd, "k--", label="frequency domain: |H|$^2$ S$_{F+}$, JONSWAP Hs 6 m "
                                                    "(parked linearisation)")
                ax.semilogy(f_fd, prec, "k:", label="frequency domain with the record's own wave spectrum")
                band = (f > 0.1) & (f < 0.51)
                fb = (f_fd > 0.1) & (f_fd < 0.51)
                nb, nfb = (f > 0.15) & (f < 0.42), (f_fd > 0.15) & (f_fd < 0.42)     # below the tower mode
                rb, rfb = (f > 0.44) & (f < 0.51), (f_fd > 0.44) & (f_fd < 0.51)     # the tower mode
                summary[ch] = {"td_sum_std_015_042": float(np.sqrt(np.trapezoid(p_d[nb], f[nb]))),
                               "fd_sum_std_015_042": float(np.sqrt(np.trapezoid(pfd[nfb], f_fd[nfb]))),
                               "fd_rec_std_015_042": float(np.sqrt(np.trapezoid(prec[nfb], f_fd[nfb]))),
                               "td_sum_std_044_051": float(np.sqrt(np.trapezoid(p_d[rb], f[rb]))),
                               "fd_rec_std_044_051": float(np.sqrt(np.trapezoid(prec[rfb], f_fd[rfb]))),
                               "td_sum_std": float(np.sqrt(np.trapezoid(p_d[band], f[band]))),
                               "fd_sum_std": float(np.sqrt(np.trapezoid(pfd[fb], f_fd[fb]))),
                               "td_peak_hz": float(f[band][np.argmax(p_d[band])]),
                               "fd_peak_hz": float(f_fd[fb][np.argmax(pfd[fb])])}
                ax.axvline(CUT_SUM[1] / (2 * math.pi), color="C3", ls="-.", lw=0.8)
                for fv in fn.get("TwFA1", []):
                    ax.axvline(fv, color="k", ls=":", lw=0.8)
                ax.set_xlim(0, 0.55)
                ax.set_ylim(max(1e-14, np.nanmax(pfd) * 1e-6), None)
                ax.set_xlabel("frequency [Hz]")
                ax.set_ylabel(f"PSD {ch} [{unit}$^2$/Hz]")
                ax.set_title(f"{title}, {t_start:.0f}-{t1:.0f} s", fontsize=9)
                ax.grid(True, which="both", alpha=0.3)
            row[0].legend(fontsize=7, loc="lower left")
            res["sum_frequency"][c_s] = summary
        fig.suptitle("Sum-frequency response, IEA-15 VolturnUS-S, Hs 6 m Tp 10 s (Welch 200 s); dotted: tower "
                     "fore-aft modes (parked linearisation), dash-dot: the deck's WvHiCOffS")
        fig.tight_layout()
        fig.savefig(FIG_DIR / "iea15_semi_sum_frequency_psd.png", dpi=110)
        print("\nsum-frequency part:", json.dumps(res["sum_frequency"], indent=1))
    (outdir / "results.json").write_text(json.dumps(res, indent=1))
