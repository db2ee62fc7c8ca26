"""Structure, part 2: flexible tower, blades and drivetrain on the floating platform
(ElastoDyn-class structural model; deck ``structure: {model: elastic, elastodyn: ...}``).

Degrees of freedom (each switchable, see elastic_kinematics for the order and signs): platform 6
(same coordinates, velocities and ports as the rigid model, so hydro and mooring work unchanged),
tower fore-aft 1/2 and side-side 1/2 (ElastoDyn polynomial shapes with bending shortening),
nacelle yaw, generator azimuth, drivetrain torsion, blade flap 1/2 and edge 1 per blade.
Equations of motion: Kane's method over the exact kinematic chain (elastic_dynamics); modal
stiffness and damping from the ElastoDyn tower/blade files (mode_shapes.tower_modal/blade_modal).

Ports
    outputs (motion): ``platform`` (1 node, reference point), ``tower`` (tower nodes + tower top),
        ``blades`` (blade k node j at index k (n_bn + 1) + j; the last node of a blade is its
        tip), ``hub`` (rotor apex, hub orientation: x along the shaft, rotating),
        ``nacelle`` (tower top / yaw bearing, nacelle orientation)
    inputs (load): ``platform_loads`` (1 node, about the displaced reference point),
        ``tower_loads`` and ``blade_loads`` (node-wise on the nodes of ``tower``/``blades``),
        ``hub_loads`` (about the apex), ``nacelle_loads`` (about the tower top)
    inputs (array): ``generator_torque`` (1,) [N m, high-speed shaft, opposing positive
        rotation], ``hss_brake_torque`` (1,) [N m, HSS, opposing the generator speed],
        ``rotor_locked`` (1,) [flag: >= 0.5 holds the generator azimuth: its acceleration is
        set to -speed / 0.05 s], ``yaw_moment`` (1,) [N m, on the nacelle about the yaw axis],
        ``blade_pitch`` (N_b,) [rad, prescribed pitch angles; their rates are neglected]
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from openfloat.core.contract import Context, ModuleInit, PortSpec, StateLayout, States, StructuralModule
from openfloat.core.errors import DeckError
from openfloat.core.inertia_tensor import body_inertia_tensor, elastodyn_platform_tensor
from openfloat.core.mesh import LoadMesh, MotionMesh
from openfloat.modules.structure import elastic_kinematics as ek
from openfloat.modules.structure import elastic_record as er
from openfloat.modules.structure import elastic_step as es
from openfloat.modules.structure.elastic_pack import check_shapes, pack_params, work_views
from openfloat.modules.structure.elastic_channels import channel_specs, dof_names, state_names
from openfloat.modules.structure.elastic_config import DOF_FLAGS, SCHEMA, resolve_file
from openfloat.modules.structure.rigid_body import combine_rigid_bodies

LOCK_TIME = es.LOCK_TIME  # s, time constant of the rotor lock


@dataclass(frozen=True)
class ElasticParams:
    n_blades: int
    n_tower: int
    n_blade_nodes: int
    layout: dict
    reference_point: np.ndarray
    tower_base: np.ndarray
    tw_h: np.ndarray
    phi_fa: np.ndarray
    dphi_fa: np.ndarray
    ax_fa: np.ndarray
    phi_ss: np.ndarray
    dphi_ss: np.ndarray
    ax_ss: np.ndarray
    ptfm_cm: np.ndarray
    nac_cm: np.ndarray
    apex_n: np.ndarray
    imu_n: np.ndarray
    shaft_axis_n: np.ndarray
    tilt: float
    hub_cm: float
    blade_az: np.ndarray
    precone: np.ndarray
    hub_rad: float
    bl_r: np.ndarray
    oop: np.ndarray
    ip: np.ndarray
    doop: np.ndarray
    dip: np.ndarray
    ax_bl: np.ndarray
    masses: np.ndarray
    act: np.ndarray
    nact: np.ndarray
    body_frame: np.ndarray
    body_inertia: np.ndarray
    gear_ratio: float
    K: np.ndarray
    C: np.ndarray
    q_neutral: np.ndarray
    enabled: np.ndarray
    gravity: float
    pitch0: np.ndarray
    summary: dict
    tower_modal: object
    blade_modal: tuple
    fb: np.ndarray          # packed float parameters (the array fields above are views into it)
    ib: np.ndarray          # packed dimensions, offsets and int parameters (elastic_pack)
    work_layout: tuple      # (size, shapes, offsets) of the work buffer
    gages: np.ndarray = None    # (N_g, 5) blade strain gages: blade, node, cos/sin structural twist, dr
    gage_ids: tuple = ()        # ((blade, gage) 1-based) per row of ``gages``
    shaft_gage: float = 0.0     # ShftGagL [m], apex -> shaft strain gage (positive for upwind rotors)


class ElasticWork:
    """Preallocated buffers of one structure instance: views into one packed work buffer ``wb``
    (elastic_pack), including the motion meshes and the load inputs the fused kernels read."""

    def __init__(self, p: ElasticParams, n: int):
        self.wb, v = work_views(*p.work_layout)
        for name in ("O", "R", "Jv", "Jw", "V", "W", "AB", "WB", "P_pos", "P_Jv", "P_vel", "P_ab", "P_R",
                     "P_Jw", "P_w", "P_acc", "kin_work", "dyn_work", "M", "f", "vdot", "x_cached",
                     "pitch_cached", "pitch"):
            setattr(self, name, v[name])
        self.pitch[:] = p.pitch0
        self.J_platform = np.zeros((6, n))
        self.J_platform[:, :6] = np.eye(6)
        self.J_point = np.zeros((6, n))
        self.mesh = {name: MotionMesh(v[f"{tag}_p"], v[f"{tag}_R"], v[f"{tag}_v"], v[f"{tag}_w"], v[f"{tag}_a"],
                                      v[f"{tag}_al"])
                     for name, tag in (("platform", "mp"), ("tower", "mt"), ("blades", "mb"), ("hub", "mh"),
                                       ("nacelle", "mn"))}
        # load inputs in the packed buffer; mass_and_forces and record copy any other LoadMesh into them
        self.load_slots = tuple((name, v[f"{tag}_f"], v[f"{tag}_m"])
                                for name, tag in (("platform_loads", "lp"), ("tower_loads", "lt"),
                                                  ("blade_loads", "lb"), ("hub_loads", "lh"),
                                                  ("nacelle_loads", "ln")))
        self.load_meshes = {name: LoadMesh(np.zeros_like(F), F, M) for name, F, M in self.load_slots}
        self.mesh["generator_speed"] = np.zeros(1)     # rad/s, HSS (calc_output)
        self.rec_scratch = np.zeros(18)     # elastic_record.record_channels scratch


def _flag(main, key: str) -> bool:
    try:
        return bool(main.get(key, bool))
    except Exception:
        return False


class ElasticTurbine(StructuralModule):
    """Flexible turbine on a 6-DOF platform (see module docstring)."""

    name = "structure"
    config_schema = SCHEMA
    input_ports = (
        PortSpec("platform_loads", "load", 1, connect="platform", unit="N, N m",
                 description="loads about the displaced platform reference point"),
        PortSpec("tower_loads", "load", 0, connect="tower", unit="N, N m", description="node-wise tower loads"),
        PortSpec("blade_loads", "load", 0, connect="blades", unit="N, N m", description="node-wise blade loads"),
        PortSpec("hub_loads", "load", 1, connect="hub", unit="N, N m", description="loads about the rotor apex"),
        PortSpec("nacelle_loads", "load", 1, connect="nacelle", unit="N, N m",
                 description="loads about the tower top"),
        PortSpec("generator_torque", "array", shape=(1,), unit="N m", description="generator torque (HSS)"),
        PortSpec("hss_brake_torque", "array", shape=(1,), unit="N m", description="HSS brake torque"),
        PortSpec("rotor_locked", "array", shape=(1,), unit="-", description="1 = rotor locked"),
        PortSpec("yaw_moment", "array", shape=(1,), unit="N m", description="yaw actuator moment"),
        PortSpec("blade_pitch", "array", shape=(3,), unit="rad", description="blade pitch angles"),
    )
    output_ports = (
        PortSpec("platform", "motion", 1, description="platform reference node"),
        PortSpec("tower", "motion", 0, description="tower nodes and tower top"),
        PortSpec("blades", "motion", 0, description="blade nodes (blade-major, tip last)"),
        PortSpec("hub", "motion", 1, description="rotor apex (hub orientation)"),
        PortSpec("nacelle", "motion", 1, description="tower top (nacelle orientation)"),
        PortSpec("generator_speed", "array", shape=(1,), unit="rad/s",
                 description="generator (HSS) speed: gearbox ratio x the generator-azimuth rate (ElastoDyn's "
                             "HSS_Spd; the rotor speed adds the drivetrain twist rate)"),
    )

    # ---- init ---------------------------------------------------------------------------------
    def init(self, config: dict, context: Context) -> ModuleInit:
        p, x0 = build_params(config, context)
        n = ek.n_dof_for(p.n_blades)
        self.n_dof = n
        self.layout = StateLayout(("q", "v"), (n, n))
        w = ElasticWork(p, n)
        nt, nb, nbn = p.n_tower, p.n_blades, p.n_blade_nodes
        inputs = dict(w.load_meshes)
        inputs.update({"generator_torque": np.zeros(1),
                  "hss_brake_torque": np.zeros(1), "rotor_locked": np.zeros(1), "yaw_moment": np.zeros(1),
                  "blade_pitch": p.pitch0.copy()})
        x = States(x0)
        self._update(p, x, w)
        self._fill_meshes(p, w)
        # the glue reads the reference point from the config after init (hydro needs it)
        config["reference_point"] = p.reference_point.copy()
        return ModuleInit(p, x, inputs, w.mesh, w)

    # ---- kinematics -----------------------------------------------------------------------------
    def _update(self, p, x, w, pitch=None):
        """Kinematics at (x, pitch) unless cached (elastic_step.ensure_kinematics)."""
        es.ensure_kinematics(x.x, w.pitch if pitch is None else pitch, p.fb, p.ib, w.wb)

    def _fill_meshes(self, p, w):
        es.fill_meshes(p.fb, p.ib, w.wb)

    def calc_output(self, t, u, p, x, w, vdot=None):
        pitch = u.get("blade_pitch") if u else None
        if vdot is not None:
            w.vdot[:] = vdot
        es.ensure_kinematics(x.x, w.pitch if pitch is None else pitch, p.fb, p.ib, w.wb)
        es.fill_meshes(p.fb, p.ib, w.wb)     # (not es.motion: one kernel less to compile, issue 19)
        w.mesh["generator_speed"][0] = p.gear_ratio * x.x[self.n_dof + ek.I_GEAZ]
        return w.mesh

    def qdot(self, p, x, out=None):
        out = np.empty(self.n_dof) if out is None else out
        es.qdot(x.x, out)
        return out

    # ---- dynamics -----------------------------------------------------------------------------
    @staticmethod
    def _sync_loads(u, w):
        """Copy load inputs that are not the module's packed arrays into them (the kernels read those)."""
        for name, F, Mo in w.load_slots:
            lm = u[name]
            if lm.force is not F:
                F[:] = lm.force
            if lm.moment is not Mo:
                Mo[:] = lm.moment

    def mass_and_forces(self, t, u, p, x, w):
        self._sync_loads(u, w)
        es.ensure_kinematics(x.x, u["blade_pitch"], p.fb, p.ib, w.wb)
        es.forces(x.x, p.fb, p.ib, w.wb, u["generator_torque"], u["hss_brake_torque"], u["yaw_moment"],
                  u["rotor_locked"])
        return w.M, w.f

    def load_port_jacobian(self, port, p, x, w):
        if port == "platform_loads":
            return w.J_platform
        L = p.layout
        if port in ("hub_loads", "nacelle_loads"):
            ip, fr = (L["apex"], ek.F_H) if port == "hub_loads" else (L["tower_top"], ek.F_N)
            w.J_point[:3] = w.P_Jv[ip]
            w.J_point[3:] = w.Jw[fr]
            return w.J_point
        return np.zeros((6, self.n_dof))

    def enabled_dofs(self, p) -> np.ndarray:
        return p.enabled

    def state_names(self, p) -> tuple[str, ...]:
        return state_names(p.n_blades)

    def state_limits(self, p) -> np.ndarray:
        """Divergence bounds (m, rad, m/s, rad/s); azimuth unbounded (it accumulates)."""
        n = self.n_dof
        lim = np.full(2 * n, 1e4)
        lim[3:5] = np.radians(80.0)
        lim[ek.I_FA1:ek.I_SS2 + 1] = 50.0
        lim[ek.I_GEAZ] = 1e12
        lim[ek.I_DRTR] = 1.0
        lim[ek.I_BLADE:n] = 40.0
        lim[n:n + 3] = 1e3
        lim[n + 3:n + 6] = 1e2
        lim[n + 6:] = 1e3
        return lim

    # ---- outputs ----------------------------------------------------------------------------
    def channels(self, p):
        return list(channel_specs(p.n_blades, p.gage_ids))

    def record(self, t, u, y, p, x, w, out):
        self._sync_loads(u, w)
        pitch = u.get("blade_pitch")
        es.ensure_kinematics(x.x, w.pitch if pitch is None else pitch, p.fb, p.ib, w.wb)
        er.fill_channels(x.x, p.fb, p.ib, w.wb, p.gages, p.shaft_gage, w.rec_scratch, out)

    def summary(self, p, x, w):
        return {"structure": p.summary}


