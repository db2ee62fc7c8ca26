"""ElastoDyn polynomial mode shapes and their generalized (modal) properties.

ElastoDyn (FAST) describes each tower and blade bending mode by a 6th-order polynomial in the
normalised span x = h / L_flex with no constant or linear term,

    phi(x) = sum_{i=2}^{6} c_i x^i,     sum c_i = 1   (unit tip deflection),

so phi(0) = phi'(0) = 0 (cantilever at the base/root). Its ``Coeff`` routine discretises the
flexible length into N equal elements (nodes at element centres, h_j = (j - 1/2) L/N), takes the
distributed properties there by linear interpolation of the station table, and forms by midpoint
quadrature (Jonkman 2005, FAST User's Guide; ElastoDyn source ``Coeff``):

Tower (per direction, modes i, l = 1, 2; M_top = rotor + nacelle + yaw bearing mass):
    M_il      = M_top phi_i(1) phi_l(1) + sum_j m_j dh phi_i(h_j) phi_l(h_j)
    K_il      = sqrt(tuner_i tuner_l) sum_j EI_j dh phi_i''(h_j) phi_l''(h_j)
    KGrav_il  = - g sum_j M_above(h_j) dh phi_i'(h_j) phi_l'(h_j)
                M_above(h_j) = M_top + mass of the tower above node j (half of element j)
    f_i (no top mass, no gravity) = sqrt(K_ii / (M_ii - M_top)) / 2pi
    f_i (with both)               = sqrt((K_ii + KGrav_ii) / M_ii) / 2pi

Blade (flap modes 1, 2 and edge mode 1; r measured from the root, R_hub = hub radius):
    M         = m_tip + sum_j m_j dr phi(r_j)^2
    K         = sum_j EI_j dr phi''(r_j)^2          (flap: FlpStff, edge: EdgStff; flap tuners)
    KCent     = Omega^2 sum_j S_j dr phi'(r_j)^2,   S_j = first mass moment about the rotor axis of
                the blade outboard of node j (half of element j, tip mass at the tip radius):
                the centrifugal tension divided by Omega^2
    f (no tip mass), f (tip mass), f (tip mass and centrifugal stiffening) as ElastoDyn prints.

ElastoDyn uses only the diagonal of M and of the gravity/centrifugal terms; we return the full 2x2
matrices (the diagonals equal ElastoDyn's). For the equations of motion the results also carry the
shape functions phi, phi', phi'' at the nodes and at the tip, the blade "twisted" shape functions
(the mode's curvature split into out-of-plane (Phi) and in-plane (Psi) parts by the structural
twist and integrated twice, as ElastoDyn does), and the axial-reduction integrals
AxRed_il(h) = int_0^h phi_i' phi_l' dh (the axial shortening of the bent beam is 0.5 q^T AxRed q).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from openfloat.core.errors import DeckError

GRAVITY = 9.80665


def shape_function(x_norm, coeffs, flex_length: float = 1.0, deriv: int = 0) -> np.ndarray:
    """phi (deriv 0), dphi/dh (1), d2phi/dh2 (2) of the polynomial with coefficients c2..c6 at
    normalised positions ``x_norm``; derivatives are with respect to the physical coordinate
    h = x_norm * flex_length (ElastoDyn's SHP)."""
    x = np.asarray(x_norm, float)
    c = np.asarray(coeffs, float)
    if c.shape[-1] != 5:
        raise DeckError("mode-shape polynomial needs the 5 coefficients of x^2..x^6",
                        key="coeffs", value=c.shape, expected="5 coefficients")
    out = np.zeros(np.broadcast_shapes(x.shape, c.shape[:-1]))
    for k, p in enumerate(range(2, 7)):
        ck = c[..., k]
        if deriv == 0:
            out = out + ck * x**p
        elif deriv == 1:
            out = out + ck * p * x ** (p - 1) / flex_length
        elif deriv == 2:
            out = out + ck * p * (p - 1) * x ** (p - 2) / flex_length**2
        else:
            raise ValueError("deriv must be 0, 1 or 2")
    return out


# ElastoDyn_IO.f90 ValidateModeShapeCoeffs: |sum(c2..c6) - 1| > 0.0015 is a fatal input error
MODE_SHAPE_SUM_TOL = 0.0015


def check_coefficients(coeffs, name: str = "mode shape") -> np.ndarray:
    """Raise DeckError unless the coefficients sum to 1 within ElastoDyn's 0.0015."""
    c = np.asarray(coeffs, float)
    if c.shape[-1] != 5 or np.any(np.abs(c.sum(-1) - 1.0) > MODE_SHAPE_SUM_TOL):
        raise DeckError("mode-shape coefficients must be 5 numbers summing to 1", key=name,
                        value=c.tolist(), expected=f"sum(c2..c6) = 1 +/- {MODE_SHAPE_SUM_TOL:g} (ElastoDyn's check)")
    return c


def _nodes(n_nodes: int, flex_length: float):
    if n_nodes < 1:
        raise DeckError("need at least one analysis node", key="n_nodes", value=n_nodes,
                        expected=">= 1")
    d = flex_length / n_nodes
    h = d * (np.arange(n_nodes) + 0.5)
    return h, np.full(n_nodes, d)


def _sf_table(coeffs, h_norm, flex_length):
    """(n_modes, n_nodes + 1, 3): phi, phi', phi'' at the nodes and at the tip (x = 1)."""
    c = np.atleast_2d(coeffs)
    x = np.concatenate([h_norm, [1.0]])
    out = np.empty((c.shape[0], x.size, 3))
    for i in range(c.shape[0]):
        for d in range(3):
            out[i, :, d] = shape_function(x, c[i], flex_length, d)
    return out


def _accumulate(inc):
    """ElastoDyn's running midpoint integral over the last axis: value at node j is
    inc_j + 2 sum_{k<j} inc_k (inc = half-element contributions), plus the tip value."""
    c = np.cumsum(inc, axis=-1)
    node = c + np.concatenate([np.zeros(inc.shape[:-1] + (1,)), c[..., :-1]], axis=-1)
    return np.concatenate([node, node[..., -1:] + inc[..., -1:]], axis=-1)


def _axial_reduction(sf, dh):
    """int_0^h phi_i' phi_l' dh at the nodes and the tip (midpoint rule, as ElastoDyn's
    AxRedTFA); the axial shortening of the bent tower at h is 0.5 q^T AxRed(h) q.
    Shape (n_modes, n_modes, n_nodes + 1)."""
    d1 = sf[:, :-1, 1]
    inc = 0.5 * dh[None, None, :] * d1[:, None, :] * d1[None, :, :]
    return _accumulate(inc)


@dataclass(frozen=True)
class TowerModal:
    """Generalized properties of the ElastoDyn tower modes (one per direction: FA and SS).

    ``h`` node heights above the tower base (m), ``dh`` element lengths, ``mass_den`` (kg/m) and
    ``fa_stiff``/``ss_stiff`` (N*m^2) at the nodes (adjusted); ``phi_fa``/``phi_ss`` (2, n+1, 3):
    phi, phi' (1/m), phi'' (1/m^2) of modes 1, 2 at the nodes and the tower top;
    ``M_fa``, ``K_fa``, ``Kgrav_fa`` (2x2; kg, N/m, N/m) and the same for SS; ``tower_top_mass``;
    ``mass_above`` (kg) carried at each node (incl. top mass); ``axred_fa``/``axred_ss``
    (2, 2, n+1) axial-reduction integrals (1/m); frequencies ``freq_fa``/``freq_ss`` (2, 2) in Hz:
    [mode, 0] without top mass and gravity, [mode, 1] with both (ElastoDyn's summary)."""

    flex_length: float
    h: np.ndarray
    dh: np.ndarray
    mass_den: np.ndarray
    fa_stiff: np.ndarray
    ss_stiff: np.ndarray
    phi_fa: np.ndarray
    phi_ss: np.ndarray
    M_fa: np.ndarray
    K_fa: np.ndarray
    Kgrav_fa: np.ndarray
    M_ss: np.ndarray
    K_ss: np.ndarray
    Kgrav_ss: np.ndarray
    tower_top_mass: float
    tower_mass: float
    mass_above: np.ndarray
    axred_fa: np.ndarray
    axred_ss: np.ndarray
    freq_fa: np.ndarray
    freq_ss: np.ndarray
    gravity: float


def tower_modal(*, ht_fract, mass_den, fa_stiff, ss_stiff, fa_coeffs, ss_coeffs,
                flex_length: float, tower_top_mass: float, n_nodes: int = 20,
                gravity: float = GRAVITY, adj_mass: float = 1.0, adj_fa_stiff: float = 1.0,
                adj_ss_stiff: float = 1.0, fa_tuner=(1.0, 1.0), ss_tuner=(1.0, 1.0)) -> TowerModal:
    """ElastoDyn tower modal properties from the tower-file data (see module docstring).

    Station arrays at ``ht_fract`` (0..1); ``fa_coeffs``/``ss_coeffs`` (2, 5); ``flex_length``
    = TowerHt - TowerBsHt (m); ``tower_top_mass`` (kg) = rotor + nacelle + yaw bearing;
    ``n_nodes`` = TwrNodes; ``gravity`` (m/s^2)."""
    fa_c = check_coefficients(np.atleast_2d(fa_coeffs), "tower fore-aft coefficients")
    ss_c = check_coefficients(np.atleast_2d(ss_coeffs), "tower side-side coefficients")
    if flex_length <= 0:
        raise DeckError("tower flexible length must be > 0", key="TowerHt - TowerBsHt",
                        value=flex_length, expected="> 0")
    h, dh = _nodes(n_nodes, flex_length)
    xn = h / flex_length
    m = np.interp(xn, ht_fract, mass_den) * adj_mass
    eifa = np.interp(xn, ht_fract, fa_stiff) * adj_fa_stiff
    eiss = np.interp(xn, ht_fract, ss_stiff) * adj_ss_stiff
    el_mass = m * dh
    # mass carried above each node: half of own element, everything above, and the top mass
    above = np.cumsum(el_mass[::-1])[::-1] - 0.5 * el_mass + tower_top_mass
    sf_fa = _sf_table(fa_c, xn, flex_length)
    sf_ss = _sf_table(ss_c, xn, flex_length)

    def gen(sf, ei, tuner):
        p0, p1, p2 = sf[:, :-1, 0], sf[:, :-1, 1], sf[:, :-1, 2]
        tip = sf[:, -1, 0]
        M = tower_top_mass * np.outer(tip, tip) + (p0 * el_mass) @ p0.T
        K = (p2 * (ei * dh)) @ p2.T
        t = np.sqrt(np.outer(tuner, tuner))
        K = t * K
        Kg = -gravity * (p1 * (above * dh)) @ p1.T
        f = np.empty((sf.shape[0], 2))
        for i in range(sf.shape[0]):
            f[i, 0] = np.sqrt(K[i, i] / (M[i, i] - tower_top_mass * tip[i] ** 2)) / (2 * np.pi)
            f[i, 1] = np.sqrt(max(K[i, i] + Kg[i, i], 0.0) / M[i, i]) / (2 * np.pi)
        return M, K, Kg, f

    Mfa, Kfa, Kgfa, ffa = gen(sf_fa, eifa, np.asarray(fa_tuner, float))
    Mss, Kss, Kgss, fss = gen(sf_ss, eiss, np.asarray(ss_tuner, float))
    return TowerModal(flex_length=float(flex_length), h=h, dh=dh, mass_den=m, fa_stiff=eifa,
                      ss_stiff=eiss, phi_fa=sf_fa, phi_ss=sf_ss, M_fa=Mfa, K_fa=Kfa, Kgrav_fa=Kgfa,
                      M_ss=Mss, K_ss=Kss, Kgrav_ss=Kgss, tower_top_mass=float(tower_top_mass),
                      tower_mass=float(el_mass.sum()), mass_above=above,
                      axred_fa=_axial_reduction(sf_fa, dh), axred_ss=_axial_reduction(sf_ss, dh),
                      freq_fa=ffa, freq_ss=fss, gravity=float(gravity))


@dataclass(frozen=True)
class BladeModal:
    """Generalized properties of the ElastoDyn blade modes of one blade.

    DOF order everywhere: (flap1, flap2, edge1). ``r`` node positions from the root (m), ``dr``;
    ``mass_den`` (kg/m), ``flap_stiff``/``edge_stiff`` (N*m^2), ``twist`` (rad) at the nodes;
    ``phi`` (3, n+1, 3): phi, phi', phi'' of each mode at the nodes and the tip;
    ``twisted`` (2, 3, n+1, 3): ElastoDyn's twisted shape functions [Phi (out of plane),
    Psi (in plane)] x mode x node x derivative; ``M`` (3x3, kg), ``K`` (3x3, N/m; flap-flap block
    and edge, no flap-edge coupling as in ElastoDyn), ``Kcent_per_omega2`` (3x3, kg: multiply by
    Omega^2 in (rad/s)^2); ``first_moment_above`` S_j (kg*m); blade mass, first and second
    mass moments about the root (kg, kg*m, kg*m^2) as ElastoDyn integrates them;
    ``axred`` (3, 3, n+1); frequencies ``freq`` (3, 3) Hz: [mode, 0] without tip mass or
    rotation, [mode, 1] with tip mass, [mode, 2] with tip mass and centrifugal stiffening at
    ``rot_speed``."""

    flex_length: float
    hub_radius: float
    r: np.ndarray
    dr: np.ndarray
    mass_den: np.ndarray
    flap_stiff: np.ndarray
    edge_stiff: np.ndarray
    twist: np.ndarray
    phi: np.ndarray
    twisted: np.ndarray
    M: np.ndarray
    K: np.ndarray
    Kcent_per_omega2: np.ndarray
    first_moment_above: np.ndarray
    tip_mass: float
    blade_mass: float
    first_moment: float
    second_moment: float
    axred: np.ndarray
    freq: np.ndarray
    rot_speed: float

    @property
    def cg_from_root(self) -> float:
        """Blade centre of mass from the root (m)."""
        return self.first_moment / self.blade_mass

    def frequencies(self, rot_speed: float) -> np.ndarray:
        """Frequencies (Hz) of flap1, flap2, edge1 with centrifugal stiffening at ``rot_speed``
        (rad/s): sqrt((K_ii + Omega^2 Kc_ii) / M_ii) / 2pi."""
        k = np.diag(self.K) + rot_speed**2 * np.diag(self.Kcent_per_omega2)
        return np.sqrt(k / np.diag(self.M)) / (2 * np.pi)


def blade_modal(*, bl_fract, mass_den, flap_stiff, edge_stiff, twist, flap_coeffs, edge_coeffs,
                flex_length: float, hub_radius: float, tip_mass: float = 0.0, n_nodes: int = 17,
                rot_speed: float = 0.0, adj_mass: float = 1.0, adj_flap_stiff: float = 1.0,
                adj_edge_stiff: float = 1.0, flap_tuner=(1.0, 1.0)) -> BladeModal:
    """ElastoDyn blade modal properties (see module docstring).

    Station arrays at ``bl_fract`` (0..1); ``twist`` structural twist in rad; ``flap_coeffs``
    (2, 5), ``edge_coeffs`` (5,); ``flex_length`` = TipRad - HubRad (m); ``hub_radius`` = HubRad
    (m); ``tip_mass`` (kg); ``n_nodes`` = BldNodes; ``rot_speed`` (rad/s) for the third
    frequency column (ElastoDyn uses the initial RotSpeed)."""
    fl = check_coefficients(np.atleast_2d(flap_coeffs), "blade flap coefficients")
    ed = check_coefficients(np.atleast_2d(edge_coeffs), "blade edge coefficients")
    if fl.shape[0] != 2 or ed.shape[0] != 1:
        raise DeckError("blade needs two flap and one edge mode", key="blade coefficients",
                        value=(fl.shape, ed.shape), expected="(2, 5) and (5,)")
    if flex_length <= 0:
        raise DeckError("blade flexible length must be > 0", key="TipRad - HubRad",
                        value=flex_length, expected="> 0")
    r, dr = _nodes(n_nodes, flex_length)
    xn = r / flex_length
    m = np.interp(xn, bl_fract, mass_den) * adj_mass
    eif = np.interp(xn, bl_fract, flap_stiff) * adj_flap_stiff
    eie = np.interp(xn, bl_fract, edge_stiff) * adj_edge_stiff
    th = np.interp(xn, bl_fract, twist)
    el_mass = m * dr
    coeffs = np.vstack([fl, ed])
    sf = _sf_table(coeffs, xn, flex_length)
    p0, p1, p2 = sf[:, :-1, 0], sf[:, :-1, 1], sf[:, :-1, 2]
    tip = sf[:, -1, 0]
    tip_radius = hub_radius + flex_length

    # first mass moment about the rotor axis of the blade outboard of each node (ElastoDyn's
    # FMomAbvNd: the two halves of an element lumped at its inner and outer edges)
    n = n_nodes
    S = np.empty(n)
    for j in range(n - 1, -1, -1):
        S[j] = 0.5 * el_mass[j] * (hub_radius + r[j] + 0.5 * dr[j])
        if j == n - 1:
            S[j] += tip_mass * tip_radius
        else:
            S[j] += S[j + 1] + 0.5 * el_mass[j + 1] * (hub_radius + r[j + 1] - 0.5 * dr[j + 1])

    M = tip_mass * np.outer(tip, tip) + (p0 * el_mass) @ p0.T
    K = np.zeros((3, 3))
    K[:2, :2] = (p2[:2] * (eif * dr)) @ p2[:2].T
    K[:2, :2] *= np.sqrt(np.outer(flap_tuner, flap_tuner))
    K[2, 2] = np.sum(eie * dr * p2[2] ** 2)
    Kc = (p1 * (S * dr)) @ p1.T
    freq = np.empty((3, 3))
    for i in range(3):
        mi = M[i, i] - tip_mass * tip[i] ** 2
        freq[i, 0] = np.sqrt(K[i, i] / mi) / (2 * np.pi)
        freq[i, 1] = np.sqrt(K[i, i] / M[i, i]) / (2 * np.pi)
        freq[i, 2] = np.sqrt((K[i, i] + rot_speed**2 * Kc[i, i]) / M[i, i]) / (2 * np.pi)

    # twisted shape functions: curvature split by the twist, integrated twice (midpoint rule,
    # half elements, as ElastoDyn)
    c, s = np.cos(th), np.sin(th)
    tw = np.zeros((2, 3, n + 1, 3))
    for k in range(3):
        if k < 2:
            tw[0, k, :n, 2], tw[1, k, :n, 2] = p2[k] * c, -p2[k] * s
        else:
            tw[0, k, :n, 2], tw[1, k, :n, 2] = p2[k] * s, p2[k] * c
    for d in (1, 0):
        tw[:, :, :, d] = _accumulate(0.5 * dr * tw[:, :, :n, d + 1])
    ctip, stip = c[-1], s[-1]
    for k in range(3):
        p2tip = sf[k, -1, 2]
        tw[0, k, n, 2], tw[1, k, n, 2] = ((p2tip * ctip, -p2tip * stip) if k < 2
                                          else (p2tip * stip, p2tip * ctip))
    d1t = tw[:, :, :n, 1]
    axred = _accumulate(0.5 * dr[None, None, :] * np.einsum("aij,alj->ilj", d1t, d1t))

    return BladeModal(flex_length=float(flex_length), hub_radius=float(hub_radius), r=r, dr=dr,
                      mass_den=m, flap_stiff=eif, edge_stiff=eie, twist=th, phi=sf, twisted=tw,
                      M=M, K=K, Kcent_per_omega2=Kc, first_moment_above=S,
                      tip_mass=float(tip_mass), blade_mass=float(el_mass.sum()),
                      first_moment=float(np.sum(el_mass * r)),
                      second_moment=float(np.sum(el_mass * r * r)), axred=axred, freq=freq,
                      rot_speed=float(rot_speed))


def rayleigh_frequency(*, s, mass_den, stiff, coeffs, flex_length: float, tip_mass: float = 0.0,
                       tip_inertia: float = 0.0, axial_force=None, n_points: int = 400) -> float:
    """Rayleigh-quotient frequency (Hz) of a cantilever for an assumed polynomial shape:
    w^2 = (int EI phi''^2 + int N phi'^2) / (int m phi^2 + M_tip phi(L)^2 + J_tip phi'(L)^2),
    Gauss-Legendre quadrature on ``n_points``; ``axial_force(h)`` tension (N) if given."""
    xg, wg = np.polynomial.legendre.leggauss(n_points)
    h = 0.5 * flex_length * (xg + 1.0)
    w = 0.5 * flex_length * wg
    xn = h / flex_length
    m = np.interp(h, s, mass_den)
    ei = np.interp(h, s, stiff)
    p0 = shape_function(xn, coeffs, flex_length, 0)
    p1 = shape_function(xn, coeffs, flex_length, 1)
    p2 = shape_function(xn, coeffs, flex_length, 2)
    k = np.sum(w * ei * p2**2)
    if axial_force is not None:
        k += np.sum(w * axial_force(h) * p1**2)
    tip0 = shape_function(1.0, coeffs, flex_length, 0)
    tip1 = shape_function(1.0, coeffs, flex_length, 1)
    mm = np.sum(w * m * p0**2) + tip_mass * tip0**2 + tip_inertia * tip1**2
    return float(np.sqrt(k / mm) / (2 * np.pi))
