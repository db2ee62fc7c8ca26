"""Benchmark: one BEM evaluation of the NREL 5-MW rotor, 3 blades x 17 nodes, with dynamic
stall (HGM) outputs from the UA states, plus one UA state update; side by side with CCBlade
(wisdem) on the same blade and polars when it is importable.

Run:  OMP_NUM_THREADS=1 python benchmarks/bench_aero_bem.py
Needs the rosco package (NREL 5-MW AeroDyn files); CCBlade is optional.
"""

from __future__ import annotations

import math
import sys

import numpy as np

from openfloat.io import rosco_data
from timing import best_of
from openfloat.io.aerodyn import read_aerodyn
from openfloat.modules.aero.bem import (N_ALPHA, N_PHI0, N_RE, N_W, PITT_PETERS, bem_rotor,
                                        default_options)
from openfloat.modules.aero.rotor_geometry import rigid_rotor_nodes, shaft_axis
from openfloat.modules.aero.steady import BemWorkspace, rotor_from_aerodyn
from openfloat.modules.aero.unsteady import UA_HGM, ua_init_all, ua_step_all


def main() -> int:
    if not rosco_data.rosco_available():
        print("rosco not installed: the NREL 5-MW AeroDyn files are needed")
        return 1
    ad = read_aerodyn(rosco_data.nrel5mw_aerodyn_file())
    d = math.radians
    opts = default_options(ai_drag=True, ti_drag=True, skew=True, ua_mode=UA_HGM)
    model = rotor_from_aerodyn(ad, hub_radius=1.5, precone=d(-2.5), shaft_tilt=d(-5.0),
                               overhang=-5.0191, shaft_height=89.56, nodes=slice(1, 18),
                               zero_load_ends=True, options=opts)
    g = model.geometry
    ws = BemWorkspace.for_model(model)
    U, rpm = 11.4, 12.1
    om = rpm * math.pi / 30
    hub = g.hub_position()
    xs = shaft_axis(g.shaft_tilt)
    nn = g.n_nodes
    rigid_rotor_nodes(0.3, om, 0.0, g.shaft_tilt, g.precone, np.zeros(3), hub, np.zeros(3), g.r,
                      np.zeros(nn), np.zeros(nn), np.asarray(g.twist), ws.pos, ws.frames,
                      ws.theta, ws.vel)
    ws.wind[..., 0] = U
    pp = model.polars
    v_disk = np.array([U, 0.0, 0.0])

    def bem():
        bem_rotor(ws.pos, ws.frames, ws.theta, ws.chord, ws.r_loc, ws.dr, ws.af_idx, ws.wind,
                  ws.vel, hub, xs, om, v_disk, 3, g.rtip, g.hub_radius, model.rho,
                  model.kin_visc, model.options, PITT_PETERS, pp.alpha, pp.cl, pp.cd, pp.cm,
                  pp.sep, pp.tab_off, pp.af_off, pp.logre, pp.ua, ws.ua_x,
                  ws.alpha_prev, 0.01, ws.phi_guess, ws.vind, ws.node, ws.force, ws.rotor)

    bem()  # compile / load cache
    alpha = ws.node[..., N_ALPHA].copy()
    W = ws.node[..., N_W].copy()
    re = ws.node[..., N_RE].copy()
    ua_init_all(UA_HGM, ws.ua_x, alpha, W, ws.chord, ws.af_idx, re, pp.alpha, pp.cl, pp.cd,
                pp.cm, pp.sep, pp.tab_off, pp.af_off, pp.logre, pp.ua)
    ws.alpha_prev[:] = alpha - 1e-4
    alpha_new = alpha + 1e-3
    wk = np.zeros((5, 4))

    def ua():
        ua_step_all(UA_HGM, 0.01, ws.ua_x, alpha, alpha_new, W, W, ws.chord, ws.af_idx, re,
                    pp.alpha, pp.cl, pp.cd, pp.cm, pp.sep, pp.tab_off, pp.af_off,
                    pp.logre, pp.ua, wk)

    ua()
    t_cold = best_of(bem, 2000)
    # time stepping: last step's phi as the starting bracket (wind changed by 1 %)
    ws.phi_guess[:] = ws.node[..., N_PHI0]
    ws.wind[..., 0] = 1.01 * U
    t_bem = best_of(bem, 2000)
    t_ua = best_of(ua, 2000)
    print(f"openfloat BEM, 3 blades x {nn} nodes, HGM dynamic-stall outputs, cold: "
          f"{t_cold * 1e6:8.1f} us/call")
    print(f"openfloat BEM, same, warm start from the previous step's phi:      "
          f"{t_bem * 1e6:8.1f} us/call")
    print(f"openfloat UA state update (RK4), 3 x {nn} nodes, dt 0.01 s:         "
          f"{t_ua * 1e6:8.1f} us/call")
    try:
        from wisdem.ccblade.ccblade import CCBlade
    except ImportError:
        print("CCBlade (wisdem) not importable: no comparison")
        return 0

    class LinAF:
        def __init__(self, t):
            self.a, self.cl, self.cd = np.rad2deg(t.alpha), t.cl, t.cd

        def evaluate(self, alpha, Re, return_cm=False):
            a = (np.rad2deg(alpha) + 180.0) % 360.0 - 180.0
            return np.interp(a, self.a, self.cl), np.interp(a, self.a, self.cd)

    bl = ad.blades[0]
    s = slice(1, 18)
    cc = CCBlade(1.5 + bl.span[s], bl.chord[s], np.rad2deg(bl.twist[s]),
                 [LinAF(ad.airfoils[k].tables[0]) for k in bl.af_id[s]], 1.5, 63.0, B=3,
                 precone=2.5, tilt=0.0, shearExp=0.0, hubHt=90.0)
    t_cc1 = best_of(lambda: cc.evaluate([U], [rpm], [0.0]), 20, repeats=3)
    t_cc3 = best_of(lambda: [cc.distributedAeroLoads(U, rpm, 0.0, az)
                              for az in (0.0, 120.0, 240.0)], 20, repeats=3)
    print(f"CCBlade evaluate (1 blade x {nn} nodes, axisymmetric):     {t_cc1 * 1e6:8.1f} us/call"
          f"   ratio cold {t_cc1 / t_cold:6.1f}x  warm {t_cc1 / t_bem:6.1f}x")
    print(f"CCBlade distributedAeroLoads x 3 ({3 * nn} solves):         {t_cc3 * 1e6:8.1f} us/call"
          f"   ratio cold {t_cc3 / t_cold:6.1f}x  warm {t_cc3 / t_bem:6.1f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
