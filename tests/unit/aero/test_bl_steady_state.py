"""Steady-state limit of the Beddoes-Leishman models (bl_steady_state.py), analytic checks.

A polar built from the model's own Kirchhoff decomposition (f < 1, f_c within its range) is
returned unchanged; a polar whose attached normal force lies above the C_nalpha line is capped
at that line while its chord force is kept; beyond UACutout the static polar is used.
"""

import math

import numpy as np
import pytest

from openfloat.modules.aero.bl_steady_state import (UA_BL_GONZALEZ, UA_BL_MINNEMA_PIERCE,
                                                    bl_steady_coefficients)

CNA, A0, CD0 = 6.2, math.radians(-3.0), 0.006
ALPHA = np.radians(np.linspace(-20.0, 30.0, 201))


def _kirchhoff(f, mode):
    return ((1 + np.sqrt(f)) / 2) ** 2 if mode == UA_BL_MINNEMA_PIERCE else ((1 + 2 * np.sqrt(f)) / 3) ** 2


def _polar(cn, cc, a=ALPHA):
    cl = cn * np.cos(a) + cc * np.sin(a)
    cd = cn * np.sin(a) - cc * np.cos(a) + CD0
    return cl, cd


@pytest.mark.parametrize("mode", [UA_BL_MINNEMA_PIERCE, UA_BL_GONZALEZ])
def test_consistent_polar_is_its_own_steady_state(mode):
    ae = ALPHA - A0
    f = 0.05 + 0.9 / (1 + np.exp((np.abs(ae) - math.radians(12)) / math.radians(2)))   # 0.05 < f < 0.95
    fc = (0.3 + 0.8 * f) ** 2                                                           # < 1.44
    cn = CNA * ae * _kirchhoff(f, mode)
    cc = CNA * ae * np.tan(ALPHA) * (np.sqrt(fc) - 0.2)
    cl, cd = _polar(cn, cc)
    cl_ss, cd_ss = bl_steady_coefficients(ALPHA, cl, cd, alpha0=A0, cn_alpha=CNA, cd0=CD0, ua_mod=mode)
    np.testing.assert_allclose(cl_ss, cl, atol=1e-12)
    np.testing.assert_allclose(cd_ss, cd, atol=1e-12)


def test_normal_force_above_the_cnalpha_line_is_capped():
    ae = ALPHA - A0
    attached = np.abs(ae) < math.radians(8)
    cn = np.where(attached, 1.1 * CNA * ae, CNA * ae * 0.3)           # 10 % above the line in the attached range
    cc = CNA * ae * np.tan(ALPHA) * 0.5                                 # f_c = 0.7^2: inside the lookup range
    cl, cd = _polar(cn, cc)
    cl_ss, cd_ss = bl_steady_coefficients(ALPHA, cl, cd, alpha0=A0, cn_alpha=CNA, cd0=CD0)
    sa, ca = np.sin(ALPHA), np.cos(ALPHA)
    cn_ss = cl_ss * ca + (cd_ss - CD0) * sa
    cc_ss = cl_ss * sa - (cd_ss - CD0) * ca
    np.testing.assert_allclose(cn_ss[attached], CNA * ae[attached], atol=1e-12)      # f clipped at 1
    np.testing.assert_allclose(cc_ss, cc, atol=1e-12)                                # chord force kept
    np.testing.assert_allclose(cn_ss[~attached], cn[~attached], atol=1e-12)          # f < 1: the polar
    # the lift is lower by exactly the capped normal force, projected
    np.testing.assert_allclose((cl - cl_ss)[attached], (0.1 * CNA * ae * ca)[attached], atol=1e-12)


def test_static_polar_beyond_ua_cutout_with_cosine_blend():
    a = np.radians(np.linspace(-180, 180, 721))
    ae = a - A0
    cn, cc = 1.2 * CNA * np.sin(ae), 0.1 * np.ones_like(a)
    cl, cd = _polar(cn, cc, a)
    cut = math.radians(30.0)
    cl_ss, cd_ss = bl_steady_coefficients(a, cl, cd, alpha0=A0, cn_alpha=CNA, cd0=CD0, ua_cutout=cut)
    far = np.abs(ae) >= cut
    np.testing.assert_array_equal(cl_ss[far], cl[far])
    np.testing.assert_array_equal(cd_ss[far], cd[far])
    near = (np.abs(ae) > cut - math.radians(5)) & (np.abs(ae) < cut)
    inner = np.abs(ae) <= cut - math.radians(5)
    full, _ = bl_steady_coefficients(a, cl, cd, alpha0=A0, cn_alpha=CNA, cd0=CD0, ua_cutout=math.pi)
    np.testing.assert_allclose(cl_ss[inner], full[inner], atol=1e-12)
    assert np.all((cl_ss[near] >= np.minimum(cl, full)[near] - 1e-12) & (cl_ss[near] <= np.maximum(cl, full)[near] + 1e-12))


def test_airfoil_without_lift_keeps_the_static_polar():
    cl = np.zeros_like(ALPHA)
    cd = 0.5 + 0 * ALPHA
    cl_ss, cd_ss = bl_steady_coefficients(ALPHA, cl, cd, alpha0=0.0, cn_alpha=0.0, cd0=0.5)
    np.testing.assert_array_equal(cl_ss, cl)
    np.testing.assert_array_equal(cd_ss, cd)


def test_unknown_model_number_is_rejected():
    with pytest.raises(ValueError, match="2 or 3"):
        bl_steady_coefficients(ALPHA, ALPHA, ALPHA, alpha0=0.0, cn_alpha=6.0, cd0=0.0, ua_mod=4)
