"""Aerodynamics module (AeroDyn-class BEM with dynamic stall, tower influence and tower drag).

Deck ``aero: {model: bem, rosco: NREL-5MW | aerodyn: file, ...}`` (schema in config.py).

Ports
    inputs (motion): ``blades`` (the structure's blade nodes, blade-major, root to tip),
        ``hub`` (rotor apex; orientation column 0 = shaft axis, angular velocity -> rotor speed),
        ``tower`` (tower nodes, for tower drag and the tower dam)
    inputs (array): ``wind_blades`` (n_blade_nodes, 3), ``wind_tower`` (n_tower, 3) [m/s] from
        the inflow module; ``blade_pitch`` (n_blades,) [rad] from the servo module (default: the
        deck's ``pitch``, used when no module provides it)
    outputs (load): ``blade_loads`` (node-wise on the structure's blade nodes), ``tower_loads``
        (node-wise on the tower nodes)

Structural and aerodynamic nodes differ (ElastoDyn stations vs AeroDyn's BlSpn). Each aerodynamic
node i of blade b sits at radius r_i on the blade; its motion is the linear interpolation (or
linear extrapolation below the first / beyond the last station) between the two bracketing
structural nodes j0, j1 of that blade with weights (w0, w1), w0 + w1 = 1, radii measured in the
initial configuration as |p_j - p_hub|. Its loads go back with the *same* weights (the transpose
of the motion map), so total force, moment about any point (positions are interpolated with the
same weights) and power are conserved; BlCrvAC/BlSwpAC offsets are added to the aerodynamic node
position and their moment arm to the transferred moment. The wind at the aerodynamic nodes is
interpolated in the same way from the wind at the structural nodes. Node frames: e_r = the
interpolated spanwise axis (column 2 of the node orientation), e_n = the shaft axis made normal
to e_r (coned-plane normal, downwind), e_t = e_n x e_r (direction of rotation). The blade pitch
enters through theta = twist + pitch; the pitch angle implied by the structure's node
orientation is checked against the pitch input once (warning when they differ by > 0.5 deg).

Dynamic stall (UA states, discrete): committed angle of attack and relative speed are stored at
every committed step; ``update_states`` advances the states over [t, t + dt] with alpha and U
linearly extrapolated from the last two committed steps (AeroDyn advances UA with the predicted
inputs in the same way). Until the first commit (t = 0) the static polars are used and the
states are then initialised at their steady values.

Rotor outputs (channels): thrust and torque along / about the hub's shaft axis about the apex,
power = torque x rotor speed (rotor speed = hub angular velocity . shaft axis, i.e. including
the platform's rotation component about the shaft), Cp, Ct, TSR with U = rotor-averaged wind
along the shaft and R the tip radius.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from openfloat.core.contract import Context, Module, ModuleInit, PortSpec, States
from openfloat.core.errors import DeckError
from openfloat.core.mesh import LoadMesh
from openfloat.modules.aero import bem as _bem
from openfloat.modules.aero import dbemt as _dbemt
from openfloat.modules.aero.channels import (N_ROTOR, NODE_QUANTITY_SPECS, ROTOR_CHANNELS, node_channel_spec,
                                             parse_node_channel)
from openfloat.modules.aero.config import BEM as BEM_SCHEMA
from openfloat.modules.aero.rotor_outputs import node_outputs, rotor_outputs
from openfloat.modules.aero.node_coupling import blade_node_map, rotor_inflow, rotor_loads
from openfloat.modules.aero.tower_influence import TWR_NONE, TWR_POTENTIAL, TWR_POTENTIAL_BAK
from openfloat.modules.aero.beddoes_leishman import K_STEP, K_TIME
from openfloat.modules.aero.unsteady import (UA_BL, UA_BL_QS, UA_HGM, UA_NONE, UA_NX, UA_OYE, is_stateful,
                                             ua_init_all, ua_mode_from_file, ua_step_all)

# ------------------------------------------------------------------------------ rotor set-up
_ROSCO_FILES = {
    "NREL-5MW": (None, "NRELOffshrBsline5MW_Onshore_AeroDyn15.dat", "NRELOffshrBsline5MW_Onshore_ElastoDyn.dat"),
    "IEA-15-240-RWT": ("IEA-15-240-RWT-UMaineSemi", "IEA-15-240-RWT-UMaineSemi_AeroDyn15.dat",
                       "IEA-15-240-RWT-UMaineSemi_ElastoDyn.dat"),
}


@dataclass(frozen=True)
class RotorSetup:
    """Everything read from files for a rotor: the AeroDyn input, the rigid RotorModel (the
    ``openfloat steady`` geometry), and the resolved switches."""

    aerodyn: object
    model: object            # openfloat.modules.aero.steady.RotorModel
    ua_mode: int
    tower_model: int
    tower_drag: bool
    elastodyn_file: str | None
    geometry: dict
    dbemt_mode: int = 0          # dbemt.DBEMT_* (aero.dynamic_inflow)
    tau1_const: float = 0.0      # s, tau1 of DBEMT_CONSTANT


def _deck_error(config_file, lines, key, message, value=None, expected=None):
    return DeckError(message, file=config_file, key=f"aero.{key}", line=lines.get(f"aero.{key}", lines.get("aero")),
                     value=value, expected=expected)


def rosco_files(preset: str) -> tuple[Path, Path]:
    """(AeroDyn main file, ElastoDyn main file) of a rosco reference turbine."""
    from openfloat.io.rosco_data import iea15mw_dir, nrel5mw_dir

    sub, ad, ed = _ROSCO_FILES[preset]
    d = nrel5mw_dir() if preset == "NREL-5MW" else iea15mw_dir(sub)
    return d / ad, d / ed


def setup_rotor(config: dict, *, file: str | None = None, lines: dict | None = None) -> RotorSetup:
    """Read the AeroDyn files and resolve the switches of a validated ``aero`` config."""
    from openfloat.io.aerodyn import read_aerodyn, read_aerodyn_blade
    from openfloat.modules.aero.steady import rotor_from_aerodyn

    lines = lines or {}
    ad_file, ed_file = config.get("aerodyn"), config.get("elastodyn")
    if config.get("rosco"):
        if ad_file:
            raise _deck_error(file, lines, "rosco", "give either rosco or aerodyn, not both",
                              value=(config["rosco"], ad_file))
        ad_path, ed_path = rosco_files(config["rosco"])
        ad_file = str(ad_path)
        ed_file = ed_file or str(ed_path)
    if not ad_file:
        raise _deck_error(file, lines, "aerodyn", "no rotor given", expected="aerodyn: <AeroDyn 15 main file> "
                          "or rosco: NREL-5MW | IEA-15-240-RWT")
    ad = read_aerodyn(ad_file)
    if config.get("aerodyn_blade"):
        bl = read_aerodyn_blade(config["aerodyn_blade"])
        if bl.af_id.max() >= len(ad.airfoils):
            raise _deck_error(file, lines, "aerodyn_blade", "BlAFID exceeds the main file's NumAFfiles",
                              value=int(bl.af_id.max()) + 1, expected=f"<= {len(ad.airfoils)}")
        ad = replace(ad, blades=(bl,) * max(1, len(ad.blades)))
    geo = {"hub_radius": None, "precone": 0.0, "shaft_tilt": 0.0, "overhang": 0.0, "shaft_height": 0.0}
    if ed_file:
        from openfloat.io.elastodyn import read_elastodyn_main

        ed = read_elastodyn_main(ed_file, backend="keys")
        geo = {"hub_radius": ed.get("HubRad"), "precone": math.radians(ed.get("PreCone(1)")),
               "shaft_tilt": math.radians(ed.get("ShftTilt")), "overhang": ed.get("OverHang"),
               "shaft_height": ed.get("TowerHt") + ed.get("Twr2Shft")}
    for key, gkey, conv in (("hub_radius", "hub_radius", float), ("precone_deg", "precone", math.radians),
                            ("shaft_tilt_deg", "shaft_tilt", math.radians), ("overhang", "overhang", float),
                            ("hub_height", "shaft_height", float)):
        if config.get(key) is not None:
            geo[gkey] = conv(config[key])
    if geo["hub_radius"] is None:
        raise _deck_error(file, lines, "hub_radius", "hub radius unknown", expected="hub_radius [m] or an "
                          "elastodyn file (HubRad)")

    def pick(key, file_value):
        v = config.get(key)
        return bool(file_value) if v is None else bool(v)

    ua_choice = config.get("unsteady", "file")
    ua = {"none": UA_NONE, "oye": UA_OYE, "hgm": UA_HGM, "bl": UA_BL, "bl_steady": UA_BL_QS}.get(ua_choice)
    if ua is None:
        ua = ua_mode_from_file(ad.ua_mod)
    drag = config.get("drag_in_induction")
    dbemt_mode, tau1_const = _dynamic_inflow(config, ad, file, lines)
    opts = _bem.default_options(
        dbemt=dbemt_mode != _dbemt.DBEMT_NONE,
        tip_loss=pick("tip_loss", ad.tip_loss), hub_loss=pick("hub_loss", ad.hub_loss),
        tan_ind=pick("tangential_induction", ad.tan_ind),
        ai_drag=ad.ai_drag if drag is None else drag, ti_drag=ad.ti_drag if drag is None else drag,
        skew=pick("skew", ad.skew_mod == 1), ua_mode=ua, induction=pick("induction", ad.wake_mod != 0),
        use_cm=pick("pitching_moment", str(ad.options.get("UseBlCm", "True")).strip("\"'").lower()
                    in ("true", "t", "1")))
    model = rotor_from_aerodyn(ad, hub_radius=geo["hub_radius"], precone=geo["precone"],
                               shaft_tilt=geo["shaft_tilt"], overhang=geo["overhang"],
                               shaft_height=geo["shaft_height"], n_blades=config.get("n_blades", 3),
                               options=opts)
    if config.get("air_density") is not None:
        model = replace(model, rho=float(config["air_density"]))
    tw_choice = config.get("tower_influence", "file")
    tmodel = {"none": TWR_NONE, "potential": TWR_POTENTIAL, "potential_bak": TWR_POTENTIAL_BAK}.get(tw_choice)
    if tmodel is None:
        tmodel = ad.twr_potent if ad.twr_potent in (TWR_POTENTIAL, TWR_POTENTIAL_BAK) else TWR_NONE
    tdrag = pick("tower_drag", ad.twr_aero)
    if (tmodel != TWR_NONE or tdrag) and ad.tower is None:
        raise _deck_error(file, lines, "tower_influence", "tower influence or drag needs the AeroDyn tower table",
                          expected="TwrElev/TwrDiam/TwrCd in the AeroDyn file, or tower_influence: none, "
                                   "tower_drag: false")
    return RotorSetup(aerodyn=ad, model=model, ua_mode=ua, tower_model=tmodel, tower_drag=tdrag,
                      elastodyn_file=ed_file, geometry=geo, dbemt_mode=dbemt_mode, tau1_const=tau1_const)


def _file_number(opts: dict, key: str, ad, kind):
    """A numeric AeroDyn keyword (None when absent or "default")."""
    tok = opts.get(key)
    if tok is None or str(tok).strip("\"'").lower() == "default":
        return None
    try:
        return kind(float(tok))
    except ValueError:
        from openfloat.core.errors import DataFileError

        raise DataFileError(f"{key} is not a number", file=str(ad.path), key=key, value=tok,
                            expected="a number") from None


def _dynamic_inflow(config: dict, ad, file, lines) -> tuple[int, float]:
    """(DBEMT model, tau1_const) from aero.dynamic_inflow / dbemt_tau1 and the AeroDyn file."""
    opts = ad.options
    choice = config.get("dynamic_inflow", "file")
    if choice == "none":
        return _dbemt.DBEMT_NONE, 0.0
    if choice == "dbemt":
        mode = _dbemt.DBEMT_VARYING
    elif choice == "dbemt_constant":
        mode = _dbemt.DBEMT_CONSTANT
    else:
        key = "Wake_Mod" if "Wake_Mod" in opts else ("WakeMod" if "WakeMod" in opts else None)
        mode = _dbemt.dbemt_mode_from_file(key, ad.wake_mod, _file_number(opts, "DBEMT_Mod", ad, int))
    tau1 = 0.0
    if mode == _dbemt.DBEMT_CONSTANT:
        if config.get("dbemt_tau1") is not None:
            tau1 = float(config["dbemt_tau1"])
        else:
            tau1 = _file_number(opts, "tau1_const", ad, float)
            if tau1 is None or not tau1 > 0.0:
                raise _deck_error(file, lines, "dbemt_tau1", "dynamic inflow with a constant tau1 needs tau1 > 0",
                                  value=tau1, expected=f"aero.dbemt_tau1 [s] or tau1_const > 0 in {ad.path}")
    return mode, tau1


# ------------------------------------------------------------------------------ the module
class DeferredLoadMesh(LoadMesh):
    """A load output sized like a motion input that the glue wires after init.

    Before its arrays are allocated, ``n_nodes`` reports the node count of the wired motion
    input ``source`` (the glue decides node-wise transfer from it at wiring time); ``allocate``
    then sizes the arrays once, on the first calc_output. The object itself stays the output.
    """

    def __init__(self, inputs: dict, source: str):
        super().__init__(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 3)), None)
        self._inputs = inputs
        self._source = source

    @property
    def n_nodes(self) -> int:
        if self.position.shape[0] == 0:
            m = self._inputs.get(self._source)
            return m.n_nodes if m is not None else 0
        return self.position.shape[0]

    def allocate(self, n: int) -> None:
        self.position = np.zeros((n, 3))
        self.force = np.zeros((n, 3))
        self.moment = np.zeros((n, 3))


@dataclass(frozen=True)
class AeroParams:
    setup: RotorSetup
    n_blades: int
    n_nodes: int
    opts: np.ndarray
    opts_static: np.ndarray
    ua_mode: int
    rho: float
    rtip: float
    rhub: float
    twist: np.ndarray
    crv: np.ndarray
    swp: np.ndarray
    pitch_default: np.ndarray
    tower_model: int
    tower_drag: bool
    tower_elev: np.ndarray
    tower_diam: np.ndarray
    tower_cd: np.ndarray
    node_channels: tuple          # (blade, node, column index or -1 for theta, scale)
    node_channel_index: np.ndarray   # (k, 3) int64 (blade, node, column) of node_channels (node_outputs)
    node_channel_scale: np.ndarray   # (k,) their scales
    node_channel_specs: tuple
    blade_geo: np.ndarray         # (3, nn): crv, swp, twist (node_coupling.rotor_inflow)
    tower_table: np.ndarray       # (3, ne): tower_elev, tower_diam, tower_cd
    dbemt_mode: int = 0           # dbemt.DBEMT_* (0: quasi-steady induction)
    tau1_const: float = 0.0       # s
    dbemt_span: np.ndarray | None = None     # (nb, nn) r / R_disk
    dbemt_weights: np.ndarray | None = None  # (nb, nn) AeroDyn's a_bar weights
    r_disk: float = 0.0           # m, largest node radius (AeroDyn R_disk)


@dataclass
class AeroDiscrete:
    """UA states and the committed angle-of-attack history."""

    ua: np.ndarray
    alpha_now: np.ndarray
    alpha_prev: np.ndarray
    U_now: np.ndarray
    U_prev: np.ndarray
    re_now: np.ndarray
    t_now: float = 0.0
    t_prev: float = 0.0
    ready: bool = False
    # DBEMT (dbemt.py): filter output and intermediate induced velocity (NaN until the first
    # commit), quasi-steady induced velocity of the last two committed steps, tau1 at t_now
    vind: np.ndarray | None = None
    vint: np.ndarray | None = None
    vs_now: np.ndarray | None = None
    vs_prev: np.ndarray | None = None
    tau1: float = 0.0


class AeroWork:
    def __init__(self, p: AeroParams):
        from openfloat.modules.aero.steady import BemWorkspace

        self.ws = BemWorkspace.for_model(p.setup.model)
        nb, nn = p.n_blades, p.n_nodes
        self.line = np.zeros((nb, nn, 3))
        self.mean = np.zeros(9)         # rotor_inflow: mean wind, mean velocity, their difference
        self.v_disk = self.mean[6:9]    # bem_rotor's rotor-averaged relative inflow (a view)
        self.alpha_new = np.zeros((nb, nn))
        self.U_new = np.zeros((nb, nn))
        self.ua_wk = np.zeros((5, 4))
        self.ua_eval = np.zeros((nb, nn, UA_NX))   # B-L states + evaluation step (calc_output)
        self.ua_eval_step = self.ua_eval[..., K_STEP]
        # the state array copied into ua_eval (None: copy again). The states change only in
        # update_states / on_step_committed, which reset it, or by being replaced (checkpoint restore)
        self.ua_eval_of = None
        self.ua_on = p.ua_mode != UA_NONE            # per-deck switches of calc_output
        self.ua_stateful = is_stateful(p.ua_mode)
        self.ua_discrete = p.ua_mode == UA_BL
        self.hub_src = (None, None, None)            # hub arrays behind hub_views (_hub_views)
        self.hub_views = None
        self.omega = 0.0                # rotor speed of the last calc_output [rad/s]
        self.mapped = False
        self.jmap = self.wmap = None    # (2, nb, nn): (j0, j1) and (w0, w1) of blade_node_map
        self.blade_loads = None
        self.tower_loads = None
        self.tower_line = np.array([0.0, 0.0, 1.0, 0.0])   # unit tower axis, elevation of node 0
        self.tower_nodes = None         # (3, nt): diameter, Cd, integration weight
        self.bem_args = None            # argument groups of bem_rotor bound once (_map)
        self.pitch_check = None
        self.y: dict = {}


class AeroModule(Module):
    """BEM rotor aerodynamics on the structure's blade nodes (see module docstring)."""

    name = "aero"
    config_schema = BEM_SCHEMA
    input_ports = (
        PortSpec("blades", "motion", 0, description="blade nodes of the structure"),
        PortSpec("hub", "motion", 1, description="rotor apex (shaft axis, rotor speed)"),
        PortSpec("tower", "motion", 0, description="tower nodes"),
        PortSpec("wind_blades", "array", unit="m/s", description="wind at the blade nodes"),
        PortSpec("wind_tower", "array", unit="m/s", description="wind at the tower nodes"),
        PortSpec("blade_pitch", "array", unit="rad", description="blade pitch angles (default: deck pitch)"),
    )
    output_ports = (
        PortSpec("blade_loads", "load", 0, connect="blade_loads", unit="N, N m", description="blade node loads"),
        PortSpec("tower_loads", "load", 0, connect="tower_loads", unit="N, N m", description="tower drag"),
    )

    def init(self, config: dict, context: Context) -> ModuleInit:
        lines = context.shared.get("deck_lines", {})
        setup = setup_rotor(config, file=str(context.deck_file), lines=lines)
        model = setup.model
        g = model.geometry
        nb, nn = g.n_blades, g.n_nodes
        opts = np.asarray(model.options, np.int64).copy()
        opts_static = opts.copy()
        opts_static[_bem.OPT_UA] = UA_NONE
        zeros = np.zeros(nn)
        tw = setup.aerodyn.tower
        node_specs, node_list = [], []
        for k, name in enumerate(config.get("node_channels") or []):
            b, i, q = parse_node_channel(name, nb, nn, file=str(context.deck_file),
                                         line=lines.get(f"aero.node_channels[{k}]", lines.get("aero.node_channels")))
            col_name, _, scale, _ = NODE_QUANTITY_SPECS[q]
            col = -1 if col_name == "THETA" else getattr(_bem, col_name)
            node_list.append((b, i, col, scale))
            node_specs.append(node_channel_spec(name, q))
        p = AeroParams(
            setup=setup, n_blades=nb, n_nodes=nn, opts=opts, opts_static=opts_static, ua_mode=setup.ua_mode,
            rho=model.rho, rtip=g.rtip, rhub=g.hub_radius, twist=np.ascontiguousarray(g.twist, dtype=float),
            crv=np.ascontiguousarray(g.crv_ac if g.crv_ac is not None else zeros, dtype=float),
            swp=np.ascontiguousarray(g.swp_ac if g.swp_ac is not None else zeros, dtype=float),
            pitch_default=np.full(nb, math.radians(config.get("pitch", 0.0))),
            tower_model=setup.tower_model, tower_drag=setup.tower_drag,
            tower_elev=np.ascontiguousarray(tw.elev if tw is not None else [0.0, 1.0], dtype=float),
            tower_diam=np.ascontiguousarray(tw.diam if tw is not None else [0.0, 0.0], dtype=float),
            tower_cd=np.ascontiguousarray(tw.cd if tw is not None else [0.0, 0.0], dtype=float),
            node_channels=tuple(node_list), node_channel_specs=tuple(node_specs),
            node_channel_index=np.array([c[:3] for c in node_list], np.int64).reshape(-1, 3),
            node_channel_scale=np.array([c[3] for c in node_list], float),
            blade_geo=None, tower_table=None)
        r_loc = np.ascontiguousarray(np.tile(np.asarray(g.r, float), (nb, 1)))
        p = replace(p, blade_geo=np.ascontiguousarray(np.stack([p.crv, p.swp, p.twist])),
                    tower_table=np.ascontiguousarray(np.stack([p.tower_elev, p.tower_diam, p.tower_cd])),
                    dbemt_mode=setup.dbemt_mode, tau1_const=setup.tau1_const,
                    dbemt_span=np.ascontiguousarray(r_loc / r_loc.max()), dbemt_weights=_dbemt.disk_weights(r_loc),
                    r_disk=float(r_loc.max()))
        xd = AeroDiscrete(ua=np.zeros((nb, nn, UA_NX)), alpha_now=np.zeros((nb, nn)), alpha_prev=np.zeros((nb, nn)),
                          U_now=np.zeros((nb, nn)), U_prev=np.zeros((nb, nn)), re_now=np.zeros((nb, nn)),
                          vind=np.full((nb, nn, 2), np.nan), vint=np.full((nb, nn, 2), np.nan),
                          vs_now=np.zeros((nb, nn, 2)), vs_prev=np.zeros((nb, nn, 2)))
        w = AeroWork(p)
        inputs = {"blade_pitch": p.pitch_default.copy()}
        w.blade_loads = DeferredLoadMesh(inputs, "blades")
        w.tower_loads = DeferredLoadMesh(inputs, "tower")
        w.y = {"blade_loads": w.blade_loads, "tower_loads": w.tower_loads}
        return ModuleInit(p, States(xd=xd), inputs, w.y, w)

    # ---- set-up on the first call (the structure's meshes are wired after init) ---------------
    def _map(self, u, p, w):
        bl, hub, tower = u["blades"], u["hub"], u["tower"]
        ns = bl.n_nodes
        rs = np.linalg.norm(bl.position - hub.position[0], axis=1)
        j0, j1, w0, w1 = blade_node_map(rs, p.n_blades, np.asarray(p.setup.model.geometry.r, float))
        w.jmap = np.ascontiguousarray(np.stack([j0, j1]))
        w.wmap = np.ascontiguousarray(np.stack([w0, w1]))
        w.blade_loads.allocate(ns)
        nt = tower.n_nodes
        w.tower_loads.allocate(nt)
        # tower line: straight, from node 0 along the initial axis; elevations as AeroDyn TwrElev
        z = tower.position[:, 2].copy()
        w.tower_line[3] = float(z[0])
        if nt > 1:
            ax = tower.position[-1] - tower.position[0]
            w.tower_line[:3] = ax / np.linalg.norm(ax)
        zc = np.clip(z, p.tower_elev[0], p.tower_elev[-1])
        wts = np.zeros(nt)
        if nt > 1:
            d = np.diff(zc)
            wts[:-1] += 0.5 * d
            wts[1:] += 0.5 * d
        w.tower_nodes = np.ascontiguousarray(np.stack([np.interp(z, p.tower_elev, p.tower_diam),
                                                       np.interp(z, p.tower_elev, p.tower_cd), wts]))
        ws, model, pp = w.ws, p.setup.model, p.setup.model.polars
        w.bem_args = ((ws.pos, ws.frames, ws.theta, ws.chord, ws.r_loc, ws.dr, ws.af_idx, ws.wind, ws.vel),
                      (p.n_blades, p.rtip, p.rhub, p.rho, model.kin_visc),
                      (model.skew_factor, pp.alpha, pp.cl, pp.cd, pp.cm, pp.sep, pp.tab_off, pp.af_off, pp.logre,
                       pp.ua),
                      (ws.node, ws.force, ws.rotor))
        w.mapped = True

    def _check_pitch(self, u, p, w, pitch):
        """Pitch implied by the structure's root node orientation vs the pitch input (once)."""
        ori = u["blades"].orientation
        ns = ori.shape[0] // p.n_blades
        fr = w.ws.frames
        diffs = []
        for b in range(p.n_blades):
            xb = ori[b * ns, :, 0]
            implied = math.atan2(xb @ fr[b, 0, 1], xb @ fr[b, 0, 0])
            diffs.append(math.degrees(implied - pitch[b]))
        w.pitch_check = max(abs(d) for d in diffs)
        if w.pitch_check > 0.5:
            warnings.warn(f"aero: the blade pitch input differs from the pitch of the structure's blade "
                          f"orientation by {w.pitch_check:.2f} deg (check aero.pitch against the structure's "
                          f"initial blade pitch, or wire a servo module)", stacklevel=2)

    # ---- verbs ----------------------------------------------------------------------------------
    def _hub_views(self, hub, w):
        """(shaft axis, hub angular velocity, apex position) views of the hub mesh, made again only
        when the glue hands over other arrays (the views cost more than the arithmetic on them)."""
        if hub.orientation is not w.hub_src[0] or hub.angular_velocity is not w.hub_src[1] \
                or hub.position is not w.hub_src[2]:
            w.hub_src = (hub.orientation, hub.angular_velocity, hub.position)
            w.hub_views = (hub.orientation[0][:, 0], hub.angular_velocity[0], hub.position[0])
        return w.hub_views

    def calc_output(self, t, u, p, x, w):
        if not w.mapped:
            self._map(u, p, w)
        ws = w.ws
        bl, hub = u["blades"], u["hub"]
        pitch = u.get("blade_pitch")
        if pitch is None or np.size(pitch) != p.n_blades:
            pitch = p.pitch_default
        shaft, hub_omega, apex = self._hub_views(hub, w)
        wind_b = u.get("wind_blades")
        if wind_b is None or wind_b.shape[0] != bl.n_nodes:
            raise DeckError("aero needs the wind at the blade nodes: add an inflow section", key="inflow",
                            expected="inflow: {model: steady, ...}")
        tower = u["tower"]
        # w.mean (9,): mean wind, mean velocity and their difference (the disk inflow w.v_disk)
        rotor_inflow(bl.position, bl.velocity, bl.angular_velocity, bl.orientation, wind_b, w.jmap, w.wmap,
                     p.blade_geo, pitch, shaft, tower.position, w.tower_line, p.tower_table, p.tower_model,
                     w.line, ws.pos, ws.frames, ws.vel, ws.wind, ws.theta, w.mean)
        if w.pitch_check is None:
            self._check_pitch(u, p, w, pitch)
        # rotor speed = hub angular velocity . shaft, summed left to right like numpy's 3-vector dot
        # (the same float64 result without its call, about 0.6 us)
        o0, o1, o2 = hub_omega.tolist()
        s0, s1, s2 = shaft.tolist()
        omega = o0 * s0 + o1 * s1 + o2 * s2
        xd = x.xd
        # state-free models (B-L steady state) apply from the start; the others once their states exist
        if w.ua_on and (xd.ready or not w.ua_stateful):
            opts = p.opts
            if t - xd.t_now > 1e-9:
                a_prev, dt_ua = xd.alpha_now, t - xd.t_now
            else:
                a_prev, dt_ua = xd.alpha_prev, (t - xd.t_prev if xd.t_now > xd.t_prev else 0.0)
        else:
            opts = p.opts_static
            a_prev, dt_ua = xd.alpha_now, 0.0
        ua_x = xd.ua
        if w.ua_discrete:
            # discrete B-L: outputs = one recursion step from the states' time to t (0: stored outputs)
            if w.ua_eval_of is not ua_x:
                np.copyto(w.ua_eval, ua_x)
                w.ua_eval_of = ua_x
            s_ua = t - ua_x[0, 0, K_TIME]
            w.ua_eval_step[...] = s_ua if s_ua > 1e-9 else 0.0
            ua_x = w.ua_eval
        nodes, rotor, polars, outs = w.bem_args
        _bem.bem_rotor(*nodes, apex, shaft, omega, w.v_disk, *rotor, opts, *polars, ua_x, a_prev, dt_ua,
                       ws.phi_guess, xd.vind, *outs)
        bload, tload = w.blade_loads, w.tower_loads
        wt = u.get("wind_tower") if p.tower_drag else tower.velocity
        rotor_loads(ws.force, ws.pos, w.line, w.jmap, w.wmap, bl.position, tower.position, tower.velocity,
                    tower.orientation, wt, w.tower_nodes, p.rho, p.tower_drag, bload.position, bload.force,
                    bload.moment, tload.position, tload.force)
        w.omega = omega
        return w.y

    def update_states(self, t, dt, u_of_t, p, x, w):
        xd = x.xd
        if xd.ready and p.dbemt_mode != _dbemt.DBEMT_NONE:
            # AeroDyn DBEMT_UpdateStates: tau1 from the inputs at t, the quasi-steady induced velocity
            # linear over [t, t + dt] (extrapolated from the last two committed steps)
            _dbemt.dbemt_step_all(dt, xd.tau1, p.dbemt_span, xd.vs_prev, xd.vs_now, xd.t_now - xd.t_prev, xd.vind,
                                  xd.vint)
        if not xd.ready or not (p.ua_mode == UA_BL or is_stateful(p.ua_mode)):
            return x            # static polars and the B-L steady states have no states to advance
        if p.ua_mode == UA_BL:
            # AeroDyn's discrete update: one step from the states' time to the last committed inputs
            dt_bl = xd.t_now - xd.ua[0, 0, K_TIME]
            if dt_bl > 1e-9:
                pp = p.setup.model.polars
                ws = w.ws
                ua_step_all(p.ua_mode, dt_bl, xd.ua, xd.alpha_prev, xd.alpha_now, xd.U_prev, xd.U_now, ws.chord,
                            ws.af_idx, xd.re_now, pp.alpha, pp.cl, pp.cd, pp.cm, pp.sep, pp.tab_off, pp.af_off,
                            pp.logre, pp.ua, w.ua_wk)
                xd.ua[..., K_TIME] = xd.t_now
                w.ua_eval_of = None
            return x
        h = xd.t_now - xd.t_prev
        f = dt / h if h > 0 else 0.0
        np.subtract(xd.alpha_now, xd.alpha_prev, out=w.alpha_new)
        w.alpha_new *= f
        w.alpha_new += xd.alpha_now
        np.subtract(xd.U_now, xd.U_prev, out=w.U_new)
        w.U_new *= f
        w.U_new += xd.U_now
        pp = p.setup.model.polars
        ws = w.ws
        ua_step_all(p.ua_mode, dt, xd.ua, xd.alpha_now, w.alpha_new, xd.U_now, w.U_new, ws.chord, ws.af_idx,
                    xd.re_now, pp.alpha, pp.cl, pp.cd, pp.cm, pp.sep, pp.tab_off, pp.af_off, pp.logre, pp.ua,
                    w.ua_wk)
        w.ua_eval_of = None
        return x

    def on_step_committed(self, t, u, y, p, x, w):
        xd = x.xd
        node = w.ws.node
        xd.alpha_prev[:] = xd.alpha_now
        xd.U_prev[:] = xd.U_now
        xd.t_prev = xd.t_now
        xd.alpha_now[:] = node[..., _bem.N_ALPHA]
        xd.U_now[:] = node[..., _bem.N_W]
        xd.re_now[:] = node[..., _bem.N_RE]
        xd.t_now = t
        w.ws.phi_guess[:] = node[..., _bem.N_PHI0]   # the root (not the skew-corrected phi)
        if p.dbemt_mode != _dbemt.DBEMT_NONE:
            xd.vs_prev[:] = xd.vs_now
            ws = w.ws
            a_bar, u0 = _dbemt.dbemt_inputs(node, _bem.N_AQS, _bem.N_APQS, _bem.N_VX, _bem.N_VY, p.dbemt_weights,
                                            ws.wind, ws.vel, u["hub"].orientation[0][:, 0], xd.vs_now)
            xd.tau1 = _dbemt.tau1_of(p.dbemt_mode, p.tau1_const, a_bar, u0, p.r_disk)
            if not xd.ready:     # AeroDyn DBEMT_InitStates: the quasi-steady solution of the first step
                xd.vs_prev[:] = xd.vs_now
                xd.vind[:] = xd.vs_now
                xd.vint[:] = xd.vs_now
        if not xd.ready:
            xd.alpha_prev[:] = xd.alpha_now
            xd.U_prev[:] = xd.U_now
            xd.t_prev = t
            if p.ua_mode != UA_NONE:
                pp = p.setup.model.polars
                ws = w.ws
                ua_init_all(p.ua_mode, xd.ua, xd.alpha_now, xd.U_now, ws.chord, ws.af_idx, xd.re_now, pp.alpha,
                            pp.cl, pp.cd, pp.cm, pp.sep, pp.tab_off, pp.af_off, pp.logre, pp.ua)
                xd.ua[..., K_TIME] = t
                w.ua_eval_of = None
            xd.ready = True
        return x

    # ---- channels -------------------------------------------------------------------------------
    def channels(self, p):
        return list(ROTOR_CHANNELS) + list(p.node_channel_specs)

    def record(self, t, u, y, p, x, w, out):
        hub, bl, ws = u["hub"], w.blade_loads, w.ws
        r, omega = ws.rotor, w.omega          # of the last calc_output
        T, Q, P = r[_bem.R_THRUST], r[_bem.R_TORQUE], r[_bem.R_POWER]
        # RtFld*, RtArea, RtSpeed into out[7:16]; AeroDyn's normalisation: U = V_dot_x (disk-averaged
        # disturbed inflow minus blade-node velocity, along the shaft), A = RtArea = pi rmax^2
        U = rotor_outputs(hub.position[0], hub.orientation[0], omega, bl.position, bl.force, bl.moment, ws.pos,
                          ws.wind, ws.vel, out[7:N_ROTOR])
        A = out[14]
        rmax = math.sqrt(A / math.pi)
        q = 0.5 * p.rho * A * U * U
        out[0] = T / 1e3
        out[1] = Q / 1e3
        out[2] = P / 1e3
        out[3] = P / (q * U) if abs(U) > 0.04 else 0.0
        out[4] = T / q if abs(U) > 0.04 else 0.0
        out[5] = omega * rmax / U if abs(U) > 0.04 else 0.0
        out[6] = U
        if p.node_channels:
            node_outputs(ws.node, ws.theta, p.node_channel_index, p.node_channel_scale, out[N_ROTOR:])

    def summary(self, p, x, w):
        return {"aero": {"rotor": str(p.setup.aerodyn.path), "n_nodes": p.n_nodes, "ua_mode": p.ua_mode,
                         "tower_influence": p.tower_model, "tower_drag": p.tower_drag,
                         "dynamic_inflow": ("none", "dbemt_constant", "dbemt")[p.dbemt_mode],
                         "dbemt_tau1_s": float(x.xd.tau1) if p.dbemt_mode != _dbemt.DBEMT_NONE else None,
                         "pitch_mismatch_deg": w.pitch_check}}
