"""Fused structure <-> aerodynamic node kernels (node_coupling.py) against numpy references of the
node map and against the array kernels of tower_influence.py; loads: force and moment of the line load
integrated exactly (OpenFAST's line2-to-point transfer onto the nearest station, core.line_load_map),
analytic root force and flap moment of a blade, nothing on the tip points."""

import numpy as np

from openfloat.modules.aero.node_coupling import blade_node_map, rotor_inflow, rotor_loads
from openfloat.modules.aero.tower_influence import (TWR_NONE, TWR_POTENTIAL, TWR_POTENTIAL_BAK,
                                                    tower_disturbed_wind, tower_drag_loads)

NB, NS, NN, NT = 3, 6, 8, 5


def _rotor(seed=0):
    rng = np.random.default_rng(seed)
    rs = np.tile(np.linspace(2.0, 60.0, NS), NB)
    j0, j1, w0, w1 = blade_node_map(rs, NB, np.linspace(1.0, 63.0, NN))   # extrapolates at both ends
    s_pos = rng.standard_normal((NB * NS, 3)) * 3.0 + [-6.0, 0.0, 90.0]
    s_ori = np.linalg.qr(rng.standard_normal((NB * NS, 3, 3)))[0]
    d = dict(s_pos=s_pos, s_vel=rng.standard_normal((NB * NS, 3)), s_omega=rng.standard_normal((NB * NS, 3)),
             s_ori=s_ori, s_wind=rng.standard_normal((NB * NS, 3)) + [11.0, 0.0, 0.0],
             jmap=np.stack([j0, j1]), wmap=np.stack([w0, w1]), geo=rng.standard_normal((3, NN)) * 0.3,
             pitch=rng.standard_normal(NB) * 0.1, shaft=np.array([0.996, 0.0, -0.087]))
    d["shaft"] /= np.linalg.norm(d["shaft"])
    return d


def _lerp(d, a):
    return d["wmap"][0][..., None] * a[d["jmap"][0]] + d["wmap"][1][..., None] * a[d["jmap"][1]]


def _inflow(d, model, t_pos, line4, table):
    out = [np.zeros((NB, NN, 3)), np.zeros((NB, NN, 3)), np.zeros((NB, NN, 3, 3)), np.zeros((NB, NN, 3)),
           np.zeros((NB, NN, 3)), np.zeros((NB, NN)), np.zeros(6)]
    rotor_inflow(d["s_pos"], d["s_vel"], d["s_omega"], d["s_ori"], d["s_wind"], d["jmap"], d["wmap"], d["geo"],
                 d["pitch"], d["shaft"], t_pos, line4, table, model, *out)
    return out


