"""Mooring module (contract adapter): taut tendons between the platform and the seabed."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from openfloat.core.channels import ChannelSpec
from openfloat.core.contract import Context, Module, ModuleInit, PortSpec, States
from openfloat.core.errors import DeckError
from openfloat.core.mesh import LoadMesh
from openfloat.modules.mooring.config import SCHEMA
from openfloat.modules.mooring.tendon import tendon_loads, tendon_step_stats


@dataclass(frozen=True)
class TendonParams:
    fairlead_body: np.ndarray   # (n,3) offsets from the platform reference point, body frame
    anchors: np.ndarray         # (n,3)
    L0: np.ndarray
    EA: np.ndarray
    w_sub: np.ndarray           # submerged weight per length [N/m]
    mbl: np.ndarray             # NaN where not given
    break_time: np.ndarray      # inf where not given
    break_tension: np.ndarray   # inf where not given


@dataclass
class TendonWork:
    loads: LoadMesh
    fair_ten: np.ndarray
    anch_ten: np.ndarray
    slack: np.ndarray
    new_slack: np.ndarray
    broke: np.ndarray
    broke_at_commit: bool = False   # a tendon broke at the last commit


@dataclass
class TendonEvents:
    intact: np.ndarray
    was_slack: np.ndarray
    slack_events: int = 0
    slack_steps: int = 0
    max_fair: np.ndarray = None
    min_fair: np.ndarray = None
    log: list = field(default_factory=list)


class TendonMooring(Module):
    name = "mooring"
    input_ports = (PortSpec("platform", "motion", 1, connect="platform"),)
    output_ports = (PortSpec("fairlead_loads", "load", connect="platform_loads",
                             description="tendon forces on the body at the fairleads"),)
    config_schema = SCHEMA

    def init(self, config: dict, context: Context) -> ModuleInit:
        ref = np.asarray(context.shared.get("platform_reference_point", np.zeros(3)), float)
        rows = []
        for i, t in enumerate(config["tendons"]):
            key = f"mooring.tendons[{i}]"
            fl, an = t["fairlead"], t["anchor"]
            if an[2] < -context.water_depth - 1e-6:
                raise _err(context, key + ".anchor", "anchor below the seabed", an[2],
                           f">= -{context.water_depth} m (water depth)")
            if fl[2] <= an[2]:
                raise _err(context, key + ".fairlead", "fairlead is not above its anchor", fl.tolist(),
                           f"fairlead z > anchor z = {an[2]} m")
            if t["unstretched_length"] > context.water_depth:
                raise _err(context, key + ".unstretched_length", "tendon longer than the water depth",
                           t["unstretched_length"], f"<= {context.water_depth} m")
            area = np.pi * t["diameter"] ** 2 / 4.0
            w_sub = (t["mass_per_length"] - context.water_density * area) * context.gravity
            for h in t["headings_deg"]:
                c, s = np.cos(np.radians(h)), np.sin(np.radians(h))
                Rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
                nan = np.nan
                rows.append((Rz @ fl - ref, Rz @ an, t["unstretched_length"], t["ea"], w_sub,
                             t["mbl"] if t["mbl"] is not None else nan,
                             t["break_time"] if t["break_time"] is not None else np.inf,
                             t["break_tension"] if t["break_tension"] is not None else np.inf))
        cols = list(zip(*rows))
        p = TendonParams(np.array(cols[0]), np.array(cols[1]), *(np.array(c, float) for c in cols[2:]))
        n = len(rows)
        w = TendonWork(LoadMesh.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n, dtype=np.bool_),
                       np.zeros(n, dtype=np.bool_), np.zeros(n, dtype=np.bool_))
        xd = TendonEvents(np.ones(n, dtype=np.bool_), np.zeros(n, dtype=np.bool_),
                          max_fair=np.full(n, -np.inf), min_fair=np.full(n, np.inf))
        return ModuleInit(p, States(xd=xd), {"platform": None}, {"fairlead_loads": w.loads}, w)

    def calc_output(self, t, u, p, x, w):
        mm = u["platform"]
        loads = w.loads
        tendon_loads(mm.position[0], mm.orientation[0], p.fairlead_body, p.anchors, p.L0, p.EA,
                     p.w_sub, x.xd.intact, loads.position, loads.force, w.fair_ten, w.anch_ten, w.slack)
        return {"fairlead_loads": loads}

    def on_step_committed(self, t, u, y, p, x, w):
        ev = x.xd
        n_new, n_broke = tendon_step_stats(t, w.fair_ten, ev.intact, w.slack, ev.was_slack, ev.max_fair,
                                           ev.min_fair, p.break_time, p.break_tension, w.new_slack, w.broke)
        if w.slack.any():
            ev.slack_steps += 1
        if n_new:
            ev.slack_events += n_new
            for i in np.flatnonzero(w.new_slack):
                if len(ev.log) < 1000:
                    ev.log.append({"time": t, "event": "slack", "line": int(i + 1)})
        w.broke_at_commit = bool(n_broke)
        if n_broke:
            for i in np.flatnonzero(w.broke):
                ev.intact[i] = False
                ev.log.append({"time": t, "event": "break", "line": int(i + 1),
                               "tension_n": float(w.fair_ten[i])})
        return x

    def outputs_changed_at_commit(self, p, x, w):
        """True right after a tendon broke at the commit (its load is then 0 at this step already)."""
        return w.broke_at_commit

    def channels(self, p):
        n = len(p.L0)
        return ([ChannelSpec(f"FAIRTEN{i + 1}", "N", f"fairlead tension of tendon {i + 1}") for i in range(n)]
                + [ChannelSpec(f"ANCHTEN{i + 1}", "N", f"anchor tension of tendon {i + 1}") for i in range(n)])

    def record(self, t, u, y, p, x, w, out):
        n = len(p.L0)
        out[:n] = w.fair_ten
        out[n:2 * n] = w.anch_ten

    def summary(self, p, x, w):
        ev = x.xd
        lines = []
        for i in range(len(p.L0)):
            entry = {"line": i + 1, "max_tension_n": float(ev.max_fair[i]),
                     "min_tension_n": float(ev.min_fair[i]) if np.isfinite(ev.min_fair[i]) else None,
                     "broken": bool(not ev.intact[i])}
            if np.isfinite(p.mbl[i]):
                entry["safety_factor"] = float(p.mbl[i] / ev.max_fair[i]) if ev.max_fair[i] > 0 else None
            lines.append(entry)
        return {"mooring": {"lines": lines, "slack_events": ev.slack_events,
                            "steps_with_slack_line": ev.slack_steps,
                            "any_slack": ev.slack_events > 0, "events": ev.log}}


def _err(context: Context, key: str, msg: str, value, expected: str) -> DeckError:
    lines = context.shared.get("deck_lines", {})
    return DeckError(msg, file=context.deck_file, key=key, line=lines.get(key) or lines.get(key.rsplit(".", 1)[0]),
                     value=value, expected=expected)
