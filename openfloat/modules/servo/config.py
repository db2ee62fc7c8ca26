"""Typed config of the servo module (deck ``servo: {model: baseline | discon | simple, ...}``).

Sections:

* ``baseline``: the built-in NREL 5-MW baseline controller (Jonkman et al. 2009, chapter 7). The
  ``preset`` gives every constant; any constant of
  :class:`~openfloat.modules.servo.baseline_controller.BaselineControllerParams` may be overridden,
  in the SI units of the DISCON source (rad, rad/s on the high-speed shaft, N-m, W, s).
* ``discon``: a Bladed-style controller library (default: ROSCO's ``libdiscon`` found inside the
  installed rosco package), its input file (default: ROSCO's NREL-5MW ``DISCON.IN``), the
  communication interval and optional DISCON.IN overrides (written to a patched copy).
* ``simple``: ServoDyn's built-in torque law of the generator speed (simple variable speed or simple
  induction generator, :mod:`~openfloat.modules.servo.simple_torque`), pitch held at ``initial_pitch``.
* ``generator``: gearbox ratio, generator and gearbox efficiency, HSS brake (ServoDyn/ElastoDyn).
* ``pitch_actuator``: ideal/first/second order, rate and angle limits (deg, deg/s as ServoDyn).
* ``modes``: operating-mode schedule: parked locked/idling, start-up, normal/emergency shutdown,
  grid loss, blade pitch fault (deg, deg/s, rpm of the generator, s).

Everything here is validated by the deck schema; :func:`build_servo_config` turns the validated
dict into the numerics' frozen dataclasses (SI).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path

from openfloat.core.errors import DeckError
from openfloat.core.schema import Field

__all__ = ["SCHEMA", "ServoConfig", "DisconConfig", "build_servo_config", "RPM"]

RPM = math.pi / 30.0   # rad/s per rpm

# units of the baseline constants (SI, as in DISCON.F90)
_BASELINE_UNITS = {
    "corner_freq": ("rad/s", "corner frequency of the generator-speed low-pass filter (CornerFreq)"),
    "pc_dt": ("s", "minimum time between pitch-controller updates (PC_DT)"),
    "pc_kp": ("s", "proportional pitch gain at zero pitch (PC_KP)"),
    "pc_ki": ("-", "integral pitch gain at zero pitch (PC_KI)"),
    "pc_kk": ("rad", "pitch angle where the pitch sensitivity has doubled (PC_KK)"),
    "pc_max_pitch": ("rad", "maximum pitch command (PC_MaxPit)"),
    "pc_min_pitch": ("rad", "minimum pitch command (PC_MinPit)"),
    "pc_max_rate": ("rad/s", "pitch-rate limit of the command (PC_MaxRat)"),
    "pc_ref_speed": ("rad/s", "generator-speed set point of the pitch controller (PC_RefSpd)"),
    "vs_dt": ("s", "minimum time between torque-controller updates (VS_DT)"),
    "vs_cut_in_speed": ("rad/s", "transitional generator speed region 1 -> 1.5 (VS_CtInSp)"),
    "vs_rgn2_start_speed": ("rad/s", "transitional generator speed region 1.5 -> 2 (VS_Rgn2Sp)"),
    "vs_rgn2_k": ("N-m/(rad/s)^2", "region-2 torque constant K in T = K w^2 (VS_Rgn2K)"),
    "vs_rated_speed": ("rad/s", "rated generator speed (VS_RtGnSp)"),
    "vs_rated_power": ("W", "rated mechanical generator power (VS_RtPwr)"),
    "vs_max_torque": ("N-m", "maximum generator torque (VS_MaxTq)"),
    "vs_max_rate": ("N-m/s", "generator-torque rate limit (VS_MaxRat)"),
    "vs_slip_percent": ("%", "slip of the region-2.5 induction-machine line (VS_SlPc)"),
    "vs_rgn3_min_pitch": ("rad", "pitch above which the torque law is region 3 (VS_Rgn3MP)"),
    "constant_power": ("-", "region 3 at constant power (true) or constant torque (false)"),
}


def _baseline_schema() -> dict:
    from openfloat.modules.servo.baseline_controller import BaselineControllerParams

    s = {"preset": Field("choice", choices=("nrel5mw",), default="nrel5mw",
                         description="parameter set the overrides below start from")}
    for f in fields(BaselineControllerParams):
        unit, desc = _BASELINE_UNITS[f.name]
        kind = "bool" if f.type in (bool, "bool") else "float"
        s[f.name] = Field(kind, unit, default=None, description=desc + " (default: preset)")
    return s


DISCON = {
    "library": Field("path", default=None,
                     description="DISCON shared library (default: ROSCO's libdiscon in the installed rosco "
                                 "package, or $OPENFLOAT_DISCON_LIB)"),
    "infile": Field("path", default=None,
                    description="controller input file passed as accINFILE (default: ROSCO's NREL-5MW DISCON.IN)"),
    "dt": Field("float", "s", minimum=0.0, exclusive_minimum=True, default=None,
                description="communication interval (default: the simulation dt)"),
    "overrides": Field("any", default={},
                       description="DISCON.IN keys to replace, e.g. {VS_ControlMode: 1, LoggingLevel: 0} "
                                   "(a patched copy is written next to the run)"),
    "proc_name": Field("str", default="DISCON", description="exported procedure name"),
    "migrate": Field("choice", choices=("auto", "off"), default="auto",
                     description="auto: a DISCON.IN written for an older ROSCO than the installed one runs with "
                                 "ROSCO's own version-update rules applied to a copy (openfloat/io/rosco_migration.py; "
                                 "announced); off: the file as it is"),
    "extended_interface": Field("bool", default=True,
                                description="send platform motions in records 1001-1018 (ROSCO Ext_Interface)"),
    "individual_pitch": Field("bool", default=False, description="record 28: individual pitch demands"),
}

SIMPLE = {
    "law": Field("choice", choices=("variable_speed", "induction"), default="variable_speed",
                 description="ServoDyn torque law: simple variable speed (VSContrl 1) or simple induction "
                             "generator (VSContrl 0, GenModel 1); pitch held at initial_pitch"),
    "rated_speed": Field("float", "rpm", minimum=0.0, default=None,
                         description="variable_speed: rated generator speed, HSS (VS_RtGnSp)"),
    "rated_torque": Field("float", "N-m", minimum=0.0, default=None,
                          description="rated generator torque, HSS (VS_RtTq / SIG_RtTq)"),
    "rgn2_k": Field("float", "N-m/rpm^2", minimum=0.0, default=0.0,
                    description="variable_speed: region-2 torque constant (VS_Rgn2K)"),
    "slip_percent": Field("float", "%", minimum=0.0, default=None,
                          description="rated slip (VS_SlPc / SIG_SlPc)"),
    "sync_speed": Field("float", "rpm", minimum=0.0, default=None,
                        description="induction: synchronous (zero-torque) generator speed (SIG_SySp)"),
    "pullout_ratio": Field("float", "-", minimum=0.0, default=None,
                           description="induction: pull-out torque / rated torque (SIG_PORt)"),
}

GENERATOR = {
    "gearbox_ratio": Field("float", "-", minimum=0.0, exclusive_minimum=True, default=97.0,
                           description="gearbox ratio N (ElastoDyn GBRatio): generator speed = N rotor speed"),
    "efficiency": Field("float", "-", minimum=0.0, exclusive_minimum=True, maximum=1.0, default=0.944,
                        description="generator efficiency (ServoDyn GenEff)"),
    "gearbox_efficiency": Field("float", "-", minimum=0.0, exclusive_minimum=True, maximum=1.0, default=1.0,
                                description="gearbox efficiency (ElastoDyn GBoxEff)"),
    "brake_torque": Field("float", "N-m", minimum=0.0, default=28116.2,
                          description="fully deployed HSS brake torque (ServoDyn HSSBrTqF)"),
}

PITCH_ACTUATOR = {
    "order": Field("int", "-", minimum=0, maximum=2, default=1,
                   description="0 ideal (rate limited), 1 first order, 2 second order"),
    "time_constant": Field("float", "s", minimum=0.0, exclusive_minimum=True, default=0.1,
                           description="first-order time constant"),
    "natural_frequency": Field("float", "rad/s", minimum=0.0, exclusive_minimum=True, default=2 * math.pi,
                               description="second-order natural frequency"),
    "damping_ratio": Field("float", "-", minimum=0.0, default=0.7, description="second-order damping ratio"),
    "max_rate": Field("float", "deg/s", minimum=0.0, exclusive_minimum=True, default=8.0,
                      description="pitch-rate limit of the actuator"),
    "min_angle": Field("float", "deg", default=-5.0, description="lower pitch stop"),
    "max_angle": Field("float", "deg", default=90.0, description="upper pitch stop"),
}

MODES = {
    "initial_mode": Field("choice", choices=("normal", "parked"), default="normal",
                          description="mode at t = 0"),
    "parked_rotor": Field("choice", choices=("locked", "idling"), default="locked",
                          description="parked: rotor held by the brake (locked) or free to idle"),
    "feather_pitch": Field("float", "deg", default=90.0, description="feathered pitch angle"),
    "startup_time": Field("float", "s", minimum=0.0, default=None, description="start-up from parked at this time"),
    "startup_pitch_rate": Field("float", "deg/s", minimum=0.0, exclusive_minimum=True, default=2.0,
                                description="pitch rate towards the controller's demand during start-up"),
    "shutdown_time": Field("float", "s", minimum=0.0, default=None, description="shutdown at this time"),
    "shutdown_kind": Field("choice", choices=("normal", "emergency"), default="normal",
                           description="kind of the scheduled shutdown"),
    "normal_pitch_rate": Field("float", "deg/s", minimum=0.0, exclusive_minimum=True, default=4.0,
                               description="pitch rate to feather in a normal shutdown"),
    "emergency_pitch_rate": Field("float", "deg/s", minimum=0.0, exclusive_minimum=True, default=8.0,
                                  description="pitch rate to feather in an emergency shutdown"),
    "normal_gen_off_delay": Field("float", "s", minimum=0.0, default=None,
                                  description="normal stop: generator off after this delay (default: when "
                                              "the generator speed falls below connect_speed)"),
    "emergency_gen_off_delay": Field("float", "s", minimum=0.0, default=0.0,
                                     description="emergency stop: generator off after this delay"),
    "normal_brake_delay": Field("float", "s", minimum=0.0, default=None,
                                description="normal stop: HSS brake deploys after this delay (default: never)"),
    "emergency_brake_delay": Field("float", "s", minimum=0.0, default=0.0,
                                   description="emergency stop: HSS brake deploys after this delay"),
    "brake_ramp_time": Field("float", "s", minimum=0.0, default=0.6,
                             description="time for the brake to deploy fully (ServoDyn HSSBrDT)"),
    "connect_speed": Field("float", "rpm", minimum=0.0, default=670.0,
                           description="generator speed (HSS) above which the generator connects / below "
                                       "which a normal stop disconnects it"),
    "lock_speed": Field("float", "rpm", minimum=0.0, default=0.5,
                        description="generator speed below which a fully braked rotor is declared locked; "
                                    "above the creep speed of the structures' regularised brake "
                                    "(tanh(w/0.01 rad/s): < 0.04 rad/s = 0.4 rpm for any torque below the brake's)"),
    "grid_loss_time": Field("float", "s", minimum=0.0, default=None, description="grid loss at this time"),
    "grid_loss_reaction": Field("choice", choices=("emergency", "normal", "none"), default="emergency",
                                description="shutdown after a grid loss (none: keep the controller's pitch)"),
    "grid_loss_detect_delay": Field("float", "s", minimum=0.0, default=0.0,
                                    description="time to detect the grid loss"),
    "pitch_fault_time": Field("float", "s", minimum=0.0, default=None,
                              description="one blade's pitch actuator seizes at this time"),
    "pitch_fault_blade": Field("int", "-", minimum=1, default=1, description="seized blade (1-based)"),
    "pitch_fault_reaction": Field("choice", choices=("none", "normal", "emergency"), default="none",
                                  description="shutdown after the fault is detected"),
    "pitch_fault_detect_delay": Field("float", "s", minimum=0.0, default=0.0,
                                      description="time to detect the pitch fault"),
}

SCHEMA = {
    "n_blades": Field("int", "-", minimum=1, default=3, description="number of blades"),
    "controller_dt": Field("float", "s", minimum=0.0, exclusive_minimum=True, default=None,
                           description="sample time of the built-in controller (default: the simulation dt; "
                                       "the DISCON interval is discon.dt)"),
    "initial_pitch": Field("float", "deg", default=None,
                           description="blade pitch at t = 0 (default: 0, or feather_pitch when parked)"),
    "baseline": Field("section", schema=_baseline_schema(), default={},
                      description="built-in NREL 5-MW baseline controller (model: baseline)"),
    "discon": Field("section", schema=DISCON, default={}, description="DISCON library (model: discon)"),
    "simple": Field("section", schema=SIMPLE, default={},
                    description="ServoDyn's built-in torque law of the generator speed, pitch held (model: simple)"),
    "generator": Field("section", schema=GENERATOR, default={}, description="generator and gearbox"),
    "pitch_actuator": Field("section", schema=PITCH_ACTUATOR, default={}, description="blade-pitch actuator"),
    "modes": Field("section", schema=MODES, default={}, description="operating-mode schedule"),
    "speed_channels": Field("bool", default=False,
                            description="also write RotSpeed/GenSpeed (rpm) from the servo's measurement; "
                                        "only for structures that do not write them (the elastic one does)"),
}


@dataclass(frozen=True)
class DisconConfig:
    library: Path
    infile: Path
    dt: float
    overrides: dict
    proc_name: str
    extended_interface: bool
    individual_pitch: bool
    migrate: str = "auto"


@dataclass(frozen=True)
class ServoConfig:
    """The validated servo section as the numerics' parameter objects (SI)."""

    model: str
    n_blades: int
    controller_dt: float
    initial_pitch: float                       # rad
    baseline: object                           # BaselineControllerParams
    discon: DisconConfig | None
    generator: object                          # GeneratorParams
    actuator: object                           # PitchActuatorParams
    schedule: object                           # OperatingSchedule
    speed_channels: bool
    simple: object = None                      # SimpleTorqueParams (model: simple)


