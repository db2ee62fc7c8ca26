"""Output channels of the flexible turbine (OpenFAST ElastoDyn names and units).

Frames: ``t`` = tower base (platform axes), ``p`` = tower top (tilted with the tower-top
rotation, not yawed), ``s`` = shaft (nacelle axes tilted by ShftTilt, x along the shaft),
``c1`` = coned root frame of blade 1 (xc out of plane, yc in plane, zc along the blade).
Side-side tower deflection is positive along +y (ElastoDyn's TwSS DOF points along -y;
YawBrTDyp here is the +y deflection, as ElastoDyn's YawBrTDyp).
"""

from openfloat.core.channels import ChannelSpec
from openfloat.modules.structure.channels import PLATFORM_CHANNELS

TURBINE_CHANNELS = (
    ChannelSpec("TwrBsFxt", "kN", "tower-base shear force along xt"),
    ChannelSpec("TwrBsFyt", "kN", "tower-base shear force along yt"),
    ChannelSpec("TwrBsFzt", "kN", "tower-base axial force along zt"),
    ChannelSpec("TwrBsMxt", "kN-m", "tower-base roll (side-side) moment about xt"),
    ChannelSpec("TwrBsMyt", "kN-m", "tower-base pitch (fore-aft) moment about yt"),
    ChannelSpec("TwrBsMzt", "kN-m", "tower-base yaw (torsional) moment about zt"),
    ChannelSpec("YawBrTDxp", "m", "tower-top fore-aft deflection (relative to the undeflected tower)"),
    ChannelSpec("YawBrTDyp", "m", "tower-top side-side deflection"),
    ChannelSpec("YawBrTAxp", "m/s^2", "tower-top fore-aft acceleration (absolute), along xp"),
    ChannelSpec("YawBrTAyp", "m/s^2", "tower-top side-side acceleration (absolute), along yp"),
    ChannelSpec("NcIMUTAxs", "m/s^2", "nacelle IMU acceleration along the shaft axis xs"),
    ChannelSpec("RootMxc1", "kN-m", "blade 1 root in-plane moment (about xc1)"),
    ChannelSpec("RootMyc1", "kN-m", "blade 1 root out-of-plane moment (about yc1)"),
    ChannelSpec("OoPDefl1", "m", "blade 1 out-of-plane tip deflection (along xc1)"),
    ChannelSpec("IPDefl1", "m", "blade 1 in-plane tip deflection (along yc1)"),
    ChannelSpec("TipDxc1", "m", "blade 1 tip deflection along xc1"),
    ChannelSpec("RotSpeed", "rpm", "rotor speed (low-speed shaft)"),
    ChannelSpec("GenSpeed", "rpm", "generator speed (high-speed shaft)"),
    ChannelSpec("Azimuth", "deg", "rotor azimuth of blade 1 (0 = up)"),
    ChannelSpec("NacYaw", "deg", "nacelle yaw angle"),
    ChannelSpec("LSShftTq", "kN-m", "low-speed shaft torque (rotor side, about xs)"),
    ChannelSpec("TTDspFA", "m", "tower-top fore-aft deflection (sum of the FA modes)"),
    ChannelSpec("TTDspSS", "m", "tower-top side-side deflection (sum of the SS modes, +y)"),
)

ALL_CHANNELS = tuple(PLATFORM_CHANNELS) + TURBINE_CHANNELS

# ElastoDyn load channels (ElastoDyn.f90 CalcOutput, OutListParameters), after ALL_CHANNELS.
# Frames: ``a`` = rotating low-speed shaft = hub frame (xa along the shaft, za along blade 1 at
# Azimuth 0), ``p`` = tower top, ``s`` = shaft (not rotating), ``c<k>`` / ``b<k>`` = coned /
# pitched root frame of blade k, ``b`` of a gage = the local structural frame of its node
# (structural twist and bending slopes).
SHAFT_AND_YAW_CHANNELS = (
    ChannelSpec("LSShftFxa", "kN", "low-speed shaft thrust: force of the rotor on the shaft at the apex, along xa "
                "(aero + rotor weight and inertia; ElastoDyn's RotThrust)"),
    ChannelSpec("LSShftFya", "kN", "low-speed shaft shear force along ya (rotating)"),
    ChannelSpec("LSShftFza", "kN", "low-speed shaft shear force along za (rotating)"),
    ChannelSpec("LSSTipMya", "kN-m", "low-speed shaft bending moment at the apex about ya (rotating)"),
    ChannelSpec("LSSTipMza", "kN-m", "low-speed shaft bending moment at the apex about za (rotating)"),
    ChannelSpec("LSSGagMya", "kN-m", "shaft bending moment at the strain gage (ShftGagL from the apex) about ya"),
    ChannelSpec("LSSGagMza", "kN-m", "shaft bending moment at the strain gage (ShftGagL from the apex) about za"),
    ChannelSpec("YawBrFxp", "kN", "yaw-bearing force of nacelle, generator and rotor along xp"),
    ChannelSpec("YawBrFyp", "kN", "yaw-bearing force along yp"),
    ChannelSpec("YawBrFzp", "kN", "yaw-bearing axial force along zp (= YawBrFzn)"),
    ChannelSpec("YawBrMxp", "kN-m", "yaw-bearing roll moment about xp"),
    ChannelSpec("YawBrMyp", "kN-m", "yaw-bearing pitch moment about yp"),
    ChannelSpec("YawBrMzp", "kN-m", "yaw-bearing yaw moment about zp (= YawBrMzn)"),
    ChannelSpec("NcIMURAxs", "deg/s^2", "nacelle angular acceleration about xs"),
    ChannelSpec("NcIMURAys", "deg/s^2", "nacelle angular (nodding) acceleration about ys"),
    ChannelSpec("NcIMURAzs", "deg/s^2", "nacelle angular acceleration about zs"),
    ChannelSpec("TTDspTwst", "deg", "tower-top torsional deflection: 0, no tower torsion (as ElastoDyn)"),
)


