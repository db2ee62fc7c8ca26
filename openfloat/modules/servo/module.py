"""Servo module: the controller of the coupled turbine (deck ``servo: {model: baseline | discon | simple}``).

Chain, sampled at the controller's own interval (``controller_dt`` for the built-in controller,
``discon.dt`` for a DISCON library) inside :meth:`ServoModule.update_states`:

    hub / nacelle motion (predicted by the glue over the step)
      -> rotor speed (omega_hub - omega_nacelle) . x_shaft, generator speed = N x rotor speed
      -> controller (built-in NREL 5-MW baseline, a Bladed-style DISCON library such as ROSCO, or
         ServoDyn's simple torque law of the generator speed with the pitch held: simple_torque.py)
      -> operating modes (parked, start-up, shutdown, grid loss, pitch fault)
      -> generator (contactor, efficiency, HSS brake)   and   pitch actuator (per blade, exact)

Sampling is causal (zero-order hold): a sample at tau_k = k dt_c uses the motion at tau_k and its
demands act over [tau_k, tau_k + dt_c). Samples on a step boundary are taken when the step is
committed (exact motion, and the recorded GenTq at t is the torque acting from t on); samples
inside a step (dt_c < dt) use the glue's Taylor prediction of the motion. The actuator integrates the held command exactly between
samples. Per glue step [t, t + dt] the outputs are

    generator_torque (1,)  N-m  time-average over the step of the applied (contactor) torque, HSS
    hss_brake_torque (1,)  N-m  deployed fraction x full brake torque (the structure applies the
                                sign against the generator speed)
    rotor_locked     (1,)  -    1 while the rotor is to be held (parked locked, or braked to rest)
    blade_pitch      (N_b,) rad actuator angles at t + dt (actual pitch, what aero and the
                                structure see)

Inputs: motion ``hub`` (rotor apex, hub orientation x along the shaft), ``nacelle`` (tower top,
nacelle orientation), ``platform`` (for the DISCON extended interface); optional array
``wind_hub`` (3,) m/s (inertial wind velocity at the hub; default zeros when no module produces it;
only a DISCON controller uses it, as record 27).

States (``x.xd``, :class:`ServoStates`): the built-in controller's state vector, the mode machine's
state vector, the actuator states and the held outputs, so a run can be checkpointed. A DISCON
library keeps its own state inside the loaded copy (not checkpointable).
"""

from __future__ import annotations

import warnings

import copy
import math
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from openfloat.core.contract import Context, Module, ModuleInit, PortSpec, States
from openfloat.core.errors import DeckError
from openfloat.modules.servo import coupled_step as cs
from openfloat.modules.servo.baseline_controller import XD_GENSPDF, XD_PITCOM
from openfloat.modules.servo.channels import servo_channels
from openfloat.modules.servo.config import SCHEMA, ServoConfig, build_servo_config
from openfloat.modules.servo.generator import (
    G_OUT_BRAKE_TORQUE,
    G_OUT_ELEC_POWER,
    G_OUT_TORQUE,
    N_GEN_OUT,
    electrical_power,
)
from openfloat.modules.servo.operating_modes import (
    MODE_NAMES,
    O_BRAKE,
    O_CONTACTOR,
    O_LOCKED,
    O_MODE,
    O_PITCH,
    O_TORQUE,
    S_BLADES,
)
from openfloat.modules.servo.pitch_actuator import pitch_actuator_step
from openfloat.modules.servo.simple_torque import simple_torque

__all__ = ["ServoModule", "ServoParams", "ServoStates"]

RPM = 30.0 / math.pi   # rpm per rad/s

# held-value layout of ServoStates.hold
(H_TQ, H_TQ_DEM, H_CONTACTOR, H_BRAKE, H_LOCKED, H_MODE, H_ELEC_POWER, H_GEN_SPEED, H_K_NEXT,
 H_STUCK, H_HUB_WIND) = range(11)
N_HOLD = 11


@dataclass(frozen=True)
class ServoParams:
    config: ServoConfig
    n_blades: int
    sample_dt: float          # s, controller interval
    pc: np.ndarray            # baseline controller parameter vector
    pm: np.ndarray            # operating-mode schedule vector
    pa: np.ndarray            # actuator parameter vector
    pg: np.ndarray            # generator parameter vector
    brake_full: float         # N-m
    efficiency: float
    gearbox_ratio: float
    platform_ref: np.ndarray  # undisplaced platform reference point (for the DISCON records 1001-1003)
    baseline: bool
    simple: np.ndarray | None = None   # simple_torque parameter vector (model: simple)