def _simple_params(s: dict, file: str):
    """servo.simple (deck units: rpm, N-m/rpm^2, %) -> SimpleTorqueParams (SI)."""
    from openfloat.modules.servo.simple_torque import SimpleTorqueParams

    law = s["law"]
    need = ("rated_speed", "rated_torque", "slip_percent") if law == "variable_speed" else \
        ("sync_speed", "rated_torque", "slip_percent", "pullout_ratio")
    for k in need:
        if s.get(k) is None:
            raise DeckError(f"servo model 'simple' with law '{law}' needs {k}", file=file,
                            key=f"servo.simple.{k}", expected="a number >= 0")
    rpm = RPM
    try:
        return SimpleTorqueParams(
            law=law, rated_speed=(s["rated_speed"] or 0.0) * rpm, rated_torque=s["rated_torque"],
            rgn2_k=s["rgn2_k"] / rpm ** 2, slip=s["slip_percent"] / 100.0,
            sync_speed=(s["sync_speed"] or 0.0) * rpm,
            pullout_ratio=s["pullout_ratio"] if s["pullout_ratio"] is not None else 1.0)
    except DeckError as exc:
        raise DeckError(exc.message, file=file, key=f"servo.simple.{exc.key}", value=exc.value,
                        expected=exc.expected) from None


