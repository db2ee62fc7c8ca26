"""Steady rotor operating points (the solver of ``openfloat steady``, used by the wind linearisation).

Steady operating points of the deck's rotor (section ``aero``): rigid rotor, uniform wind along
the shaft-level x axis, loads averaged over azimuth (tilt and precone make them vary), geometry
from the ElastoDyn file the aero section names (or its rosco preset).

* ``--rpm`` (and ``--pitch``, default 0): prescribed rotor speed and pitch.
* otherwise the deck's controller (``servo: {model: baseline}``) defines the operating point,
  solved algebraically (no time simulation):
    region 1.5/2/2.5 (pitch at its minimum): rotor speed Omega where the aerodynamic torque equals
    the generator torque referred to the low-speed shaft, Q(U, Omega, pitch_min) eta_gb =
    N T_gen(N Omega) with the controller's torque law T_gen (vs_torque_law);
    between the region-2.5 end and the pitch set point: constant power T_gen = P_rated / omega_gen
    at minimum pitch;
    region 3: rotor speed at the pitch controller's set point N Omega = pc_ref_speed and the pitch
    for which Q eta_gb Omega = P_rated (the constant-power torque law at that speed).
  GenPwr = eta_gen x N T_gen x Omega (electrical, as ServoDyn GenPwr).
Outputs per wind speed (JSON columns with --json): wind [m/s], RotSpeed [rpm], BldPitch1 [deg],
GenPwr [kW], RotThrust [kN] and RotTorq [kN-m] (aerodynamic, along / about the shaft as AeroDyn
RtFldFxh / RtFldMxh), RotPwr [kW], RtAeroCp, RtAeroCt, RtTSR, GenTq [kN-m], Region.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from openfloat.core.errors import DeckError

RPM = 2.0 * math.pi / 60.0
COLUMNS = ("wind", "RotSpeed", "BldPitch1", "GenPwr", "RotThrust", "RotTorq", "RotPwr", "RtAeroCp",
           "RtAeroCt", "RtTSR", "GenTq", "Region")
UNITS = {"wind": "m/s", "RotSpeed": "rpm", "BldPitch1": "deg", "GenPwr": "kW", "RotThrust": "kN",
         "RotTorq": "kN-m", "RotPwr": "kW", "RtAeroCp": "-", "RtAeroCt": "-", "RtTSR": "-", "GenTq": "kN-m",
         "Region": "-"}


@dataclass(frozen=True)
class Controller:
    """The parts of a variable-speed, pitch-regulated controller the steady solution needs (SI)."""

    torque_params: np.ndarray     # baseline_controller parameter vector (vs_torque_law)
    gearbox_ratio: float
    gen_efficiency: float
    gearbox_efficiency: float
    rated_speed: float            # rad/s generator, end of region 2.5 (vs_rated_speed)
    ref_speed: float              # rad/s generator, pitch set point (pc_ref_speed)
    rated_power: float            # W mechanical (vs_rated_power)
    cut_in_speed: float           # rad/s generator
    min_pitch: float              # rad
    max_pitch: float              # rad


def controller_from_deck(deck) -> Controller | None:
    """Controller of the deck's servo section (None without one)."""
    if "servo" not in deck.data:
        return None
    cfg = deck.data["servo"]
    if cfg.get("model", "baseline") != "baseline":
        raise DeckError("steady operating points are solved for the built-in baseline controller; with a DISCON "
                        "controller give --rpm and --pitch", file=str(deck.file), key="servo.model",
                        value=cfg.get("model"), expected="baseline")
    from openfloat.modules.servo.config import build_servo_config

    sc = build_servo_config(cfg, dt=deck.data["simulation"]["dt"], file=str(deck.file))
    b, g = sc.baseline, sc.generator
    return Controller(torque_params=b.to_array(), gearbox_ratio=g.gearbox_ratio, gen_efficiency=g.efficiency,
                      gearbox_efficiency=g.gearbox_efficiency, rated_speed=b.vs_rated_speed,
                      ref_speed=b.pc_ref_speed, rated_power=b.vs_rated_power, cut_in_speed=b.vs_cut_in_speed,
                      min_pitch=b.pc_min_pitch, max_pitch=min(b.pc_max_pitch, math.radians(60.0)))


def _brent(f, a, b, fa=None, fb=None, tol=1e-7):
    from scipy.optimize import brentq

    return brentq(f, a, b, xtol=tol, rtol=1e-10, maxiter=200)


