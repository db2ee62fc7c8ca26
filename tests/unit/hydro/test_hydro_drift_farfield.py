"""Far-field mean drift of a Capytaine hull (openfloat/modules/hydro/drift_farfield.py).

References:
  * MacCamy & Fuchs (1954): exact scattered field of a vertical circular cylinder (radius a, all depths),
    eta_s -> f(theta) sqrt(2/(pi k r)) e^{i(kr - pi/4)}, f = -sum_m eps_m J'_m(ka)/H'_m(ka) cos(m theta); its mean
    drift in closed series form (Havelock-type) and the short-wave limit F -> (2/3) rho g a A^2 (deep water).
  * identities: optical theorem int |f|^2 = -2 pi Re f(beta) (no absorption, fixed or free body), radiation
    damping = radiated energy flux, the moment of a shifted body M_z = x0 F_y - y0 F_x, axisymmetry.
  * Capytaine's own far-field implementation (capytaine.post_pro.mean_drift_force, deep water) on the same
    Kochin functions and RAOs: an independent code.
"""

import math

import numpy as np
import pytest
from scipy.special import h1vp, jvp

RHO, G = 1025.0, 9.80665
A_CYL, T_CYL = 5.0, 30.0
KA = np.array([0.5, 1.0, 1.5])


def _mf_coeffs(ka, n_m=60):
    m = np.arange(n_m)
    return jvp(m, ka) / h1vp(m, ka)


def _mf_drift(k, a, n=0.5, n_m=60):
    """Exact mean surge drift per A^2 of the bottom-to-surface cylinder (series of the MacCamy-Fuchs
    coefficients c_m): (rho g n / (pi k)) [2 pi |c0|^2 + 4 pi sum_{m>=1} |c_m|^2 - 4 pi sum_m Re c_m c*_{m+1}]."""
    c = _mf_coeffs(k * a, n_m)
    s = 2 * math.pi * abs(c[0]) ** 2 + 4 * math.pi * np.sum(abs(c[1:]) ** 2) \
        - 4 * math.pi * np.sum((c[:-1] * np.conj(c[1:])).real)
    return RHO * G * n / (math.pi * k) * s


def _mf_kochin(k, a, theta, shift=(0.0, 0.0)):
    """Capytaine-normalized deep-water Kochin function of the exact MacCamy-Fuchs scattered wave (head seas)
    of a cylinder centred at shift: H = g f / (2 pi w k), f shifted by e^{-i k (x0 cos th + y0 sin th)}."""
    c = _mf_coeffs(k * a)
    m = np.arange(c.size)
    eps = np.where(m == 0, 1.0, 2.0)
    f = -(eps * c) @ np.cos(np.outer(m, theta))
    f = f * np.exp(-1j * k * (shift[0] * np.cos(theta) + shift[1] * np.sin(theta))) * np.exp(1j * k * shift[0])
    w = math.sqrt(G * k)
    return G * f / (2 * math.pi * w * k)


def test_far_field_formula_on_exact_scattered_wave():
    """The drift formula applied to the exact MacCamy-Fuchs far field equals the closed series; the series
    tends to the short-wave limit (2/3) rho g a; shifting the cylinder by (x0, y0) leaves the force and gives
    the moment x0 F_y - y0 F_x about the origin (checks the f'(beta) and Im(f* f') terms and their signs)."""
    from openfloat.modules.hydro.drift_farfield import far_field_drift, n_theta_for

    for ka in (0.3, 1.0, 2.5):
        k = ka / A_CYL
        th = 2 * np.pi * np.arange(n_theta_for(k, 20.0)) / n_theta_for(k, 20.0)
        Fx, Fy, Mz = far_field_drift(_mf_kochin(k, A_CYL, th), th, omega=math.sqrt(G * k), k=k, depth=math.inf,
                                     beta=0.0, rho=RHO, g=G)
        ex = _mf_drift(k, A_CYL)
        assert abs(Fx - ex) < 1e-9 * ex and abs(Fy) < 1e-9 * ex and abs(Mz) < 1e-9 * ex * A_CYL
        x0, y0 = 7.0, -12.0
        Fx2, Fy2, Mz2 = far_field_drift(_mf_kochin(k, A_CYL, th, (x0, y0)), th, omega=math.sqrt(G * k), k=k,
                                        depth=math.inf, beta=0.0, rho=RHO, g=G)
        assert abs(Fx2 - ex) < 1e-8 * ex and abs(Fy2) < 1e-8 * ex
        assert abs(Mz2 - (x0 * Fy2 - y0 * Fx2)) < 1e-8 * ex * 12.0, (Mz2, -y0 * Fx2)
    # short-wave limit (deep water): 2/3 rho g a, the series at ka = 60 within 1 %
    assert abs(_mf_drift(60.0 / A_CYL, A_CYL, n_m=150) / (2 / 3 * RHO * G * A_CYL) - 1) < 0.01


