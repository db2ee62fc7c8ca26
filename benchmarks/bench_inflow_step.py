"""Per-evaluation cost of the inflow module on the flagship's wind (turbulent box 16 x 16, 150 m,
11.4 m/s, cached with examples/nrel5mw_tlp.yaml) at the NREL 5-MW's moving nodes (elastic
structure, 54 blade + 21 tower nodes + hub).

A/B in the same process, interleaved, best of the batches (the machine is shared): the former
path (one field evaluation per point set: blades, tower, hub) against InflowModule.calc_output
(the three point sets stacked, one evaluation).

    python benchmarks/bench_inflow_step.py
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from timing import best_of  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def main():
    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import validate_deck

    raw = {"openfloat": 1, "simulation": {"dt": 0.02, "t_max": 0.2, "integrator": "rk4"},
           "structure": {"model": "elastic", "elastodyn": "rosco:NREL-5MW/NRELOffshrBsline5MW_Onshore_ElastoDyn.dat",
                         "initial": {"rotor_speed": 12.1}},
           "inflow": {"model": "turbulent_box", "mean_speed": 11.4, "reference_height": 90.0,
                      "turbulence_class": "B", "turbulence_model": "NTM", "shear_exponent": 0.14, "ny": 16,
                      "nz": 16, "width": 150.0, "height": 150.0, "seed": 11, "duration": 600.0,
                      "cache_dir": str(ROOT / "examples" / ".openfloat_cache" / "wind")}}
    sim = Simulation(validate_deck(raw, ROOT / "bench.yaml"))
    sim.run()
    slot = next(s for s in sim.slots if s.section == "inflow")
    mod, u, p, x, w = slot.module, slot.u, slot.p, slot.x, slot.w
    f = p.field
    pb, pt, ph = u["blades"].position, u["tower"].position, u["hub"].position
    yb, yt, yh = np.zeros_like(pb), np.zeros_like(pt), np.zeros((1, 3))
    t = [10.0]

    def legacy():
        t[0] += 1e-3
        f.velocity_at(pb, t[0], yb)
        f.velocity_at(pt, t[0], yt)
        f.velocity_at(ph, t[0], yh)

    def stacked():
        t[0] += 1e-3
        mod.calc_output(t[0], u, p, x, w)

    legacy()
    y = mod.calc_output(t[0], u, p, x, w)
    assert np.array_equal(y["wind_blades"], yb) and np.array_equal(y["wind_tower"], yt) \
        and np.array_equal(y["wind_hub"], yh[0])
    print(f"points: {pb.shape[0]} blade, {pt.shape[0]} tower, 1 hub; outputs identical: True")
    res = {"legacy": [], "stacked": []}
    for _ in range(15):
        res["legacy"].append(best_of(legacy, 500, 1) * 1e6)
        res["stacked"].append(best_of(stacked, 500, 1) * 1e6)
    old, new = min(res["legacy"]), min(res["stacked"])
    print(f"one velocity_at per point set (former) {old:7.2f} us")
    print(f"InflowModule.calc_output (stacked)     {new:7.2f} us")
    print(f"ratio former / stacked: {old / new:.2f} (best of 15 interleaved batches of 500 calls)")


if __name__ == "__main__":
    main()