# -------------------------------------------------------------------------------------------
# parameters from the ElastoDyn files and the deck
# -------------------------------------------------------------------------------------------
def build_params(config: dict, context: Context):
    """(ElasticParams, initial state x0) from the validated deck section."""
    from openfloat.io.elastodyn import read_elastodyn_blade, read_elastodyn_main, read_elastodyn_tower
    from openfloat.modules.structure.mode_shapes import blade_modal, tower_modal

    deck_file = context.deck_file
    main_path = resolve_file(config["elastodyn"], context.deck_dir, "structure.elastodyn", deck_file)
    backend = config["backend"]
    main = read_elastodyn_main(main_path, backend=backend)
    g = context.gravity
    nb = main.num_blades
    tower_path = (resolve_file(config["tower_file"], context.deck_dir, "structure.tower_file", deck_file)
                  if config["tower_file"] else main.tower_file)
    if config["blade_files"]:
        bf = config["blade_files"]
        if len(bf) not in (1, nb):
            raise DeckError("give one blade file for all blades or one per blade", file=deck_file,
                            key="structure.blade_files", value=bf, expected=f"1 or {nb} files")
        blade_paths = [resolve_file(b, context.deck_dir, "structure.blade_files", deck_file) for b in bf]
        if len(blade_paths) == 1:
            blade_paths = blade_paths * nb
    else:
        blade_paths = main.blade_files
    tower = read_elastodyn_tower(tower_path, backend=backend)
    blades = [read_elastodyn_blade(bp, backend=backend) for bp in blade_paths]
    G = lambda k, d=...: main.get(k, float, d)  # noqa: E731
    nt = config["tower_nodes"] or main.get("TwrNodes", int)
    nbn = config["blade_nodes"] or main.get("BldNodes", int)
    Lt = main.tower_flex_length
    hub_rad = G("HubRad")
    tip_masses = main.tip_masses()
    bmods = []
    for k in range(nb):
        bmods.append(blade_modal(**blades[k].modal_kwargs(), flex_length=main.blade_flex_length,
                                 hub_radius=hub_rad, tip_mass=float(tip_masses[k]), n_nodes=nbn))
    rotor_mass = sum(b.blade_mass + b.tip_mass for b in bmods) + G("HubMass")
    top_mass = rotor_mass + G("NacMass") + G("YawBrMass")
    tower_bs_ht = G("TowerBsHt")
    if config.get("tower_base_height") is not None:  # a land-based ElastoDyn file on a floater
        if config.get("tower_table") is not None:
            raise DeckError("give the tower base either here or in tower_table.base_height", file=deck_file,
                            key="structure.tower_base_height", value=config["tower_base_height"],
                            expected="tower_base_height or tower_table, not both")
        tower_bs_ht = float(config["tower_base_height"])
        Lt = G("TowerHt") - tower_bs_ht
        if Lt <= 0:
            raise DeckError("tower base must be below the tower top", file=deck_file,
                            key="structure.tower_base_height", value=tower_bs_ht,
                            expected=f"< TowerHt = {G('TowerHt')} m of {main_path.name}")
    if config.get("tower_table") is not None:  # tower from a station table + beam-FE modes
        from openfloat.modules.structure.tower_from_table import elastodyn_tower_from_table
        tower = elastodyn_tower_from_table(config["tower_table"], main, bmods, n_nodes=nt, gravity=g, file=deck_file,
                                           default_damping=(tower.fa_damping_pct, tower.ss_damping_pct))
        Lt, tower_bs_ht = tower.flex_length, tower.base_height
    tm = tower_modal(**tower.modal_kwargs(), flex_length=Lt, tower_top_mass=top_mass, n_nodes=nt, gravity=g)

    # reference point, platform and extra bodies
    ref = (np.asarray(config["reference_point"], float) if config["reference_point"] is not None
           else np.array([G("PtfmRefxt", 0.0), G("PtfmRefyt", 0.0), G("PtfmRefzt", 0.0)]))
    plat = config["platform"]
    if plat is not None:
        pm, pcm, pin = plat["mass"], np.asarray(plat["cm"], float), np.diag(plat["inertia"])
    else:
        pm = G("PtfmMass", 0.0)
        pcm = np.array([G("PtfmCMxt", 0.0), G("PtfmCMyt", 0.0), G("PtfmCMzt", 0.0)])
        pin = elastodyn_platform_tensor(*(G(k, 0.0) for k in ("PtfmRIner", "PtfmPIner", "PtfmYIner",
                                                               "PtfmXYIner", "PtfmXZIner", "PtfmYZIner")))
    masses_b, cms_b, in_b = [], [], []
    if pm > 0:
        masses_b.append(pm)
        cms_b.append(pcm)
        in_b.append(pin)
    for i, b in enumerate(config["bodies"]):
        masses_b.append(b["mass"])
        cms_b.append(np.asarray(b["cm"], float))
        in_b.append(body_inertia_tensor(b, file=deck_file, key=f"structure.bodies[{i}]",
                                        lines=context.shared.get("deck_lines", {})))
    if masses_b:
        ptfm_mass, ptfm_cm_abs, ptfm_in = combine_rigid_bodies(masses_b, cms_b, in_b)
    else:
        ptfm_mass, ptfm_cm_abs, ptfm_in = 0.0, ref.copy(), np.zeros((3, 3))

    # geometry
    tilt = np.radians(G("ShftTilt"))
    c1 = np.array([np.cos(tilt), 0.0, np.sin(tilt)])
    apex_n = np.array([0.0, 0.0, G("Twr2Shft")]) + G("OverHang") * c1
    nac_cm = np.array([G("NacCMxn"), G("NacCMyn"), G("NacCMzn")])
    imu = np.array([G("NcIMUxn", 0.0), G("NcIMUyn", 0.0), G("NcIMUzn", 0.0)])
    tower_base = np.array([0.0, 0.0, tower_bs_ht]) - ref
    tw_h = np.concatenate([tm.h, [Lt]])
    phi_fa = np.ascontiguousarray(tm.phi_fa[:, :, 0])
    dphi_fa = np.ascontiguousarray(tm.phi_fa[:, :, 1])
    phi_ss = np.ascontiguousarray(tm.phi_ss[:, :, 0])
    dphi_ss = np.ascontiguousarray(tm.phi_ss[:, :, 1])
    bl_r = np.concatenate([bmods[0].r, [main.blade_flex_length]])
    oop = np.ascontiguousarray(np.stack([b.twisted[0, :, :, 0] for b in bmods]))
    ipm = np.ascontiguousarray(np.stack([b.twisted[1, :, :, 0] for b in bmods]))
    doop = np.ascontiguousarray(np.stack([b.twisted[0, :, :, 1] for b in bmods]))
    dip = np.ascontiguousarray(np.stack([b.twisted[1, :, :, 1] for b in bmods]))
    ax_bl = np.ascontiguousarray(np.stack([b.axred for b in bmods]))
    blade_az = 2 * np.pi * np.arange(nb) / nb
    precone = main.precone_rad()

    # points: masses and active DOF columns
    layout = ek.point_layout(nt, nb, nbn)
    npt = layout["n_points"]
    n = ek.n_dof_for(nb)
    masses = np.zeros(npt)
    act = np.zeros((npt, n), np.int64)
    nact = np.zeros(npt, np.int64)

    def set_act(ip, cols):
        act[ip, :len(cols)] = cols
        nact[ip] = len(cols)

    masses[0] = ptfm_mass
    set_act(0, list(range(6)))
    t0 = layout["tower0"]
    masses[t0:t0 + nt] = tm.mass_den * tm.dh
    for j in range(nt + 1):
        set_act(t0 + j, list(range(10)))
    masses[layout["tower_top"]] = G("YawBrMass")
    masses[layout["nacelle_cm"]] = G("NacMass")
    for key in ("nacelle_cm", "imu"):
        set_act(layout[key], list(range(11)))
    masses[layout["hub_cm"]] = G("HubMass")
    for key in ("hub_cm", "apex"):
        set_act(layout[key], list(range(13)))
    b0 = layout["blade0"]
    for k in range(nb):
        s = b0 + k * (nbn + 1)
        masses[s:s + nbn] = bmods[k].mass_den * bmods[k].dr
        masses[s + nbn] = tip_masses[k]
        cols = list(range(13)) + [13 + 3 * k, 14 + 3 * k, 15 + 3 * k]
        for j in range(nbn + 1):
            set_act(s + j, cols)

    # rigid-body rotational inertias: platform, nacelle, generator, hub
    nac_iner = G("NacYIner") - G("NacMass") * (nac_cm[0] ** 2 + nac_cm[1] ** 2)
    if nac_iner < 0:
        raise DeckError("NacYIner is smaller than NacMass (NacCMxn^2 + NacCMyn^2)", file=str(main_path),
                        key="NacYIner", value=G("NacYIner"), expected=">= NacMass * (NacCMxn^2 + NacCMyn^2)")
    body_frame = np.array([ek.F_P, ek.F_N, -1, ek.F_H], np.int64)
    body_inertia = np.zeros((4, 3, 3))
    body_inertia[0] = ptfm_in
    body_inertia[1, 2, 2] = nac_iner
    body_inertia[2] = G("GenIner") * np.outer(c1, c1)
    body_inertia[3, 0, 0] = G("HubIner")

    # stiffness and damping
    damp = config["structural_damping"]
    K = np.zeros((n, n))
    C = np.zeros((n, n))
    K[6:8, 6:8] = tm.K_fa
    K[8:10, 8:10] = tm.K_ss
    C[6:8, 6:8] = damp * tm.K_fa * (0.01 * tower.fa_damping_pct)[None, :] / (np.pi * tm.freq_fa[:, 0])[None, :]
    C[8:10, 8:10] = damp * tm.K_ss * (0.01 * tower.ss_damping_pct)[None, :] / (np.pi * tm.freq_ss[:, 0])[None, :]
    K[ek.I_YAW, ek.I_YAW] = config["yaw_spring"]
    C[ek.I_YAW, ek.I_YAW] = config["yaw_damping"]
    K[ek.I_DRTR, ek.I_DRTR] = G("DTTorSpr")
    C[ek.I_DRTR, ek.I_DRTR] = G("DTTorDmp")
    for k in range(nb):
        s = 13 + 3 * k
        bm = bmods[k]
        zeta = 0.01 * np.concatenate([blades[k].flap_damping_pct, blades[k].edge_damping_pct])
        K[s:s + 3, s:s + 3] = bm.K
        C[s:s + 3, s:s + 3] = damp * bm.K * zeta[None, :] / (np.pi * bm.freq[:, 0])[None, :]
    q_neutral = np.zeros(n)
    q_neutral[ek.I_YAW] = np.radians(config["yaw_neutral"])

    # DOF switches
    enabled = np.zeros(n, bool)
    over = config["dofs"] or {}

    def on(name):
        v = over.get(name)
        return _flag(main, DOF_FLAGS[name]) if v is None else bool(v)

    for i, name in enumerate(("surge", "sway", "heave", "roll", "pitch", "yaw", "tower_fa1", "tower_fa2",
                              "tower_ss1", "tower_ss2", "nacelle_yaw", "generator", "drivetrain")):
        enabled[i] = on(name)
    for k in range(nb):
        s = 13 + 3 * k
        enabled[s] = on("flap1")
        enabled[s + 1] = on("flap2")
        enabled[s + 2] = on("edge1")
    if ptfm_mass <= 0 and enabled[:6].any():
        raise DeckError("platform DOFs are enabled but the platform has no mass", file=deck_file,
                        key="structure.dofs", expected="PtfmMass > 0 (or structure.platform / bodies) "
                        "or the platform DOFs disabled")

    # initial conditions
    ini = config["initial"] or {}

    def init_val(key, ed_key, default=0.0):
        v = ini.get(key)
        return float(main.get(ed_key, float, default)) if v is None else float(v)

    q0 = np.zeros(n)
    u0 = np.zeros(n)
    q0[:3] = ref + np.array([init_val("surge", "PtfmSurge"), init_val("sway", "PtfmSway"),
                             init_val("heave", "PtfmHeave")])
    q0[3:6] = np.radians([init_val("roll", "PtfmRoll"), init_val("pitch", "PtfmPitch"), init_val("yaw", "PtfmYaw")])
    if enabled[ek.I_FA1]:
        q0[ek.I_FA1] = init_val("tower_fa", "TTDspFA")
    if enabled[ek.I_SS1]:
        q0[ek.I_SS1] = init_val("tower_ss", "TTDspSS")
    q0[ek.I_YAW] = np.radians(init_val("nacelle_yaw", "NacYaw"))
    q0[ek.I_GEAZ] = np.radians(init_val("azimuth", "Azimuth"))
    u0[ek.I_GEAZ] = init_val("rotor_speed", "RotSpeed") * np.pi / 30.0
    oop0, ip0 = init_val("blade_oop", "OoPDefl"), init_val("blade_ip", "IPDefl")
    for k in range(nb):
        s = 13 + 3 * k
        if enabled[s]:
            q0[s] = oop0
        if enabled[s + 2]:
            q0[s + 2] = ip0
    if ini.get("blade_pitch") is not None:
        pitch0 = np.full(nb, np.radians(ini["blade_pitch"]))
    else:
        pitch0 = np.radians([main.get(f"BlPitch({k + 1})", float, 0.0) for k in range(nb)])

    summary = {"model": "elastic", "elastodyn": str(main_path), "tower_file": str(tower_path),
               "blade_files": [str(b) for b in blade_paths], "platform_mass_kg": float(ptfm_mass),
               "tower_mass_kg": float(tm.tower_mass), "rotor_mass_kg": float(rotor_mass),
               "tower_top_mass_kg": float(top_mass), "tower_base_height_m": float(tower_bs_ht),
               "tower_flex_length_m": float(Lt), "enabled_dofs": [d for d, e in zip(dof_names(nb), enabled) if e],
               "notes": list(main.notes)}
    if hasattr(tower, "summary"):
        summary["tower_table"] = tower.summary()
    hub_cm = G("HubCM", 0.0)
    gear_ratio = G("GBRatio")
    fpar = dict(reference_point=ref, tower_base=tower_base, tw_h=tw_h, phi_fa=phi_fa, dphi_fa=dphi_fa,
                ax_fa=tm.axred_fa, phi_ss=phi_ss, dphi_ss=dphi_ss, ax_ss=tm.axred_ss, ptfm_cm=ptfm_cm_abs - ref,
                nac_cm=nac_cm, apex_n=apex_n, imu_n=imu, blade_az=blade_az, precone=precone, bl_r=bl_r, oop=oop,
                ip=ipm, doop=doop, dip=dip, ax_bl=ax_bl, masses=masses, body_inertia=body_inertia,
                shaft_axis_n=c1, K=K, C=C, q_neutral=q_neutral, body_scale=np.ones(body_frame.shape[0]),
                scalars=[float(tilt), hub_cm, hub_rad, gear_ratio, g])
    dims = dict(n=n, nt=nt, nb=nb, nbn=nbn, npt=npt, tower0=layout["tower0"], tower_top=layout["tower_top"],
                apex=layout["apex"], blade0=layout["blade0"], hub_cm=layout["hub_cm"], imu=layout["imu"],
                geaz_enabled=bool(enabled[ek.I_GEAZ]))
    # beams as composite bodies in the mass matrix (elastic_dynamics.assemble_composite): frame,
    # kmax (frame columns), first point, count, first local column, local columns
    groups = [[ek.F_P, 6, t0, nt + 1, ek.I_FA1, 4]]
    for k in range(nb):
        groups.append([ek.F_C0 + nb + k, 13, b0 + k * (nbn + 1), nbn + 1, 13 + 3 * k, 3])
    singles = [layout[k] for k in ("ptfm_cm", "nacelle_cm", "hub_cm", "apex", "imu")]
    ipar = dict(act=act, nact=nact, body_frame=body_frame, groups=np.array(groups, np.int64),
                singles=np.array(singles, np.int64))
    gages, gage_ids = blade_gages(main, bmods, nbn, str(main_path))
    fb, ib, fv, iv, work_layout = pack_params(fpar, ipar, dims)
    check_shapes(fv, iv, dims)
    p = ElasticParams(
        n_blades=nb, n_tower=nt, n_blade_nodes=nbn, layout=layout, reference_point=fv["reference_point"],
        tower_base=fv["tower_base"], tw_h=fv["tw_h"], phi_fa=fv["phi_fa"], dphi_fa=fv["dphi_fa"],
        ax_fa=fv["ax_fa"], phi_ss=fv["phi_ss"], dphi_ss=fv["dphi_ss"], ax_ss=fv["ax_ss"], ptfm_cm=fv["ptfm_cm"],
        nac_cm=fv["nac_cm"], apex_n=fv["apex_n"], imu_n=fv["imu_n"], shaft_axis_n=fv["shaft_axis_n"],
        tilt=float(tilt), hub_cm=hub_cm, blade_az=fv["blade_az"], precone=fv["precone"], hub_rad=hub_rad,
        bl_r=fv["bl_r"], oop=fv["oop"], ip=fv["ip"], doop=fv["doop"], dip=fv["dip"], ax_bl=fv["ax_bl"],
        masses=fv["masses"], act=iv["act"], nact=iv["nact"], body_frame=iv["body_frame"],
        body_inertia=fv["body_inertia"], gear_ratio=gear_ratio, K=fv["K"], C=fv["C"], q_neutral=fv["q_neutral"],
        enabled=enabled, gravity=g, pitch0=pitch0, summary=summary, tower_modal=tm, blade_modal=tuple(bmods),
        fb=fb, ib=ib, work_layout=work_layout, gages=gages, gage_ids=gage_ids,
        shaft_gage=G("ShftGagL", 0.0))
    return p, np.concatenate([q0, u0])