def test_rotor_inflow_matches_node_map_and_tower_dam():
    d = _rotor()
    t_pos = np.zeros((NT, 3))
    t_pos[:, 0] = -1.0
    t_pos[:, 2] = np.linspace(10.0, 87.6, NT)
    line4 = np.array([0.0, 0.0, 1.0, 10.0])
    table = np.array([[0.0, 40.0, 100.0], [6.0, 5.0, 3.9], [1.0, 0.8, 0.6]])
    line, pos, frames, vel, wind0, theta, mean = _inflow(d, TWR_NONE, t_pos, line4, table)
    np.testing.assert_allclose(line, _lerp(d, d["s_pos"]), rtol=0, atol=1e-12)
    np.testing.assert_allclose(wind0, _lerp(d, d["s_wind"]), rtol=0, atol=1e-12)
    np.testing.assert_allclose(theta, d["geo"][2][None, :] + d["pitch"][:, None], rtol=0, atol=1e-15)
    en, et, er = frames[..., 0, :], frames[..., 1, :], frames[..., 2, :]
    er_ref = _lerp(d, d["s_ori"][:, :, 2])
    np.testing.assert_allclose(er, er_ref / np.linalg.norm(er_ref, axis=-1, keepdims=True), atol=1e-12)
    np.testing.assert_allclose(np.einsum("...ij,...kj->...ik", frames, frames), np.broadcast_to(np.eye(3), frames.shape),
                               atol=1e-12)
    np.testing.assert_allclose(np.cross(en, er), et, atol=1e-12)      # e_t = e_n x e_r
    off = d["geo"][0][None, :, None] * en - d["geo"][1][None, :, None] * et
    np.testing.assert_allclose(pos, line + off, atol=1e-12)
    np.testing.assert_allclose(vel, _lerp(d, d["s_vel"]) + np.cross(_lerp(d, d["s_omega"]), off), atol=1e-12)
    np.testing.assert_allclose(mean, np.r_[wind0.mean(axis=(0, 1)), vel.mean(axis=(0, 1))], atol=1e-12)
    for model in (TWR_POTENTIAL, TWR_POTENTIAL_BAK):
        out = _inflow(d, model, t_pos, line4, table)
        ref = np.zeros((NB * NN, 3))
        base = t_pos[0] - line4[:3] * line4[3]
        tower_disturbed_wind(out[1].reshape(-1, 3), wind0.reshape(-1, 3), base, line4[:3], *table, model, ref)
        assert np.array_equal(out[4].reshape(-1, 3), ref)
        assert np.array_equal(out[6], mean)            # the mean is of the undisturbed wind


def test_rotor_loads_conserve_force_and_moment_and_tower_drag():
    d = _rotor(1)
    rng = np.random.default_rng(2)
    line = _lerp(d, d["s_pos"])
    pos = line + rng.standard_normal((NB, NN, 3)) * 0.2
    force = rng.standard_normal((NB, NN, 6)) * 1e3
    t_pos, t_vel = rng.standard_normal((NT, 3)), rng.standard_normal((NT, 3))
    t_ori = np.linalg.qr(rng.standard_normal((NT, 3, 3)))[0]
    t_wind = rng.standard_normal((NT, 3)) + [10.0, 0.0, 0.0]
    tnodes = np.abs(rng.standard_normal((3, NT))) + 0.1
    bpos, bf, bm = np.zeros((NB * NS, 3)), np.zeros((NB * NS, 3)), np.zeros((NB * NS, 3))
    tpos, tf = np.zeros((NT, 3)), np.full((NT, 3), 7.0)
    rotor_loads(force, pos, line, d["jmap"], d["wmap"], d["s_pos"], t_pos, t_vel, t_ori, t_wind, tnodes, 1.225,
                False, bpos, bf, bm, tpos, tf)
    assert np.array_equal(bpos, d["s_pos"]) and np.array_equal(tpos, t_pos)
    assert np.all(tf == 7.0)                             # no tower drag: left as it is
    # reference: the exact integral of the loads linear along each straight element (x(s), f(s), m(s) linear),
    # per unit length of the structural line (line), acting at pos
    f, m, L = force[..., :3], force[..., 3:], np.linalg.norm(np.diff(line, axis=1), axis=2)[..., None]
    x0, x1, f0, f1 = pos[:, :-1], pos[:, 1:], f[:, :-1], f[:, 1:]
    ref_f = (L * (f0 + f1) / 2).sum(axis=(0, 1))
    ref_m = (L * ((m[:, :-1] + m[:, 1:]) / 2 + (np.cross(x0, 2 * f0 + f1) + np.cross(x1, f0 + 2 * f1)) / 6)
             ).sum(axis=(0, 1))                          # about the origin
    np.testing.assert_allclose(bf.sum(axis=0), ref_f, rtol=1e-12, atol=1e-8)
    np.testing.assert_allclose((bm + np.cross(bpos, bf)).sum(axis=0), ref_m, rtol=1e-10, atol=1e-6)
    assert np.all(bf[NS - 1::NS] == 0.0) and np.all(bm[NS - 1::NS] == 0.0)   # the tip points (last of a blade)
    rotor_loads(force, pos, line, d["jmap"], d["wmap"], d["s_pos"], t_pos, t_vel, t_ori, t_wind, tnodes, 1.225,
                True, bpos, bf, bm, tpos, tf)
    fpl = np.zeros((NT, 3))
    tower_drag_loads(t_wind - t_vel, np.ascontiguousarray(t_ori[:, :, 2]), tnodes[0], tnodes[1], 1.225, fpl)
    assert np.array_equal(tf, fpl * tnodes[2][:, None])


