"""A Capytaine hull deck with Newman drift switched on (no WAMIT files) runs a TLP in an irregular sea; its
mean surge offset vs the frequency-domain estimate sum_j a_j^2 D(w_j) / K_11 (K_11 = tendon tension / length)
of the same drift table (sign and order of magnitude: slow-drift surge oscillations at the 37 s surge period
remain in the 200 s average)."""

import math

import numpy as np
import pytest

pytest.importorskip("capytaine")

from tests.unit.hydro.test_hydro_hull_irregular import DEPTH, DRAFT, G, HULL, RHO, D  # noqa: E402


def test_capytaine_hull_with_newman_drift_mean_offset(tmp_path, monkeypatch):
    import yaml

    from openfloat.io.deck import load_deck  # noqa: F401  (deck schema incl. hydro.drift)
    from openfloat.modules.hydro.drift import mean_drift
    from openfloat.simulation import run

    monkeypatch.setenv("OPENFLOAT_CACHE", str(tmp_path / "cache"))
    V = math.pi * (D / 2) ** 2 * DRAFT
    mass, zg = 1.0e6, -8.0
    T_each = (RHO * V - mass) * G / 3
    L, ea = DEPTH - DRAFT, 1.0e9
    M = np.zeros((6, 6))
    M[:3, :3] = mass * np.eye(3)
    M[0, 4] = M[4, 0] = mass * zg
    M[1, 3] = M[3, 1] = -mass * zg
    M[3, 3] = M[4, 4] = 4.0e7 + mass * zg**2
    M[5, 5] = 1.25e7
    K11 = 3 * T_each / L
    K = np.zeros((6, 6))
    K[0, 0] = K[1, 1] = K11
    K[2, 2] = 3 * ea / L
    K[3, 3] = K[4, 4] = ea / L * 3 * 25.0 / 2
    sea = {"waves": "irregular", "spectrum": "jonswap", "hs": 6.0, "tp": 9.0, "gamma": 3.3, "seed": 3,
           "duration": 400.0, "omega_min": 0.2, "omega_max": 2.5, "ramp_time": 20.0}
    deck = {
        "openfloat": 1, "name": "hull_tlp_drift",
        "simulation": {"dt": 0.05, "t_max": 240.0, "integrator": "generalized_alpha", "rho_inf": 1.0},
        "environment": {"gravity": G, "water_density": RHO, "water_depth": DEPTH, "sea_state": sea},
        "structure": {"model": "rigid", "reference_point": [0.0, 0.0, 0.0],
                      "bodies": [{"name": "hull", "mass": mass, "cm": [0.0, 0.0, zg],
                                  "inertia": [4.0e7, 4.0e7, 1.25e7]}]},
        "hydro": {"model": "potential_flow", "radiation": {"method": "convolution", "t_cut": 30.0}, "hull": HULL,
                  "drift": {"method": "newman", "motion": "free", "mass_matrix": M.tolist(), "stiffness": K.tolist()}},
        "mooring": {"model": "tendons", "tendons": [
            {"fairlead": [5.0, 0.0, -DRAFT], "anchor": [5.0, 0.0, -DEPTH], "unstretched_length": L / (1 + T_each / ea),
             "ea": ea, "mass_per_length": 0.0, "diameter": 0.0, "headings_deg": [0, 120, 240]}]},
    }
    p = tmp_path / "deck.yaml"
    p.write_text(yaml.safe_dump(deck))
    res = run(p)
    assert res.diverged is None
    hyd = res.summary["hydro"]
    assert hyd["potential_flow"] == "capytaine" and hyd["drift"]["motion"] == "free"
    # frequency-domain estimate from the same drift table and the run's wave components
    from openfloat.commands.hydro import hull_coefficients_of_deck
    from openfloat.io.deck import load_deck as _ld
    from openfloat.modules.hydro.module import HydroModule
    from openfloat.modules.hydro.sea_state import build_sea_state

    coeffs, hit, _ = hull_coefficients_of_deck(p)
    assert hit and coeffs.kochin is not None
    cfg = _ld(p).data["hydro"]
    s = build_sea_state(_ld(p).data["environment"]["sea_state"], depth=DEPTH, g=G, t_max=240.0)
    om, hd, tab = HydroModule._capytaine_drift(cfg, coeffs.wamit, coeffs.kochin, coeffs.wamit.C_hst,
                                               cfg["additional"], np.zeros(3), RHO, G, {}, None)
    F = mean_drift(om, hd, tab, omega=s.waves.omega, amplitude=s.waves.amplitude, heading=s.waves.heading)[0]
    x_est = F / K11
    t = res.time
    x = res.channel("PtfmSurge")[t > 40.0]
    assert F > 0 and x_est > 0
    ratio = float(np.mean(x)) / x_est
    assert 0.5 < ratio < 2.0, (np.mean(x), x_est)
