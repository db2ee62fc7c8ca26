"""Benchmark: cost of the second-order wave loads (run on demand: python benchmarks/bench_second_order.py).

The IEA 15-MW UMaineSemi hull (WAMIT .1/.3/.hst/.12d/.12s of the rosco package) in a JONSWAP sea
(Hs 6 m, Tp 10 s, 0.2-2.5 rad/s, repeat period 3600 s: ~1300 components), dt 0.025 s, radiation off (it
is the same in every case). For hydro.second_order none / newman (geometric, HydroDyn NewmanApp) / full
difference QTF / full difference + sum QTF it reports

  * the init time of the hydro module (the full QTF: interpolation of the QTF on all component pairs,
    binning and one inverse FFT per load component, second_order.py) and the series size;
  * microseconds per ``calc_output`` (best of batches), with the first-order excitation summed at the
    displaced position (ExctnDisp = 1) or interpolated from its series (ExctnDisp = 0), and the
    increment over ``none``;
  * the per-step ratio full QTF / Newman (the issue's criterion: <= 2), for the whole evaluation and
    for the second-order part alone.
"""

from __future__ import annotations

import os
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from timing import best_of_us  # noqa: E402

SEA = {"waves": "irregular", "spectrum": "jonswap", "hs": 6.0, "tp": 10.0, "seed": 1, "omega_min": 0.2,
       "omega_max": 2.5, "duration": 3600.0}
DT = 0.025


def hydro(second_order, excitation_at):
    from openfloat.core.contract import Context
    from openfloat.core.mesh import MotionMesh
    from openfloat.core.schema import Where, validate
    from openfloat.io.deck import ENVIRONMENT
    from openfloat.io.rosco_data import rosco_test_cases_dir
    from openfloat.modules.hydro.config import SCHEMA
    from openfloat.modules.hydro.module import HydroModule

    root = (rosco_test_cases_dir() / "IEA-15-240-RWT" / "IEA-15-240-RWT-UMaineSemi" / "HydroData"
            / "IEA-15-240-RWT-UMaineSemi")
    where = Where("bench.yaml")
    cfg = validate({"wamit": str(root), "displaced_volume": 20206.0, "radiation": {"method": "none"},
                    "excitation_at": excitation_at, "second_order": second_order}, SCHEMA, where, "hydro")
    env = validate({"water_depth": 200.0, "sea_state": SEA}, ENVIRONMENT, where, "environment")
    ctx = Context(deck_file="bench.yaml", deck_dir=".", dt=DT, t_max=3600.0, water_depth=200.0,
                  shared={"environment": env, "platform_reference_point": np.zeros(3)})
    mod = HydroModule()
    t0 = time.perf_counter()
    ini = mod.init(cfg, ctx)
    t_init = time.perf_counter() - t0
    mm = MotionMesh.zeros(1)
    mm.position[0] = (1.5, -0.3, 0.2)
    u = {"platform": mm}
    state = {"t": 100.0}

    def call():
        state["t"] += DT
        mod.calc_output(state["t"], u, ini.params, ini.states, ini.workspace)

    return ini, t_init, call


def main() -> None:
    cases = {"none": {}, "newman": {"difference": "newman", "newman_form": "geometric"},
             "full_qtf (difference)": {"difference": "full_qtf"},
             "full_qtf (difference + sum)": {"difference": "full_qtf", "sum": "full_qtf"}}
    hydro({}, "displaced")                       # compile / warm the kernels once
    for exc_at in ("displaced", "undisplaced"):
        print(f"\nexcitation_at: {exc_at} (ExctnDisp = {1 if exc_at == 'displaced' else 0})")
        built = {name: hydro(so, exc_at) for name, so in cases.items()}
        res = {name: float("inf") for name in cases}
        for _ in range(5):                       # interleaved rounds: the machine is shared
            for name, (_, _, call) in built.items():
                res[name] = min(res[name], best_of_us(call, 2000, repeats=3))
        for name, (ini, t_init, _) in built.items():
            us = res[name]
            so_info = ini.params.info.get("second_order", {})
            extra = ""
            if "samples" in so_info:
                mb = ini.params.second_order.series.nbytes / 2**20
                extra = (f", series {so_info['samples']} x 6 ({mb:.1f} MB), QTF build {so_info['init_seconds']:.2f} s, "
                         f"pairs diff {so_info.get('difference_pairs', 0)} sum {so_info.get('sum_pairs', 0)}")
            print(f"  {name:30s} init {t_init:6.2f} s   calc_output {us:7.2f} us   "
                  f"(+{us - res['none']:6.2f} us over none){extra}")
        n = built["none"][0].params.sea.waves.n
        base = res["none"]
        for name in ("full_qtf (difference)", "full_qtf (difference + sum)"):
            inc_full = res[name] - base
            inc_new = res["newman"] - base
            print(f"  {n} components: {name} / newman per step = {res[name] / res['newman']:.2f} "
                  f"(second-order part alone: {inc_full:.2f} / {inc_new:.2f} us)")


if __name__ == "__main__":
    main()