@dataclass
class ServoStates:
    ctrl: np.ndarray          # baseline controller state (baseline_controller.XD_*)
    modes: np.ndarray         # mode-machine state (operating_modes.S_*)
    act: np.ndarray           # (n_b, 2) actuator angle rad, rate rad/s
    frozen: np.ndarray        # (n_b,) bool, seized actuators
    cmd: np.ndarray           # (n_b,) held pitch demand rad
    hold: np.ndarray          # held scalars (H_*)

    def copy(self) -> "ServoStates":
        return copy.deepcopy(self)


@dataclass
class ServoWork:
    outputs: dict
    meas: np.ndarray
    ctrl_out: np.ndarray
    modes_out: np.ndarray
    gen_out: np.ndarray
    meas_pitch: np.ndarray
    ext_pitch: np.ndarray
    discon: object = None
    tmpdir: Path | None = None
    events: list = field(default_factory=list)
    samples: int = 0
    sampled_at_commit: bool = False


def _generator_side(u, p, rotor_speed: float) -> float:
    """Generator speed / gearbox ratio [rad/s]: the structure's HSS speed where it provides one (ElastoDyn's
    HSS_Spd, which the DLL, the torque law and the electrical power use), else the rotor speed."""
    g = u.get("generator_speed") if u else None
    return float(g[0]) / p.gearbox_ratio if g is not None and g[0] == g[0] else rotor_speed


