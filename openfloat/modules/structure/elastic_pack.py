"""Packed storage of the flexible structure: all parameters in one float and one int buffer, all
work arrays (frames, points, mass matrix, motion meshes, load inputs) in one float buffer.

Why: a numba call costs ~0.3 us per array argument; the structure kernels took 25-43 arguments
each. The Python objects (ElasticParams fields, ElasticWork attributes, the MotionMesh/LoadMesh
arrays) are *views* into these buffers, so Python code reads and writes the same memory the
fused kernels (elastic_step) use, and each kernel call passes three buffers.

Layout: ``ib[:IH_FOFF]`` is a header of dimensions and point indices, followed by the offsets of
the float parameters (order FP_NAMES) in ``fb``, of the int arrays (order IP_NAMES) in ``ib``
and of the work arrays (order WK_NAMES) in ``wb``. Shapes follow from the header dimensions
(elastic_step builds the same views from them).
"""

from __future__ import annotations

import numpy as np

from openfloat.modules.structure.elastic_dynamics import dyn_work_size
from openfloat.modules.structure.elastic_kinematics import KIN_WORK

# header of the int buffer
IH_N, IH_NT, IH_NB, IH_NBN, IH_NPT, IH_NBODY = 0, 1, 2, 3, 4, 5
IH_TOWER0, IH_TOP, IH_APEX, IH_BLADE0, IH_GEAZ_ON = 6, 7, 8, 9, 10
IH_NGROUP, IH_NSINGLE, IH_HUB_CM, IH_IMU = 11, 12, 13, 14
IH_FOFF = 16

FP_NAMES = ("reference_point", "tower_base", "tw_h", "phi_fa", "dphi_fa", "ax_fa", "phi_ss", "dphi_ss",
            "ax_ss", "ptfm_cm", "nac_cm", "apex_n", "imu_n", "blade_az", "precone", "bl_r", "oop", "ip",
            "doop", "dip", "ax_bl", "masses", "body_inertia", "shaft_axis_n", "K", "C", "q_neutral",
            "body_scale", "scalars")
IP_NAMES = ("act", "nact", "body_frame", "groups", "singles")
WK_NAMES = ("O", "R", "Jv", "Jw", "V", "W", "AB", "WB", "P_pos", "P_Jv", "P_vel", "P_ab", "P_R", "P_Jw",
            "P_w", "P_acc", "kin_work", "dyn_work", "M", "f", "vdot", "x_cached", "pitch_cached", "pitch",
            # motion meshes: tower, blades, platform, hub, nacelle (position, orientation, velocity,
            # angular velocity, acceleration, angular acceleration)
            "mt_p", "mt_R", "mt_v", "mt_w", "mt_a", "mt_al",
            "mb_p", "mb_R", "mb_v", "mb_w", "mb_a", "mb_al",
            "mp_p", "mp_R", "mp_v", "mp_w", "mp_a", "mp_al",
            "mh_p", "mh_R", "mh_v", "mh_w", "mh_a", "mh_al",
            "mn_p", "mn_R", "mn_v", "mn_w", "mn_a", "mn_al",
            # load inputs (force, moment): platform, tower, blades, hub, nacelle
            "lp_f", "lp_m", "lt_f", "lt_m", "lb_f", "lb_m", "lh_f", "lh_m", "ln_f", "ln_m",
            # output channels (elastic_record): external loads per point, scratch
            "ext_f", "ext_m", "rec_work")
# scalars (index in the "scalars" parameter)
S_TILT, S_HUB_CM, S_HUB_RAD, S_GEAR, S_GRAVITY = 0, 1, 2, 3, 4
N_SCALARS = 5
IP_OFF = IH_FOFF + len(FP_NAMES)
WK_OFF = IP_OFF + len(IP_NAMES)
IB_HEADER = WK_OFF + len(WK_NAMES)

# indices (into FP_NAMES / IP_NAMES / WK_NAMES) used by the kernels
FP = {name: i for i, name in enumerate(FP_NAMES)}
WK = {name: i for i, name in enumerate(WK_NAMES)}


def work_shapes(n: int, nt: int, nb: int, nbn: int, npt: int) -> list[tuple[str, tuple]]:
    """Shapes of the work arrays (same order as WK_NAMES); F_C0 = 5 frames before the blades."""
    nf = 5 + 2 * nb
    nmt, nmb = nt + 1, nb * (nbn + 1)
    shapes = {"O": (nf, 3), "R": (nf, 3, 3), "Jv": (nf, 3, n), "Jw": (nf, 3, n), "V": (nf, 3), "W": (nf, 3),
              "AB": (nf, 3), "WB": (nf, 3), "P_pos": (npt, 3), "P_Jv": (npt, 3, n), "P_vel": (npt, 3),
              "P_ab": (npt, 3), "P_R": (npt, 3, 3), "P_Jw": (npt, 3, n), "P_w": (npt, 3), "P_acc": (npt, 3),
              "kin_work": (KIN_WORK,), "dyn_work": (dyn_work_size(n),), "M": (n, n), "f": (n,), "vdot": (n,),
              "x_cached": (2 * n,), "pitch_cached": (nb,), "pitch": (nb,)}
    for tag, nn in (("mt", nmt), ("mb", nmb), ("mp", 1), ("mh", 1), ("mn", 1)):
        shapes.update({f"{tag}_p": (nn, 3), f"{tag}_R": (nn, 3, 3), f"{tag}_v": (nn, 3), f"{tag}_w": (nn, 3),
                       f"{tag}_a": (nn, 3), f"{tag}_al": (nn, 3)})
    for tag, nn in (("lp", 1), ("lt", nmt), ("lb", nmb), ("lh", 1), ("ln", 1)):
        shapes.update({f"{tag}_f": (nn, 3), f"{tag}_m": (nn, 3)})
    shapes.update({"ext_f": (npt, 3), "ext_m": (npt, 3), "rec_work": (40,)})
    return [(name, shapes[name]) for name in WK_NAMES]