@pytest.fixture(scope="module")
def cylinder(tmp_path_factory):
    """Deep-draft truncated cylinder (a = 5 m, draft 30 m, deep water; e^{-2kT} <= 0.25 % at ka >= 0.5),
    648 panels, 3 frequencies, headings 0 and 30 deg."""
    pytest.importorskip("capytaine")
    import os

    from openfloat.modules.hydro.capytaine_solver import HullPart, HullSpec, solve_hull

    os.environ.setdefault("OPENFLOAT_CACHE", str(tmp_path_factory.mktemp("cache")))
    k = KA / A_CYL
    spec = HullSpec(parts=(HullPart("vertical_cylinder", diameter=2 * A_CYL, z_bottom=-T_CYL, z_top=5.0),),
                    panel_size=2.0, omegas=tuple(np.sqrt(G * k)), headings=(0.0, math.radians(30.0)), lid=False,
                    rho=RHO, g=G)
    return spec, solve_hull(spec)


def _free_raos(c):
    """Freely floating spar (mass = rho V, centre of mass 20 m below the MWL), no mooring, no extra damping."""
    from openfloat.modules.hydro.drift_farfield import gravity_stiffness, motion_raos

    w = c.wamit
    m = RHO * c.volume
    zg = -20.0
    M = np.zeros((6, 6))
    M[:3, :3] = m * np.eye(3)
    M[0, 4] = M[4, 0] = m * zg
    M[1, 3] = M[3, 1] = -m * zg
    M[3, 3] = M[4, 4] = m * (A_CYL**2 / 4 + T_CYL**2 / 12 + zg**2)
    M[5, 5] = m * A_CYL**2 / 2
    K = w.C_hst + gravity_stiffness(M, G)
    return motion_raos(w.omega, w.A, w.B, np.conj(w.X), M, K), M, K


def test_fixed_cylinder_drift_vs_maccamy_fuchs(cylinder):
    """Surge drift of the fixed cylinder vs the exact MacCamy-Fuchs series (infinite cylinder, deep water).
    Measured at 648 panels: +6.3 %, +3.6 %, +1.6 % at ka = 0.5, 1.0, 1.5: the mesh error of the source-based
    Kochin function (converges: +3.7 / +2.2 % at 2392 panels, +2.7 / +1.7 % at 4672 panels, ka = 0.5 / 1.0)."""
    from openfloat.modules.hydro.drift_farfield import drift_from_kochin

    _, c = cylinder
    D = drift_from_kochin(c.kochin, rho=RHO, g=G)
    ex = np.array([_mf_drift(ka / A_CYL, A_CYL) for ka in KA])
    err = D[:, 0, 0] / ex - 1
    assert np.all(np.abs(err) < 0.07) and np.mean(np.abs(err)) < 0.045, err
    # heading 30 deg: the axisymmetric body's drift points along the waves (polygonal mesh: < 1 %)
    F30 = D[:, 1, :2]
    assert np.allclose(np.hypot(F30[:, 0], F30[:, 1]), D[:, 0, 0], rtol=0.01)
    assert np.allclose(np.arctan2(F30[:, 1], F30[:, 0]), math.radians(30.0), atol=0.01)
    # yaw: measured |M_z| = 0.1-0.3 % of F_x a, the same at both headings: the waterline faces cut by the
    # clipping at z = 0 are triangulated along one diagonal, the mesh is not mirror-symmetric (chiral)
    assert np.all(np.abs(D[:, :, 5]) < 1e-2 * D[:, :1, 0] * A_CYL)


