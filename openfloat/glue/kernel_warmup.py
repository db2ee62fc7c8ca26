"""First-run compilation of a deck's numba kernels in a second process, from a recorded list.

Numba compiles a kernel at its first call and, with ``cache=True``, stores it on disk
(``__pycache__`` next to the source, or ``$NUMBA_CACHE_DIR``; numba falls back to
``~/.cache/numba`` when the package folder is read-only), so only the first run on a machine
compiles. That first run compiles one kernel after the other on one core, while the other core
waits (and the Capytaine hull solve of a hull deck runs on the same core before them).

``kernel_signatures.json`` lists, per module set of a deck (:func:`deck_key`: the sorted
``section=model`` pairs), the top-level kernels (module, qualified name, argument types) in the order
a run of a bundled deck first called them, each marked with the phase of that first call (``init``:
while the modules were set up; ``run``: the sanity checks and the time loop). When a run starts with
those kernels missing from the disk cache, :func:`start_helper` starts one background process
(``python -m openfloat.glue.kernel_warmup``) while the run itself goes forward. Every kernel the
helper has saved, the run loads from the cache instead of compiling it. The two share the list so
that neither waits:

* the run compiles its ``init`` kernels itself, at the module set-up, as before (the run needs them
  at once; a helper that started them first would leave the run's core idle while it waits);
* the helper compiles the ``run`` kernels in the order the run will need them (then the ``init``
  ones the run has not reached), meanwhile the run is busy with its init kernels and, for a hull
  deck, its Capytaine solve;
* once its modules are set up, the run compiles the missing kernels *from the end of the list*
  (:meth:`Helper.compile_rest`, called by ``openfloat run`` through ``simulation.run(on_init=...)``),
  so the two meet in the middle.

Neither compiles a kernel twice: each process writes the kernel it is compiling to a status file;
each skips the kernel the other is compiling, and a run that misses a kernel the helper is compiling
waits for it and loads it from the cache (:class:`_WaitForHelper`, a wrapper of the dispatcher's
cache). A list without phases (recorded before them) is compiled by the helper from its end.
Nothing depends on the list being complete or current: a kernel that is missing from it is compiled
by the run as before, an entry that no longer resolves (renamed kernel, changed signature) is
skipped or compiles a signature nobody uses. Decks whose module set is not in the list get no helper.

Regenerate the list after changing kernels or their argument types (each deck runs to its first
second in a fresh numba cache, ~100 s for the flagship)::

    python -m openfloat.glue.kernel_warmup --record examples/nrel5mw_tlp.yaml [more decks]
"""

from __future__ import annotations

import base64
import importlib
import json
import os
import pickle
import subprocess
import sys
import tempfile
from pathlib import Path

SIGNATURES = Path(__file__).with_name("kernel_signatures.json")

__all__ = ["deck_key", "kernel_list", "missing_kernels", "start_helper", "stop_helper", "compile_kernels",
           "Helper", "SIGNATURES"]


def deck_key(deck) -> str:
    """'section=model,...' of a deck's module sections (sorted): the key of its kernel list."""
    return ",".join(sorted(f"{s}={deck.data[s].get('model')}" for s in deck.module_sections()))


def kernel_list(key: str, path: Path = SIGNATURES) -> list[dict]:
    """The recorded kernels of a module set ([] when the set, or the file, is unknown)."""
    try:
        return json.loads(Path(path).read_text())["decks"].get(key, [])
    except (OSError, ValueError, KeyError):
        return []


def _resolve(entry: dict):
    """(dispatcher, argument types) of a list entry, or None if it no longer resolves."""
    try:
        obj = importlib.import_module(entry["module"])
        for part in entry["qualname"].split("."):
            obj = getattr(obj, part)
        sig = pickle.loads(base64.b64decode(entry["types"]))
    except Exception:  # noqa: BLE001 - a stale entry is skipped, never an error
        return None
    if not hasattr(obj, "compile") or not hasattr(obj, "_cache"):
        return None
    return obj, tuple(sig)


def _in_disk_cache(disp, sig) -> bool:
    """True when the numba disk cache has ``sig`` of ``disp`` for this source (numba's own index)."""
    try:
        cache = disp._cache
        key = cache._index_key(sig, disp.targetctx.codegen())
        return key in cache._cache_file._load_index()
    except Exception:  # noqa: BLE001 - numba internals: unknown means "not cached"
        return False


