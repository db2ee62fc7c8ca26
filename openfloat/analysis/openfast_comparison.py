"""Compare an openfloat run with OpenFAST's own output of the same deck, channel by channel.

Per channel over a time window: mean and population standard deviation (ddof = 0) of both records,
their differences, and for deterministic inputs (steady wind, still water) the time-series difference
``max |ours(t) - OpenFAST(t)| / (max - min of OpenFAST's)`` on OpenFAST's time samples (ours
interpolated linearly). The acceptance rule of issue 14: a mean within 2 % (or, where the mean is
near zero, 0.2 deg for angles and 0.05 m for displacements), a standard deviation within 15 %.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

MEAN_TOL = 0.02
STD_TOL = 0.15
# absolute mean tolerance for channels whose mean is near zero, by unit
_ABS_MEAN_TOL = {"deg": 0.2, "m": 0.05}


@dataclass
class ChannelComparison:
    channel: str
    unit: str
    openfast_mean: float
    ours_mean: float
    openfast_std: float
    ours_std: float
    mean_error: float            # relative (or absolute, see mean_error_kind)
    mean_error_kind: str         # "relative" or "absolute [unit]"
    std_error: float | None      # relative; None where OpenFAST's std is ~0
    series_error: float | None   # max |diff| / OpenFAST's range; None when not deterministic
    mean_ok: bool
    std_ok: bool | None

    def as_dict(self) -> dict:
        return asdict(self)


def _unit(u: str) -> str:
    return u.strip().strip("()[]").strip()


def compare_channel(name: str, unit: str, t_ref: np.ndarray, y_ref: np.ndarray, t: np.ndarray, y: np.ndarray,
                    window: tuple[float, float], *, deterministic: bool) -> ChannelComparison:
    """Statistics of one channel of both records over ``window`` = (t0, t1) [s]."""
    wr = (t_ref >= window[0] - 1e-9) & (t_ref <= window[1] + 1e-9)
    wo = (t >= window[0] - 1e-9) & (t <= window[1] + 1e-9)
    ref, ours = y_ref[wr], y[wo]
    m_ref, m = float(np.mean(ref)), float(np.mean(ours))
    s_ref, s = float(np.std(ref)), float(np.std(ours))
    u = _unit(unit)
    scale = max(abs(m_ref), abs(m))
    abs_tol = _ABS_MEAN_TOL.get(u)
    if abs_tol is not None and abs(m_ref) * MEAN_TOL < abs_tol:
        err, kind, ok = m - m_ref, f"absolute [{u}]", abs(m - m_ref) <= abs_tol
    elif scale == 0.0:
        err, kind, ok = 0.0, "relative", True
    else:
        err = (m - m_ref) / abs(m_ref) if m_ref != 0 else np.inf
        kind, ok = "relative", abs(err) <= MEAN_TOL
    if s_ref > 1e-9 * max(1.0, abs(m_ref)):
        s_err = (s - s_ref) / s_ref
        s_ok = abs(s_err) <= STD_TOL
    else:
        s_err, s_ok = None, None
    series = None
    if deterministic:
        rng = float(np.max(ref) - np.min(ref))
        yi = np.interp(t_ref[wr], t, y)
        series = float(np.max(np.abs(yi - ref)) / rng) if rng > 0 else None
    return ChannelComparison(name, u, m_ref, m, s_ref, s, float(err), kind, s_err, series, bool(ok), s_ok)


def compare_records(ref, ours, channels: list[str], window: tuple[float, float], *,
                    deterministic: bool) -> list[ChannelComparison]:
    """``ref``/``ours``: pandas DataFrames with a Time column and units in ``df.attrs['units']``
    (openfloat.io.out_file.read_out_dataframe). Channel names match case-insensitively."""
    def column(df, name):
        low = {c.lower(): c for c in df.columns}
        return low.get(name.lower())

    rows = []
    for name in channels:
        cr, co = column(ref, name), column(ours, name)
        if cr is None or co is None:
            continue
        unit = ref.attrs.get("units", {}).get(cr, "")
        rows.append(compare_channel(name, unit, ref["Time"].to_numpy(), ref[cr].to_numpy(float),
                                    ours["Time"].to_numpy(), ours[co].to_numpy(float), window,
                                    deterministic=deterministic))
    return rows


def markdown_table(rows: list[ChannelComparison]) -> str:
    head = ("| channel | unit | OpenFAST mean | openfloat mean | mean error | OpenFAST std | openfloat std | "
            "std error | series error | pass |\n|---|---|---|---|---|---|---|---|---|---|")
    out = [head]
    for r in rows:
        merr = f"{100 * r.mean_error:+.2f} %" if r.mean_error_kind == "relative" else \
            f"{r.mean_error:+.4g} {r.unit}"
        serr = "-" if r.std_error is None else f"{100 * r.std_error:+.1f} %"
        ser = "-" if r.series_error is None else f"{100 * r.series_error:.1f} %"
        ok = "yes" if r.mean_ok and r.std_ok is not False else "NO"
        out.append(f"| {r.channel} | {r.unit} | {r.openfast_mean:.5g} | {r.ours_mean:.5g} | {merr} | "
                   f"{r.openfast_std:.4g} | {r.ours_std:.4g} | {serr} | {ser} | {ok} |")
    return "\n".join(out)
