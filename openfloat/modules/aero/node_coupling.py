"""Coupling of the structure's nodes to the aerodynamic nodes, fused around the BEM solve.

Two kernels per rotor evaluation (AeroModule.calc_output; the maps are described in module.py):

- ``rotor_inflow``: aerodynamic-node kinematics and wind interpolated from the structural blade
  nodes (weights w0, w1 of the bracketing nodes j0, j1), node frames, theta = twist + pitch, the
  mean wind / structural velocity, then the potential-flow tower dam on the node wind.
- ``rotor_loads``: the line load of the aerodynamic nodes onto the nearest structural blade stations
  (OpenFAST's line2-to-point load transfer, core.line_load_map), and the tower drag loads on the
  tower nodes.

Constant per-rotor data are packed into few arrays (fewer dispatcher argument checks):
jmap (2, nb, nn) int64 = (j0, j1); wmap (2, nb, nn) = (w0, w1); blade_geo (3, nn) = (BlCrvAC,
BlSwpAC, twist); tower_line (4,) = (unit axis, elevation z0 of the first tower node);
tower_table (3, ne) = AeroDyn (TwrElev, TwrDiam, TwrCd); tower_nodes (3, nt) = (diameter, Cd,
integration weight) at the tower nodes. Both kernels allocate nothing (compiled without numba's
runtime, so no reference counting of the array arguments).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from openfloat.core.errors import DeckError
from openfloat.core.line_load_map import lump_line2_to_points
from openfloat.modules.aero.tower_influence import disturbed_wind_point, drag_per_length

__all__ = ["blade_node_map", "rotor_inflow", "rotor_loads"]


def blade_node_map(s_radius: np.ndarray, n_blades: int, r_aero: np.ndarray):
    """Indices and weights of the linear map structural -> aerodynamic blade nodes.

    s_radius: (nb * ns,) radii of the structural nodes (blade-major); r_aero (nn,) radii of the
    aerodynamic nodes. Returns j0, j1 (nb, nn) int64 global indices and w0, w1 (nb, nn).
    """
    ns_total = s_radius.size
    if ns_total % n_blades:
        raise DeckError(f"the structure's blade mesh has {ns_total} nodes, not a multiple of "
                        f"{n_blades} blades", key="aero.n_blades", value=ns_total)
    ns = ns_total // n_blades
    nn = r_aero.size
    j0 = np.zeros((n_blades, nn), np.int64)
    j1 = np.zeros((n_blades, nn), np.int64)
    w0 = np.zeros((n_blades, nn))
    w1 = np.zeros((n_blades, nn))
    for b in range(n_blades):
        rs = s_radius[b * ns:(b + 1) * ns]
        if ns == 1:
            j0[b] = j1[b] = b * ns
            w0[b] = 1.0
            continue
        if np.any(np.diff(rs) <= 0):
            raise DeckError("the structure's blade nodes are not ordered root to tip", key="aero",
                            value=rs.tolist()[:5])
        k = np.clip(np.searchsorted(rs, r_aero) - 1, 0, ns - 2)
        t = (r_aero - rs[k]) / (rs[k + 1] - rs[k])
        j0[b] = b * ns + k
        j1[b] = b * ns + k + 1
        w0[b] = 1.0 - t
        w1[b] = t
    return j0, j1, w0, w1


@numba.njit(cache=True, _nrt=False)
def rotor_inflow(s_pos, s_vel, s_omega, s_ori, s_wind, jmap, wmap, blade_geo, pitch, shaft, t_pos,
                 tower_line, tower_table, tower_model, out_line, out_pos, out_frames, out_vel, out_wind,
                 out_theta, out_mean):
    """Aerodynamic-node kinematics and wind from the structural blade nodes, then the tower dam.

    s_*: structural nodes (ns, 3) / (ns, 3, 3); an aerodynamic node offset o = BlCrvAC e_n -
    BlSwpAC e_t from the structural line moves rigidly with the section: v = v_line + omega x o
    (omega interpolated); e_r = interpolated column 2 of the orientation, e_n = shaft made normal
    to e_r, e_t = e_n x e_r. pitch (nb,) [rad]; shaft (3,) unit; t_pos (nt, 3) tower nodes (the
    tower base is t_pos[0] - z0 axis). Outputs (nb, nn, ...) and out_mean (6,) or (9,): mean
    undisturbed wind (0:3) and mean structural velocity (3:6) over the nodes, with 9 also their
    difference (6:9, bem_rotor's v_disk); out_wind includes the dam (tower_model TWR_*; none:
    undisturbed).
    """
    nb = jmap.shape[1]
    nn = jmap.shape[2]
    for k in range(6):
        out_mean[k] = 0.0
    z0 = tower_line[3]
    b0 = t_pos[0, 0] - tower_line[0] * z0
    b1 = t_pos[0, 1] - tower_line[1] * z0
    b2 = t_pos[0, 2] - tower_line[2] * z0
    t_elev = tower_table[0]
    t_diam = tower_table[1]
    t_cd = tower_table[2]
    for b in range(nb):
        for i in range(nn):
            a = jmap[0, b, i]
            c = jmap[1, b, i]
            wa = wmap[0, b, i]
            wc = wmap[1, b, i]
            er0 = wa * s_ori[a, 0, 2] + wc * s_ori[c, 0, 2]
            er1 = wa * s_ori[a, 1, 2] + wc * s_ori[c, 1, 2]
            er2 = wa * s_ori[a, 2, 2] + wc * s_ori[c, 2, 2]
            nr = math.sqrt(er0 * er0 + er1 * er1 + er2 * er2)
            er0 /= nr
            er1 /= nr
            er2 /= nr
            d = shaft[0] * er0 + shaft[1] * er1 + shaft[2] * er2
            en0 = shaft[0] - d * er0
            en1 = shaft[1] - d * er1
            en2 = shaft[2] - d * er2
            nn_ = math.sqrt(en0 * en0 + en1 * en1 + en2 * en2)
            en0 /= nn_
            en1 /= nn_
            en2 /= nn_
            et0 = en1 * er2 - en2 * er1
            et1 = en2 * er0 - en0 * er2
            et2 = en0 * er1 - en1 * er0
            out_frames[b, i, 0, 0] = en0
            out_frames[b, i, 0, 1] = en1
            out_frames[b, i, 0, 2] = en2
            out_frames[b, i, 1, 0] = et0
            out_frames[b, i, 1, 1] = et1
            out_frames[b, i, 1, 2] = et2
            out_frames[b, i, 2, 0] = er0
            out_frames[b, i, 2, 1] = er1
            out_frames[b, i, 2, 2] = er2
            crv = blade_geo[0, i]
            swp = blade_geo[1, i]
            o0 = crv * en0 - swp * et0
            o1 = crv * en1 - swp * et1
            o2 = crv * en2 - swp * et2
            om0 = wa * s_omega[a, 0] + wc * s_omega[c, 0]
            om1 = wa * s_omega[a, 1] + wc * s_omega[c, 1]
            om2 = wa * s_omega[a, 2] + wc * s_omega[c, 2]
            ox0 = om1 * o2 - om2 * o1
            ox1 = om2 * o0 - om0 * o2
            ox2 = om0 * o1 - om1 * o0
            for k in range(3):
                pl = wa * s_pos[a, k] + wc * s_pos[c, k]
                out_line[b, i, k] = pl
                ok = o0 if k == 0 else (o1 if k == 1 else o2)
                out_pos[b, i, k] = pl + ok
                v = wa * s_vel[a, k] + wc * s_vel[c, k] + (ox0 if k == 0 else (ox1 if k == 1 else ox2))
                out_vel[b, i, k] = v
                ww = wa * s_wind[a, k] + wc * s_wind[c, k]
                out_wind[b, i, k] = ww
                out_mean[k] += ww
                out_mean[3 + k] += v
            out_theta[b, i] = blade_geo[2, i] + pitch[b]
            w0, w1, w2 = disturbed_wind_point(out_pos[b, i, 0], out_pos[b, i, 1], out_pos[b, i, 2],
                                              out_wind[b, i, 0], out_wind[b, i, 1], out_wind[b, i, 2],
                                              b0, b1, b2, tower_line, t_elev, t_diam, t_cd, tower_model)
            out_wind[b, i, 0] = w0
            out_wind[b, i, 1] = w1
            out_wind[b, i, 2] = w2
    for k in range(6):
        out_mean[k] /= nb * nn
    if out_mean.shape[0] >= 9:
        for k in range(3):
            out_mean[6 + k] = out_mean[k] - out_mean[3 + k]


@numba.njit(cache=True, _nrt=False)
def rotor_loads(force, pos, line, jmap, wmap, s_pos, t_pos, t_vel, t_ori, t_wind, tower_nodes, rho,
                tower_drag, out_bpos, out_bf, out_bm, out_tpos, out_tf):
    """Blade node loads onto the structural blade nodes and the tower drag onto the tower nodes.

    Blades: force (nb, nn, 6) per-length force/moment acting at the aerodynamic nodes pos (nb, nn, 3),
    linear between them (AeroDyn's line2 load mesh), per unit length of the structural line through
    ``line`` (nb, nn, 3) (the span, as the BEM's dr: the force sum is sum dr f, the rotor thrust of the
    BEM kernel), transferred as OpenFAST's Transfer_Line2_to_Point onto ElastoDyn's BladePtLoads
    (core.line_load_map): every element split at the projections of the stations, each part lumped as
    the exact integral of its linear load (Lump_Line2_to_Point), each lump moved to the nearest station
    with the moment of the offset. The stations are the structure's blade nodes except the last one of
    each blade, the tip point (ElastoDyn: loads at the BldNodes element centres only, none at the tip).
    Where an aerodynamic node lies along the stations comes from the motion map (jmap, wmap; reference
    configuration). Force and moment about any point are the exact integral of the line load
    (docs/theory/blade_load_transfer.md). out_bf, out_bm (ns, 3), zero at the tip points;
    out_bpos = s_pos. Tower (tower_drag):
    out_tf[k] = weight_k rho/2 Cd D |V_n| V_n, V = t_wind - t_vel normal to the node axis (column 2
    of t_ori); out_tpos = t_pos. out_tf is left as it is without tower drag.
    """
    for j in range(s_pos.shape[0]):
        for k in range(3):
            out_bpos[j, k] = s_pos[j, k]
            out_bf[j, k] = 0.0
            out_bm[j, k] = 0.0
    nb = jmap.shape[1]
    ns = s_pos.shape[0] // nb
    n_st = ns - 1 if ns > 1 else 1          # load stations: all but the tip point
    for b in range(nb):
        lump_line2_to_points(pos[b], line[b], force[b], jmap[0, b], wmap[1, b], b * ns, n_st, s_pos, out_bf,
                             out_bm)
    for k in range(t_pos.shape[0]):
        for j in range(3):
            out_tpos[k, j] = t_pos[k, j]
        if tower_drag:
            f0, f1, f2 = drag_per_length(t_wind[k, 0] - t_vel[k, 0], t_wind[k, 1] - t_vel[k, 1],
                                         t_wind[k, 2] - t_vel[k, 2], t_ori[k, 0, 2], t_ori[k, 1, 2],
                                         t_ori[k, 2, 2], tower_nodes[0, k], tower_nodes[1, k], rho)
            wt = tower_nodes[2, k]
            out_tf[k, 0] = f0 * wt
            out_tf[k, 1] = f1 * wt
            out_tf[k, 2] = f2 * wt