def missing_kernels(entries: list[dict]) -> list[dict]:
    """The entries whose kernel is neither loaded in this process nor in the disk cache."""
    out = []
    for e in entries:
        r = _resolve(e)
        if r is None:
            continue
        disp, sig = r
        if sig in disp.overloads or _in_disk_cache(disp, sig):
            continue
        out.append(e)
    return out


def _name(disp) -> str:
    fn = getattr(disp, "py_func", None)
    return f"{getattr(fn, '__module__', '?')}.{getattr(fn, '__qualname__', '?')}"


def _read(path: Path) -> str:
    try:
        return path.read_text()
    except OSError:
        return ""


def _write(path: Path, text: str) -> None:
    tmp = path.with_suffix(".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


class _Status:
    """The kernel a process is compiling, in ``<dir>/<who>`` (numba compile events, outermost only)."""

    def __init__(self, folder: Path, who: str):
        self.path = Path(folder) / who
        self.depth = 0

    def on_start(self, event) -> None:
        self.depth += 1
        if self.depth == 1:
            _write(self.path, _name((event.data or {}).get("dispatcher")))

    def on_end(self, event) -> None:
        self.depth -= 1
        if self.depth == 0:
            _write(self.path, "")

    def register(self):
        from openfloat.core.numba_compiles import listen_to_compiles

        self.listener = listen_to_compiles(self.on_start, self.on_end)
        return self

    def unregister(self) -> None:
        from openfloat.core.numba_compiles import stop_listening

        stop_listening(self.listener)


class _WaitForHelper:
    """Stands in for a dispatcher's disk cache in the run: on a miss of a kernel the helper is compiling
    right now, wait until it is done and load it from the cache instead of compiling it a second time."""

    def __init__(self, cache, name: str, helper):
        self._inner, self._name, self._helper = cache, name, helper

    def load_overload(self, sig, target_context):
        res = self._inner.load_overload(sig, target_context)
        if res is None and self._helper.proc.poll() is None and _read(self._helper.status / "helper") == self._name:
            import time

            while self._helper.proc.poll() is None and _read(self._helper.status / "helper") == self._name:
                time.sleep(0.05)
            res = self._inner.load_overload(sig, target_context)
        return res

    def __getattr__(self, attr):
        return getattr(self._inner, attr)


class Helper:
    """A running helper process: ``proc`` (Popen), ``status`` (folder of the status files), ``entries``
    (the deck's kernel list)."""

    def __init__(self, proc, status: Path, wrapped: list, own: _Status, entries: list[dict] = ()):
        self.proc, self.status, self._wrapped, self._own = proc, status, wrapped, own
        self.entries = list(entries)

    def compile_rest(self, sim=None) -> int:
        """The run's share (after its module init): compile the list's kernels from its end, skipping the
        one the helper is compiling; kernels the helper has saved are loaded. Returns the count compiled.
        Does nothing for a list without phases (the helper then works from the end itself). ``sim`` is
        not read: it is the argument of the ``simulation.run(on_init=...)`` hook this is passed as."""
        if not _has_phases(self.entries) or self.proc.poll() is not None:
            return 0
        return compile_kernels(self.entries, reverse=True, skip_status=self.status / "helper")


def start_helper(deck, *, min_cores: int = 2) -> Helper | None:
    """Start the background compile of ``deck``'s recorded kernels when some are not cached yet.

    Returns a :class:`Helper` (end it with :func:`stop_helper`) or None: no list for the deck's
    module set, everything cached already, or fewer than ``min_cores`` cores available.
    """
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:
        cores = os.cpu_count() or 1
    if cores < min_cores:
        return None
    key = deck_key(deck)
    entries = kernel_list(key)
    todo = missing_kernels(entries)
    if not todo:
        return None
    status = Path(tempfile.mkdtemp(prefix="openfloat_compile_"))
    own = _Status(status, "run").register()
    proc = subprocess.Popen([sys.executable, "-m", "openfloat.glue.kernel_warmup", "--compile", key, str(status)],
                            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            env=dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p)))
    helper = Helper(proc, status, [], own, entries)
    for e in todo:
        disp, _sig = _resolve(e)
        if not isinstance(disp._cache, _WaitForHelper):
            helper._wrapped.append((disp, disp._cache))
            disp._cache = _WaitForHelper(disp._cache, _name(disp), helper)
    return helper


def stop_helper(helper: Helper | None) -> None:
    """End a helper (a kernel it is compiling is lost; what it saved stays in the cache)."""
    if helper is None:
        return
    for disp, cache in helper._wrapped:
        disp._cache = cache
    helper._wrapped = []
    helper._own.unregister()
    proc = helper.proc
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    import shutil

    shutil.rmtree(helper.status, ignore_errors=True)


