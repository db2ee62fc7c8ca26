"""Dynamic BEM (DBEMT): Oye's dynamic-inflow filter on the quasi-steady induced velocity, as in AeroDyn.

AeroDyn's DBEMT module (Branlard et al. 2022, "Dynamic inflow and unsteady aerodynamics models for
modal and stability analyses in OpenFAST", J. Phys. Conf. Ser. 2265 032044; Damiani & Jonkman,
"DBEMT Theory Rev. 3"). Per blade node and for each component of the induced velocity
v_ind = (-a Vx, a' Vy) (axial, tangential), with v_s the quasi-steady value of the BEM solve:

    v_int + tau1 dv_int/dt = v_s + k tau1 dv_s/dt        (k = 0.6)
    v_ind + tau2 dv_ind/dt = v_int,    tau2 = (0.39 - 0.26 (r/R)^2) tau1

tau1 = tau1_const (DBEMT_Mod 1 and 3) or, DBEMT_Mod 2, tau1 = 1.1 R / ((1 - 1.3 min(a_bar, 0.5)) U0)
capped at 100 s, with U0 = max(0.1, the disk-averaged relative wind along the shaft) and a_bar the
rotor-averaged quasi-steady axial induction weighted with AeroDyn's kernel (triweight in r/R
centred on 0.7, half-width 0.1, normalised per blade, divided by the blade count).

Discretisation (AeroDyn DBEMT_UpdateStates, DBEMT_Mod 1/2): over one step dt the input is linear,
v_s(t + s) = v0 + B s with B = (v1 - v0)/dt, and both filters are solved exactly:

    A = v0 + k tau1 B,  C0 = v_int(t) - A + B tau1
    v_int(t+dt) = C0 e^{-dt/tau1} + A + B (dt - tau1)
    C2 = v_ind(t) - C0/(1 - k_tau) - A + B (tau1 + tau2),  k_tau = tau2/tau1
    v_ind(t+dt) = C2 e^{-dt/tau2} + A + B (dt - tau1 - tau2) + C0/(1 - k_tau) e^{-dt/tau1}

DBEMT_Mod 3 is the same ODE written with the reduced state v_int - k v_s and integrated by
AeroDyn with ABM4; here it uses the exact update above (same model, no integration error).
The states start at the quasi-steady solution of the first step (v_int = v_ind = v_s) and
advance once per committed step. The rotor kernel replaces the quasi-steady inductions by
a = -v_ind,x / Vx, a' = v_ind,y / Vy (limited to AeroDyn's [-1, 1.5] and [-1, 1]) before the
skewed-wake correction and the loads (AeroDyn BEMT_CalcOutput_Inductions).

Public API
----------
- ``DBEMT_NONE, DBEMT_CONSTANT, DBEMT_VARYING`` model indices; :func:`dbemt_mode_from_file`
- :func:`disk_weights(r_loc)` AeroDyn's averaging weights for a_bar
- :func:`tau1_of(mode, tau1_const, a_bar, u0, r_disk)`, :func:`tau2_ratio(span)`
- :func:`oye_step(dt, tau1, k_tau, v0, v1, v_int, v_ind)` one node and component
- :func:`dbemt_inputs(...)` quasi-steady induced velocities and rotor averages (commit)
- :func:`dbemt_step_all(...)` advance every node (update_states)
- :func:`filtered_induction(...)` the inductions from the states (inlined in bem_rotor)
"""

from __future__ import annotations

import math

import numba
import numpy as np

DBEMT_NONE, DBEMT_CONSTANT, DBEMT_VARYING = 0, 1, 2
K_OYE = 0.6
MAX_AXIND_TAU = 0.5      # a_bar limit in tau1
MIN_UN_TAU = 0.1         # m/s, U0 limit in tau1
MAX_TAU1 = 100.0         # s
A_MIN, A_MAX = -1.0, 1.5     # AeroDyn BEMT_MinInduction / BEMT_MaxInduction (axial)
AP_MIN, AP_MAX = -1.0, 1.0   # (tangential)


def dbemt_mode_from_file(wake_key: str | None, wake_mod: int, dbemt_mod: int | None) -> int:
    """DBEMT model an AeroDyn file asks for (AeroDyn_IO legacy logic).

    AeroDyn >= v4 (``Wake_Mod``): DBEMT_Mod 1 -> constant tau1, 2 -> time-dependent, 3 ->
    continuous with constant tau1 (same model, see module docstring) when Wake_Mod = 1;
    AeroDyn <= v3 (``WakeMod``): WakeMod 2 means DBEMT with DBEMT_Mod, WakeMod 1 none.
    DBEMT_Mod 0 and -1 (frozen wake, linearisation only) -> none.
    """
    d = int(dbemt_mod or 0)
    if wake_key == "WakeMod":
        if wake_mod != 2:
            return DBEMT_NONE
    elif wake_mod not in (1, 2):
        return DBEMT_NONE
    if d == 2:
        return DBEMT_VARYING
    if d in (1, 3):
        return DBEMT_CONSTANT
    return DBEMT_NONE


