"""Benchmark: lumped-mass mooring (OC3-Hywind, 3 lines x 20 segments, 1 ms internal RK2 step) inside the
coupled simulation, vs the quasi-static model and vs MoorDyn (python package) on the same lines.

Runs validation/oc3_hywind/deck_rigid.yaml (glue step 0.05 s) released from 10 m surge and reports wall seconds
per simulated second for the whole coupled run, the part spent in the mooring module (update_states +
calc_output, CPU time as for MoorDyn), and MoorDyn's CPU per simulated second stepping the same
lines with the same outer step.  The machine is shared: the runs alternate and the fastest of REPS
repetitions of each is reported.

    python benchmarks/bench_mooring_coupled.py [sim_seconds] [reps]
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from openfloat.core.paths import PROJECT_ROOT, reference_path

DECK = PROJECT_ROOT / "validation" / "oc3_hywind" / "deck_rigid.yaml"


def coupled(model_over: dict, T: float):
    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import load_deck

    over = {"structure": {"initial": {"surge": 10.0}}, "mooring": model_over}
    sim = Simulation(load_deck(DECK, overrides=over), t_max=T)
    slot = next(s for s in sim.slots if s.section == "mooring")
    mod = slot.module
    spent = [0.0]
    for name in ("update_states", "calc_output"):
        f = getattr(mod, name)

        def timed(*a, _f=f):
            t0 = time.process_time()
            try:
                return _f(*a)
            finally:
                spent[0] += time.process_time() - t0
        setattr(mod, name, timed)
    w0 = time.perf_counter()
    res = sim.run()
    wall = time.perf_counter() - w0
    return wall / T, spent[0] / T, res


def main():
    T = float(sys.argv[1]) if len(sys.argv) > 1 else 60.0
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    coupled({"model": "lumped_mass", "dt": 1e-3, "initial_settle": 0.0}, 1.0)   # compile / warm up
    sys.path.insert(0, str(Path(__file__).parent))
    import bench_mooring_lumped as bl
    from openfloat.io.map_input import read_map_input

    spec = read_map_input(reference_path("oc3_hywind", "openfast", "NRELOffshrBsline5MW_OC3Hywind_MAP.dat"),
                          depth=320.0, n_segments=20)
    bl.DT_OUTER = 0.05
    # the machine is shared: the runs alternate and the fastest of `reps` repetitions of each is reported
    lm_total, lm_moor, qs_total, qs_moor, md = [], [], [], [], []
    res = None
    for _ in range(reps):
        a, b, res = coupled({"model": "lumped_mass", "dt": 1e-3, "n_segments": 20, "initial_settle": 0.0}, T)
        lm_total.append(a)
        lm_moor.append(b)
        m, _ = bl.run_moordyn(spec, T)
        if m is not None:
            md.append(m)
        a, b, _ = coupled({"model": "quasi_static"}, T)
        qs_total.append(a)
        qs_moor.append(b)
    print(f"coupled OC3 run, {T:g} s simulated, glue dt 0.05 s (fastest of {reps} alternating repetitions)")
    print(f"  lumped-mass 3x20, dt 1 ms: {min(lm_total):.4f} wall s / sim s, mooring module {min(lm_moor):.4f}")
    print(f"  quasi-static:              {min(qs_total):.4f} wall s / sim s, mooring module {min(qs_moor):.4f}")
    if not md:
        print("moordyn not importable: no comparison")
        return
    print(f"  MoorDyn alone (same lines, 1 ms, outer 0.05 s): {min(md):.4f} CPU s / sim s")
    print(f"  ratio openfloat mooring module / MoorDyn = {min(lm_moor) / min(md):.2f}  (< 1 means faster)")
    print(f"  surge after {T:g} s: {res.channel('PtfmSurge')[-1]:.3f} m")


if __name__ == "__main__":
    main()
