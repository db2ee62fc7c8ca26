"""Command line: ``openfloat run | decay | validate | ...``.

Exit status: 0 success, 1 validation failure, 2 bad input (DeckError), 3 simulation diverged.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from openfloat.core.errors import DeckError, OpenfloatError, SimulationDiverged

# A DISCON library's Fortran output (ROSCO's banner and status lines) unbuffered, so that it comes in order with
# ours; buffered, libgfortran writes it at exit at its own file offset, over the end of a redirected log. Read
# when libgfortran is first loaded (scipy or the DLL), so set before either.
os.environ.setdefault("GFORTRAN_UNBUFFERED_ALL", "y")


def _progress_bar():
    """A rich progress bar showing simulated time and speed (sim s per wall s)."""
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    progress = Progress(TextColumn("[bold]{task.description}"), BarColumn(),
                        TextColumn("t = {task.completed:8.1f} / {task.total:.0f} s"),
                        TextColumn("{task.fields[speed]}"), TimeElapsedColumn(), TimeRemainingColumn(),
                        transient=False)
    return progress


def _load(args):
    """The deck of a command: YAML, or an OpenFAST .fst imported (substitutions printed)."""
    from openfloat.io.deck import load_deck

    if Path(args.deck).suffix.lower() == ".fst":
        from openfloat.io.openfast_deck.fst import load_openfast_deck

        deck = load_openfast_deck(args.deck, options={"second_order": getattr(args, "second_order", None)})
        for line in deck.imported.announce():
            print(line, file=sys.stderr)
        return deck
    return load_deck(args.deck)


def cmd_run(args) -> int:
    import time

    from openfloat.core.numba_compiles import CompileTracker
    from openfloat.glue.kernel_warmup import start_helper, stop_helper
    from openfloat.simulation import run

    deck = _load(args)          # validated before the progress bar is drawn
    progress = _progress_bar()
    task = []                   # the bar starts with the time loop: module set-up errors and the deck
    t0 = time.perf_counter()    # sanity warnings are printed without an empty bar above them
    helper = None if os.environ.get("OPENFLOAT_COMPILE_HELPER") == "0" else start_helper(deck)
    compiles = CompileTracker(on_first=lambda: print(
        "compiling numba kernels (first run only" + (", with a helper process" if helper else "") + ") ...",
        file=sys.stderr, flush=True)).start()

    def compiled():
        if compiles.count:
            print(f"compiling (first run only) done in {compiles.seconds:.1f} s ({compiles.count} kernel "
                  "signatures, cached for later runs)", file=sys.stderr, flush=True)
        compiles.stop()
        stop_helper(helper)

    def update(t, t_max):
        if not task:
            compiled()
            progress.start()
            task.append(progress.add_task(Path(args.deck).stem, total=t_max, speed=""))
        wall = time.perf_counter() - t0
        progress.update(task[0], completed=t, total=t_max, speed=f"{t / wall:6.1f}x real time" if wall > 0 else "")

    try:
        result = run(deck, outdir=args.outdir, t_max=args.tmax, progress=update,
                     checkpoint_every=args.checkpoint_every, restart=args.restart,
                     on_init=helper.compile_rest if helper else None)
    finally:
        if task:
            progress.stop()
        else:
            compiled()
    s = result.summary
    print(f"wrote {result.out_file} and {Path(args.outdir) / 'summary.json'}")
    if result.diverged is not None:
        print(f"error: {result.diverged}", file=sys.stderr)
        print(f"the output up to t = {result.diverged.time:.4g} s is kept in {result.out_file}", file=sys.stderr)
        return 3
    print(f"simulated {s['t_end_s']:.1f} s in {s['wall_time_s']:.2f} s wall ({s['sim_to_wall']:.0f}x real time)")
    return 0


def cmd_convert(args) -> int:
    from openfloat.io.openfast_deck.convert import convert
    from openfloat.io.openfast_deck.fst import load_openfast_deck

    imp = load_openfast_deck(args.deck, options={"second_order": args.second_order}).imported   # validated
    deck_file = convert(imp, args.outdir)
    print(f"wrote {deck_file} and {Path(args.outdir) / 'not_carried_over.txt'} "
          f"({len(imp.record.dropped)} inputs not carried over, {len(imp.record.substitutions)} substitutions)")
    return 0


def cmd_decay(args) -> int:
    from openfloat.simulation import free_decay

    res = free_decay(args.deck, args.dof, args.offset, t_max=args.tmax)
    if args.json:
        print(json.dumps({k: res[k] for k in ("dof", "offset", "period_s", "damping_ratio", "equilibrium")}
                         | {"frequency_hz": res["frequency_hz"], "period_fft_s": res["period_fft_s"]}
                         | {k: res[k] for k in ("method", "fit_quality", "single_mode", "components", "warnings")},
                         default=float))
    else:
        unit = "deg" if args.dof in ("roll", "pitch", "yaw") else "m"
        print(f"{args.dof} decay from {args.offset} {unit}: period {res['period_s']:.4f} s "
              f"({res['frequency_hz']:.5f} Hz; FFT {res['period_fft_s']:.4f} s), "
              f"damping ratio {res['damping_ratio']:.4%}, equilibrium {res['equilibrium']:.5g} {unit}")
        print(f"method {res['method']}, fit quality R^2 = {res['fit_quality']:.4f}")
        for c in res["components"]:
            print(f"  mode {c['frequency_hz']:.5f} Hz (period {c['period_s']:.4f} s): damping ratio "
                  f"{c['damping_ratio']:.4%}, amplitude {c['amplitude']:.4g} {unit}")
    for w in res["warnings"]:
        print(f"warning: {w}", file=sys.stderr)
    return 0


def cmd_validate(args) -> int:
    from openfloat.validate import run_validation

    rows = run_validation(args.names or None, cases_dir=args.cases_dir)
    if args.json:
        print(json.dumps(rows, indent=1))
    else:
        head = (f"{'case':<16} {'quantity':<28} {'reference':>11} {'computed':>11} {'error %':>8} {'tol %':>6}  pass"
                f"    {'zeta %':>7} {'R^2':>6}  decay method")
        print(head)
        print("-" * len(head))
        for r in rows:
            tol = f"{100 * r['tolerance']:.1f}" if r["tolerance"] is not None else "-"
            ok = {True: "yes", False: "NO", None: "report"}[r["passed"]]
            extra = ""
            if "method" in r:
                extra = f"  {100 * r['damping_ratio']:>7.3f} {r['fit_quality']:>6.4f}  {r['method']}"
                extra += "".join(f"\n{'':<16} warning: {w}" for w in r["warnings"])
            print(f"{r['case']:<16} {r['quantity']:<28} {r['reference']:>11.5g} {r['computed']:>11.5g} "
                  f"{100 * r['rel_error']:>8.2f} {tol:>6}  {ok:<6}{extra}")
    return 1 if any(r["passed"] is False for r in rows) else 0


def cmd_campaign(args) -> int:
    from openfloat.campaign import cli_campaign

    return cli_campaign(args.rest)


def cmd_report(args) -> int:
    from openfloat.campaign import cli_report

    return cli_report(args.rest)


# subcommand modules with a register(subparsers) function; imported only if present
COMMAND_MODULES = ("openfloat.commands.modes", "openfloat.commands.linear", "openfloat.commands.hydro",
                   "openfloat.commands.steady", "openfloat.commands.examples")


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="openfloat", description="Coupled simulation of floating wind turbines")
    sub = ap.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run a deck")
    r.add_argument("deck")
    r.add_argument("-o", "--outdir", default="out")
    r.add_argument("--tmax", type=float, default=None, help="simulated time [s] (overrides the deck)")
    r.add_argument("--checkpoint-every", type=float, default=None, metavar="S",
                   help="write OUTDIR/<stem>.chkp every S simulated seconds")
    r.add_argument("--restart", default=None, metavar="FILE", help="continue from a checkpoint of the same deck")
    r.add_argument("--second-order", default=None, choices=("newman",),
                   help="OpenFAST deck with DiffQTF: run with Newman's approximation from its .12d file")
    r.set_defaults(func=cmd_run)
    cv = sub.add_parser("convert", help="write the openfloat deck (YAML) equivalent to an OpenFAST .fst")
    cv.add_argument("deck", help="OpenFAST .fst file")
    cv.add_argument("-o", "--outdir", required=True)
    cv.add_argument("--second-order", default=None, choices=("newman",),
                    help="OpenFAST deck with DiffQTF: convert with Newman's approximation from its .12d file")
    cv.set_defaults(func=cmd_convert)
    d = sub.add_parser("decay", help="free decay from an initial offset in still water")
    d.add_argument("deck")
    d.add_argument("--dof", required=True, choices=("surge", "sway", "heave", "roll", "pitch", "yaw"))
    d.add_argument("--offset", type=float, required=True, help="initial offset [m or deg]")
    d.add_argument("--tmax", type=float, default=None)
    d.add_argument("--json", action="store_true")
    d.set_defaults(func=cmd_decay)
    v = sub.add_parser("validate", help="run the validation cases and compare with published figures")
    v.add_argument("names", nargs="*")
    v.add_argument("--json", action="store_true")
    v.add_argument("--cases-dir", default=None,
                   help="folder of validation cases (default: the checkout's validation/, else the package's copy)")
    v.set_defaults(func=cmd_validate)
    c = sub.add_parser("campaign", help="run a design-load-case campaign (see docs/user/campaigns.md)",
                       add_help=False)
    c.add_argument("rest", nargs=argparse.REMAINDER)
    c.set_defaults(func=cmd_campaign)
    rp = sub.add_parser("report", help="statistics, plots and a report of a campaign folder", add_help=False)
    rp.add_argument("rest", nargs=argparse.REMAINDER)
    rp.set_defaults(func=cmd_report)
    import importlib
    import importlib.util

    for name in COMMAND_MODULES:
        if importlib.util.find_spec(name) is not None:
            importlib.import_module(name).register(sub)
    return ap


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv and argv[0] in ("campaign", "report"):   # they parse their own options
        argv = [argv[0], "--"] + argv[1:]
    args = build_parser().parse_args(argv)
    if getattr(args, "rest", None) and args.rest[0] == "--":
        args.rest = args.rest[1:]
    try:
        if getattr(args, "json", False):           # native code (DISCON) must not write into the JSON
            from openfloat.commands.json_stdout import native_output_to_stderr

            with native_output_to_stderr():
                return args.func(args)
        return args.func(args)
    except DeckError as exc:
        _error(exc)
        return 2
    except SimulationDiverged as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 3
    except OpenfloatError as exc:
        _error(exc)
        return 2


def _error(exc) -> None:
    """Print an input error; a missing reference-data path gets a hint on $OPENFLOAT_REFERENCE."""
    from openfloat.core.paths import reference_hint

    print(f"error: {exc}", file=sys.stderr)
    hint = reference_hint(str(exc))
    if hint:
        print(f"hint: {hint}", file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main())
