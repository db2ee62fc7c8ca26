"""Benchmark: Morison strip-theory cost per time step (run on demand: python benchmarks/bench_hydro_morison.py).

A semi-submersible-like set of members (3 offset columns, a centre column, 3 pontoons; 50 strips in
total) at a moving pose. Reports microseconds per step for
  * the loads kernel alone (kinematics given: the part that scales with strips only),
  * kinematics (still water + current) + loads: the whole per-step cost without waves,
  * kinematics in a regular wave and in an irregular sea of N components (cost ~ strips x components),
and the ratio to the 20 us target.
"""

from __future__ import annotations

import math
import os

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from openfloat.modules.hydro import current, morison, spectra, waves  # noqa: E402
from timing import best_of_us  # noqa: E402

TARGET_US = 20.0


def build() -> morison.MorisonModel:
    members = []
    for i in range(3):
        a = 2 * math.pi * i / 3
        x, y = 28.87 * math.cos(a), 28.87 * math.sin(a)
        members.append(morison.MorisonMember((x, y, -20.0), (x, y, 12.0), 12.0, cd=0.6, ca=0.63,
                                             max_strip_length=32 / 8, axial_cd=4.8, axial_ca=0.6,
                                             exposed_ends=(True, False), plate_diameter=24.0))
    members.append(morison.MorisonMember((0, 0, -20.0), (0, 0, 10.0), 6.5, cd=0.56, ca=0.63,
                                         max_strip_length=30 / 8))
    for i in range(3):
        a = 2 * math.pi * i / 3
        members.append(morison.MorisonMember((0, 0, -17.0), (28.87 * math.cos(a), 28.87 * math.sin(a), -17.0),
                                             1.6, cd=0.63, ca=0.63, max_strip_length=28.87 / 6))
    return morison.MorisonModel(members, stretching="wheeler")


def main() -> None:
    model = build()
    print(f"strips: {model.n_elements}, ends: {model.n_ends}, members: {len(model.members)}")
    r0 = np.array([1.0, 0.5, -0.3])
    R = morison.rotation_matrix(0.02, 0.05, 0.01)
    v0 = np.array([0.3, 0.1, 0.05])
    w0 = np.array([0.01, 0.02, 0.0])
    prof = current.CurrentProfile(uniform_speed=0.5, subsurface_speed=0.3, depth=200.0)
    cp = prof.params()
    wave = waves.regular_wave(6.0, 10.0, depth=200.0)
    sea = waves.irregular_waves(spectra.WaveSpectrum("jonswap", hs=6.0, tp=10.0), duration=600.0,
                                omega_max=2.5, seed=1, depth=200.0)
    m = model

    def loads_only():
        morison.morison_loads_kernel(m.body, m.rho, m.g, m.geo_el, m.st_el, m.geo_end, m.st_end, m.geo_mem,
                                     m.out_loads, m.added_mass, m.el_force)

    def kernel_step(tab):
        return lambda: morison.morison_step_kernel(m.body, m.body, tab, 200.0, m.g, m.rho, 1.0, 3, cp, m.geo_el,
                                                   m.geo_end, m.geo_mem, m.st_el, m.st_end, m.out_loads,
                                                   m.added_mass, m.el_force)

    model.compute(0.0, r0, R, v0, w0, waves=wave, current=cp)
    t_loads = best_of_us(loads_only, 5000)
    t_still_k = best_of_us(kernel_step(np.zeros((6, 0))), 5000)
    t_reg_k = best_of_us(kernel_step(wave.table), 5000)
    t_still = best_of_us(lambda: model.compute(1.0, r0, R, v0, w0, current=cp), 5000)
    t_reg = best_of_us(lambda: model.compute(1.0, r0, R, v0, w0, waves=wave, current=cp), 5000)
    t_sea = best_of_us(lambda: model.compute(1.0, r0, R, v0, w0, waves=sea, current=cp), 100)
    print(f"loads kernel only              : {t_loads:8.2f} us/step  "
          f"({t_loads / TARGET_US:.2f} x target {TARGET_US} us)")
    print(f"step kernel, still water + current: {t_still_k:8.2f} us/step  ({t_still_k / TARGET_US:.2f} x target)")
    print(f"step kernel, regular wave + current: {t_reg_k:8.2f} us/step  ({t_reg_k / TARGET_US:.2f} x target)")
    print(f"still water + current (Python) : {t_still:8.2f} us/step  ({t_still / TARGET_US:.2f} x target)")
    print(f"regular wave + current (Python): {t_reg:8.2f} us/step  ({t_reg / TARGET_US:.2f} x target)")
    print(f"irregular sea, {sea.n:4d} components : {t_sea:8.2f} us/step  "
          f"(kinematics scale with strips x components)")


if __name__ == "__main__":
    main()