class ServoModule(Module):
    name = "servo"
    config_schema = SCHEMA
    input_ports = (
        PortSpec("hub", "motion", 1, description="rotor apex, hub orientation (x along the shaft)"),
        PortSpec("nacelle", "motion", 1, description="tower top, nacelle orientation"),
        PortSpec("platform", "motion", 1, description="platform reference node (DISCON records 1001-1018)"),
        PortSpec("wind_hub", "array", shape=(3,), unit="m/s", description="wind velocity at the hub (optional)"),
        PortSpec("generator_speed", "array", shape=(1,), unit="rad/s",
                 description="generator (HSS) speed (optional; ServoDyn's HSS_Spd: with drivetrain torsion it differs "
                             "from the gearbox ratio x rotor speed; without it that product is used)"),
    )
    output_ports = (
        PortSpec("generator_torque", "array", shape=(1,), unit="N m", description="generator torque, HSS"),
        PortSpec("hss_brake_torque", "array", shape=(1,), unit="N m", description="HSS brake torque"),
        PortSpec("rotor_locked", "array", shape=(1,), unit="-", description="1 = hold the rotor"),
        PortSpec("blade_pitch", "array", shape=(3,), unit="rad", description="actual blade pitch"),
    )

    # ------------------------------------------------------------------------------ init
    def init(self, config: dict, context: Context) -> ModuleInit:
        cfg = build_servo_config(config, dt=context.dt, file=context.deck_file)
        nb = cfg.n_blades
        baseline = cfg.model == "baseline"
        use_discon = cfg.model == "discon"
        sample_dt = cfg.discon.dt if use_discon else cfg.controller_dt
        if sample_dt > context.dt * (1 + 1e-9) and abs(sample_dt / context.dt - round(sample_dt / context.dt)) > 1e-6:
            raise DeckError("the controller interval must be a multiple of the simulation dt when it is larger",
                            file=context.deck_file, key="servo.discon.dt" if use_discon else "servo.controller_dt",
                            value=sample_dt, expected=f"k x {context.dt} s")
        ref = np.asarray(context.shared.get("platform_reference_point", np.zeros(3)), float)
        p = ServoParams(cfg, nb, float(sample_dt), cfg.baseline.to_array(), cfg.schedule.to_array(),
                        cfg.actuator.to_array(), cfg.generator.to_array(), cfg.generator.brake_torque,
                        cfg.generator.efficiency, cfg.generator.gearbox_ratio, ref, baseline,
                        cfg.simple.to_array() if cfg.simple is not None else None)
        act = np.zeros((nb, 2))
        act[:, 0] = cfg.initial_pitch
        hold = np.zeros(N_HOLD)
        hold[H_CONTACTOR] = 1.0 if cfg.schedule.initial_mode == "normal" else 0.0
        if cfg.schedule.initial_mode == "parked":
            hold[H_MODE] = 3.0
            if cfg.schedule.parked_rotor == "locked":
                hold[H_BRAKE] = 1.0
                hold[H_LOCKED] = 1.0
        xd = ServoStates(np.zeros(XD_PITCOM + nb), np.zeros(S_BLADES + 3 * nb), act,
                         np.zeros(nb, dtype=np.bool_), np.full(nb, cfg.initial_pitch), hold)
        outputs = {"generator_torque": np.zeros(1), "hss_brake_torque": np.zeros(1),
                   "rotor_locked": np.zeros(1), "blade_pitch": act[:, 0].copy()}
        outputs["hss_brake_torque"][0] = hold[H_BRAKE] * p.brake_full
        outputs["rotor_locked"][0] = hold[H_LOCKED]
        w = ServoWork(outputs, cs.zeros_meas(), np.zeros(1 + nb), np.zeros(O_PITCH + 2 * nb), np.zeros(N_GEN_OUT),
                      np.zeros(nb), np.zeros(nb))
        if use_discon:
            w.discon, w.tmpdir = self._open_discon(cfg, nb, context)
        inputs = {"hub": None, "nacelle": None, "platform": None, "wind_hub": np.zeros(3),
                  "generator_speed": np.full(1, np.nan)}      # NaN: not provided (rigid structures)
        return ModuleInit(p, States(xd=xd), inputs, outputs, w)

    @staticmethod
    def _open_discon(cfg: ServoConfig, nb: int, context: Context):
        from openfloat.modules.servo.discon import DisconController

        d = cfg.discon
        tmp = Path(tempfile.mkdtemp(prefix="openfloat_servo_"))
        infile = d.infile
        try:
            from openfloat.io.rosco_migration import migrate_discon_in, needs_migration

            if d.migrate == "auto" and needs_migration(d.infile):
                infile, updates = migrate_discon_in(d.infile, tmp / d.infile.name, d.overrides)
                if updates:
                    warnings.warn(f"servo: {d.infile} was written for an older ROSCO than the installed one; "
                                  f"run with ROSCO's version-update rules applied (openfloat.io.rosco_migration): "
                                  + ", ".join(f"{k} = {v}" for k, v in updates.items())
                                  + " (servo.discon.migrate: off to run the file as it is)", stacklevel=2)
            elif d.overrides:
                from openfloat.io.discon_in import patch_discon_in

                infile = patch_discon_in(d.infile, tmp / d.infile.name, d.overrides)
            a = cfg.actuator
            ctrl = DisconController(d.library, infile, dt=d.dt, n_blades=nb, outname=str(tmp / "openfloat.SrvD"),
                                    workdir=tmp, proc_name=d.proc_name,
                                    pitch_limits=(a.min_angle, a.max_angle),
                                    pitch_rate_limits=(-a.max_rate, a.max_rate),
                                    individual_pitch=d.individual_pitch, extended_interface=d.extended_interface)
        except DeckError as exc:
            shutil.rmtree(tmp, ignore_errors=True)
            raise DeckError(exc.message, file=exc.file or context.deck_file,
                            key="servo.discon." + (exc.key.split(".")[-1] if exc.key else ""),
                            value=exc.value, expected=exc.expected) from None
        return ctrl, tmp

    # ------------------------------------------------------------------------------ verbs
    def calc_output(self, t, u, p, x, w):
        return w.outputs

    def update_states(self, t, dt, u_of_t, p, x, w):
        """Samples strictly inside (t, t + dt) with the glue's predicted motion; the sample at a
        step boundary is taken in :meth:`on_step_committed` with the committed motion."""
        s = x.xd
        hold = s.hold
        t_end = t + dt
        tol = 1e-9 * max(dt, p.sample_dt)
        t_cur = t
        acc = 0.0
        k = int(hold[H_K_NEXT])
        while k * p.sample_dt < t_end - tol:
            tau = max(k * p.sample_dt, t)
            if tau > t_cur + tol:
                h = tau - t_cur
                acc += hold[H_TQ] * h
                pitch_actuator_step(h, s.cmd, p.pa, s.act, s.frozen)
                t_cur = tau
            self._sample(tau, u_of_t(tau), p, s, w)
            k += 1
        if t_end > t_cur + tol:
            h = t_end - t_cur
            acc += hold[H_TQ] * h
            pitch_actuator_step(h, s.cmd, p.pa, s.act, s.frozen)
        hold[H_K_NEXT] = k
        out = w.outputs
        out["generator_torque"][0] = acc / dt
        out["hss_brake_torque"][0] = hold[H_BRAKE] * p.brake_full
        out["rotor_locked"][0] = hold[H_LOCKED]
        out["blade_pitch"][:] = s.act[:, 0]
        return x

    def _sample(self, tau, u, p, s, w):
        hub, nac = u["hub"], u["nacelle"]
        m = w.meas
        cs.measure_drivetrain(hub.orientation[0], hub.angular_velocity[0], nac.orientation[0],
                              nac.angular_velocity[0], nac.acceleration[0], nac.angular_acceleration[0], m)
        rotor_speed = m[cs.M_ROTSPD]
        gen_rotor = _generator_side(u, p, rotor_speed)     # generator speed / gearbox ratio
        hold = s.hold
        wind = u.get("wind_hub")
        hub_wind = math.hypot(wind[0], wind[1]) if wind is not None else 0.0
        if p.baseline:
            cs.baseline_sample(tau, gen_rotor, s.act, p.pc, s.ctrl, w.ctrl_out, p.pm, s.modes, w.modes_out,
                               p.pg, w.gen_out, w.meas_pitch, s.cmd, s.frozen)
            hold[H_TQ_DEM] = w.ctrl_out[0]
        else:
            if p.simple is not None:    # ServoDyn simple torque law, pitch held at the initial pitch
                trq_dem, brake_req = simple_torque(p.gearbox_ratio * gen_rotor, p.simple), False
                w.ext_pitch[:] = p.config.initial_pitch
            else:
                trq_dem, brake_req = self._discon_sample(tau, rotor_speed, gen_rotor, hub_wind, u, p, s, w)
            hold[H_TQ_DEM] = trq_dem
            w.meas_pitch[:] = s.act[:, 0]
            cs.modes_after_external(tau, p.gearbox_ratio * gen_rotor, w.meas_pitch, trq_dem, w.ext_pitch,
                                    p.pm, s.modes, w.modes_out, s.cmd, s.frozen)
            if brake_req:
                w.modes_out[O_BRAKE] = 1.0
            from openfloat.modules.servo.generator import generator_outputs

            generator_outputs(gen_rotor, w.modes_out[O_TORQUE], w.modes_out[O_CONTACTOR], w.modes_out[O_BRAKE],
                              p.pg, w.gen_out)
        mo = w.modes_out
        new_mode = mo[O_MODE]
        if w.samples == 0 or new_mode != hold[H_MODE]:
            w.events.append((float(tau), MODE_NAMES[int(new_mode)]))
        w.samples += 1
        hold[H_TQ] = w.gen_out[G_OUT_TORQUE]
        hold[H_CONTACTOR] = mo[O_CONTACTOR]
        hold[H_BRAKE] = mo[O_BRAKE]
        hold[H_LOCKED] = mo[O_LOCKED]
        hold[H_MODE] = new_mode
        hold[H_ELEC_POWER] = w.gen_out[G_OUT_ELEC_POWER]
        hold[H_GEN_SPEED] = p.gearbox_ratio * gen_rotor
        hold[H_STUCK] = float(np.count_nonzero(s.frozen))
        hold[H_HUB_WIND] = hub_wind

    def _discon_sample(self, tau, rotor_speed, gen_rotor, hub_wind, u, p, s, w):
        from openfloat.core.frames import angles_from_matrix
        from openfloat.modules.servo.discon import DisconInputs

        m = w.meas
        hold = s.hold
        wg = p.gearbox_ratio * gen_rotor
        plat = u.get("platform")
        ptfm = np.zeros(18)
        if plat is not None:
            ptfm[0:3] = plat.position[0] - p.platform_ref
            ptfm[3:6] = angles_from_matrix(plat.orientation[0])
            ptfm[6:9] = plat.velocity[0]
            ptfm[9:12] = plat.angular_velocity[0]
            ptfm[12:15] = plat.acceleration[0]
            ptfm[15:18] = plat.angular_acceleration[0]
        din = DisconInputs(gen_speed=wg, rotor_speed=rotor_speed, bl_pitch=s.act[:, 0].copy(), hub_wind=hub_wind,
                           gen_torque=hold[H_TQ], elec_power=hold[H_ELEC_POWER],
                           shaft_power=hold[H_TQ] * wg, nacelle_yaw=m[cs.M_NAC_YAW], azimuth=m[cs.M_AZIMUTH],
                           tower_top_acc_fa=m[cs.M_ACC_FA], tower_top_acc_ss=m[cs.M_ACC_SS],
                           nacelle_acc=m[cs.M_NAC_ALPHA:cs.M_NAC_ALPHA + 3].copy(), platform=ptfm)
        y = w.discon.update(tau, din)
        w.ext_pitch[:] = y.pitch
        trq = y.gen_torque if y.contactor != 0 else 0.0
        return trq, y.brake != 0

    def on_step_committed(self, t, u, y, p, x, w):
        """Controller sample at a committed step time that is a sample time (tau_k = k dt_c), with
        the committed (not predicted) motion; its demands hold over [t, t + dt_c)."""
        s = x.xd
        hold = s.hold
        tol = 1e-9 * p.sample_dt
        w.sampled_at_commit = False
        if int(hold[H_K_NEXT]) * p.sample_dt <= t + tol:
            w.sampled_at_commit = True
            self._sample(t, u, p, s, w)
            hold[H_K_NEXT] = math.floor(t / p.sample_dt + 1e-9) + 1
            out = w.outputs
            out["generator_torque"][0] = hold[H_TQ]
            out["hss_brake_torque"][0] = hold[H_BRAKE] * p.brake_full
            out["rotor_locked"][0] = hold[H_LOCKED]
        return x

    def outputs_changed_at_commit(self, p, x, w):
        return getattr(w, "sampled_at_commit", False)

    # ------------------------------------------------------------------------------ outputs
    def channels(self, p):
        return servo_channels(p.n_blades, baseline=p.baseline, speed_channels=p.config.speed_channels)

    def record(self, t, u, y, p, x, w, out):
        s = x.xd
        hold = s.hold
        hub, nac = u["hub"], u["nacelle"]
        m = w.meas
        cs.measure_drivetrain(hub.orientation[0], hub.angular_velocity[0], nac.orientation[0],
                              nac.angular_velocity[0], nac.acceleration[0], nac.angular_acceleration[0], m)
        rotor_speed = m[cs.M_ROTSPD]
        wg = p.gearbox_ratio * _generator_side(u, p, rotor_speed)
        trq = hold[H_TQ]
        nb = p.n_blades
        i = 0
        out[i] = trq / 1e3
        out[i + 1] = electrical_power(trq, wg, p.efficiency) / 1e3
        out[i + 2] = hold[H_BRAKE] * p.brake_full / 1e3
        i = 3
        out[i:i + nb] = np.degrees(s.act[:, 0])
        i += nb
        out[i:i + nb] = np.degrees(s.cmd)
        i += nb
        out[i] = wg * RPM
        out[i + 1] = hold[H_MODE]
        out[i + 2] = hold[H_CONTACTOR]
        out[i + 3] = hold[H_BRAKE]
        out[i + 4] = hold[H_LOCKED]
        out[i + 5] = hold[H_STUCK]
        out[i + 6] = hold[H_HUB_WIND]
        i += 7
        if p.baseline:
            out[i] = s.ctrl[XD_GENSPDF] * RPM
            out[i + 1] = hold[H_TQ_DEM] / 1e3
            i += 2
        else:
            out[i] = hold[H_TQ_DEM] / 1e3
            i += 1
        if p.config.speed_channels:
            out[i] = rotor_speed * RPM
            out[i + 1] = wg * RPM

    def summary(self, p, x, w):
        info = {"model": p.config.model, "controller_dt_s": p.sample_dt, "samples": w.samples,
                "mode_changes": [{"time_s": t, "mode": m} for t, m in w.events]}
        if w.discon is not None:
            info["library"] = str(p.config.discon.library)
            info["infile"] = str(p.config.discon.infile)
            info["messages"] = list(w.discon.messages)[-20:]
        return {"servo": info}

    def end(self, p, x, w):
        if w.discon is not None:
            try:
                w.discon.close()
            finally:
                w.discon = None
                if w.tmpdir is not None:
                    shutil.rmtree(w.tmpdir, ignore_errors=True)
