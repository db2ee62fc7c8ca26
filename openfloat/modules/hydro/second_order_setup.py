"""The deck's ``hydro.second_order`` section (with the older ``hydro.drift``) turned into what the module builds.

:func:`resolve_second_order` maps the two sections to one plan: ``difference`` in none / mean / newman /
full_qtf (unset -> from ``hydro.drift.method``: newman -> newman arithmetic, newman_geometric -> newman
geometric), the Newman form, the drift-file extension for the mean/Newman path and the QTF files of
the full-QTF path. :func:`build_full_qtf_loads` reads the QTF files (openfloat/io/wamit_qtf.py) and
precomputes :class:`~openfloat.modules.hydro.second_order.SecondOrderLoads` for the sea.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from openfloat.core.errors import DeckError

_FROM_DRIFT = {"none": ("none", "arithmetic"), "mean": ("mean", "arithmetic"),
               "newman": ("newman", "arithmetic"), "newman_geometric": ("newman", "geometric")}


@dataclass(frozen=True)
class SecondOrderPlan:
    difference: str          # none | mean | newman | full_qtf
    newman_form: str         # arithmetic | geometric
    sum: str                 # none | full_qtf
    drift_method: str        # the hydro.drift-style method of the mean/Newman path (none, mean, newman, newman_geometric)
    drift_ext: str | None    # drift file extension next to the WAMIT root for the mean/Newman path
    drift_file: str | None   # explicit mean-drift / QTF file of the mean/Newman path
    key: str                 # deck key that chose the difference method (for messages)


def resolve_second_order(config: dict, err=None) -> SecondOrderPlan:
    """Plan from a validated hydro config (see module doc). err(key, msg, value, expected) -> DeckError
    (default: a plain DeckError); a hydro.drift.method that disagrees with hydro.second_order.difference,
    and second_order keys set away from their defaults that the chosen methods do not use, are errors
    (nothing asked for is dropped)."""
    if err is None:
        def err(key, msg, value=None, expected=None):
            return DeckError(msg, key=key, value=value, expected=expected)
    so = config.get("second_order") or {}
    dr = config.get("drift") or {"method": "none", "file_ext": ".12d"}
    diff = so.get("difference")
    key = "hydro.second_order.difference"
    if diff is None:
        diff, form = _FROM_DRIFT[dr["method"]]
        key = "hydro.drift.method"
    else:
        form = so.get("newman_form", "geometric")
        if dr["method"] != "none" and _FROM_DRIFT[dr["method"]] != (diff, form if diff == "newman" else "arithmetic"):
            raise err("hydro.drift.method", f"hydro.drift.method disagrees with hydro.second_order.difference "
                      f"({diff}{', ' + form if diff == 'newman' else ''})", dr["method"],
                      "none (hydro.second_order decides) or the same method")
    sum_ = so.get("sum") or "none"
    from openfloat.modules.hydro.config import SECOND_ORDER

    used = {"difference", "sum"}
    if diff == "newman" and key != "hydro.drift.method":
        used.add("newman_form")
    if diff in ("mean", "newman", "full_qtf"):
        used.add("difference_file")
    if diff == "full_qtf":
        used |= {"difference_omega_min", "difference_omega_max", "wave_dt"}
    if sum_ == "full_qtf":
        used |= {"sum_file", "sum_omega_min", "sum_omega_max", "wave_dt"}
    for k, f in SECOND_ORDER.items():
        if k not in used and k in so and so[k] != f.default:
            raise err(f"hydro.second_order.{k}", f"has no effect with difference: {diff}, sum: {sum_}", so[k],
                      f"the default ({f.default}) or a method that uses it")
    drift_method = {"none": "none", "full_qtf": "none", "mean": "mean",
                    "newman": "newman_geometric" if form == "geometric" else "newman"}[diff]
    dfile = so.get("difference_file") if diff in ("mean", "newman") else None
    return SecondOrderPlan(difference=diff, newman_form=form, sum=sum_, drift_method=drift_method,
                           drift_ext=dr.get("file_ext", ".12d") if drift_method != "none" and dfile is None else None,
                           drift_file=dfile, key=key)


def _diagonal_check(q, path, rho, g, ulen) -> dict:
    """{drift file: per-mode max |diag(.12d) - D| / max|D|} for the .7/.8/.9 files next to the QTF file; a
    warning when a loaded mode (|D| above 1e-3 of the largest force/moment) differs by more than 5 %."""
    import warnings
    from pathlib import Path

    from openfloat.core.errors import DataFileError
    from openfloat.io.wamit import read_wamit_drift
    from openfloat.io.wamit_qtf import diagonal_vs_mean_drift

    out = {}
    base = Path(path).with_suffix("")
    for ext in (".9", ".8", ".7"):
        f = Path(str(base) + ext)
        if not f.is_file():
            continue
        try:
            w, b, D = read_wamit_drift(f, rho=rho, g=g, ulen=ulen)
        except DataFileError as exc:
            warnings.warn(f"mean-drift file next to the QTF not compared: {exc}", stacklevel=3)
            continue
        err = diagonal_vs_mean_drift(q, w, b, D)
        out[str(f)] = [round(float(e), 6) for e in err]
        big = np.abs(D[..., :err.size]).reshape(-1, err.size).max(axis=0)
        rot = (np.arange(err.size) % 6) >= 3
        ref = np.where(rot, big[rot].max(initial=0.0), big[~rot].max(initial=0.0))
        loaded = big > 1e-3 * ref            # modes the waves load (not numerical noise)
        if np.any(err[loaded] > 0.05):
            warnings.warn(f"{path}: the QTF diagonal differs from the mean drift of {f} by up to "
                          f"{100 * err[loaded].max():.1f} % (modes {list(np.flatnonzero(loaded & (err > 0.05)) + 1)})",
                          stacklevel=3)
    return out


def build_full_qtf_loads(config: dict, plan: SecondOrderPlan, waves, *, rest_xy, dt: float, t_max: float,
                         rho: float, g: float, err):
    """(SecondOrderLoads | None, info dict) of the full-QTF parts of the plan; err(key, msg, value, expected)
    makes the DeckError."""
    from openfloat.core.errors import DataFileError
    from openfloat.io.wamit_qtf import read_wamit_qtf
    from openfloat.modules.hydro.second_order import SecondOrderLoads

    so = config.get("second_order") or {}
    want_d = plan.difference == "full_qtf"
    want_s = plan.sum == "full_qtf"
    if not (want_d or want_s) or waves.n == 0:
        return None, {}
    tabs = {}
    info = {}
    for name, want, ext in (("difference", want_d, ".12d"), ("sum", want_s, ".12s")):
        if not want:
            continue
        key = f"hydro.second_order.{name}_file"
        path = so.get(f"{name}_file")
        if path is None:
            if config.get("wamit") is None:
                raise err(key, f"the full {name}-frequency QTF needs a WAMIT {ext} file", None,
                          f"hydro.second_order.{name}_file or a hydro.wamit root with a {ext} file next to it")
            path = str(config["wamit"]) + ext
        try:
            q = read_wamit_qtf(path, kind=name, rho=rho, g=g, ulen=config.get("wamit_ulen", 1.0))
        except DataFileError as exc:
            raise err(key, f"cannot use the {name}-frequency QTF: {exc}", path,
                      f"a readable WAMIT {ext} file") from None
        if not q.complete:
            raise err(key, f"the {name}-frequency QTF file leaves (w1, w2, b1, b2) pairs out (sparse QTF)", path,
                      "every frequency pair and heading pair of the file's grid, in one triangle at least")
        tabs[name] = (q.omega, q.headings, np.ascontiguousarray(q.values[..., :6]))
        info[f"{name}_qtf"] = {"file": str(path), "frequencies": int(q.omega.size), "headings_deg":
                      np.rad2deg(q.headings).round(6).tolist(),
                      "omega_range": [float(q.omega[0]), float(q.omega[-1])]}
        if name == "difference":
            info["difference_qtf"]["diagonal_vs_mean_drift"] = _diagonal_check(q, path, rho, g,
                                                                               config.get("wamit_ulen", 1.0))
        if waves.omega.max() > q.omega[-1] * (1 + 1e-9) or waves.omega[waves.omega > 0].min() < q.omega[0]:
            info[f"{name}_qtf"]["note"] = (f"wave components outside {q.omega[0]:.3g}-{q.omega[-1]:.3g} rad/s (the QTF "
                                  "table) carry reduced (below) or no (above) second-order load")
    try:
        loads = SecondOrderLoads.from_components(
            omega=waves.omega, amplitude=waves.amplitude, phase=waves.phase, heading=waves.heading,
            wavenumber=waves.k, dt=so.get("wave_dt") or dt, t_max=t_max, rest_xy=tuple(rest_xy),
            diff=tabs.get("difference"), sum=tabs.get("sum"),
            diff_cutoff=(so.get("difference_omega_min", 0.0), so.get("difference_omega_max", math.inf)),
            sum_cutoff=(so.get("sum_omega_min", 0.0), so.get("sum_omega_max", math.inf)))
    except DeckError as exc:
        if exc.key == "heading":
            raise err("environment.sea_state.heading_deg", f"second-order QTF: {exc.message}", exc.value,
                      exc.expected) from None
        raise
    info.update(loads.info)
    return loads, info