def load_channels(n_blades: int, gages: tuple = ()) -> tuple:
    """ElastoDyn load channels of an ``n_blades`` rotor with blade strain gages ``gages``
    ((blade 1-based, gage number 1-based) per gage, blade-major): the order
    elastic_record.record_channels writes them."""
    specs = list(SHAFT_AND_YAW_CHANNELS)
    for k in range(1, n_blades + 1):
        specs += [ChannelSpec(f"RootFxc{k}", "kN", f"blade {k} root out-of-plane shear force along xc{k}"),
                  ChannelSpec(f"RootFyc{k}", "kN", f"blade {k} root in-plane shear force along yc{k}"),
                  ChannelSpec(f"RootFzc{k}", "kN", f"blade {k} root axial force along zc{k} (= RootFzb{k})"),
                  ChannelSpec(f"RootFxb{k}", "kN", f"blade {k} root flapwise shear force along xb{k} (pitched)"),
                  ChannelSpec(f"RootFyb{k}", "kN", f"blade {k} root edgewise shear force along yb{k} (pitched)"),
                  ChannelSpec(f"RootMxb{k}", "kN-m", f"blade {k} root edgewise moment about xb{k}"),
                  ChannelSpec(f"RootMyb{k}", "kN-m", f"blade {k} root flapwise moment about yb{k}"),
                  ChannelSpec(f"RootMzc{k}", "kN-m", f"blade {k} root pitching moment about zc{k} (= RootMzb{k})"),
                  ChannelSpec(f"TwstDefl{k}", "deg", f"blade {k} tip torsional deflection: 0, no blade torsion "
                              "(as ElastoDyn)")]
    for k in range(2, n_blades + 1):
        specs += [ChannelSpec(f"RootMxc{k}", "kN-m", f"blade {k} root in-plane moment about xc{k}"),
                  ChannelSpec(f"RootMyc{k}", "kN-m", f"blade {k} root out-of-plane moment about yc{k}")]
    for k, gi in gages:
        specs += [ChannelSpec(f"Spn{gi}MLxb{k}", "kN-m", f"blade {k} local edgewise moment at strain gage {gi}"),
                  ChannelSpec(f"Spn{gi}MLyb{k}", "kN-m", f"blade {k} local flapwise moment at strain gage {gi}"),
                  ChannelSpec(f"Spn{gi}MLzb{k}", "kN-m", f"blade {k} local pitching moment at strain gage {gi}")]
    return tuple(specs)


def motion_channels(n_blades: int) -> tuple:
    """Nacelle IMU acceleration along ys/zs and the tip deflections of blades 2..N (after the load
    channels)."""
    specs = [ChannelSpec("NcIMUTAys", "m/s^2", "nacelle IMU acceleration along ys"),
             ChannelSpec("NcIMUTAzs", "m/s^2", "nacelle IMU acceleration along zs")]
    for k in range(2, n_blades + 1):
        specs += [ChannelSpec(f"OoPDefl{k}", "m", f"blade {k} out-of-plane tip deflection (along xc{k})"),
                  ChannelSpec(f"IPDefl{k}", "m", f"blade {k} in-plane tip deflection (along yc{k})")]
    return tuple(specs)


def channel_specs(n_blades: int, gages: tuple = ()) -> tuple:
    """Every channel of the flexible turbine, in record order."""
    return ALL_CHANNELS + load_channels(n_blades, gages) + motion_channels(n_blades)

DOF_NAMES_FIXED = ("PtfmSurge", "PtfmSway", "PtfmHeave", "PtfmRoll", "PtfmPitch", "PtfmYaw",
                   "TwFA1", "TwFA2", "TwSS1", "TwSS2", "NacYaw", "GeAz", "DrTr")


def dof_names(n_blades: int) -> tuple[str, ...]:
    """Names of the generalized coordinates (blade k: B{k}F1, B{k}F2, B{k}E1)."""
    names = list(DOF_NAMES_FIXED)
    for k in range(1, n_blades + 1):
        names += [f"B{k}F1", f"B{k}F2", f"B{k}E1"]
    return tuple(names)


def state_names(n_blades: int) -> tuple[str, ...]:
    """Coordinates then their speeds (the platform speeds as in the rigid model)."""
    q = dof_names(n_blades)
    v = ["PtfmTVxi", "PtfmTVyi", "PtfmTVzi", "PtfmRVxi", "PtfmRVyi", "PtfmRVzi"] + [f"{s}_dot" for s in q[6:]]
    return tuple(q) + tuple(v)
