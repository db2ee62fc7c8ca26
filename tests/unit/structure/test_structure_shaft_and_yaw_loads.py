"""ElastoDyn load channels of the flexible turbine (elastic_record, ElastoDyn.f90 CalcOutput):
low-speed shaft (LSShftFxa/Fya/Fza, LSSTipMya/Mza, LSSGagMya/Mza), yaw bearing (YawBrFxp..Mzp),
blade roots (RootF*c/b, RootM*c/b of every blade), blade gages (Spn<g>ML*b<k>), NcIMURA*s,
against closed forms on the rosco NREL 5-MW (land) ElastoDyn model:

* parked, rigid, gravity only: yaw-bearing force = RNA weight, yaw-bearing pitch moment = RNA
  weight x CM offset, shaft axial force = rotor weight x sin(tilt), blade-root moments = blade
  weight x first moment, gage moment = weight moment of the blade beyond the gage;
* rigid rotor spun up from rest by a known aerodynamic torque Q about the shaft: rotor
  acceleration Q / (J_rotor + N^2 J_gen), shaft torque = Q - J_rotor x acceleration.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from openfloat.modules.structure import elastic_kinematics as ek
from tests.unit.structure.elastic_decks import rosco_dir

DOFS_OFF = {k: False for k in ("surge", "sway", "heave", "roll", "pitch", "yaw", "tower_fa1", "tower_fa2",
                               "tower_ss1", "tower_ss2", "nacelle_yaw", "generator", "drivetrain", "flap1",
                               "flap2", "edge1")}


def _structure(dofs: dict, azimuth: float = 0.0):
    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import validate_deck

    ed = rosco_dir() / "NRELOffshrBsline5MW_Onshore_ElastoDyn.dat"
    raw = {"openfloat": 1, "simulation": {"dt": 0.01, "t_max": 1.0, "integrator": "rk4"},
           "structure": {"model": "elastic", "elastodyn": str(ed), "dofs": {**DOFS_OFF, **dofs},
                         "initial": {"rotor_speed": 0.0, "azimuth": azimuth, "blade_pitch": 0.0,
                                     "tower_fa": 0.0, "tower_ss": 0.0, "blade_oop": 0.0, "blade_ip": 0.0}}}
    return Simulation(validate_deck(raw, Path("loads.yaml").resolve())).structure


def _record(st, hub_moment=None):
    """Channels {name: value} after solving the accelerations with the given hub moment [N m]."""
    from openfloat.glue.solve import solve_enabled

    m, p, w, u = st.module, st.p, st.w, st.u
    for name in ("platform_loads", "tower_loads", "blade_loads", "hub_loads", "nacelle_loads"):
        u[name].force[:] = 0.0
        u[name].moment[:] = 0.0
    if hub_moment is not None:
        u["hub_loads"].moment[0] = hub_moment
    u["blade_pitch"] = np.zeros(p.n_blades)
    n = m.n_dof
    Mm, f = m.mass_and_forces(0.0, u, p, st.x, w)
    vd = np.zeros(n)
    assert solve_enabled(Mm, f, p.enabled, np.zeros((n, n + 1)), vd)
    w.vdot[:] = vd
    out = np.zeros(len(m.channels(p)))
    m.record(0.0, u, None, p, st.x, w, out)
    return dict(zip([c.name for c in m.channels(p)], out)), vd


def _main():
    from openfloat.io.elastodyn import read_elastodyn_main
    return read_elastodyn_main(rosco_dir() / "NRELOffshrBsline5MW_Onshore_ElastoDyn.dat")


def _blade_sums(p):
    """Per blade: mass, first moment about the root and second moment about the root (lumped
    nodes of the structural model: element masses at the element centres, tip mass at the tip)."""
    out = []
    for k, bm in enumerate(p.blade_modal):
        m = np.append(bm.mass_den * bm.dr, bm.tip_mass)
        r = np.append(bm.r, bm.flex_length)
        out.append((m.sum(), (m * r).sum(), (m * r * r).sum(), m, r))
    return out


@pytest.mark.parametrize("azimuth", [0.0, 37.0])
def test_parked_gravity_loads_closed_form(azimuth):
    st = _structure({}, azimuth=azimuth)
    p = st.p
    ch, _ = _record(st)
    main = _main()
    g = p.gravity
    tilt, beta = np.radians(main.get("ShftTilt")), p.precone[0]
    hub_rad = p.hub_rad
    blades = _blade_sums(p)
    m_bl = sum(b[0] for b in blades)
    m_rot = m_bl + main.get("HubMass")
    m_rna = m_rot + main.get("NacMass")
    # yaw bearing: the weight of nacelle + rotor (YawBrMass is below the bearing, as ElastoDyn)
    assert ch["YawBrFzp"] == pytest.approx(-m_rna * g / 1e3, rel=1e-12)
    assert abs(ch["YawBrFxp"]) < 1e-9 and abs(ch["YawBrFyp"]) < 1e-9
    # pitch moment = g sum m x (x downwind of the tower axis); the coned blades of a symmetric rotor
    # put their weight on the shaft axis at apex + sum m (hub_rad + r) sin(beta) along x_s
    x_apex = main.get("OverHang") * np.cos(tilt)
    cone = sum(((hub_rad + b[4]) * b[3]).sum() for b in blades) * np.sin(beta)
    mx = (main.get("NacMass") * main.get("NacCMxn") + main.get("HubMass") * (x_apex + main.get("HubCM") * np.cos(tilt))
          + m_bl * x_apex + cone * np.cos(tilt))
    assert ch["YawBrMyp"] == pytest.approx(g * mx / 1e3, rel=1e-9)
    assert abs(ch["YawBrMzp"]) < 1e-6
    assert ch["YawBrMxp"] == pytest.approx(-g * main.get("NacMass") * main.get("NacCMyn") / 1e3, abs=1e-6)
    # shaft: axial force = rotor weight component along the tilted shaft; no torque
    assert ch["LSShftFxa"] == pytest.approx(-m_rot * g * np.sin(tilt) / 1e3, rel=1e-9)
    assert abs(ch["LSShftTq"]) < 1e-6
    shear = np.hypot(ch["LSShftFya"], ch["LSShftFza"])
    assert shear == pytest.approx(m_rot * g * np.cos(tilt) / 1e3, rel=1e-9)
    # shaft bending at the apex: weight of hub (HubCM) and coned blades about the apex
    bend = g * (main.get("HubMass") * main.get("HubCM") + cone) * np.cos(tilt) / 1e3
    assert np.hypot(ch["LSSTipMya"], ch["LSSTipMza"]) == pytest.approx(abs(bend), rel=1e-9)
    L = p.shaft_gage
    assert ch["LSSGagMya"] == pytest.approx(ch["LSSTipMya"] + L * ch["LSShftFza"], rel=1e-12)
    # blade roots: weight x first moment; blade k at azimuth psi_k, z_c = blade axis
    R = st.w.R
    ez = np.array([0.0, 0.0, 1.0])
    for k, (mb, s1, _, m, r) in enumerate(blades, start=1):
        Rc = R[ek.F_C0 + k - 1]
        assert ch[f"RootFzc{k}"] == pytest.approx(-mb * g * (Rc[:, 2] @ ez) / 1e3, rel=1e-9)
        assert ch[f"RootFxc{k}"] == pytest.approx(-mb * g * (Rc[:, 0] @ ez) / 1e3, rel=1e-9, abs=1e-9)
        mxc = g * s1 * (Rc[:, 1] @ ez) / 1e3       # (r z_c) x (-m g e_z) . x_c
        myc = -g * s1 * (Rc[:, 0] @ ez) / 1e3
        name_x, name_y = ("RootMxc1", "RootMyc1") if k == 1 else (f"RootMxc{k}", f"RootMyc{k}")
        assert ch[name_x] == pytest.approx(mxc, rel=1e-9, abs=1e-9)
        assert ch[name_y] == pytest.approx(myc, rel=1e-9, abs=1e-9)
        # pitch 0: b = c
        assert ch[f"RootMxb{k}"] == pytest.approx(ch[name_x], rel=1e-12, abs=1e-12)
        assert ch[f"RootMyb{k}"] == pytest.approx(ch[name_y], rel=1e-12, abs=1e-12)
        assert ch[f"TwstDefl{k}"] == 0.0
    # a gage: the blade beyond it (half the gage element, arm dr/4) about the gage node
    for row, (k, gi) in zip(p.gages, p.gage_ids):
        kb, j = int(row[0]), int(row[1])
        _, _, _, m, r = blades[kb]
        w_ = m.copy()
        w_[:j] = 0.0
        w_[j] *= 0.5
        arm = r - r[j]
        arm[j] = 0.25 * row[4]
        s1 = (w_ * arm).sum()
        Rc = R[ek.F_C0 + kb]
        th = p.blade_modal[kb].twist[j]
        xb = np.cos(th) * Rc[:, 0] - np.sin(th) * Rc[:, 1]
        yb = np.sin(th) * Rc[:, 0] + np.cos(th) * Rc[:, 1]
        M = np.cross(s1 * Rc[:, 2], -g * ez)
        assert ch[f"Spn{gi}MLxb{k}"] == pytest.approx(M @ xb / 1e3, rel=1e-9, abs=1e-9)
        assert ch[f"Spn{gi}MLyb{k}"] == pytest.approx(M @ yb / 1e3, rel=1e-9, abs=1e-9)


def test_gages_from_the_elastodyn_file():
    st = _structure({})
    main = _main()
    nodes = main.get("BldGagNd", list)[:main.get("NBlGages", int)]
    assert [int(r[1]) + 1 for r in st.p.gages[:len(nodes)]] == [int(v) for v in nodes]
    assert st.p.shaft_gage == main.get("ShftGagL")
    names = [c.name for c in st.module.channels(st.p)]
    assert len(names) == len(set(names))
    for n in ("Spn2MLxb1", "Spn2MLyb1", "RootMyc2", "RootMyc3", "YawBrMyp", "LSSGagMza", "NcIMURAys"):
        assert n in names


def test_rigid_rotor_spin_up_shaft_torque():
    """Q on the hub, rotor from rest: alpha = Q / (J_r + N^2 J_g); LSShftTq = Q - J_r alpha
    (the generator inertia's reaction, what the shaft transmits); thrust unchanged by Q."""
    st = _structure({"generator": True}, azimuth=20.0)
    p = st.p
    main = _main()
    Q = 2.0e6
    ch0, _ = _record(st, None)
    x_s = st.w.R[ek.F_S][:, 0]
    ch, vd = _record(st, Q * x_s)
    beta = p.precone[0]
    j_rot = main.get("HubIner") + sum((b[3] * ((p.hub_rad + b[4]) * np.cos(beta)) ** 2).sum()
                                      for b in _blade_sums(p))
    j_gen = main.get("GenIner") * main.get("GBRatio") ** 2
    alpha = Q / (j_rot + j_gen)
    assert vd[ek.I_GEAZ] == pytest.approx(alpha, rel=1e-9)
    assert ch["LSShftTq"] == pytest.approx((Q - j_rot * alpha) / 1e3, rel=1e-9)
    assert ch["LSShftFxa"] == pytest.approx(ch0["LSShftFxa"], rel=1e-9)
    # the nacelle does not move (tower and yaw rigid): no nodding acceleration
    assert abs(ch["NcIMURAys"]) < 1e-9
    # yaw bearing about the shaft: Q less the rate of angular momentum above it, J_r alpha + J_g N alpha
    # (the generator spins at N x the rotor speed, ElastoDyn's AngVelEG); the gearbox housing takes
    # J_g N (N - 1) alpha
    mom = np.array([ch["YawBrMxp"], ch["YawBrMyp"], ch["YawBrMzp"]]) - np.array(
        [ch0["YawBrMxp"], ch0["YawBrMyp"], ch0["YawBrMzp"]])
    n_gear = main.get("GBRatio")
    expected = Q - (j_rot + main.get("GenIner") * n_gear) * alpha
    assert mom @ x_s == pytest.approx(expected / 1e3, rel=1e-9)
    assert expected > 0.05 * Q


@pytest.mark.slow
@pytest.mark.reference
@pytest.mark.turbines
def test_rosco_nrel5mw_deck_shaft_loads_vs_openfast(tmp_path):
    """The rosco NREL-5MW.fst imported unchanged, 60 s (rotor decelerating from 12.1 rpm): the
    ElastoDyn RotTorq the deck asks for is the shaft torque (LSShftTq); its mean and standard
    deviation against OpenFAST v5's output of the same deck (mean within 2 %, std within 15 %),
    and RootMyc1 (blade root, c frame) within 2 %. YawBrMyp is not asserted: see the report in
    docs/user/channels.md (aerodynamic nodding moment, not the channel's definition)."""
    import warnings

    from openfloat.core.paths import reference_root
    from openfloat.io.out_file import read_out_dataframe
    from openfloat.simulation import run

    ref_file = reference_root() / "openfast_outputs" / "rosco_nrel5mw_land.out"
    if not ref_file.is_file():
        pytest.skip(f"OpenFAST reference output not found: {ref_file}")
    ref = read_out_dataframe(ref_file)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = run(rosco_dir() / "NREL-5MW.fst", outdir=tmp_path, t_max=float(ref["Time"].iloc[-1]))
    assert "RotTorq" in res.names
    np.testing.assert_array_equal(res.channel("RotTorq"), res.channel("LSShftTq"))
    for name, tol_std in (("RotTorq", 0.15), ("RootMyc1", 0.15)):
        ours, theirs = res.channel(name), ref[name].to_numpy()
        assert ours.mean() == pytest.approx(theirs.mean(), rel=0.02), name
        assert ours.std() == pytest.approx(theirs.std(), rel=tol_std), name


def test_blade_tip_deflections_all_blades_and_imu_under_yaw_acceleration():
    """Blades 2..N deflected as blade 1 have its OoPDefl/IPDefl (rotational symmetry); a yaw
    moment on the nacelle at rest: IMU acceleration = alpha e_z x r_imu along ys/zs, nacelle angular
    acceleration alpha e_z along xs/ys/zs (shaft tilted by ShftTilt)."""
    st = _structure({"flap1": True, "edge1": True, "nacelle_yaw": True}, azimuth=25.0)
    p, w = st.p, st.w
    x = st.x.x
    for k in range(p.n_blades):
        x[ek.I_BLADE + 3 * k:ek.I_BLADE + 3 * k + 3] = [1.2, 0.0, -0.4]
    w.x_cached[:] = np.nan
    st.u["yaw_moment"][0] = 5.0e6
    ch, vd = _record(st)
    for k in range(2, p.n_blades + 1):
        assert ch[f"OoPDefl{k}"] == pytest.approx(ch["OoPDefl1"], rel=1e-9)
        assert ch[f"IPDefl{k}"] == pytest.approx(ch["IPDefl1"], rel=1e-9)
    assert abs(ch["OoPDefl1"]) > 0.5 and abs(ch["IPDefl1"]) > 0.1
    # IMU: rigid nacelle yawing from rest about the tower axis through the tower top
    main = _main()
    alpha = vd[ek.I_YAW]
    assert abs(alpha) > 0.0
    tilt = np.radians(main.get("ShftTilt"))
    r = np.array([main.get("NcIMUxn"), main.get("NcIMUyn"), main.get("NcIMUzn")])
    a = np.cross([0.0, 0.0, alpha], r)
    ys, zs = np.array([0.0, 1.0, 0.0]), np.array([-np.sin(tilt), 0.0, np.cos(tilt)])
    xs = np.array([np.cos(tilt), 0.0, np.sin(tilt)])
    assert ch["NcIMUTAys"] == pytest.approx(a @ ys, rel=1e-9, abs=1e-12)
    assert ch["NcIMUTAzs"] == pytest.approx(a @ zs, rel=1e-9, abs=1e-12)
    for name, axis in (("NcIMURAxs", xs), ("NcIMURAys", ys), ("NcIMURAzs", zs)):
        assert ch[name] == pytest.approx(np.degrees(alpha * axis[2]), rel=1e-9, abs=1e-12), name
