"""Benchmark: one coupled step of the aero module (NREL 5-MW, HGM dynamic stall, tower dam and
tower drag) as the glue calls it: calc_output (node map from 3 x 18 structural blade nodes, the
ElastoDyn layout with BldNodes = 17 + tip, to 3 x 19 AeroDyn nodes, tower influence, BEM with UA
outputs, loads mapped back, tower drag) + update_states (UA RK4 over the step) +
on_step_committed. Reports microseconds per call and the ratio to one CCBlade evaluation measured
here earlier (about 1.3 ms without cone/tilt, 10.7 ms with cone, tilt and 8 sectors; issue 5).

Run:  OMP_NUM_THREADS=1 python benchmarks/bench_aero_module.py   (needs the rosco package)
"""

from __future__ import annotations

import math

import numpy as np

from openfloat.core.contract import Context
from openfloat.core.mesh import MotionMesh
from openfloat.io import rosco_data
from timing import best_of
from openfloat.modules.aero.module import AeroModule
from openfloat.modules.aero.rotor_geometry import rigid_rotor_nodes

CCBLADE_MS = 1.3


def main() -> int:
    if not rosco_data.rosco_available():
        print("rosco not installed: the NREL 5-MW AeroDyn files are needed")
        return 1
    mod = AeroModule()
    cfg = {"rosco": "NREL-5MW", "unsteady": "hgm", "tower_influence": "potential", "tower_drag": True,
           "n_blades": 3, "pitch": 0.0, "node_channels": []}
    ctx = Context(deck_file="bench", deck_dir=".", dt=0.02, t_max=10.0)
    init = mod.init(cfg, ctx)
    p, x, u, w = init.params, init.states, init.inputs, init.workspace
    nb, ns = 3, 18
    r = 1.5 + np.linspace(61.5 / 34, 61.5, ns)      # ElastoDyn-like stations + tip
    pos, fr = np.zeros((nb, ns, 3)), np.zeros((nb, ns, 3, 3))
    th, vel = np.zeros((nb, ns)), np.zeros((nb, ns, 3))
    om, tilt, cone = 12.1 * math.pi / 30, math.radians(-5.0), math.radians(-2.5)
    hub = np.array([-5.0, 0.0, 90.0])
    z = np.zeros(ns)
    rigid_rotor_nodes(0.3, om, 0.0, tilt, cone, np.zeros(nb), hub, np.zeros(3), r, z, z, z, pos, fr, th, vel)
    bl = MotionMesh.zeros(nb * ns)
    bl.position[:] = pos.reshape(-1, 3)
    bl.velocity[:] = vel.reshape(-1, 3)
    bl.orientation[:] = np.stack([fr[..., 0, :], np.cross(fr[..., 2, :], fr[..., 0, :]), fr[..., 2, :]],
                                 axis=-1).reshape(-1, 3, 3)
    xs = np.array([math.cos(tilt), 0.0, math.sin(tilt)])
    bl.angular_velocity[:] = om * xs
    hm = MotionMesh.zeros(1)
    hm.position[0] = hub
    hm.orientation[0] = np.stack([xs, [0, 1, 0], np.cross(xs, [0, 1, 0])], axis=-1)
    hm.angular_velocity[0] = om * xs
    tw = MotionMesh.zeros(21)
    tw.position[:, 2] = np.linspace(0.0, 87.6, 21)
    u.update({"blades": bl, "hub": hm, "tower": tw, "wind_blades": np.tile([11.4, 0.0, 0.0], (nb * ns, 1)),
              "wind_tower": np.tile([11.4, 0.0, 0.0], (21, 1))})
    mod.calc_output(0.0, u, p, x, w)
    mod.on_step_committed(0.0, u, w.y, p, x, w)
    state = {"t": 0.0}

    def step():
        t = state["t"]
        x2 = mod.update_states(t, 0.02, None, p, x, w)
        mod.calc_output(t + 0.02, u, p, x2, w)
        mod.on_step_committed(t + 0.02, u, w.y, p, x2, w)
        state["t"] = t + 0.02

    def out_only():
        mod.calc_output(state["t"] + 0.01, u, p, x, w)

    cc_t = None
    try:   # CCBlade on the same blade and polars, measured now (the machine may be loaded)
        from wisdem.ccblade.ccblade import CCAirfoil, CCBlade

        ad = p.setup.aerodyn
        bld = ad.blades[0]
        afs = [CCAirfoil(np.rad2deg(t.alpha), [1e6], t.cl, t.cd) for t in (a.tables[0] for a in ad.airfoils)]
        inner = slice(1, bld.n_nodes - 1)
        cc = CCBlade(1.5 + bld.span[inner], bld.chord[inner], np.rad2deg(bld.twist[inner]),
                     [afs[k] for k in bld.af_id[inner]], 1.5, 1.5 + bld.span[-1], B=3, rho=1.225, mu=1.8e-5,
                     precone=0.0, tilt=0.0, yaw=0.0, shearExp=0.0, hubHt=90.0, nSector=1)
        cc_t = best_of(lambda: cc.evaluate([11.4], [12.1], [0.0]), 20, repeats=3)
    except Exception:   # wisdem is a test extra
        pass
    for _ in range(20):
        step()
    t_step = best_of(step, 300)
    t_out = best_of(out_only, 300)
    print(f"aero module, NREL 5-MW, 3 x 19 aero nodes (3 x 18 structural), HGM dynamic stall, tower dam + drag")
    print(f"  calc_output:                      {t_out * 1e6:8.1f} us")
    print(f"  step (update + output + commit):  {t_step * 1e6:8.1f} us")
    print(f"  CCBlade evaluation (issue 5):     {CCBLADE_MS * 1e3:8.1f} us  -> ratio {CCBLADE_MS * 1e-3 / t_out:6.1f}x")
    if cc_t is not None:
        print(f"  CCBlade evaluate, measured now:   {cc_t * 1e6:8.1f} us  -> ratio {cc_t / t_out:6.1f}x "
              f"(axisymmetric, 17 nodes; the module does 3 blades, cone, tilt, UA, tower)")
    print(f"  rotor thrust {w.rotor[0] / 1e3:.1f} kN, power {w.rotor[2] / 1e3:.0f} kW (sanity)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
