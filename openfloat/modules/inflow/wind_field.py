"""Wind fields and their evaluation at arbitrary points and times (numba kernels).

Inflow frame: x downwind (along the mean flow), y lateral, z up from the mean sea level / ground,
right-handed; velocities (u, v, w) along (x, y, z) in m/s.

GridWindField   full-field turbulence box (TurbSim-like): velocity on a regular y-z grid at times
                k dt, advected as frozen turbulence (Taylor) at the mean hub speed U:
                    V(x, y, z, t) = V_grid(y, z, tau),   tau = t + (x_offset - x) / U
                (x_offset = 0: the grid plane passes x = 0 at tau = t; InflowWind uses half the grid
                width for non-periodic TurbSim files). Trilinear in (tau, y, z); periodic fields wrap
                in tau with period nt dt. Below the grid, TurbSim tower points (a column at y = 0 with
                spacing dz starting at the grid bottom) are interpolated in z only, as InflowWind does.
                Points outside are clamped to the nearest grid value and counted.
SteadyWindField power-law or log-law sheared steady wind with direction and upflow angle.
UniformWindField  time series of hub-height parameters, InflowWind "uniform wind" semantics:
                    V_h = V(t) [(z/z_ref)^a(t) + (H(t) (y cos d + x sin d) + G(t) (z - z_ref)) / L_ref] + V_g(t)
                    (u, v, w) = V_h (cos d cos phi, -sin d cos phi, sin phi) + (0, 0, V_z(t))
                with direction d (wind from, positive counter-clockwise seen from above) and upflow phi.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numba
import numpy as np

from openfloat.core.errors import DeckError


# --------------------------------------------------------------------------------------------------
# kernels
# --------------------------------------------------------------------------------------------------
@numba.njit(cache=True)
def grid_velocity(vel, twr, y0, dy, z0, dz, dt, periodic, u_adv, x_offset, t, pts, out):
    """Fill out[i, :] with the field velocity at pts[i] = (x, y, z) and time t; returns #clamped.

    vel: float32 (nt, nz, ny, 3); twr: float32 (nt, ntwr, 3) (ntwr may be 0).
    """
    nt, nz, ny = vel.shape[0], vel.shape[1], vel.shape[2]
    ntwr = twr.shape[1]
    n_clamped = 0
    period = nt * dt
    for i in range(pts.shape[0]):
        x, y, z = pts[i, 0], pts[i, 1], pts[i, 2]
        clamped = False
        tau = t + (x_offset - x) / u_adv
        # ---- time
        if periodic:
            tau = tau - np.floor(tau / period) * period
            ft = tau / dt
            it0 = int(ft)
            if it0 >= nt:
                it0 = nt - 1
            wt = ft - it0
            it1 = it0 + 1
            if it1 >= nt:
                it1 = 0
        else:
            ft = tau / dt
            if ft < 0.0:
                ft = 0.0
                clamped = True
            elif ft > nt - 1:
                ft = nt - 1.0
                clamped = True
            it0 = int(ft)
            if it0 >= nt - 1:
                it0 = nt - 2 if nt > 1 else 0
            wt = ft - it0
            it1 = it0 + 1 if nt > 1 else 0
        # ---- lateral
        if ny > 1:
            fy = (y - y0) / dy
            if fy < 0.0:
                fy = 0.0
                clamped = True
            elif fy > ny - 1:
                fy = ny - 1.0
                clamped = True
            iy0 = int(fy)
            if iy0 >= ny - 1:
                iy0 = ny - 2
            wy = fy - iy0
            iy1 = iy0 + 1
        else:
            iy0 = 0
            iy1 = 0
            wy = 0.0
        # ---- vertical (tower below the grid)
        fz = (z - z0) / dz if nz > 1 else 0.0
        if fz < 0.0 and ntwr > 1:
            fk = (z0 - z) / dz
            if fk > ntwr - 1:
                fk = ntwr - 1.0
                clamped = True
            ik0 = int(fk)
            if ik0 >= ntwr - 1:
                ik0 = ntwr - 2
            wk = fk - ik0
            for c in range(3):
                a0 = (1.0 - wk) * twr[it0, ik0, c] + wk * twr[it0, ik0 + 1, c]
                a1 = (1.0 - wk) * twr[it1, ik0, c] + wk * twr[it1, ik0 + 1, c]
                out[i, c] = (1.0 - wt) * a0 + wt * a1
            if clamped:
                n_clamped += 1
            continue
        if nz > 1:
            if fz < 0.0:
                fz = 0.0
                clamped = True
            elif fz > nz - 1:
                fz = nz - 1.0
                clamped = True
            iz0 = int(fz)
            if iz0 >= nz - 1:
                iz0 = nz - 2
            wz = fz - iz0
            iz1 = iz0 + 1
        else:
            if z != z0:
                clamped = True
            iz0 = 0
            iz1 = 0
            wz = 0.0
        for c in range(3):
            acc = 0.0
            for a in range(2):
                it = it0 if a == 0 else it1
                w_t = (1.0 - wt) if a == 0 else wt
                if w_t == 0.0:
                    continue
                v00 = vel[it, iz0, iy0, c]
                v01 = vel[it, iz0, iy1, c]
                v10 = vel[it, iz1, iy0, c]
                v11 = vel[it, iz1, iy1, c]
                acc += w_t * ((1.0 - wz) * ((1.0 - wy) * v00 + wy * v01)
                              + wz * ((1.0 - wy) * v10 + wy * v11))
            out[i, c] = acc
        if clamped:
            n_clamped += 1
    return n_clamped


@numba.njit(cache=True)
def _copy_rows(src, out, k):
    for i in range(src.shape[0]):
        out[k + i, 0] = src[i, 0]
        out[k + i, 1] = src[i, 1]
        out[k + i, 2] = src[i, 2]
    return k + src.shape[0]


@numba.njit(cache=True)
def gather_points(a, b, c, out):
    """out = the rows of the (n, 3) arrays a, b and c stacked (one field evaluation for several
    point sets)."""
    _copy_rows(c, out, _copy_rows(b, out, _copy_rows(a, out, 0)))


@numba.njit(cache=True)
def uniform_velocity(time, speed, direction, vshr, hlinshr, vlinshr, gust, upflow, vz, z_ref, l_ref,
                     t, pts, out):
    """InflowWind uniform-wind formula at time t (parameters linearly interpolated, held at ends;
    at a repeated time the later row applies from that time on)."""
    n = time.size
    if n == 1 or t <= time[0]:
        j, w = 0, 0.0
    elif t >= time[n - 1]:
        j, w = n - 2, 1.0
    else:
        j = np.searchsorted(time, t, side="right") - 1   # time[j] <= t < time[j + 1]: repeated times
        w = (t - time[j]) / (time[j + 1] - time[j])       # are steps (InflowWind's search does the same)
    j1 = j + 1 if n > 1 else 0
    v = (1 - w) * speed[j] + w * speed[j1]
    d = (1 - w) * direction[j] + w * direction[j1]
    a = (1 - w) * vshr[j] + w * vshr[j1]
    h = (1 - w) * hlinshr[j] + w * hlinshr[j1]
    g = (1 - w) * vlinshr[j] + w * vlinshr[j1]
    vg = (1 - w) * gust[j] + w * gust[j1]
    ph = (1 - w) * upflow[j] + w * upflow[j1]
    wz = (1 - w) * vz[j] + w * vz[j1]
    cd, sd = np.cos(d), np.sin(d)
    cp, sp = np.cos(ph), np.sin(ph)
    for i in range(pts.shape[0]):
        x, y, z = pts[i, 0], pts[i, 1], pts[i, 2]
        zr = z / z_ref
        prof = zr ** a if zr > 0.0 else 0.0
        vh = v * (prof + (h * (y * cd + x * sd) + g * (z - z_ref)) / l_ref) + vg
        out[i, 0] = vh * cd * cp
        out[i, 1] = -vh * sd * cp
        out[i, 2] = vh * sp + wz


# --------------------------------------------------------------------------------------------------
# dataclasses
# --------------------------------------------------------------------------------------------------
def _points(points) -> np.ndarray:
    p = np.ascontiguousarray(points, dtype=float)
    if p.ndim == 1:
        p = p.reshape(1, -1)
    if p.ndim != 2 or p.shape[1] != 3:
        raise DeckError("points must be an (n, 3) array of x, y, z", key="points", value=p.shape,
                        expected="(n, 3)")
    return p


@dataclass
class GridWindField:
    """Full-field wind on a regular y-z grid (see module docstring for the advection convention).

    velocity: float32 (nt, nz, ny, 3) total velocity [m/s] (TurbSim .bts memory order).
    y, z: grid coordinates [m] (uniform); dt [s]; u_advect: Taylor advection speed [m/s];
    z_hub [m]; periodic: wrap in time; x_offset [m]; tower_velocity: float32 (nt, ntwr, 3) or None
    (column at y = 0, z = z[0] - k dz).
    """

    velocity: np.ndarray
    y: np.ndarray
    z: np.ndarray
    dt: float
    u_advect: float
    z_hub: float
    periodic: bool = True
    x_offset: float = 0.0
    tower_velocity: np.ndarray | None = None
    description: str = ""
    _twr: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        self.velocity = np.ascontiguousarray(self.velocity, dtype=np.float32)
        self.y = np.asarray(self.y, dtype=float)
        self.z = np.asarray(self.z, dtype=float)
        v = self.velocity
        if v.ndim != 4 or v.shape[3] != 3 or v.shape[1] != self.z.size or v.shape[2] != self.y.size:
            raise DeckError("velocity must have shape (nt, nz, ny, 3) matching z and y", key="velocity",
                            value=v.shape, expected=f"(nt, {self.z.size}, {self.y.size}, 3)")
        for name, c in (("y", self.y), ("z", self.z)):
            if c.size > 1 and np.ptp(np.diff(c)) > 1e-6 * abs(c[1] - c[0]) or (c.size > 1 and c[1] <= c[0]):
                raise DeckError("grid coordinates must be uniform and increasing", key=name,
                                value=c[:5].tolist())
        if not (self.dt > 0 and self.u_advect > 0):
            raise DeckError("dt and u_advect must be positive", key="dt/u_advect",
                            value=(self.dt, self.u_advect))
        if self.tower_velocity is None:
            self._twr = np.zeros((v.shape[0], 0, 3), dtype=np.float32)
        else:
            tw = np.ascontiguousarray(self.tower_velocity, dtype=np.float32)
            if tw.ndim != 3 or tw.shape[0] != v.shape[0] or tw.shape[2] != 3:
                raise DeckError("tower_velocity must have shape (nt, ntwr, 3)", key="tower_velocity",
                                value=tw.shape)
            self.tower_velocity = tw
            self._twr = tw

    # ---- geometry
    @property
    def nt(self) -> int:
        return self.velocity.shape[0]

    @property
    def dy(self) -> float:
        return float(self.y[1] - self.y[0]) if self.y.size > 1 else 1.0

    @property
    def dz(self) -> float:
        return float(self.z[1] - self.z[0]) if self.z.size > 1 else 1.0

    @property
    def duration(self) -> float:
        """Length of the time axis [s]: nt dt if periodic else (nt - 1) dt."""
        return self.nt * self.dt if self.periodic else (self.nt - 1) * self.dt

    @property
    def time(self) -> np.ndarray:
        return np.arange(self.nt) * self.dt

    def component(self, k: int) -> np.ndarray:
        """View (nt, nz, ny) of component k (0 = u, 1 = v, 2 = w)."""
        return self.velocity[:, :, :, k]

    # ---- evaluation
    def velocity_at(self, points, t: float, out: np.ndarray | None = None, *, strict: bool = False):
        """Velocity [m/s] (n, 3) at points (n, 3) [m] and time t [s]; strict raises if outside the box."""
        p = _points(points)
        if out is None:
            out = np.empty((p.shape[0], 3))
        n_out = grid_velocity(self.velocity, self._twr, float(self.y[0]), self.dy, float(self.z[0]),
                              self.dz, float(self.dt), bool(self.periodic), float(self.u_advect),
                              float(self.x_offset), float(t), p, out)
        if strict and n_out:
            raise DeckError(f"{n_out} point(s) outside the wind box at t = {t:g} s",
                            key="points", value=p[:3].tolist(),
                            expected=f"y in [{self.y[0]:g}, {self.y[-1]:g}], z in [{self.z[0]:g}, {self.z[-1]:g}] m")
        return out

    def kernel_args(self):
        """Arguments (before t, pts, out) of :func:`grid_velocity`, for callers holding the kernel."""
        return (self.velocity, self._twr, float(self.y[0]), self.dy, float(self.z[0]), self.dz,
                float(self.dt), bool(self.periodic), float(self.u_advect), float(self.x_offset))


@dataclass(frozen=True)
class SteadyWindField:
    """Steady sheared wind: speed u_ref [m/s] at z_ref [m], power-law ``alpha`` (default) or log-law
    roughness ``z0`` [m] if given, direction [rad] (wind from, + counter-clockwise) and upflow [rad]."""

    u_ref: float
    z_ref: float
    alpha: float = 0.0
    z0: float | None = None
    direction: float = 0.0
    upflow: float = 0.0

    def velocity_at(self, points, t: float = 0.0, out: np.ndarray | None = None):
        p = _points(points)
        if out is None:
            out = np.empty((p.shape[0], 3))
        if self.z0 is None:
            _steady_power(self.u_ref, self.z_ref, self.alpha, self.direction, self.upflow, p, out)
        else:
            _steady_log(self.u_ref, self.z_ref, self.z0, self.direction, self.upflow, p, out)
        return out


@numba.njit(cache=True)
def _steady_power(u_ref, z_ref, alpha, direction, upflow, pts, out):
    cd, sd, cp, sp = np.cos(direction), np.sin(direction), np.cos(upflow), np.sin(upflow)
    for i in range(pts.shape[0]):
        z = pts[i, 2]
        vh = u_ref * (z / z_ref) ** alpha if z > 0.0 else 0.0
        out[i, 0] = vh * cd * cp
        out[i, 1] = -vh * sd * cp
        out[i, 2] = vh * sp


@numba.njit(cache=True)
def _steady_log(u_ref, z_ref, z0, direction, upflow, pts, out):
    cd, sd, cp, sp = np.cos(direction), np.sin(direction), np.cos(upflow), np.sin(upflow)
    den = np.log(z_ref / z0)
    for i in range(pts.shape[0]):
        z = pts[i, 2]
        vh = u_ref * np.log(z / z0) / den if z > z0 else 0.0
        out[i, 0] = vh * cd * cp
        out[i, 1] = -vh * sd * cp
        out[i, 2] = vh * sp


@dataclass
class UniformWindField:
    """Hub-height time series with InflowWind uniform-wind semantics (see module docstring).

    time [s]; speed [m/s]; direction [rad]; vshr power-law exponent [-]; hlinshr, vlinshr linear
    shears [-] over ref_length; gust [m/s]; upflow [rad]; ref_height z_ref [m]; ref_length [m];
    vz vertical wind speed [m/s] added to w (InflowWind's VZ column).
    """

    time: np.ndarray
    speed: np.ndarray
    ref_height: float
    ref_length: float
    direction: np.ndarray | None = None
    vshr: np.ndarray | None = None
    hlinshr: np.ndarray | None = None
    vlinshr: np.ndarray | None = None
    gust: np.ndarray | None = None
    upflow: np.ndarray | None = None
    vz: np.ndarray | None = None

    def __post_init__(self):
        self.time = np.ascontiguousarray(self.time, dtype=float)
        n = self.time.size
        if n < 1 or (n > 1 and (np.any(np.diff(self.time) < 0) or self.time[-1] <= self.time[0])):
            raise DeckError("uniform wind time must be increasing (a repeated time is a step)", key="time",
                            value=self.time[:5].tolist())
        for name in ("speed", "direction", "vshr", "hlinshr", "vlinshr", "gust", "upflow", "vz"):
            val = getattr(self, name)
            arr = np.zeros(n) if val is None else np.ascontiguousarray(np.broadcast_to(val, (n,)), dtype=float)
            if not np.all(np.isfinite(arr)):
                raise DeckError("uniform wind column has non-finite values", key=name)
            setattr(self, name, arr)
        if not (self.ref_height > 0 and self.ref_length > 0):
            raise DeckError("ref_height and ref_length must be positive", key="ref_height/ref_length",
                            value=(self.ref_height, self.ref_length))

    def velocity_at(self, points, t: float, out: np.ndarray | None = None):
        p = _points(points)
        if out is None:
            out = np.empty((p.shape[0], 3))
        uniform_velocity(self.time, self.speed, self.direction, self.vshr, self.hlinshr, self.vlinshr,
                         self.gust, self.upflow, self.vz, float(self.ref_height), float(self.ref_length),
                         float(t), p, out)
        return out
