"""Natural modes with frequency-dependent added mass and radiation damping ("wet" modes).

For a linear model M0 qddot + D qdot + K q = J^T F_rad, with the radiation load of the platform
(potential flow, frequency domain) F_rad = -A(w) J qddot - B(w) J qdot, the eigenproblem at a
frozen frequency w is that of

    M(w) = M0 + J^T A(w) J,    D(w) = D + J^T B(w) J,    K

(state matrix [[0, I], [-M^-1 K, -M^-1 D]]). Each mode is followed as a fixed point in w, as a
wet-mode analysis does (e.g. Newman 1977, sec. 6.17; Jonkman 2007, NREL/TP-500-41958 ch. 3):
start from the eigenpairs at A_inf, then w_{k+1} = |lambda_j(w_k)| for the eigenvalue j whose
displacement shape matches the mode best (mass-weighted modal assurance criterion), until
|w_{k+1} - w_k| <= tol w_k. The result: undamped natural frequency |lambda| / 2 pi, damping
ratio -Re(lambda) / |lambda| (radiation damping B(w_n) and the model's linear damping, coupled),
label = DOF with the largest kinetic-energy share M_ii |phi_i|^2.

M0 is the linearisation's effective mass without the potential-flow added mass (M_eff - J^T A_inf J
when A_inf was in the glue's mass matrix); J (6, n) maps the generalised velocities to the
platform reference point (identity for a rigid platform).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from openfloat.glue.linearize import DOF_LABELS, Mode

__all__ = ["WetMode", "wet_modes", "wet_modes_of_linear_model"]


@dataclass
class WetMode(Mode):
    """A :class:`~openfloat.glue.linearize.Mode` with A(w_n), B(w_n) at its own frequency.

    iterations: fixed-point iterations in w; converged: |dw| <= tol w reached;
    added_mass: 'A(w_n)' (frequency-dependent) or 'A_inf' (no frequency dependence available).
    """

    iterations: int = 0
    converged: bool = True
    added_mass: str = "A(w_n)"

    def to_dict(self) -> dict:
        return {"frequency_hz": float(self.frequency_hz), "damping_ratio": float(self.damping_ratio),
                "label": self.label}


def _mac(phi: np.ndarray, vec: np.ndarray, W: np.ndarray | None = None) -> np.ndarray:
    """Modal assurance criterion of phi (m,) against the columns of vec (m, k), weighted by the
    (mass) matrix W: |phi^H W v|^2 / ((phi^H W phi)(v^H W v)). The mass weighting makes modes of
    mixed units distinguishable (a TLP pitch mode is mostly surge in metres, yet M-orthogonal to
    the surge mode)."""
    W = np.eye(phi.size) if W is None else W
    num = np.abs(vec.conj().T @ (W @ phi)) ** 2
    den = np.einsum("ik,ij,jk->k", vec.conj(), W, vec).real * np.vdot(phi, W @ phi).real
    return num / np.where(den > 0, den, np.inf)


def wet_modes(M0, K, D, hydro, *, J=None, enabled=None, labels=None, tol: float = 1e-8,
              max_iter: int = 50, zero_tol: float = 1e-8) -> list[WetMode]:
    """Wet modes of (M0, D, K) with the platform's A(w), B(w) (see module docstring).

    M0, K, D (n, n); hydro: :class:`openfloat.analysis.frequency_domain.HydroCoefficients`
    (``added_mass(w)``, ``damping(w)``, ``A_inf``); J (6, n) (default identity, n = 6);
    enabled (n,) bool; labels (n,) DOF names. Sorted by frequency. Non-oscillatory eigenvalues have
    no frequency to iterate on: reported at A_inf (damping ratio 1, or -1 if unstable, iterations 0,
    added_mass 'A_inf'); exact zeros (no stiffness, no damping) are skipped.
    """
    M0, K, D = (np.asarray(a, float) for a in (M0, K, D))
    n = M0.shape[0]
    J = np.eye(6, n) if J is None else np.asarray(J, float)
    enabled = np.ones(n, bool) if enabled is None else np.asarray(enabled, bool)
    labels = tuple(labels) if labels is not None else tuple(f"q{i + 1}" for i in range(n))
    idx = np.flatnonzero(enabled)
    m = idx.size
    if m == 0:
        return []
    Js = J[:, idx]
    Ks, Ds, M0s = K[np.ix_(idx, idx)], D[np.ix_(idx, idx)], M0[np.ix_(idx, idx)]
    freq_dep = getattr(hydro, "frequency_dependent", True)
    A_inf = np.asarray(hydro.A_inf if freq_dep else hydro.added_mass(1.0)[0], float)

    def matrices(w):
        if w is None:
            Aw, Bw = A_inf, np.zeros((6, 6))
        else:
            Aw, Bw = hydro.added_mass(w)[0], hydro.damping(w)[0]
        return M0s + Js.T @ Aw @ Js, Ds + Js.T @ Bw @ Js

    def solve(w):
        Mw, Dw = matrices(w)
        Minv = np.linalg.inv(Mw)
        S = np.block([[np.zeros((m, m)), np.eye(m)], [-Minv @ Ks, -Minv @ Dw]])
        lam, vec = np.linalg.eig(S)
        return lam, vec[:m], Mw

    lam0, vec0, _ = solve(None)
    scale = max(float(np.max(np.abs(lam0))), 1e-30)

    def oscillatory(lam):
        return (np.abs(lam) > zero_tol * scale) & (lam.imag > 1e-12 * np.abs(lam))

    def track(phi, w):
        """Fixed point in w for the mode with shape phi: (lambda, shape, iterations, converged)."""
        lk = None
        for it in range(1, max_iter + 1):
            lam, vec, Mw = solve(w)
            ok = oscillatory(lam)
            if not ok.any():
                return lk, phi, it, False
            # mass-weighted MAC with the current M(w): modes of mixed units (a TLP pitch mode is
            # mostly surge in metres) stay apart, as they are M-orthogonal
            j = int(np.argmax(np.where(ok, _mac(phi, vec, 0.5 * (Mw + Mw.T)), -1.0)))
            lk, phi = lam[j], vec[:, j]
            w_new = abs(lk)
            if abs(w_new - w) <= tol * w:
                return lk, phi, it, True
            w = w_new
        return lk, phi, max_iter, False

    raw = []
    for k in np.flatnonzero(oscillatory(lam0)):
        lk, phi, it, conv = (lam0[k], vec0[:, k], 0, True) if not freq_dep else track(vec0[:, k], abs(lam0[k]))
        if lk is None:
            lk, phi, conv = lam0[k], vec0[:, k], False
        raw.append([abs(lk), lk, phi, it, conv, vec0[:, k]])
    # starting modes that converged to the same frequency (degenerate pairs such as surge/sway of a
    # symmetric platform, whose eigenvectors are any combination): the cluster takes as many distinct
    # eigenvalues of M(w_c) as it has members, the nearest to w_c
    raw.sort(key=lambda r: r[0])
    out: list[WetMode] = []
    c0 = 0
    while c0 < len(raw):
        c1 = c0 + 1
        while c1 < len(raw) and raw[c1][0] - raw[c0][0] <= 1e-6 * raw[c0][0]:
            c1 += 1
        group = raw[c0:c1]
        if len(group) > 1 and freq_dep:
            wc = float(np.mean([g[0] for g in group]))
            lam, vec, _ = solve(wc)
            cand = np.flatnonzero(oscillatory(lam))
            cand = cand[np.argsort(np.abs(np.abs(lam[cand]) - wc))][: len(group)]
            # within the (near-)degenerate subspace, the combination closest to each starting shape
            # (the A_inf eigenvectors, e.g. pure surge and pure sway)
            V = vec[:, cand]
            P = np.column_stack([g[5] for g in group])
            coef = np.linalg.lstsq(V, P, rcond=None)[0]
            for c, (g, jj) in enumerate(zip(group, cand)):
                g[1], g[2] = lam[jj], V @ coef[:, c]
                g[4] = g[4] and abs(abs(lam[jj]) - wc) <= 1e-4 * wc
        for _, lk, phi, it, conv, _start in group:
            Mw = matrices(abs(lk) if freq_dep else None)[0]
            e = np.abs(np.diag(Mw)) * np.abs(phi) ** 2
            share = e / e.sum() if e.sum() > 0 else e
            full = np.zeros(n, complex)
            full[idx] = phi / phi[np.argmax(np.abs(phi))]
            wn = abs(lk)
            out.append(WetMode(wn / (2 * math.pi), abs(lk.imag) / (2 * math.pi), float(-lk.real / wn),
                               labels[idx[int(np.argmax(share))]],
                               {labels[i]: float(s) for i, s in zip(idx, share)}, complex(lk), full,
                               iterations=it, converged=conv, added_mass="A(w_n)" if freq_dep else "A_inf"))
        c0 = c1
    # non-oscillatory (overdamped) eigenvalues: no frequency to iterate on, reported at A_inf as
    # modal_analysis does (damping ratio 1, or -1 if unstable)
    Mi = matrices(None)[0]
    for k in np.flatnonzero((np.abs(lam0) > zero_tol * scale) & (np.abs(lam0.imag) <= 1e-12 * np.abs(lam0))):
        phi = vec0[:, k].real
        e = np.abs(np.diag(Mi)) * phi**2
        share = e / e.sum() if e.sum() > 0 else e
        full = np.zeros(n, complex)
        full[idx] = phi / phi[np.argmax(np.abs(phi))]
        lk = lam0[k]
        out.append(WetMode(abs(lk) / (2 * math.pi), 0.0, 1.0 if lk.real < 0 else -1.0,
                           labels[idx[int(np.argmax(share))]], {labels[i]: float(s) for i, s in zip(idx, share)},
                           complex(lk), full, iterations=0, converged=True, added_mass="A_inf"))
    out.sort(key=lambda md: md.frequency_hz)
    return out


def wet_modes_of_linear_model(lin, hydro, *, a_inf_in_mass: bool = True, labels=None, **kw) -> list[WetMode]:
    """Wet modes of a :class:`openfloat.glue.linearize.LinearModel` (rigid or elastic).

    ``a_inf_in_mass``: the linearisation's effective mass contains the potential-flow A_inf
    (hydro.added_mass: wamit_infinite), which A(w) replaces. Uses the platform load-port
    Jacobian stored with the model (``lin.J_load``; identity for 6 DOFs when absent).
    """
    n = lin.n_dof
    J = getattr(lin, "J_load", None)
    if J is None:
        J = np.eye(6, n)
    A_inf = np.asarray(hydro.A_inf, float) if a_inf_in_mass else np.zeros((6, 6))
    M0 = lin.M_eff - J.T @ A_inf @ J
    if labels is None:
        labels = tuple(DOF_LABELS.get(s, s) for s in lin.state_names[:n])
    return wet_modes(M0, lin.stiffness, lin.damping, hydro, J=J, enabled=lin.enabled, labels=labels, **kw)
