"""Radiation memory (Cummins equation): retardation kernel, convolution and state-space forms.

Cummins (1962) / Ogilvie (1964)::

    F_rad,i(t) = -A_inf,ij xddot_j - int_0^t K_ij(tau) xdot_j(t - tau) dtau
    K_ij(t)    = (2/pi) int_0^inf B_ij(w) cos(w t) dw
    B_ij(w)    = int_0^inf K_ij(t) cos(w t) dt
    A_ij(w)    = A_inf,ij - (1/w) int_0^inf K_ij(t) sin(w t) dt

The A_inf term is the glue's job (it goes into the structural mass matrix); this file provides the
memory part only.

**Kernel** (:func:`radiation_kernel`). B(w) is taken as piecewise linear through the WAMIT points,
extended by

* the low-frequency limit B(0) = 0 (true for a body of finite size in a free surface: radiated
  waves carry no energy as w -> 0), joined linearly to the first tabulated frequency;
* a cos^2 taper from the last tabulated value to zero over ``taper_fraction * w_last`` beyond the
  last tabulated frequency (the WAMIT range should cover the range where B is significant; the
  taper only removes the jump that would otherwise ring in K(t));
* if the table extends beyond the Nyquist frequency pi/dt of the kernel step, the data are
  tapered to zero between 0.8 pi/dt and pi/dt, so the sampled kernel carries no aliased content
  (HydroDyn similarly uses RdtnOmegaMax = pi/RdtnDT).

The cosine transform of that piecewise-linear B is evaluated *exactly* (no FFT, no frequency
step): with nodes w_k, increments dB_k = B_{k+1} - B_k, mid-points wb_k and widths d_k,
``K(t) = -(2/pi) sum_k dB_k wb_k sinc(wb_k t) sinc(d_k t / 2)`` (sinc x = sin x / x), stable at
t = 0 where it reduces to the trapezoidal (2/pi) int B dw. The kernel is sampled at t_n = n dt,
n = 0 .. round(t_cut/dt) (``t_cut`` default 60 s like HydroDyn's RdtnTMax).

**Convolution** (:func:`memory_force`): trapezoidal rule over the kernel samples,
``F_i = -sum_n w_n K_ij(n dt) xdot_j(t - n dt)`` with w_0 = w_N = dt/2, else dt. The velocity
history is a preallocated ring buffer of the N previous *committed* velocities (one per kernel
step); the current velocity is passed separately (it is not state until the step is committed),
so ``calc_output`` does not change anything. The kernel step **must equal the interval at which
velocities are committed** (the simulation step, or a multiple of it at which the glue samples);
to run at another step rebuild the kernel with that ``dt`` (the exact transform makes that cheap)
rather than resampling the history. Before t = 0 the body is taken at rest (zero history).

**State space** (:func:`fit_state_space`): each significant K_ij(t) is fitted by a sum of damped
exponentials with the matrix-pencil method (Hua & Sarkar 1990; a robust Prony method) on the
kernel decimated to ``fit_dt``; unstable or non-physical poles are reflected into the left half
plane and residues refitted by least squares. The pairs are realised as real blocks in one system
``x' = A x + B xdot``, ``F_rad,memory = -C x``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numba
import numpy as np

from openfloat.core.errors import DeckError

__all__ = [
    "extend_damping",
    "radiation_kernel",
    "kernel_weights",
    "memory_force",
    "push_history",
    "history_force",
    "commit_velocity",
    "RadiationMemory",
    "damping_from_kernel",
    "added_mass_from_kernel",
    "estimate_A_inf",
    "RadiationStateSpace",
    "fit_state_space",
    "discretize_state_space",
    "ss_derivative",
    "ss_output",
    "ss_step",
]


# --------------------------------------------------------------------------------------------
# kernel
# --------------------------------------------------------------------------------------------
def extend_damping(omega, B, *, taper_fraction: float = 0.2, omega_nyquist: float | None = None,
                   n_taper: int = 24, low: str = "zero"):
    """Frequency nodes and piecewise-linear B (M, n, n) from 0 to where B has tapered to zero.

    See the module docstring for the extrapolation rules; ``low="zero"`` (default, B(0) = 0) or
    ``"constant"`` (B held at its first tabulated value down to w = 0, for non-wave damping
    models). Returns (w_nodes (M,), B_nodes).
    """
    if low not in ("zero", "constant"):
        raise DeckError("unknown low-frequency rule", key="low", value=low,
                        expected="'zero' or 'constant'")
    omega = np.asarray(omega, float)
    B = np.asarray(B, float)
    if omega.ndim != 1 or B.shape[0] != omega.size or B.ndim != 3:
        raise DeckError("damping table must be omega (n_w,) and B (n_w, n, n)",
                        value=(omega.shape, B.shape))
    if omega.size < 2 or np.any(omega <= 0) or np.any(np.diff(omega) <= 0):
        raise DeckError("omega must be > 0, strictly ascending, at least 2 values",
                        key="omega", value=omega[:5])
    if taper_fraction <= 0:
        raise DeckError("taper_fraction must be > 0", key="taper_fraction", value=taper_fraction)
    w = omega
    Bw = B
    if omega_nyquist is not None and w[-1] > 0.8 * omega_nyquist:
        w_end = omega_nyquist
        w_start = 0.8 * omega_nyquist
        keep = w < w_start
        b_start = np.array([np.interp(w_start, omega, B[:, i, j]) for i in range(B.shape[1])
                            for j in range(B.shape[2])]).reshape(B.shape[1:])
        w = np.concatenate([w[keep], [w_start]])
        Bw = np.concatenate([B[keep], b_start[None]], axis=0)
    else:
        w_start = w[-1]
        w_end = w[-1] * (1.0 + taper_fraction)
        if omega_nyquist is not None:
            w_end = min(w_end, omega_nyquist)
    s = np.linspace(0.0, 1.0, n_taper + 1)[1:]
    w_t = w_start + s * (w_end - w_start)
    taper = np.cos(0.5 * np.pi * s) ** 2
    B_t = Bw[-1][None] * taper[:, None, None]
    B_low = np.zeros((1,) + B.shape[1:]) if low == "zero" else Bw[:1]
    w_nodes = np.concatenate([[0.0], w, w_t])
    B_nodes = np.concatenate([B_low, Bw, B_t], axis=0)
    return w_nodes, B_nodes


def _cosine_transform_pl(w_nodes, f_nodes, t):
    """(2/pi) int f(w) cos(w t) dw of piecewise-linear f with f = 0 at the upper end; f (M, m).

    Summation by parts of the exact segment integrals; a non-zero f(0) adds nothing because
    sin(0 t) = 0 (the boundary term f(w) sin(w t)/t vanishes at w = 0 and at the upper end).
    """
    d = np.diff(w_nodes)
    wb = 0.5 * (w_nodes[1:] + w_nodes[:-1])
    df = np.diff(f_nodes, axis=0)
    out = np.empty((t.size, f_nodes.shape[1]))
    chunk = max(1, 2_000_000 // max(1, d.size))
    for a in range(0, t.size, chunk):
        tt = t[a:a + chunk, None]
        S = wb * np.sinc(wb * tt / np.pi) * np.sinc(d * tt / (2.0 * np.pi))
        out[a:a + chunk] = -(2.0 / np.pi) * (S @ df)
    return out


def radiation_kernel(omega, B, *, dt: float, t_cut: float = 60.0, taper_fraction: float = 0.2,
                     low: str = "zero"):
    """Retardation kernel K(t) = (2/pi) int_0^inf B(w) cos(w t) dw sampled at t_n = n dt.

    omega (n_w,) [rad/s] ascending; B (n_w, n, n) [N s/m ...]; dt [s] kernel step (= the step at
    which the velocity history is committed); t_cut [s] kernel length (HydroDyn RdtnTMax).
    Returns (t (N+1,), K (N+1, n, n)) [N/m/s, ...], N = round(t_cut / dt).
    """
    if not (np.isfinite(dt) and dt > 0):
        raise DeckError("kernel time step must be > 0", key="dt", value=dt)
    if not (np.isfinite(t_cut) and t_cut >= dt):
        raise DeckError("kernel cut-off time must be >= dt", key="t_cut", value=t_cut)
    w_nodes, B_nodes = extend_damping(omega, B, taper_fraction=taper_fraction,
                                      omega_nyquist=np.pi / dt, low=low)
    n = B_nodes.shape[1]
    nt = int(round(t_cut / dt))
    t = np.arange(nt + 1) * dt
    K = _cosine_transform_pl(w_nodes, B_nodes.reshape(len(w_nodes), n * n), t)
    return t, K.reshape(nt + 1, n, n)


def kernel_weights(K, dt: float):
    """Trapezoidal quadrature weights folded into the kernel: Kw_n = w_n K_n (w_0 = w_N = dt/2)."""
    Kw = K * dt
    Kw[0] *= 0.5
    Kw[-1] *= 0.5
    return np.ascontiguousarray(Kw)


def damping_from_kernel(t, K, omega):
    """B(w) = int_0^Tc K(t) cos(w t) dt (trapezoid) for checks; K (nt, ...) -> (n_w, ...)."""
    t = np.asarray(t, float)
    w = np.asarray(omega, float)
    tw = np.full(t.size, t[1] - t[0])
    tw[0] *= 0.5
    tw[-1] *= 0.5
    C = np.cos(np.outer(w, t)) * tw
    return np.tensordot(C, K, axes=(1, 0))


def added_mass_from_kernel(t, K, omega, A_inf):
    """Ogilvie: A(w) = A_inf - (1/w) int_0^Tc K(t) sin(w t) dt; returns (n_w, n, n)."""
    t = np.asarray(t, float)
    w = np.asarray(omega, float)
    tw = np.full(t.size, t[1] - t[0])
    tw[0] *= 0.5
    tw[-1] *= 0.5
    S = np.sin(np.outer(w, t)) * tw / w[:, None]
    return np.asarray(A_inf)[None] - np.tensordot(S, K, axes=(1, 0))


def estimate_A_inf(omega, A, t, K, *, omega_min: float | None = None):
    """A_inf estimated from A(w) and the kernel by Ogilvie's relation, averaged over the
    frequencies >= omega_min (default: all): A_inf = A(w) + (1/w) int K sin(w t) dt."""
    w = np.asarray(omega, float)
    sel = w >= (omega_min if omega_min is not None else 0.0)
    est = np.asarray(A)[sel] - added_mass_from_kernel(t, K, w[sel], np.zeros(A.shape[1:]))
    return est.mean(axis=0)


# --------------------------------------------------------------------------------------------
# convolution kernels (per time step)
# --------------------------------------------------------------------------------------------
@numba.njit(cache=True)
def memory_force(Kw, pairs, history, head, v_now, out):
    """Radiation memory force out (n,) = -sum_n Kw[n] v(t - n dt).

    Kw (N+1, n, n): kernel times quadrature weights (``kernel_weights``); pairs (P, 2) int:
    the (i, j) entries of K that are not negligible; history (N, n): ring buffer of the N
    previous committed velocities, history[head] = v(t - dt), history[head - 1] = v(t - 2 dt)...;
    v_now (n,): velocity at t. Does not modify history.
    """
    n = out.shape[0]
    nh = history.shape[0]
    for i in range(n):
        out[i] = 0.0
    for p in range(pairs.shape[0]):
        i = pairs[p, 0]
        j = pairs[p, 1]
        out[i] -= Kw[0, i, j] * v_now[j]
    idx = head
    for k in range(1, Kw.shape[0]):
        for p in range(pairs.shape[0]):
            i = pairs[p, 0]
            j = pairs[p, 1]
            out[i] -= Kw[k, i, j] * history[idx, j]
        idx -= 1
        if idx < 0:
            idx += nh
    return out


@numba.njit(cache=True)
def push_history(history, head, v):
    """Commit velocity v (n,) into the ring buffer; returns the new head index."""
    head += 1
    if head >= history.shape[0]:
        head = 0
    for j in range(history.shape[1]):
        history[head, j] = v[j]
    return head


def _significant_pairs(K, rel_tol: float):
    n = K.shape[1]
    peak = np.abs(K).max(axis=0)
    ref = max(peak.max(), 1e-300)
    # compare each entry with its own diagonal scale so small-but-physical couplings survive
    diag = np.sqrt(np.outer(np.diag(peak), np.diag(peak)))
    scale = np.where(diag > 0, diag, ref)
    pairs = [(i, j) for i in range(n) for j in range(n) if peak[i, j] > rel_tol * scale[i, j]
             and peak[i, j] > 1e-12 * ref]
    return np.array(pairs, dtype=np.int64).reshape(-1, 2)


@numba.njit(cache=True, fastmath={"reassoc", "contract"})
def history_force(Krev, pairs, buf, idx, out):
    """History part of the memory force, out (n,) = -sum_{k>=1} w_k K(k dt) v(t - k dt).

    Fast form of :func:`memory_force` for the time loop: ``buf`` (n, 2N) holds every committed
    velocity twice (at columns c and c + N), so the N most recent ones are the contiguous window
    buf[:, idx+1 : idx+N+1] (oldest first), and ``Krev`` (P, N) holds each significant pair's
    weighted kernel in the same (reversed) order: each pair is one contiguous dot product. The
    dot products may be summed in any order (fastmath reassoc: vectorised, ~6x faster for
    N = 3000); the result differs from the sequential sum by round-off only (~1e-15 relative).
    """
    n = out.shape[0]
    N = Krev.shape[1]
    for i in range(n):
        out[i] = 0.0
    for p in range(pairs.shape[0]):
        i = pairs[p, 0]
        j = pairs[p, 1]
        acc = 0.0
        window = buf[j, idx + 1: idx + 1 + N]
        kr = Krev[p]
        for m in range(N):
            acc += kr[m] * window[m]
        out[i] -= acc
    return out


@numba.njit(cache=True)
def commit_velocity(buf, idx, v):
    """Store v in the doubled ring buffer; returns the new write index."""
    N = buf.shape[1] // 2
    idx += 1
    if idx >= N:
        idx = 0
    for j in range(buf.shape[0]):
        buf[j, idx] = v[j]
        buf[j, idx + N] = v[j]
    return idx


@dataclass
class RadiationMemory:
    """Convolution form of the radiation memory with its preallocated velocity history.

    Build with :meth:`from_damping`; call :meth:`force` (pure) at every output and
    :meth:`commit` once per kernel step with the converged velocity. ``buf``/``idx`` are the
    (discrete) state to checkpoint. :meth:`history_force` is the part of the force that depends on
    committed velocities only; ``Kw[0]`` weights the current velocity.
    """

    dt: float
    t: np.ndarray
    K: np.ndarray
    Kw: np.ndarray
    pairs: np.ndarray
    Krev: np.ndarray
    buf: np.ndarray
    idx: int = 0
    _out: np.ndarray = field(default=None, repr=False)

    @classmethod
    def from_damping(cls, omega, B, *, dt: float, t_cut: float = 60.0,
                     taper_fraction: float = 0.2, pair_tol: float = 1e-6) -> "RadiationMemory":
        t, K = radiation_kernel(omega, B, dt=dt, t_cut=t_cut, taper_fraction=taper_fraction)
        Kw = kernel_weights(K, dt)
        n = K.shape[1]
        pairs = _significant_pairs(K, pair_tol)
        N = K.shape[0] - 1
        # Krev[p, m] multiplies the m-th oldest of the N stored velocities, v(t - (N - m) dt)
        Krev = np.ascontiguousarray(np.stack([Kw[N:0:-1, i, j] for i, j in pairs])
                                    if len(pairs) else np.zeros((0, N)))
        return cls(dt=dt, t=t, K=K, Kw=Kw, pairs=pairs, Krev=Krev, buf=np.zeros((n, 2 * N)), idx=N - 1,
                   _out=np.zeros(n))

    def history_force(self, out=None):
        out = self._out if out is None else out
        return history_force(self.Krev, self.pairs, self.buf, self.idx, out)

    def force(self, v_now, out=None):
        """Memory force (n,) [N, N m] for current velocity v_now (n,) [m/s, rad/s]."""
        out = self.history_force(out)
        v = np.asarray(v_now, dtype=float)
        for i, j in self.pairs:
            out[i] -= self.Kw[0, i, j] * v[j]
        return out

    def commit(self, v) -> None:
        self.idx = commit_velocity(self.buf, self.idx, np.ascontiguousarray(v, dtype=float))

    def reset(self) -> None:
        self.buf[:] = 0.0
        self.idx = self.buf.shape[1] // 2 - 1


# --------------------------------------------------------------------------------------------
# state-space approximation
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class RadiationStateSpace:
    """x' = A x + B xdot ; F_memory = -C x. A (ns, ns), B (ns, n), C (n, ns).

    ``fit_error`` (n, n): relative L2 error of the fitted kernel per (i, j) (nan where not fitted).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    fit_error: np.ndarray

    @property
    def n_states(self) -> int:
        return self.A.shape[0]

    def kernel(self, t):
        """Impulse response of the realised system, K_fit(t) (nt, n, n)."""
        from scipy.linalg import expm
        out = np.empty((len(t), self.C.shape[0], self.B.shape[1]))
        for k, tk in enumerate(t):
            out[k] = self.C @ expm(self.A * tk) @ self.B
        return out