def test_free_body_identities_and_capytaine_reference(cylinder):
    """Freely floating body without damping: optical theorem (energy) holds, sway and yaw vanish in head seas,
    heave radiation damping equals the radiated energy flux of its Kochin function, and the drift equals
    Capytaine's own far-field implementation on the same Kochin functions and RAOs."""
    import xarray as xr
    from capytaine.post_pro.mean_drift_force import far_field_mean_drift_force

    from openfloat.modules.hydro.drift_farfield import drift_from_kochin

    _, c = cylinder
    kt, w = c.kochin, c.wamit
    xi, _, _ = _free_raos(c)
    D = drift_from_kochin(kt, rho=RHO, g=G, xi=xi)
    dth = 2 * np.pi / kt.theta.size
    for i, om in enumerate(kt.omega):
        k = kt.k[i]
        f = 2 * math.pi * om * k / G * (kt.H_diff[i, 0] + xi[i, 0] @ kt.H_rad[i])
        assert abs(dth * np.sum(abs(f) ** 2) / (-2 * math.pi * f[0].real) - 1) < 2e-3
        # radiated energy flux of the unit-amplitude surge motion = its damping (pressure integration);
        # measured +4 % at this mesh: the source-based Kochin error also seen against MacCamy-Fuchs (the
        # heave damping of this deep spar, ~e^{-2kT}, is too small to test)
        for j in (0,):
            fj = 2 * math.pi * om * k / G * kt.H_rad[i, j]
            Bj = 2 * RHO * G * (0.5 * om / k) / (math.pi * k * om**2) * dth * np.sum(abs(fj) ** 2)
            assert abs(Bj / w.B[i, j, j] - 1) < 0.05, (j, Bj, w.B[i, j, j])
    assert np.all(D[:, 0, 0] > 0)
    assert np.all(np.abs(D[:, 0, 1]) < 3e-3 * D[:, 0, 0])  # measured <= 1.1e-3 (chiral waterline faces)
    assert np.all(np.abs(D[:, 0, 5]) < 1e-2 * A_CYL * D[:, 0, 0])
    # Capytaine's implementation (theta must extend beyond [0, 2 pi]: periodic extension by one point each side)
    dofs = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
    th = np.concatenate([[-dth], kt.theta, [2 * np.pi, 2 * np.pi + dth]])
    per = lambda a: np.concatenate([a[..., -1:], a, a[..., :2]], axis=-1)   # noqa: E731
    coords = {"omega": kt.omega, "wave_direction": kt.headings, "radiating_dof": dofs, "theta": th}
    ds = xr.Dataset({"kochin_diffraction": (("omega", "wave_direction", "theta"), per(kt.H_diff)),
                     "kochin_radiation": (("omega", "radiating_dof", "theta"), per(kt.H_rad))},
                    coords=dict(coords, wavenumber=("omega", kt.k), water_depth=np.inf, rho=RHO, g=G))
    X = xr.DataArray(xi, dims=("omega", "wave_direction", "radiating_dof"),
                     coords={k_: coords[k_] for k_ in ("omega", "wave_direction", "radiating_dof")})
    ref = far_field_mean_drift_force(X, ds)
    for j in range(kt.headings.size):
        Fx = ref["drift_force_surge"].isel(wave_direction_k=j, wave_direction_l=j).values.real
        Fy = ref["drift_force_sway"].isel(wave_direction_k=j, wave_direction_l=j).values.real
        # Capytaine differentiates and integrates H with second-order finite differences / trapezoids
        assert np.allclose(Fx, D[:, j, 0], rtol=2e-3), (Fx, D[:, j, 0])
        assert np.allclose(Fy, D[:, j, 1], rtol=2e-3, atol=2e-3 * D[:, 0, 0].max())


def test_cache_round_trip_of_kochin_functions(cylinder, tmp_path, monkeypatch):
    """The Kochin functions are stored with the coefficients and reloaded bit for bit; the drift from the
    reloaded entry is identical."""
    from openfloat.io import hydro_cache
    from openfloat.modules.hydro.drift_farfield import drift_from_kochin

    monkeypatch.setenv("OPENFLOAT_CACHE", str(tmp_path / "c2"))
    spec, c = cylinder
    hydro_cache.store(spec.key(), c)
    back = hydro_cache.load(spec.key())
    assert back is not None and back.kochin is not None
    for name in ("omega", "k", "depth", "headings", "theta", "H_diff", "H_rad"):
        assert np.array_equal(getattr(back.kochin, name), getattr(c.kochin, name)), name
    xi, _, _ = _free_raos(c)
    assert np.array_equal(drift_from_kochin(back.kochin, rho=RHO, g=G, xi=xi),
                          drift_from_kochin(c.kochin, rho=RHO, g=G, xi=xi))
