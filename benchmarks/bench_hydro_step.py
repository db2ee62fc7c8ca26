"""Benchmark: cost of the hydro module per time step (run on demand: python benchmarks/bench_hydro_step.py).

The MIT/NREL TLP (WAMIT coefficients from the reference data) in a JONSWAP sea (Hs 6 m, Tp 10 s,
examples/mit_nrel_tlp_jonswap.yaml) with the central column split into ~50 drag-only Morison strips.
Reports microseconds per call of

  * ``calc_output`` (one evaluation: hydrostatics, interpolated radiation history, first-order
    excitation of N wave components, Morison kinematics + loads of the strips), with and without the
    strips, with waves (N components) or still water, and for the kinematics summed at every call
    (WaveDisp = 1 / ExctnDisp = 1) or precomputed at init and interpolated (WaveDisp = 0 /
    ExctnDisp = 0, wave_series.py; init time and series size printed);
  * ``on_step_committed`` (the radiation convolution: history force over t_cut / dt committed steps),

and the ratio of the evaluation cost to the 20 us target (the convolution is counted separately,
it runs once per step, not per evaluation). Last, an A/B in the same process of the displaced-position
component sums alone (first-order excitation, Newman drift) with cos/sin from libm vs phasors.cos_sin
(the time loop uses the latter; same values to ~1e-16).
"""

from __future__ import annotations

import math
import os
import time
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from timing import best_of_us  # noqa: E402

TARGET_US = 20.0
ROOT = Path(__file__).resolve().parents[1]
DECK = ROOT / "examples" / "mit_nrel_tlp_jonswap.yaml"


def hydro_slot(overrides):
    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import load_deck

    sim = Simulation(load_deck(DECK, overrides=overrides))
    slot = next(s for s in sim.slots if s.section == "hydro")
    sim.rhs(0.0, sim.structure.x.x.copy())   # wires the motion mesh into the hydro inputs
    return sim, slot


def main() -> None:
    from openfloat.core.paths import reference_path

    if not reference_path("mit_nrel_tlp").exists():
        raise SystemExit("reference data ../shared/reference/mit_nrel_tlp not found (set OPENFLOAT_REFERENCE)")
    und = {"morison": {"kinematics_at": "undisplaced"}, "excitation_at": "undisplaced"}
    cases = {
        "waves + 48 strips, WaveDisp=1 ExctnDisp=1 (direct sums)": {"hydro": {"morison": {"kinematics_at": "displaced"}}},
        "waves + 48 strips, WaveDisp=0 ExctnDisp=1": {"hydro": {"morison": {"kinematics_at": "undisplaced"}}},
        "waves + 48 strips, WaveDisp=0 ExctnDisp=0 (all precomputed)": {"hydro": dict(und)},
        "waves + 48 strips, precomputed, wave_dt 0.25 s cubic": {"hydro": {"morison": {"kinematics_at": "undisplaced",
                                                                                     "wave_dt": 0.25,
                                                                                     "interpolation": "cubic"},
                                                                         "excitation_at": "undisplaced"}},
        "waves, no strips, ExctnDisp=1": {"hydro": {"members": None}},
        "waves, no strips, ExctnDisp=0": {"hydro": {"members": None, "excitation_at": "undisplaced"}},
        "still water + 48 strips": {"environment": {"sea_state": {"waves": "still"}}},
        "still water, no strips": {"environment": {"sea_state": {"waves": "still"}}, "hydro": {"members": None}},
    }
    print(f"deck: {DECK.relative_to(ROOT)}")
    conv = None
    for label, over in cases.items():
        over = dict(over)
        hyd = dict(over.get("hydro", {}))
        if "members" not in hyd:
            hyd["members"] = [{"name": "column", "joint1": [0.0, 0.0, -47.89], "joint2": [0.0, 0.0, 0.0],
                               "diameter": 18.0, "cd": 0.6, "terms": "drag_only", "max_strip_length": 1.0}]
        over["hydro"] = hyd
        t0 = time.perf_counter()
        sim, s = hydro_slot(over)
        t_init = time.perf_counter() - t0
        mm = s.u["platform"]
        mm.position[0] = [0.8, 0.1, -0.05]
        mm.velocity[0] = [0.3, 0.02, 0.01]
        mm.angular_velocity[0] = [0.001, 0.004, 0.0005]
        info = s.p.info
        t = [100.0]

        def evaluate():
            t[0] += 0.0125
            s.module.calc_output(t[0], s.u, s.p, s.x, s.w)

        us = best_of_us(evaluate, 2000)
        ws = info.get("wave_series")
        extra = (f", series {ws['megabytes']:.0f} MB ({ws['samples']} samples, dt {ws['dt']:.4g} s, "
                 f"<= {ws['levels_max']} depth levels)" if ws else "")
        print(f"{label:<62} calc_output {us:8.2f} us  ({us / TARGET_US:5.2f} x target)  "
              f"components {info.get('wave_components', 0)}, strips {info.get('morison_elements', 0)}, "
              f"init {t_init:.1f} s{extra}")
        if conv is None:
            y = s.module.calc_output(t[0], s.u, s.p, s.x, s.w)
            conv = best_of_us(lambda: s.module.on_step_committed(t[0], s.u, y, s.p, s.x, s.w), 2000)
            mem = s.x.xd.memory
            print(f"radiation convolution (once per committed step): {conv:8.2f} us "
                  f"({len(mem.pairs)} coefficient pairs x {mem.Krev.shape[-1]} kernel samples)")
        if "ExctnDisp=1" in label and "no strips" in label:
            sums_ab(s)


def sums_ab(s) -> None:
    """Excitation and Newman-drift sums at a displaced (x, y): libm cos/sin vs phasors.cos_sin."""
    from openfloat.modules.hydro.drift import newman_drift_force, newman_drift_force_phasor
    from openfloat.modules.hydro.excitation import excitation_force, excitation_force_phasor

    _, w, kx, ky, cre, cim = s.p.exc
    n = w.size
    cs = np.zeros((3, n))
    out = np.zeros(6)
    rng = np.random.default_rng(0)
    P, Q = rng.normal(size=(n, 6)), np.ones((n, 6))
    PT, QT, creT, cimT = (np.ascontiguousarray(a.T) for a in (P, Q, cre, cim))
    amp, ph, dw = np.full(n, 0.05), rng.uniform(0, 2 * math.pi, n), np.zeros((4, 6))
    t = [100.0]

    def nxt():
        t[0] += 0.0125
        return t[0]
    fns = {"excitation sum, libm cos/sin": lambda: excitation_force(nxt(), 0.8, 0.1, w, kx, ky, cre, cim, out),
           "excitation sum, phasors.cos_sin": lambda: excitation_force_phasor(nxt(), 0.8, 0.1, w, kx, ky, creT, cimT,
                                                                             cs, out),
           "Newman drift sum, libm cos/sin": lambda: newman_drift_force(nxt(), 0.8, 0.1, w, kx, ky, amp, ph, P, Q,
                                                                        dw, out),
           "Newman drift sum, phasors.cos_sin": lambda: newman_drift_force_phasor(nxt(), 0.8, 0.1, w, kx, ky, amp,
                                                                                 ph, PT, QT, cs, dw, out)}
    for rep in range(2):
        res = {k: best_of_us(f, 2000) for k, f in fns.items()}
        a, b, c, d = res.values()
        print(f"  A/B run {rep + 1} ({n} components): " + ", ".join(f"{k} {v:6.2f} us" for k, v in res.items())
              + f"; ratios libm/phasor: excitation {a / b:4.1f}, drift {c / d:4.1f}")


if __name__ == "__main__":
    main()