def _matrix_pencil(y, dt, order):
    """Poles p (M,) and residues r (M,) with y_k ~ sum r e^{p k dt}; complex."""
    N = y.size
    L = N // 2
    Y = np.lib.stride_tricks.sliding_window_view(y, L + 1)  # (N-L, L+1) Hankel
    _, s, Vh = np.linalg.svd(Y, full_matrices=False)
    M = min(order, int(np.sum(s > 1e-13 * s[0])))
    V = Vh[:M].conj().T
    z = np.linalg.eigvals(np.linalg.pinv(V[:-1]) @ V[1:])
    # physical, stable poles: reflect |z| > 1 inside, drop poles on the negative real axis
    z = np.where(np.abs(z) > 1.0, 1.0 / np.conj(z), z)
    z = z[np.abs(np.angle(z)) < np.pi * 0.95]
    z = z[np.abs(z) > 1e-8]
    p = np.log(z) / dt
    p = np.where(p.real >= -1e-6, -1e-6 + 1j * p.imag, p)
    return p


def _residues(p, t, y):
    Z = np.exp(np.outer(t, p))
    r, *_ = np.linalg.lstsq(Z, y.astype(complex), rcond=None)
    return r


def _realise(p, r):
    """Real blocks (A_blk, b_blk, c_blk) for poles/residues; keeps one of each conjugate pair."""
    blocks = []
    used = np.zeros(p.size, bool)
    for k in range(p.size):
        if used[k]:
            continue
        used[k] = True
        if abs(p[k].imag) < 1e-9 * max(1.0, abs(p[k])):
            blocks.append((np.array([[p[k].real]]), np.array([1.0]), np.array([r[k].real])))
            continue
        # find the conjugate partner
        d = np.abs(p - np.conj(p[k]))
        d[used] = np.inf
        m = int(np.argmin(d))
        if np.isfinite(d[m]) and d[m] < 1e-6 * max(1.0, abs(p[k])):
            used[m] = True
        pk, rk = (p[k], r[k]) if p[k].imag > 0 else (np.conj(p[k]), np.conj(r[k]))
        s, w = pk.real, pk.imag
        a, b = rk.real, rk.imag
        blocks.append((np.array([[s, -w], [w, s]]), np.array([1.0, 0.0]),
                       np.array([2.0 * a, -2.0 * b])))
    return blocks