def disk_weights(r_loc: np.ndarray) -> np.ndarray:
    """AeroDyn's weights of the rotor-averaged axial induction (BEMT_SetParameters):
    u = (r/R_max - 0.7)/0.1 clipped to [-1, 1], w = 35/32 (1 - u^2)^3, normalised per blade,
    divided by the number of blades. r_loc (nb, nn)."""
    r = np.asarray(r_loc, float)
    u = np.clip((r / r.max() - 0.7) / 0.1, -1.0, 1.0)
    w = 35.0 / 32.0 * (1.0 - np.abs(u) ** 2) ** 3
    s = w.sum(axis=1, keepdims=True)
    w = np.where(s > 0.0, w / np.where(s > 0.0, s, 1.0), w)
    return np.ascontiguousarray(w / r.shape[0])


@numba.njit(cache=True, _nrt=False)
def tau1_of(mode, tau1_const, a_bar, u0, r_disk):
    """tau1 [s]: tau1_const, or 1.1 R / ((1 - 1.3 min(a_bar, 0.5)) max(U0, 0.1)) <= 100 s."""
    if mode != DBEMT_VARYING:
        return tau1_const
    a = min(a_bar, MAX_AXIND_TAU)
    un = max(u0, MIN_UN_TAU)
    return min(1.1 * r_disk / ((1.0 - 1.3 * a) * un), MAX_TAU1)


@numba.njit(cache=True, inline="always")
def tau2_ratio(span):
    """k_tau = tau2/tau1 = 0.39 - 0.26 (r/R)^2."""
    return 0.39 - 0.26 * span * span


@numba.njit(cache=True, _nrt=False)
def oye_step(dt, tau1, k_tau, v0, v1, v_int, v_ind):
    """Exact update of the two filters over dt for an input linear from v0 to v1.
    Returns (v_int, v_ind) at t + dt (module docstring)."""
    tau2 = k_tau * tau1
    B = (v1 - v0) / dt
    A = v0 + K_OYE * tau1 * B
    C0 = v_int - A + B * tau1
    e1 = math.exp(-dt / tau1)
    c1 = C0 / (1.0 - k_tau)
    C2 = v_ind - c1 - A + B * (tau1 + tau2)
    return (C0 * e1 + A + B * (dt - tau1),
            C2 * math.exp(-dt / tau2) + A + B * (dt - tau1 - tau2) + c1 * e1)


@numba.njit(cache=True, _nrt=False)
def dbemt_inputs(node, col_a, col_ap, col_vx, col_vy, weights, wind, vel, shaft, out_vs):
    """Quasi-steady induced velocities of a rotor solve and the rotor averages for tau1.

    node (nb, nn, *) bem_rotor node output; col_a, col_ap its quasi-steady induction columns,
    col_vx, col_vy the inflow components; weights (nb, nn) :func:`disk_weights`; wind, vel
    (nb, nn, 3) node wind (with the tower dam) and structural velocity; shaft (3,) unit.
    Fills out_vs (nb, nn, 2) = (-a Vx, a' Vy) with a, a' limited as AeroDyn; returns
    (a_bar, U0), U0 = mean(wind - vel) . shaft (AeroDyn Un_disk).
    """
    nb = node.shape[0]
    nn = node.shape[1]
    a_bar = 0.0
    u0 = 0.0
    for b in range(nb):
        for i in range(nn):
            a = min(max(node[b, i, col_a], A_MIN), A_MAX)
            ap = min(max(node[b, i, col_ap], AP_MIN), AP_MAX)
            out_vs[b, i, 0] = -a * node[b, i, col_vx]
            out_vs[b, i, 1] = ap * node[b, i, col_vy]
            a_bar += a * weights[b, i]
            for k in range(3):
                u0 += (wind[b, i, k] - vel[b, i, k]) * shaft[k]
    return a_bar, u0 / (nb * nn)


@numba.njit(cache=True, _nrt=False)
def dbemt_step_all(dt, tau1, span, vs_prev, vs_now, h, vind, vint):
    """Advance every node's filters from t to t + dt (AeroDyn DBEMT_UpdateStates).

    vs_now (nb, nn, 2) quasi-steady induced velocity at t, vs_prev at t - h: the input at t + dt
    is their linear extrapolation (h <= 0: held). span (nb, nn) r/R. vind, vint (nb, nn, 2)
    the states (filter output and intermediate velocity), updated in place.
    """
    f = dt / h if h > 0.0 else 0.0
    nb = vind.shape[0]
    nn = vind.shape[1]
    for b in range(nb):
        for i in range(nn):
            kt = tau2_ratio(span[b, i])
            for c in range(2):
                v0 = vs_now[b, i, c]
                v1 = v0 + (v0 - vs_prev[b, i, c]) * f
                vint[b, i, c], vind[b, i, c] = oye_step(dt, tau1, kt, v0, v1, vint[b, i, c], vind[b, i, c])


@numba.njit(cache=True, inline="always")
def filtered_induction(v_ax, v_tan, Vx, Vy):
    """(a, a') from the filtered induced velocity (AeroDyn calculate_Inductions_from_DBEMT):
    a = -v_ax/Vx, a' = v_tan/Vy (0 where the velocity is 0), limited to [-1, 1.5], [-1, 1]."""
    a = -v_ax / Vx if Vx != 0.0 else 0.0
    ap = v_tan / Vy if Vy != 0.0 else 0.0
    return min(max(a, A_MIN), A_MAX), min(max(ap, AP_MIN), AP_MAX)