def test_blade_root_force_and_flap_moment_of_a_linear_line_load_are_exact():
    """A straight blade along z (NREL 5-MW AeroDyn node radii, ElastoDyn-like structural stations at the
    element centres plus the tip), normal load f(r) = a + b r per unit length [N/m] in x. Root force
    int f dr and flap moment int (r - r_root) f dr are exact on the structural nodes; the trapezoid
    lumps alone (sum r f dr) miss the moment by sum L^3 b / 6 (checked, so the test tells them apart)."""
    r = np.array([1.5, 2.8667, 5.6, 8.3333, 11.75, 15.85, 19.95, 24.05, 28.15, 32.25, 36.35, 40.45, 44.55,
                  48.65, 52.75, 56.1667, 58.9, 61.6333, 63.0])
    nn, r_root, tip = r.size, 1.5, 63.0
    stations = r_root + (np.arange(17) + 0.5) * (tip - r_root) / 17
    s_r = np.concatenate([stations, [tip]])
    ns = s_r.size
    j0, j1, w0, w1 = blade_node_map(s_r, 1, r)
    jmap, wmap = np.stack([j0, j1]), np.stack([w0, w1])
    s_pos = np.zeros((ns, 3))
    s_pos[:, 2] = s_r
    pos = np.zeros((1, nn, 3))
    pos[0, :, 2] = r
    line = pos.copy()
    a, b = 500.0, 60.0
    force = np.zeros((1, nn, 6))
    force[0, :, 0] = a + b * r
    L = np.diff(r)
    dr = np.zeros((1, nn))
    dr[0, :-1] += 0.5 * L
    dr[0, 1:] += 0.5 * L
    bpos, bf, bm = np.zeros((ns, 3)), np.zeros((ns, 3)), np.zeros((ns, 3))
    z3 = np.zeros((1, 3))
    rotor_loads(force, pos, line, jmap, wmap, s_pos, z3, z3, np.eye(3)[None], z3, np.ones((3, 1)), 1.225,
                False, bpos, bf, bm, np.zeros((1, 3)), np.zeros((1, 3)))
    F_exact = a * (tip - r_root) + b * (tip ** 2 - r_root ** 2) / 2
    u = lambda x: a * (x ** 2 / 2 - r_root * x) + b * (x ** 3 / 3 - r_root * x ** 2 / 2)
    M_exact = u(tip) - u(r_root)                         # int (r - r_root)(a + b r) dr, about -y
    root = np.array([0.0, 0.0, r_root])
    M_root = (bm + np.cross(bpos - root, bf)).sum(axis=0)
    np.testing.assert_allclose(bf.sum(axis=0), [F_exact, 0.0, 0.0], rtol=1e-13, atol=1e-8)
    np.testing.assert_allclose(M_root, [0.0, M_exact, 0.0], rtol=1e-13, atol=1e-6)
    # ElastoDyn has no load node at the tip: the outermost aerodynamic loads land on the last station
    assert np.all(bf[-1] == 0.0) and np.all(bm[-1] == 0.0) and np.all(bf[:-1, 0] > 0.0)
    M_trap = np.sum(dr[0] * force[0, :, 0] * (r - r_root))
    assert abs(M_trap - M_exact - b * np.sum(L ** 3) / 6) < 1e-8 * M_exact
    assert abs(M_trap / M_exact - 1) > 1e-3