def fit_state_space(t, K, *, fit_dt: float = 0.25, max_order: int = 10, rel_tol: float = 0.02,
                    pair_tol: float = 1e-3) -> RadiationStateSpace:
    """Fit a state-space radiation model to a sampled kernel (t, K (nt, n, n)).

    For each (i, j) with max|K_ij| > pair_tol * sqrt(max|K_ii| max|K_jj|): matrix-pencil fit of
    increasing order (2, 4, ... max_order) on the kernel decimated to ``fit_dt``; the lowest order
    with relative L2 error <= rel_tol is kept (else the best). Returns a RadiationStateSpace.
    """
    t = np.asarray(t, float)
    K = np.asarray(K, float)
    dt0 = t[1] - t[0]
    step = max(1, int(round(fit_dt / dt0)))
    ts = t[::step]
    Ks = K[::step]
    n = K.shape[1]
    pairs = _significant_pairs(K, pair_tol)
    err = np.full((n, n), np.nan)
    A_blocks, B_cols, C_rows = [], [], []
    for i, j in pairs:
        y = Ks[:, i, j]
        norm = np.linalg.norm(y)
        if norm == 0:
            continue
        best = None
        for order in range(2, max_order + 1, 2):
            p = _matrix_pencil(y, ts[1] - ts[0], order)
            if p.size == 0:
                continue
            r = _residues(p, ts, y)
            fit = (np.exp(np.outer(ts, p)) @ r).real
            e = np.linalg.norm(fit - y) / norm
            if best is None or e < best[0] - 1e-12:
                best = (e, p, r)
            if e <= rel_tol:
                break
        if best is None:
            continue
        err[i, j] = best[0]
        for Ab, bb, cb in _realise(best[1], best[2]):
            A_blocks.append(Ab)
            B_cols.append((j, bb))
            C_rows.append((i, cb))
    ns = sum(a.shape[0] for a in A_blocks)
    A = np.zeros((ns, ns))
    Bm = np.zeros((ns, n))
    C = np.zeros((n, ns))
    k = 0
    for Ab, (j, bb), (i, cb) in zip(A_blocks, B_cols, C_rows):
        m = Ab.shape[0]
        A[k:k + m, k:k + m] = Ab
        Bm[k:k + m, j] = bb
        C[i, k:k + m] = cb
        k += m
    return RadiationStateSpace(A=A, B=Bm, C=C, fit_error=err)