class SteadySolver:
    """Rigid-rotor steady loads and controller operating points of one rotor."""

    def __init__(self, model, controller: Controller | None = None, *, n_azimuth: int | None = None):
        from openfloat.modules.aero.steady import BemWorkspace

        self.model = model
        self.ctrl = controller
        self.ws = BemWorkspace.for_model(model)
        self.n_azimuth = n_azimuth

    def loads(self, wind: float, rpm: float, pitch_deg: float):
        from openfloat.modules.aero.steady import steady_loads

        return steady_loads(self.model, wind, rpm, pitch_deg, workspace=self.ws, n_azimuth=self.n_azimuth)

    def _gen_torque(self, omega_rotor: float, pitch: float) -> float:
        from openfloat.modules.servo.baseline_controller import vs_torque_law

        c = self.ctrl
        return float(vs_torque_law(omega_rotor * c.gearbox_ratio, pitch, c.torque_params))

    def operating_point(self, wind: float) -> dict:
        """Controller steady state at one wind speed (see module docstring)."""
        c = self.ctrl
        if c is None:
            raise DeckError("no controller in the deck: give --rpm (and --pitch) or add a servo section",
                            key="servo", expected="servo: {model: baseline}")
        N, eta_gb = c.gearbox_ratio, c.gearbox_efficiency
        pmin = math.degrees(c.min_pitch)

        def residual(omega, pitch_deg=pmin):
            q = self.loads(wind, omega / RPM, pitch_deg).torque
            return q * eta_gb - N * self._gen_torque(omega, math.radians(pitch_deg))

        w_cut = c.cut_in_speed / N
        w_r = c.rated_speed / N * (1.0 - 1e-9)
        w_ref = c.ref_speed / N
        region = "2"
        f_cut = residual(w_cut * 1.0001)
        if f_cut <= 0.0:
            raise DeckError(f"wind {wind:g} m/s is below cut-in: the rotor cannot reach the generator cut-in speed",
                            key="--wind", value=wind)
        f_r = residual(w_r)
        pitch = pmin
        if f_r <= 0.0:
            omega = _brent(residual, w_cut * 1.0001, w_r)
            region = "1.5-2.5"
        else:
            def res_cp(omega):
                q = self.loads(wind, omega / RPM, pmin).torque
                return q * eta_gb - c.rated_power / omega
            if res_cp(w_ref) <= 0.0:
                omega = _brent(res_cp, c.rated_speed / N, w_ref)
                region = "2.5-3"
            else:
                omega = w_ref

                def res_pitch(p_deg):
                    return self.loads(wind, omega / RPM, p_deg).torque * eta_gb - c.rated_power / omega
                hi = math.degrees(c.max_pitch)
                if res_pitch(hi) > 0.0:
                    raise DeckError(f"no pitch below {hi:g} deg holds rated power at {wind:g} m/s", key="--wind",
                                    value=wind)
                pitch = _brent(res_pitch, pmin, hi, tol=1e-6)
                region = "3"
        res = self.loads(wind, omega / RPM, pitch)
        gen_tq = res.torque * eta_gb / N
        return self._row(wind, omega, pitch, res, gen_tq, c.gen_efficiency * gen_tq * N * omega, region)

    def prescribed(self, wind: float, rpm: float, pitch_deg: float) -> dict:
        res = self.loads(wind, rpm, pitch_deg)
        omega = rpm * RPM
        c = self.ctrl
        if c is not None:
            gen_tq = res.torque * c.gearbox_efficiency / c.gearbox_ratio
            gen_pwr = c.gen_efficiency * res.power * c.gearbox_efficiency
        else:
            gen_tq, gen_pwr = float("nan"), float("nan")
        return self._row(wind, omega, pitch_deg, res, gen_tq, gen_pwr, "prescribed")

    @staticmethod
    def _row(wind, omega, pitch_deg, res, gen_tq, gen_pwr, region) -> dict:
        return {"wind": float(wind), "RotSpeed": omega / RPM, "BldPitch1": float(pitch_deg), "GenPwr": gen_pwr / 1e3,
                "RotThrust": res.thrust / 1e3, "RotTorq": res.torque / 1e3, "RotPwr": res.power / 1e3,
                "RtAeroCp": res.cp, "RtAeroCt": res.ct, "RtTSR": res.tsr, "GenTq": gen_tq / 1e3, "Region": region}


def steady_table(deck_path, winds, *, rpm: float | None = None, pitch: float | None = None,
                 n_azimuth: int | None = None) -> list[dict]:
    """Rows of steady operating points (see module docstring) for a deck and wind speeds [m/s]."""
    from openfloat.io.deck import load_deck
    from openfloat.modules.aero.module import setup_rotor

    deck = load_deck(deck_path)
    if "aero" not in deck.data:
        raise DeckError("the deck has no aero section", file=str(deck.file), key="aero",
                        expected="aero: {model: bem, rosco: NREL-5MW | aerodyn: ...}")
    setup = setup_rotor(deck.data["aero"], file=str(deck.file), lines=deck.lines)
    servo_model = (deck.data.get("servo") or {}).get("model", "baseline")
    # a prescribed rotor speed needs no controller (a DISCON deck is solved with the generator data left out)
    ctrl = None if rpm is not None and servo_model != "baseline" else controller_from_deck(deck)
    solver = SteadySolver(setup.model, ctrl, n_azimuth=n_azimuth)
    rows = []
    for u in winds:
        if not u > 0:
            raise DeckError("wind speeds must be positive", key="--wind", value=u)
        if rpm is not None:
            rows.append(solver.prescribed(u, rpm, 0.0 if pitch is None else pitch))
        elif pitch is not None:
            raise DeckError("--pitch needs --rpm", key="--pitch", value=pitch)
        else:
            rows.append(solver.operating_point(u))
    return rows
