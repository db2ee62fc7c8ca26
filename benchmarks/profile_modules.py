"""Per-module, per-verb wall-time profile of a coupled run (issue 19): where one time step goes.

Each module's verbs (``calc_output``, ``update_states``, ``on_step_committed``, ``record`` and the
structure's ``mass_and_forces``) and the glue's own calls (integrator step, input-output solve, commit)
are wrapped with a timer on the instance (no code of the package is changed); the rest of the time loop is
the Python glue.  The table gives calls per step and microseconds per call / per step.  The clock is the
thread's CPU time (``time.thread_time``, ~0.3 us per reading; the machine is shared, wall time then
counts other processes) or with ``--clock wall`` ``perf_counter``; the loop total is on the same clock.

    python benchmarks/profile_modules.py DECK [--tmax 60] [--dt DT] [--set section.key=value ...]
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import time  # noqa: E402
from collections import defaultdict  # noqa: E402

VERBS = ("calc_output", "update_states", "on_step_committed", "record", "mass_and_forces")


class Timers:
    """Accumulated wall time and call counts per (owner, verb)."""

    def __init__(self, clock=time.thread_time):
        self.t = defaultdict(float)
        self.n = defaultdict(int)
        self.clock = clock
        self.loop_start = None

    def wrap(self, owner, key, fn):
        t, n, clock = self.t, self.n, self.clock

        def timed(*args, **kw):
            c0 = clock()
            try:
                return fn(*args, **kw)
            finally:
                t[key] += clock() - c0
                n[key] += 1
        return timed


def instrument(sim, timers: Timers) -> None:
    """Wrap the verbs of every module of ``sim`` and the glue's rhs / integrator step / commit."""
    for slot in sim.slots:
        for verb in VERBS:
            fn = getattr(slot.module, verb, None)
            if fn is not None:
                setattr(slot.module, verb, timers.wrap(slot.module, (slot.section, verb), fn))
    sim.rhs = timers.wrap(sim, ("glue", "rhs (input-output solve, total)"), sim.rhs)
    advance = timers.wrap(sim, ("glue", "advance discrete (total)"), sim._advance_discrete)
    started = []

    def first_in_loop(*args):        # the time loop starts: forget the calls of the initial solve
        if not started:
            started.append(True)
            timers.t.clear()
            timers.n.clear()
            timers.loop_start = timers.clock()
        return advance(*args)
    sim._advance_discrete = first_in_loop
    sim._commit = timers.wrap(sim, ("glue", "commit (total)"), sim._commit)
    sim._record = timers.wrap(sim, ("glue", "record (total)"), sim._record)
    integ = sim.integrator
    integ.step = timers.wrap(integ, ("glue", "integrator step (total)"), integ.step)


def profile(deck, *, t_max: float, overrides: dict | None = None, clock: str = "cpu") -> tuple:
    """Run ``deck`` for ``t_max`` seconds instrumented; returns (timers, loop time, steps, summary)."""
    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import load_deck

    d = load_deck(deck, overrides=overrides)
    sim = Simulation(d, t_max=t_max)
    timers = Timers(time.thread_time if clock == "cpu" else time.perf_counter)
    instrument(sim, timers)
    r = sim.run()
    loop = timers.clock() - timers.loop_start
    steps = round(t_max / r.summary["dt_s"])
    return timers, loop, steps, r.summary


def table(timers: Timers, wall: float, steps: int, summary: dict, title: str) -> str:
    """A markdown table: module, verb, calls/step, us/call, us/step, % of the time loop."""
    rows = [f"**{title}**: {steps} steps of {summary['dt_s']:g} s, time loop {wall:.2f} s "
            f"({steps * summary['dt_s'] / wall:.1f}x real time), {wall / steps * 1e6:.0f} us per step; "
            f"rhs evaluations per step {summary['rhs_evaluations'] / steps:.2f}"
            + (f", Newton iterations per step {summary['integrator_stats']['newton_iterations_per_step']:.2f}"
               if summary.get("integrator_stats") else ""),
            "", "| module | call | calls/step | us/call | us/step | % of loop |", "|---|---|---:|---:|---:|---:|"]
    module_total = 0.0
    for (owner, verb), tt in sorted(timers.t.items(), key=lambda kv: (kv[0][0] == "glue", -kv[1])):
        n = timers.n[(owner, verb)]
        if owner != "glue" and verb != "record":
            module_total += tt
        rows.append(f"| {owner} | {verb} | {n / steps:.2f} | {tt / max(n, 1) * 1e6:.1f} | {tt / steps * 1e6:.1f} "
                    f"| {100 * tt / wall:.1f} |")
    rec = sum(tt for (o, v), tt in timers.t.items() if v == "record" and o != "glue")
    glue = wall - module_total - rec
    rows.append(f"| glue | Python glue (loop minus module verbs and records) | | | {glue / steps * 1e6:.1f} "
                f"| {100 * glue / wall:.1f} |")
    return "\n".join(rows)


def main() -> None:
    import yaml

    ap = argparse.ArgumentParser()
    ap.add_argument("deck")
    ap.add_argument("--tmax", type=float, default=60.0)
    ap.add_argument("--warmup", type=float, default=2.0)
    ap.add_argument("--clock", choices=("cpu", "wall"), default="cpu")
    ap.add_argument("--set", action="append", default=[], help="section.key=value (YAML value) override")
    a = ap.parse_args()
    over: dict = {}
    for item in a.set:
        key, val = item.split("=", 1)
        node = over
        parts = key.split(".")
        for p in parts[:-1]:
            node = node.setdefault(p, {})
        node[parts[-1]] = yaml.safe_load(val)
    profile(a.deck, t_max=a.warmup, overrides=over)
    timers, wall, steps, summary = profile(a.deck, t_max=a.tmax, overrides=over, clock=a.clock)
    print(table(timers, wall, steps, summary, a.deck))


if __name__ == "__main__":
    main()