def blade_gages(main, bmods, n_nodes: int, file: str):
    """Blade strain gages of the ElastoDyn file (NBlGages, BldGagNd: nodes 1..BldNodes at the
    element centres r = (J - 1/2) dr): (rows blade, node, cos/sin of the structural twist, dr;
    ids (blade, gage)). With the ElastoDyn node count the gage is node J - 1; otherwise the node
    nearest to the gage radius."""
    ng = main.get("NBlGages", int, 0)
    if ng <= 0:
        return np.zeros((0, 5)), ()
    nodes = main.get("BldGagNd", list)
    n_ed = main.get("BldNodes", int)
    if len(nodes) < ng or any(isinstance(v, bool) or not isinstance(v, (int, float)) or int(v) != v
                              or not 1 <= v <= n_ed for v in nodes[:ng]):
        raise DeckError("BldGagNd must list NBlGages blade nodes in 1..BldNodes", file=file, key="BldGagNd",
                        line=main.keyfile.line_of("BldGagNd"), value=nodes, expected=f"{ng} integers in 1..{n_ed}")
    rows, ids = [], []
    for k, bm in enumerate(bmods):
        for gi, J in enumerate(nodes[:ng], start=1):
            if n_nodes == n_ed:
                j = int(J) - 1
            else:
                j = int(np.argmin(np.abs(bm.r - (J - 0.5) * bm.flex_length / n_ed)))
            rows.append([k, j, np.cos(bm.twist[j]), np.sin(bm.twist[j]), bm.dr[j]])
            ids.append((k + 1, gi))
    return np.array(rows, float), tuple(ids)
