"""The coupling scheduler: builds the module graph from a deck and advances it in time.

One step t -> t + dt (see docs/developer/architecture_as_built.md):
  1. modules with their own discrete / sub-stepped states advance over [t, t+dt] with inputs
     interpolated between the committed inputs at t and a linear extrapolation to t+dt;
  2. the coupled continuous states (the structural DOFs and any module that declares
     derivatives) are integrated with the deck's integrator. Every evaluation of the right-hand
     side is one input-output solve: structure kinematics -> load modules (direct feedthrough) ->
     loads transferred to the structural load ports (displaced positions) -> accelerations from
     (M - sum J^T dF/da J) vdot = f, i.e. acceleration-proportional loads (added mass) are moved
     into the mass matrix instead of being lagged, which keeps light bodies with large added mass
     stable;
  3. the step is committed: outputs at t+dt, on_step_committed of every module, divergence check,
     channels recorded.
"""

from __future__ import annotations

import time as _time
from pathlib import Path
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from openfloat.core.contract import Context, Module, StructuralModule
from openfloat.core.errors import DeckError, SimulationDiverged
from openfloat.core.mesh import LoadMesh, extrapolate_motion, transfer_loads_to_point
from openfloat.glue.integrators import make_integrator
from openfloat.glue.solve import first_out_of_bounds, solve_enabled, store_point_load, subtract_congruence
from openfloat.glue.registry import EVALUATION_ORDER, module_class

_COPY_NODES, _ADD_NODES, _TO_POINT, _TO_PORTS = range(4)   # how a load output reaches its structural input


@dataclass
class ModuleSlot:
    """A module instance with its data (the glue's view of it)."""

    section: str
    module: Module
    p: object
    x: object
    u: dict
    y: dict
    w: object
    n_channels: int = 0
    channel_slice: slice = field(default_factory=lambda: slice(0, 0))
    load_links: list = field(default_factory=list)   # (output port, structural input port)
    motion_links: list = field(default_factory=list)  # (input port, structural output port)
    array_links: list = field(default_factory=list)   # (input port, producer slot, producer output port)
    array_outputs: tuple = ()                          # names of the array (signal) output ports
    load_plan: list = field(default_factory=list)     # (output port, transfer op, input port, point of)
    has_update: bool = False
    has_commit: bool = False
    held: bool = False        # outputs held over the step (simulation.hold_within_step)


@dataclass
class RunResult:
    time: np.ndarray
    data: np.ndarray
    names: list[str]
    units: list[str]
    summary: dict
    wall_time_s: float
    out_file: str | None = None
    diverged: SimulationDiverged | None = None
    aliases: dict = field(default_factory=dict)   # openfloat channel name -> written name (outputs.names)

    def channel(self, name: str) -> np.ndarray:
        """A column by its written name or by its openfloat channel name."""
        if name not in self.names and name in self.aliases:
            name = self.aliases[name]
        return self.data[:, self.names.index(name)]

    def to_dataframe(self):
        import pandas as pd

        df = pd.DataFrame(self.data, columns=self.names)
        df.attrs["units"] = dict(zip(self.names, self.units))
        return df