def discretize_state_space(ss: RadiationStateSpace, dt: float):
    """Exact discretisation for velocity linear over the step (first-order hold):
    x_{k+1} = Ad x_k + B0 v_k + B1 v_{k+1}. Returns (Ad, B0, B1)."""
    from scipy.linalg import expm
    ns, n = ss.B.shape
    M = np.zeros((ns + 2 * n, ns + 2 * n))
    M[:ns, :ns] = ss.A * dt
    M[:ns, ns:ns + n] = ss.B * dt
    M[ns:ns + n, ns + n:] = np.eye(n)
    E = expm(M)
    Ad = E[:ns, :ns]
    G1 = E[:ns, ns:ns + n]          # int_0^dt e^{A s} ds B
    G2 = E[:ns, ns + n:]            # int_0^dt e^{A s} (dt - s)/dt ds B ... (see below)
    # with v(s) = v_k + (v_{k+1} - v_k) s/dt: x_{k+1} = Ad x + G1 v_k + G2 (v_{k+1} - v_k)
    return np.ascontiguousarray(Ad), np.ascontiguousarray(G1 - G2), np.ascontiguousarray(G2)


@numba.njit(cache=True)
def ss_derivative(A, B, x, v, out):
    """out = A x + B v (state derivative of the radiation state space)."""
    for r in range(A.shape[0]):
        acc = 0.0
        for c in range(A.shape[1]):
            acc += A[r, c] * x[c]
        for j in range(B.shape[1]):
            acc += B[r, j] * v[j]
        out[r] = acc
    return out


@numba.njit(cache=True)
def ss_output(C, x, out):
    """out = -C x : radiation memory force of the state-space model."""
    for i in range(C.shape[0]):
        acc = 0.0
        for c in range(C.shape[1]):
            acc += C[i, c] * x[c]
        out[i] = -acc
    return out


@numba.njit(cache=True)
def ss_step(Ad, B0, B1, x, v0, v1, work):
    """x <- Ad x + B0 v0 + B1 v1 in place (exact for velocity linear over the step)."""
    ns = Ad.shape[0]
    for r in range(ns):
        acc = 0.0
        for c in range(ns):
            acc += Ad[r, c] * x[c]
        for j in range(B0.shape[1]):
            acc += B0[r, j] * v0[j] + B1[r, j] * v1[j]
        work[r] = acc
    for r in range(ns):
        x[r] = work[r]
    return x
