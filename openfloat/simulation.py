"""Python API: run a deck, run a free decay, load results.

    >>> from openfloat.simulation import run
    >>> result = run("validation/mit_nrel_tlp/deck.yaml", outdir="out", t_max=60)
    >>> df = result.to_dataframe()
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from openfloat.analysis.free_decay import decay_analysis
from openfloat.glue.simulation import RunResult, Simulation
from openfloat.io.deck import Deck, load_deck, validate_deck

DOF_CHANNEL = {"surge": "PtfmSurge", "sway": "PtfmSway", "heave": "PtfmHeave",
               "roll": "PtfmRoll", "pitch": "PtfmPitch", "yaw": "PtfmYaw"}


def _json_default(obj):
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, (np.integer,)):
        return int(obj)
    if isinstance(obj, (np.floating,)):
        return float(obj)
    if isinstance(obj, (np.bool_,)):
        return bool(obj)
    return str(obj)


def write_summary(summary: dict, path: str | Path) -> None:
    Path(path).write_text(json.dumps(summary, indent=2, default=_json_default))


def run(deck: str | Path | Deck, *, outdir: str | Path | None = None, t_max: float | None = None,
        overrides: dict | None = None, progress=None, checkpoint_every: float | None = None,
        restart: str | Path | None = None, skip_checks: tuple = (), on_init=None) -> RunResult:
    """Run a deck; with ``outdir`` write <stem>.out and summary.json there.

    ``checkpoint_every`` [s] writes OUTDIR/<stem>.chkp periodically; ``restart`` continues from one.
    Before the run, the deck sanity checks at t = 0 (openfloat.analysis.deck_sanity; ``skip_checks``
    names checks not to run) print ``warning: ...`` lines on stderr and go to summary["sanity_warnings"].
    ``on_init(sim)`` is called once the modules are set up, before the checks (``openfloat run`` lets the
    first-run compile helper's partner work start there: glue/kernel_warmup.py).
    """
    from openfloat.core.numba_compiles import CompileTracker

    if not isinstance(deck, Deck):
        deck = load_deck(deck, overrides=overrides)
    compiles = CompileTracker().start()    # numba cache misses of this run: module init to the last step
    try:
        sim = Simulation(deck, t_max=t_max)
        if on_init is not None:
            on_init(sim)
        sanity = []
        if restart is None:
            import sys

            from openfloat.analysis.deck_sanity import deck_warnings

            sanity = deck_warnings(sim, skip=skip_checks)
            for w in sanity:
                print(f"warning: {w['message']}", file=sys.stderr)
        out_file = None
        if outdir is not None:
            outdir = Path(outdir)
            outdir.mkdir(parents=True, exist_ok=True)
            out_file = outdir / f"{deck.file.stem}.out"
        ck_file = None
        if checkpoint_every:
            ck_file = str((Path(outdir) if outdir is not None else Path(".")) / f"{deck.file.stem}.chkp")
        result = sim.run(out_file=str(out_file) if out_file else None, progress=progress,
                         description=deck.data["description"] or deck.name, checkpoint_every=checkpoint_every,
                         checkpoint_file=ck_file, restart=str(restart) if restart else None)
    finally:
        compiles.stop()
    result.summary["numba_compiles"] = {"signatures": compiles.count, "seconds": compiles.seconds}
    if restart is None:
        result.summary["sanity_warnings"] = sanity
    if deck.imported is not None:
        result.summary["openfast_import"] = deck.imported.summary()
    if outdir is not None:
        if deck.data["outputs"].get("outb"):
            from openfloat.io.outb_file import write_outb

            t0 = deck.data["outputs"].get("t_start", 0.0) - 1e-6 * deck.data["simulation"]["dt"]
            write_outb(outdir / f"{deck.file.stem}.outb", result.names, result.units,
                       result.data[result.data[:, 0] >= t0], deck.data["description"] or deck.name)
        write_summary(result.summary, outdir / "summary.json")
        if deck.data["outputs"].get("figures"):
            from openfloat.viz.run_report import figure_page_from_result

            figure_page_from_result(result, outdir / f"{deck.file.stem}_report.png",
                                    title=deck.data["description"] or deck.name)
    return result


def run_case(deck: dict, deck_dir: str, outdir: str) -> dict:
    """Campaign entry point: run an already resolved deck dict; returns the summary."""
    path = Path(deck_dir) / f"{deck.get('name') or 'case'}.yaml"
    d = validate_deck(deck, path)
    result = run(d, outdir=outdir)
    return result.summary


def free_decay(deck: str | Path, dof: str, offset: float, *, t_max: float | None = None,
               overrides: dict | None = None) -> dict:
    """Release the system from an initial offset (m or deg) in still water; analyse the decay
    (openfloat.analysis.free_decay: period, damping ratio, equilibrium, the method used, the fit
    quality R^2, the fitted modes of a multi-mode record and warnings)."""
    if dof not in DOF_CHANNEL:
        raise ValueError(f"dof must be one of {', '.join(DOF_CHANNEL)}")
    over = {"structure": {"initial": {dof: float(offset)}}}
    if overrides:
        from openfloat.io.deck import merge

        over = merge(over, overrides)
    result = run(deck, t_max=t_max, overrides=over, skip_checks=("far_from_equilibrium",))   # the offset is wanted
    if result.diverged is not None:
        raise result.diverged
    x = result.channel(DOF_CHANNEL[dof])
    res = decay_analysis(result.time, x)
    return {"dof": dof, "offset": float(offset), "period_s": res.period_s, "period_fft_s": res.period_fft_s,
            "frequency_hz": res.frequency_hz, "damping_ratio": res.damping_ratio,
            "equilibrium": res.equilibrium, "cycles": res.n_cycles, "method": res.method,
            "fit_quality": res.fit_quality, "single_mode": res.single_mode, "components": list(res.components),
            "warnings": list(res.warnings), "damping_ratio_peaks": res.damping_ratio_peaks}