def _pack(arrays, dtype):
    """One contiguous buffer holding ``arrays`` (list of array-likes); returns (buffer, offsets,
    views with the original shapes)."""
    arrays = [np.asarray(a, dtype) for a in arrays]
    offsets = np.cumsum([0] + [a.size for a in arrays])
    buf = np.zeros(max(int(offsets[-1]), 1), dtype)
    views = []
    for a, o in zip(arrays, offsets[:-1]):
        v = buf[o:o + a.size].reshape(a.shape)
        v[...] = a
        views.append(v)
    return buf, offsets[:-1].astype(np.int64), views


def pack_params(float_params: dict, int_params: dict, dims: dict):
    """(fb, ib, float views by name, int views by name, work offsets); ``dims`` holds n, nt, nb, nbn,
    npt, the point indices tower0, tower_top, apex, blade0, hub_cm, imu and geaz_enabled."""
    fb, foff, fviews = _pack([float_params[k] for k in FP_NAMES], np.float64)
    wshapes = work_shapes(dims["n"], dims["nt"], dims["nb"], dims["nbn"], dims["npt"])
    woff = np.cumsum([0] + [int(np.prod(s)) for _, s in wshapes])
    header = np.zeros(IB_HEADER, np.int64)
    header[IH_N], header[IH_NT], header[IH_NB], header[IH_NBN] = dims["n"], dims["nt"], dims["nb"], dims["nbn"]
    header[IH_NPT], header[IH_NBODY] = dims["npt"], np.asarray(int_params["body_frame"]).shape[0]
    header[IH_TOWER0], header[IH_TOP], header[IH_APEX] = dims["tower0"], dims["tower_top"], dims["apex"]
    header[IH_BLADE0], header[IH_GEAZ_ON] = dims["blade0"], int(dims["geaz_enabled"])
    header[IH_HUB_CM], header[IH_IMU] = dims["hub_cm"], dims["imu"]
    header[IH_NGROUP] = np.asarray(int_params["groups"]).shape[0]
    header[IH_NSINGLE] = np.asarray(int_params["singles"]).shape[0]
    header[IH_FOFF:IP_OFF] = foff
    header[WK_OFF:IB_HEADER] = woff[:-1]
    ib, ioff, iviews = _pack([header] + [int_params[k] for k in IP_NAMES], np.int64)
    ib[IP_OFF:WK_OFF] = ioff[1:]
    return (fb, ib, dict(zip(FP_NAMES, fviews)), dict(zip(IP_NAMES, iviews[1:])),
            (int(woff[-1]), wshapes, woff[:-1]))


def param_shapes(dims: dict) -> dict:
    """Shapes the kernels assume for the packed parameters."""
    n, nt1, nb, nbn1, npt = dims["n"], dims["nt"] + 1, dims["nb"], dims["nbn"] + 1, dims["npt"]
    return {"reference_point": (3,), "tower_base": (3,), "tw_h": (nt1,), "phi_fa": (2, nt1), "dphi_fa": (2, nt1),
            "ax_fa": (2, 2, nt1), "phi_ss": (2, nt1), "dphi_ss": (2, nt1), "ax_ss": (2, 2, nt1), "ptfm_cm": (3,),
            "nac_cm": (3,), "apex_n": (3,), "imu_n": (3,), "blade_az": (nb,), "precone": (nb,), "bl_r": (nbn1,),
            "oop": (nb, 3, nbn1), "ip": (nb, 3, nbn1), "doop": (nb, 3, nbn1), "dip": (nb, 3, nbn1),
            "ax_bl": (nb, 3, 3, nbn1), "masses": (npt,), "body_inertia": (4, 3, 3), "shaft_axis_n": (3,),
            "K": (n, n), "C": (n, n), "q_neutral": (n,), "body_scale": (4,), "scalars": (N_SCALARS,),
            "act": (npt, n), "nact": (npt,), "body_frame": (4,), "groups": (dims["nb"] + 1, 6),
            "singles": (5,)}


def check_shapes(fviews: dict, iviews: dict, dims: dict) -> None:
    """The packed arrays have the shapes the kernels rebuild from the header (internal check)."""
    expected = param_shapes(dims)
    for name, v in {**fviews, **iviews}.items():
        if v.shape != expected[name]:
            raise AssertionError(f"packed structure parameter {name}: shape {v.shape}, kernels assume "
                                 f"{expected[name]}")


def work_views(size: int, wshapes, woff):
    """The work buffer and its named views (orientations initialised to the identity)."""
    wb = np.zeros(max(size, 1))
    views = {}
    for (name, shape), o in zip(wshapes, woff):
        views[name] = wb[o:o + int(np.prod(shape))].reshape(shape)
    for name in ("P_R", "mt_R", "mb_R", "mp_R", "mh_R", "mn_R"):
        views[name][:] = np.eye(3)
    views["x_cached"][:] = np.nan
    views["pitch_cached"][:] = np.nan
    return wb, views