def _rad(v):
    return None if v is None else math.radians(v)


def build_servo_config(cfg: dict, *, dt: float, file: str = "") -> ServoConfig:
    """Validated deck section (defaults filled) -> :class:`ServoConfig`. ``dt``: simulation step."""
    from openfloat.modules.servo.baseline_controller import BaselineControllerParams
    from openfloat.modules.servo.generator import GeneratorParams
    from openfloat.modules.servo.operating_modes import OperatingSchedule
    from openfloat.modules.servo.pitch_actuator import PitchActuatorParams

    def wrap(section, fn):
        try:
            return fn()
        except DeckError as exc:
            key = f"servo.{section}.{exc.key}" if getattr(exc, "key", None) else f"servo.{section}"
            raise DeckError(str(getattr(exc, "message", exc)), file=file, key=key,
                            value=getattr(exc, "value", None), expected=getattr(exc, "expected", None)) from None

    model = cfg.get("model", "baseline")
    nb = int(cfg["n_blades"])
    ctrl_dt = float(cfg["controller_dt"]) if cfg.get("controller_dt") is not None else float(dt)
    b = {k: v for k, v in cfg["baseline"].items() if k != "preset" and v is not None}
    baseline = wrap("baseline", lambda: BaselineControllerParams.nrel5mw(**b))
    g = cfg["generator"]
    generator = wrap("generator", lambda: GeneratorParams(
        gearbox_ratio=g["gearbox_ratio"], efficiency=g["efficiency"], gearbox_efficiency=g["gearbox_efficiency"],
        brake_torque=g["brake_torque"], lock_speed=0.0))
    a = cfg["pitch_actuator"]
    actuator = wrap("pitch_actuator", lambda: PitchActuatorParams(
        order=int(a["order"]), time_constant=a["time_constant"], natural_frequency=a["natural_frequency"],
        damping_ratio=a["damping_ratio"], max_rate=math.radians(a["max_rate"]),
        min_angle=math.radians(a["min_angle"]), max_angle=math.radians(a["max_angle"])))
    m = dict(cfg["modes"])
    if m["pitch_fault_time"] is not None and m["pitch_fault_blade"] > nb:
        raise DeckError("the faulted blade does not exist", file=file, key="servo.modes.pitch_fault_blade",
                        value=m["pitch_fault_blade"], expected=f"1..{nb}")
    sched_kw = dict(m)
    for k in ("feather_pitch", "startup_pitch_rate", "normal_pitch_rate", "emergency_pitch_rate"):
        sched_kw[k] = math.radians(m[k])
    for k in ("connect_speed", "lock_speed"):
        sched_kw[k] = m[k] * RPM
    schedule = wrap("modes", lambda: OperatingSchedule(**sched_kw))
    if cfg.get("initial_pitch") is not None:
        pitch0 = math.radians(cfg["initial_pitch"])
    else:
        pitch0 = schedule.feather_pitch if schedule.initial_mode == "parked" else 0.0
    discon = None
    if model == "discon":
        d = cfg["discon"]
        if d["library"] is not None:
            lib = Path(d["library"])
        else:
            from openfloat.io.discon_in import find_rosco_library
            lib = find_rosco_library()
        if d["infile"] is not None:
            infile = Path(d["infile"])
        else:
            from openfloat.io.discon_in import find_rosco_test_case
            infile = find_rosco_test_case("NREL-5MW", "DISCON.IN")
        if not isinstance(d["overrides"], dict):
            raise DeckError("DISCON.IN overrides must be a mapping of key: value", file=file,
                            key="servo.discon.overrides", value=d["overrides"])
        discon = DisconConfig(lib, infile, float(d["dt"]) if d["dt"] is not None else float(dt),
                              dict(d["overrides"]), d["proc_name"], bool(d["extended_interface"]),
                              bool(d["individual_pitch"]), d["migrate"])
    simple = _simple_params(cfg["simple"], file) if model == "simple" else None
    return ServoConfig(model, nb, ctrl_dt, pitch0, baseline, discon, generator, actuator, schedule,
                       bool(cfg["speed_channels"]), simple)