class Simulation:
    """A deck turned into coupled modules, ready to run."""

    def __init__(self, deck, *, t_max: float | None = None):
        self.deck = deck
        sim = deck.data["simulation"]
        env = deck.data["environment"]
        self.dt = sim["dt"]
        self.t_max = t_max if t_max is not None else sim["t_max"]
        if self.t_max < self.dt:
            raise DeckError("t_max is shorter than one time step", file=str(deck.file), key="simulation.t_max",
                            value=self.t_max, expected=f">= dt = {self.dt} s")
        self.context = Context(deck_file=str(deck.file), deck_dir=str(deck.dir), dt=self.dt, t_max=self.t_max,
                               gravity=env["gravity"], water_density=env["water_density"],
                               water_depth=env["water_depth"], air_density=env["air_density"],
                               shared={"deck_lines": deck.lines, "environment": env})
        self.slots: list[ModuleSlot] = []
        bodies = deck.data.get("bodies") or []
        if bodies:     # several rigid bodies (docs/developer/multibody.md)
            from openfloat.glue.structure_assembly import body_reference_points

            self.context.shared["body_reference_points"] = body_reference_points(bodies)
        order = [s for s in EVALUATION_ORDER if s in deck.data] + \
                [s for s in deck.module_sections() if s not in EVALUATION_ORDER]
        for section in order:
            cfg = deck.data[section]
            cls = module_class(section, cfg["model"], file=str(deck.file))
            mod = cls()
            init = mod.init(cfg, self.context)
            slot = ModuleSlot(section, mod, init.params, init.states, init.inputs, init.outputs, init.workspace)
            slot.has_update = type(mod).update_states is not Module.update_states
            slot.has_commit = type(mod).on_step_committed is not Module.on_step_committed
            slot.held = section in sim["hold_within_step"]
            self.slots.append(slot)
            if isinstance(mod, StructuralModule):
                self.context.shared["platform_reference_point"] = cfg.get("reference_point", np.zeros(3))
                if bodies:
                    self.context.shared["body_reference_points"]["platform"] = \
                        self.context.shared["platform_reference_point"]
        structural = [s for s in self.slots if isinstance(s.module, StructuralModule)]
        if len(structural) != 1:
            raise DeckError("exactly one structural module is needed", file=str(deck.file), key="structure",
                            value=len(structural), expected="1")
        self.structure = structural[0]
        if bodies:
            from openfloat.glue.structure_assembly import assemble

            assemble(self.structure, bodies, self.context, deck)
        self.loaders = [s for s in self.slots if s is not self.structure]
        self._wire()
        self.integrator = make_integrator(sim["integrator"], **(
            {"rho_inf": sim["rho_inf"], "jacobian_refresh": sim["jacobian_refresh"], "rtol": sim["newton_rtol"],
             "atol": sim["newton_atol"], "azimuth_index": self._rotor_azimuth_state(),
             "azimuth_sectors": sim["jacobian_azimuth_sectors"]}
            if sim["integrator"] == "generalized_alpha" else {}))
        self._build_channels()
        self.n_eval = 0
        self.n_partial = 0      # re-solves that reused some load modules' outputs (part of n_eval)
        self._predicted: dict[str, dict] = {}   # per module: motion buffers of _advance_discrete

    # ---- wiring ---------------------------------------------------------------------------
    def _wire(self) -> None:
        """Connect ports by their declared names.

        A load output is summed into the structural load input it names: node by node when that
        input has as many nodes, else transferred onto the input's single node at the displaced
        position of the structural motion output the input pairs with (``connect`` of the
        structural port, default ``platform``). Acceleration Jacobians are only taken on
        single-node inputs.
        """
        st = self.structure
        st_out = {p.name: p for p in st.module.output_ports}
        st_in = {p.name: p for p in st.module.input_ports}
        for slot in self.loaders:
            for port in slot.module.input_ports:
                if port.kind == "motion":
                    src = port.connect or port.name
                    if src not in st_out:
                        raise DeckError(f"module '{slot.section}' needs motion '{src}' that the structure "
                                        f"does not provide", file=str(self.deck.file), key=slot.section,
                                        expected="one of " + ", ".join(st_out))
                    slot.motion_links.append((port.name, src))
                    slot.u[port.name] = st.y[src]
            for port in slot.module.output_ports:
                if port.kind == "load" and port.node_ports:
                    from openfloat.glue.structure_assembly import node_ports_link

                    slot.load_links.append(node_ports_link(slot, port, st, st_in, self.deck))
                elif port.kind == "load":
                    dst = port.connect or port.name
                    if dst not in st_in:
                        raise DeckError(f"module '{slot.section}' produces loads '{dst}' that the structure "
                                        f"cannot take", file=str(self.deck.file), key=slot.section,
                                        expected="one of " + ", ".join(st_in))
                    target = st.u[dst]
                    nodewise = target.n_nodes > 1 and slot.y[port.name].n_nodes == target.n_nodes
                    point_of = st_in[dst].connect or "platform"
                    slot.load_links.append((port.name, dst, nodewise, point_of))
        self._wire_arrays()
        self._load_ports = [name for name in st_in if st_in[name].kind == "load"]
        self._target_ports = sorted({d for slot in self.loaders for link in slot.load_links
                                     for d in (link[1] if isinstance(link[1], tuple) else (link[1],))})
        self._point_ports = [name for name in self._target_ports if st.u[name].n_nodes == 1]
        self._point_loads = {name: np.zeros(6) for name in self._load_ports}
        self._plan_load_transfer()
        self._multi = None
        if any(op == _TO_PORTS for slot in self.loaders for _, op, _, _ in slot.load_plan):
            from openfloat.glue.structure_assembly import NodePortLoads

            self._multi = NodePortLoads()
        self._acc_jac = {name: np.zeros((6, 6)) for name in self._load_ports}
        identity = getattr(st.module, "load_port_jacobian_is_identity", None)
        self._identity_jac = {name: bool(identity(name, st.p)) if identity else False for name in self._load_ports}
        n = st.module.n_dof
        self._ydot = np.zeros(2 * n)
        self._vdot = np.zeros(n)
        self._M_eff = np.zeros((n, n))
        self._solve_work = np.zeros((n, n + 1))
        self._enabled = np.ascontiguousarray(st.module.enabled_dofs(st.p), dtype=np.bool_)
        limits = st.module.state_limits(st.p) if hasattr(st.module, "state_limits") else None
        self._limits = np.zeros(0) if limits is None else np.ascontiguousarray(limits, dtype=float)

    def _plan_load_transfer(self) -> None:
        """Per load module, how each load output reaches its structural input (fixed by the wiring):
        the first node-by-node contribution to an input is copied and later ones added; point
        transfers accumulate into a 6-vector per single-node input, stored into it at the end."""
        st = self.structure
        seen = set()
        for slot in self.loaders:
            slot.load_plan = []
            for oport, dst, nodewise, point_of in slot.load_links:
                if isinstance(dst, tuple):
                    op = _TO_PORTS
                elif nodewise:
                    op = _ADD_NODES if dst in seen else _COPY_NODES
                    seen.add(dst)
                elif st.u[dst].n_nodes == 1:
                    op = _TO_POINT
                else:
                    raise DeckError(f"module '{slot.section}' output '{oport}' has {slot.y[oport].n_nodes} nodes and "
                                    f"cannot be mapped onto the structure's '{dst}' ({st.u[dst].n_nodes} nodes)",
                                    file=str(self.deck.file), key=slot.section,
                                    expected=f"{st.u[dst].n_nodes} nodes (node by node) or a single-node input")
                slot.load_plan.append((oport, op, dst, point_of))

    def _wire_arrays(self) -> None:
        """Array ports (control signals, wind, ...) connect an input to the output of the same name
        (or its ``connect``) of exactly one other module. Producers are evaluated before consumers in
        each input-output solve (registry.EVALUATION_ORDER); the structure, evaluated first, sees its
        array inputs from the previous solve (held signals such as generator torque)."""
        producers: dict[str, ModuleSlot] = {}
        self._slot_of = {slot.section: slot for slot in self.slots}
        for slot in self.slots:
            slot.array_outputs = tuple(port.name for port in slot.module.output_ports if port.kind == "array")
            for port in slot.module.output_ports:
                if port.kind == "array":
                    if port.name in producers:
                        raise DeckError(f"two modules produce '{port.name}'", file=str(self.deck.file),
                                        key=slot.section, expected="one producer per signal")
                    producers[port.name] = slot
        for slot in self.slots:
            for port in slot.module.input_ports:
                if port.kind != "array":
                    continue
                src = port.connect or port.name
                if src not in producers:
                    if slot.u.get(port.name) is not None:
                        continue   # optional input with a default the module provided
                    raise DeckError(f"module '{slot.section}' needs '{src}' that no module provides",
                                    file=str(self.deck.file), key=slot.section,
                                    expected="a module section that produces it")
                producer = producers[src]
                slot.array_links.append((port.name, producer, src))
                slot.u[port.name] = producer.y[src]

    def _build_channels(self) -> None:
        names, units = ["Time"], ["s"]
        k = 1
        for slot in self.slots:
            specs = slot.module.channels(slot.p)
            slot.n_channels = len(specs)
            slot.channel_slice = slice(k, k + len(specs))
            k += len(specs)
            names += [c.name for c in specs]
            units += [c.unit for c in specs]
        outputs = self.deck.data["outputs"]
        wanted = outputs["channels"]
        self.unavailable: list[str] = []
        if wanted is not None:
            exact = {n: i for i, n in reversed(list(enumerate(names)))}
            lower = {n.lower(): i for i, n in reversed(list(enumerate(names)))}
            asked = [c for c in wanted if c != "Time"]
            found = [exact.get(c, lower.get(c.lower())) for c in asked]     # OpenFAST: case-insensitive
            missing = [c for c, i in zip(asked, found) if i is None]
            if missing and outputs.get("unavailable", "error") == "error":
                from openfloat.core.errors import did_you_mean

                raise DeckError(f"unknown output channel '{missing[0]}'{did_you_mean(missing[0], names)}",
                                file=str(self.deck.file), key="outputs.channels",
                                line=self.deck.lines.get("outputs.channels"), value=missing[0],
                                expected="a channel the modules provide")
            renamed = {k.lower(): v for k, v in (outputs.get("names") or {}).items()}
            self.unavailable = [renamed.get(c.lower(), c) for c in missing]    # as the deck asked for them
            self._select = np.array([0] + [i for i in found if i is not None], dtype=int)
        else:
            self._select = np.arange(len(names))
        self._all_names, self._all_units = names, units
        # written names (outputs.names: channel -> name in the .out, summary.json, DataFrame)
        rename = {k.lower(): v for k, v in (outputs.get("names") or {}).items()}
        self.channel_names = [names[i] for i in self._select]
        self.names = [rename.get(n.lower(), n) for n in self.channel_names]
        for j, w in enumerate(self.names):
            if w != self.channel_names[j] and any(w.lower() == n.lower() for k, n in enumerate(self.channel_names)
                                                  if k != j):
                ch = self.channel_names[j]
                raise DeckError(f"outputs.names writes '{ch}' as '{w}', the name of another channel written",
                                file=str(self.deck.file), key=f"outputs.names.{ch}",
                                line=self.deck.lines.get("outputs.names"), value=w,
                                expected="a name no other channel has")
        self.units = [units[i] for i in self._select]
        self._row = np.zeros(len(names))

    # ---- the input-output solve -----------------------------------------------------------
    def _rotor_azimuth_state(self) -> int | None:
        """Index of the rotor azimuth (the structure's state ``GeAz``) in the coupled state, if there is one."""
        st = self.structure
        names = list(st.module.state_names(st.p))
        return names.index("GeAz") if names.count("GeAz") == 1 else None

    def _set_states(self, y: np.ndarray) -> None:
        st = self.structure
        n = st.x.x.size
        st.x.x = y[:n]

    def rhs(self, t: float, y: np.ndarray, commit: bool = False, keep: frozenset = frozenset(),
            reuse: tuple | None = None) -> np.ndarray:
        """dy/dt of the coupled continuous states: one input-output solve (returns a new array).

        With ``commit`` the structural motion meshes are refreshed with the solved accelerations
        (needed for outputs; loads never depend on them: acceleration-linear loads are Jacobians).
        Load modules named in ``keep`` are not evaluated: their outputs of the last evaluation at
        the same (t, y) and inputs are reused (the re-solve after a commit, :meth:`_resolve_committed`).
        ``reuse = (changed, before)`` decides that per module as the solve goes (see there)."""
        self.n_eval += 1
        st = self.structure
        stm = st.module
        self._set_states(y)
        for name, producer, src in st.array_links:
            st.u[name] = producer.y[src]
        st_y = stm.calc_output(t, st.u, st.p, st.x, st.w)
        st_u = st.u
        point_loads = self._point_loads
        for name in self._point_ports:
            point_loads[name].fill(0.0)
        jac = {}
        if self._multi is not None:
            self._multi.start()
        fresh = None if reuse is None else set(reuse[0])   # sections whose outputs may differ from `before`
        self._kept = 0
        for slot in self.loaders:
            if (slot.held and not commit) or slot.section in keep or (
                    fresh is not None and slot.section not in fresh and not self._inputs_changed(slot, fresh,
                                                                                               reuse[1])):
                out = slot.y                  # loose coupling (outputs of the committed step) or unchanged
                if fresh is not None:
                    self._kept += 1
            else:
                if fresh is not None:
                    fresh.add(slot.section)
                for name, producer, src in slot.array_links:
                    slot.u[name] = producer.y[src]
                out = slot.module.calc_output(t, slot.u, slot.p, slot.x, slot.w)
                slot.y = out
            for oport, op, dst, point_of in slot.load_plan:
                lm = out[oport]
                if op == _TO_POINT:
                    transfer_loads_to_point(lm.position, lm.force, lm.moment, st_y[point_of].position[0],
                                            point_loads[dst])
                elif op == _COPY_NODES:
                    target = st_u[dst]
                    np.copyto(target.force, lm.force)
                    np.copyto(target.moment, lm.moment)
                elif op == _TO_PORTS:      # one node per body (docs/developer/multibody.md)
                    self._multi.add(lm, dst, point_of, st_y, point_loads)
                    continue
                else:
                    target = st_u[dst]
                    target.force += lm.force
                    target.moment += lm.moment
                A = lm.acc_jacobian
                if A is not None:
                    if dst not in jac:
                        jac[dst] = A
                    else:
                        if jac[dst] is not self._acc_jac[dst]:
                            np.copyto(self._acc_jac[dst], jac[dst])
                            jac[dst] = self._acc_jac[dst]
                        jac[dst] += A
        for name in self._point_ports:
            target = st_u[name]
            store_point_load(point_loads[name], target.force, target.moment)
        M, f = stm.mass_and_forces(t, st_u, st.p, st.x, st.w)
        M_eff = M
        if jac:
            M_eff = self._M_eff
            np.copyto(M_eff, M)
            for name, A in jac.items():
                if self._identity_jac[name]:
                    M_eff -= A
                else:
                    subtract_congruence(M_eff, stm.load_port_jacobian(name, st.p, st.x, st.w), A)
        if self._multi is not None and self._multi.pending:
            if M_eff is M:
                M_eff = self._M_eff
                np.copyto(M_eff, M)
            self._multi.subtract(M_eff, stm, st)
        vdot = self._vdot
        if not solve_enabled(M_eff, f, self._enabled, self._solve_work, vdot):
            raise SimulationDiverged(time=t, module=st.section, state="mass matrix", value="singular",
                                     detail="the structural mass matrix with added mass is singular")
        np.copyto(st.w.vdot, vdot)
        if commit:
            stm.calc_output(t, st_u, st.p, st.x, st.w)   # motion meshes now carry the solved accelerations
        n = stm.n_dof
        ydot = np.empty(2 * n)
        stm.qdot(st.p, st.x, ydot[:n])
        ydot[n:] = vdot
        return ydot

    # ---- time loop -------------------------------------------------------------------------
    def run(self, *, out_file: str | None = None, progress: Callable[[float, float], None] | None = None,
            description: str = "", checkpoint_every: float | None = None,
            checkpoint_file: str | None = None, restart: str | None = None) -> RunResult:
        """Run to t_max. With ``checkpoint_every`` [s] write ``checkpoint_file`` periodically; with
        ``restart`` continue from such a file (same deck), reproducing the uninterrupted run."""
        from openfloat.glue.checkpoint import deck_hash, load_checkpoint, save_checkpoint
        from openfloat.io.out_file import OutWriter

        dt, t_max = self.dt, self.t_max
        n_steps = int(round(t_max / dt))
        every = self.deck.data["simulation"]["output_every"]
        n_rows = n_steps // every + 1
        data = np.empty((n_rows, len(self.names)))
        st = self.structure
        dhash = deck_hash(self.deck.data) if (checkpoint_every or restart) else ""
        if restart:
            ck = load_checkpoint(restart, dhash)
            n0, t, y, ydot = ck["n"], ck["t"], ck["y"], ck["ydot"]
            self.integrator = ck["integrator"]
            for slot, x in zip(self.slots, ck["states"]):
                slot.x = x
            self.n_eval = ck["n_eval"]
            self.n_partial = ck.get("n_partial", 0)
            row = len(ck["data"])
            data[:row] = ck["data"]
            self.rhs(t, y, commit=True)   # rebuild workspaces at the restored state (pure)
        else:
            n0, t = 0, 0.0
            y = st.x.x.copy()
            ydot = self.rhs(t, y, commit=True)
            if self._commit(t, y):                # first commit: modules start their states, full re-solve
                ydot = self.rhs(t, y, commit=True)
            data[0] = self._record(t)
            row = 1
            self.integrator.start(self.rhs, t, y, ydot)
        if self.unavailable:
            import warnings

            warnings.warn(f"{len(self.unavailable)} requested output channel(s) no module provides, not written: "
                          + ", ".join(self.unavailable), stacklevel=2)
        t_start = self.deck.data["outputs"].get("t_start", 0.0) - 1e-6 * dt   # OpenFAST: rows with t >= TStart
        writer = OutWriter(out_file, self.names, self.units, description) if out_file else None
        if writer:
            for r in range(row):
                if data[r, 0] >= t_start:
                    writer.append(data[r])
        ck_steps = max(1, int(round(checkpoint_every / dt))) if checkpoint_every else 0
        if ck_steps and not checkpoint_file:
            checkpoint_file = str(Path(out_file).with_suffix(".chkp")) if out_file else "openfloat.chkp"
        wall0 = _time.perf_counter()
        diverged = None
        try:
            for n in range(n0 + 1, n_steps + 1):
                self._advance_discrete(t, dt)
                y_new, _ = self.integrator.step(self.rhs, t, y, dt, ydot)
                t = n * dt
                self._check(t, y_new)
                y = y_new
                ydot = self.rhs(t, y, commit=True)
                before = self._array_outputs_before_commit()
                changed = self._commit(t, y)
                if changed:
                    ydot = self._resolve_committed(t, y, changed, before)
                if n % every == 0:
                    data[row] = self._record(t)
                    if writer and t >= t_start:
                        writer.append(data[row])
                    row += 1
                if ck_steps and n % ck_steps == 0 and n < n_steps:
                    save_checkpoint(checkpoint_file, {
                        "deck_hash": dhash, "n": n, "t": t, "y": y.copy(), "ydot": ydot.copy(),
                        "integrator": self.integrator, "states": [slot.x for slot in self.slots],
                        "n_eval": self.n_eval, "n_partial": self.n_partial, "data": data[:row].copy()})
                if progress is not None and (n % 200 == 0 or n == n_steps):
                    progress(t, t_max)
        except SimulationDiverged as exc:
            diverged = exc
        finally:
            if writer:
                writer.close()
        wall = _time.perf_counter() - wall0
        data = data[:row]
        summary = self._summary(data, wall, t, diverged)
        if ck_steps:
            summary["checkpoint_file"] = checkpoint_file
        for slot in self.slots:
            slot.module.end(slot.p, slot.x, slot.w)
        return RunResult(data[:, 0], data, self.names, self.units, summary, wall,
                         str(out_file) if out_file else None, diverged,
                         aliases=dict(zip(self.channel_names, self.names)))

    def _advance_discrete(self, t: float, dt: float) -> None:
        """Advance modules with their own (sub-stepped, discrete) states over [t, t+dt].

        Their motion inputs over the step are predicted from the committed motion at t by a Taylor
        expansion with the solved accelerations (core.mesh.extrapolate_motion), so sub-stepping
        modules see a smooth fairlead motion rather than a held one.
        """
        for slot in self.loaders:
            if not slot.has_update:
                continue
            committed = {name: slot.u[name] for name, _ in slot.motion_links}
            predicted = self._predicted.get(slot.section)
            if predicted is None:        # buffers of the predicted motion, fully rewritten by u_of_t
                predicted = self._predicted[slot.section] = {name: mm.copy() for name, mm in committed.items()}
            u_pred = dict(slot.u)
            u_pred.update(predicted)

            def u_of_t(tau, _c=committed, _p=predicted, _u=u_pred, _t0=t):
                h = tau - _t0
                for name, mm in _c.items():
                    pm = _p[name]
                    extrapolate_motion(mm.position, mm.orientation, mm.velocity, mm.angular_velocity,
                                       mm.acceleration, mm.angular_acceleration, h, pm.position,
                                       pm.orientation, pm.velocity, pm.angular_velocity)
                    pm.acceleration[:] = mm.acceleration
                    pm.angular_acceleration[:] = mm.angular_acceleration
                return _u
            slot.x = slot.module.update_states(t, dt, u_of_t, slot.p, slot.x, slot.w)

    def _commit(self, t: float, y: np.ndarray) -> list[str]:
        """on_step_committed of every module; the sections whose outputs it changed (re-solve needed)."""
        changed = []
        for slot in self.slots:
            if slot.has_commit:
                slot.x = slot.module.on_step_committed(t, slot.u, slot.y, slot.p, slot.x, slot.w)
                if slot.module.outputs_changed_at_commit(slot.p, slot.x, slot.w):
                    changed.append(slot.section)
        return changed

    def _array_outputs_before_commit(self) -> dict:
        """The array outputs (signals) of the modules that act at a commit, as bytes (exact copies)."""
        return {(slot.section, name): np.asarray(slot.y[name]).tobytes()
                for slot in self.slots if slot.has_commit for name in slot.array_outputs}

    def _resolve_committed(self, t: float, y: np.ndarray, changed: list[str], before: dict) -> np.ndarray:
        """Re-solve the committed step after on_step_committed changed outputs of ``changed``.

        A load module's outputs are a function of (t, its inputs, its states) and do not depend on
        the structural accelerations (contract), so only the changed modules and the modules one of
        whose array inputs now differs from its value in the commit evaluation are evaluated again
        (decided in evaluation order as the solve goes: producers come first); the others keep the
        outputs of the commit evaluation at the same (t, y). Signals are compared bit for bit
        (``before``: the array outputs of the modules that act at a commit, before it); a module
        evaluated again without such a copy counts as changed. A controller sample that changes the
        generator torque but not the blade pitch thus costs one structural solve, not an aero one.
        """
        ydot = self.rhs(t, y, commit=True, reuse=(frozenset(changed), before))
        self.n_partial += bool(self._kept)
        return ydot

    @staticmethod
    def _inputs_changed(slot: ModuleSlot, fresh: set, before: dict) -> bool:
        """Whether an array input of ``slot`` comes from a module evaluated again (or changed at the
        commit) in this re-solve with a value other than ``before``'s (bit for bit)."""
        for _, producer, src in slot.array_links:
            if producer.section in fresh:
                old = before.get((producer.section, src))
                if old is None or np.asarray(producer.y[src]).tobytes() != old:
                    return True
        return False

    def _record(self, t: float) -> np.ndarray:
        row = self._row
        row[0] = t
        for slot in self.slots:
            if slot.n_channels:
                slot.module.record(t, slot.u, slot.y, slot.p, slot.x, slot.w, row[slot.channel_slice])
        return row[self._select]

    def _check(self, t: float, y: np.ndarray) -> None:
        i = first_out_of_bounds(y, self._limits)
        if i < 0:
            return
        st = self.structure
        names = st.module.state_names(st.p)
        name = names[i] if i < len(names) else f"x[{i}]"
        if not np.isfinite(y[i]):
            raise SimulationDiverged(time=t, module=st.section, state=name, value=float(y[i]),
                                     detail="non-finite state; reduce dt or use generalized_alpha")
        raise SimulationDiverged(time=t, module=st.section, state=name, value=float(y[i]),
                                 detail=f"|value| exceeds {self._limits[i]:g}; reduce dt or check the deck")

    def _summary(self, data: np.ndarray, wall: float, t_end: float, diverged) -> dict:
        channels = {}
        for j, name in enumerate(self.names):
            col = data[:, j]
            channels[name] = {"unit": self.units[j], "mean": float(col.mean()), "std": float(col.std()),
                              "min": float(col.min()), "max": float(col.max())}
        summary = {"case": self.deck.name, "deck": str(self.deck.file), "dt_s": self.dt,
                   "t_end_s": t_end, "t_max_s": self.t_max, "wall_time_s": wall,
                   "sim_to_wall": (t_end / wall) if wall > 0 else None,
                   "integrator": self.integrator.name, "rhs_evaluations": self.n_eval,
                   "rhs_partial_evaluations": self.n_partial,
                   "completed": diverged is None, "channels": channels}
        if self.unavailable:
            summary["unavailable_channels"] = list(self.unavailable)
        if self.deck.data["outputs"].get("t_start", 0.0) > 0:
            summary["out_file_t_start_s"] = self.deck.data["outputs"]["t_start"]
        if hasattr(self.integrator, "stats"):
            summary["integrator_stats"] = self.integrator.stats()
        if diverged is not None:
            summary["diverged"] = {"time_s": diverged.time, "module": diverged.module,
                                   "state": diverged.state, "value": diverged.value, "message": str(diverged)}
        for slot in self.slots:
            summary.update(slot.module.summary(slot.p, slot.x, slot.w))
        return summary