def _has_phases(entries: list[dict]) -> bool:
    return bool(entries) and all("phase" in e for e in entries)


def helper_order(entries: list[dict]) -> list[dict]:
    """The helper's compile order: the ``run``-phase kernels in first-call order, then the ``init`` ones;
    a list without phases from its end (meeting a run that compiles from the start)."""
    if not _has_phases(entries):
        return entries[::-1]
    return [e for e in entries if e["phase"] != "init"] + [e for e in entries if e["phase"] == "init"]


def compile_kernels(entries: list[dict], *, reverse: bool = False, status: Path | None = None,
                    skip_status: Path | None = None) -> int:
    """Compile (or load) the entries' signatures in this process; returns how many were compiled.

    With ``status`` (the run's status folder: the helper process) the kernel being compiled is written to
    ``status/helper`` and an entry the run is compiling (``status/run``) is skipped; ``skip_status`` (a
    status file: the run's share) names the one kernel to skip."""
    from openfloat.core.numba_compiles import CompileTracker

    own = _Status(status, "helper").register() if status is not None else None
    skip = Path(status) / "run" if status is not None else skip_status
    with CompileTracker() as ct:
        for e in (reversed(entries) if reverse else entries):
            r = _resolve(e)
            if r is None:
                continue
            disp, sig = r
            if sig in disp.overloads or (skip is not None and _read(skip) == _name(disp)):
                continue
            try:
                disp.compile(sig)
            except Exception:  # noqa: BLE001 - a stale signature: the run compiles what it needs
                continue
    if own is not None:
        own.unregister()
    return ct.count


# ---- recording ---------------------------------------------------------------------------------
def _record_child(deck_path: str, out: str, t_max: float) -> None:
    """Run a deck to t_max with a tracker; write its top-level openfloat kernels in first-call order."""
    from openfloat.core.numba_compiles import CompileTracker
    from openfloat.io.deck import load_deck
    from openfloat.simulation import run

    deck = load_deck(deck_path)
    seen: list = []
    phase = ["init"]

    class Recorder(CompileTracker):
        def _on_end(self, event):
            nested = len(self._local.stack) > 1
            super()._on_end(event)
            disp = (event.data or {}).get("dispatcher")
            fn = getattr(disp, "py_func", None)
            if nested or fn is None or not fn.__module__.startswith("openfloat."):
                return
            args = tuple(event.data["args"])
            seen.append({"module": fn.__module__, "qualname": fn.__qualname__, "phase": phase[0],
                         "signature": ", ".join(str(a) for a in args),
                         "types": base64.b64encode(pickle.dumps(args)).decode()})

    with Recorder():
        run(deck, t_max=t_max, on_init=lambda sim: phase.__setitem__(0, "run"))
    Path(out).write_text(json.dumps({"key": deck_key(deck), "kernels": seen}))


def record(deck_paths: list[str], *, t_max: float = 1.0, path: Path = SIGNATURES) -> None:
    """Record the kernel lists of decks (each in a fresh process with an empty numba cache)."""
    import numba

    data = {"numba": numba.__version__, "decks": {}}
    if Path(path).is_file():
        data["decks"] = json.loads(Path(path).read_text()).get("decks", {})
    for deck in deck_paths:
        with tempfile.TemporaryDirectory(prefix="openfloat_record_") as tmp:
            out = Path(tmp) / "kernels.json"
            env = dict(os.environ, NUMBA_CACHE_DIR=str(Path(tmp) / "numba"),
                       PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
            subprocess.run([sys.executable, "-m", "openfloat.glue.kernel_warmup", "--record-child",
                            str(Path(deck).resolve()), str(out), str(t_max)], env=env, check=True)
            rec = json.loads(out.read_text())
        data["decks"][rec["key"]] = rec["kernels"]
        print(f"{deck}: {len(rec['kernels'])} top-level kernel signatures ({rec['key']})")
    Path(path).write_text(json.dumps(data, indent=1) + "\n")


def main(argv: list[str]) -> int:
    if argv[:1] == ["--compile"]:
        compile_kernels(helper_order(kernel_list(argv[1])), status=Path(argv[2]) if len(argv) > 2 else None)
        return 0
    if argv[:1] == ["--record-child"]:
        _record_child(argv[1], argv[2], float(argv[3]))
        return 0
    if argv[:1] == ["--record"] and len(argv) > 1:
        record(argv[1:])
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
