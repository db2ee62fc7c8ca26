"""The recorded kernel list of the first-run compile helper (openfloat/glue/kernel_warmup.py) against the code.

Cheap checks (imports only, nothing compiled): every entry still names a cached numba kernel whose
parameter count equals the recorded signature's length (a renamed kernel or a changed argument list
makes the list stale: regenerate it with ``python -m openfloat.glue.kernel_warmup --record ...``), and
the flagship's module set has a list, so its first run gets the helper.
"""

import base64
import inspect
import pickle

import numba
import pytest

from openfloat.core.paths import PROJECT_ROOT
from openfloat.glue import kernel_warmup as kw
from openfloat.io.deck import load_deck


def _entries():
    import json

    data = json.loads(kw.SIGNATURES.read_text())
    return [(key, e) for key, lst in data["decks"].items() for e in lst]


@pytest.mark.parametrize("key,entry", _entries(), ids=lambda v: v["qualname"] if isinstance(v, dict) else "")
def test_recorded_kernel_resolves_with_its_parameter_count(key, entry):
    r = kw._resolve(entry)
    assert r is not None, f"{entry['module']}.{entry['qualname']} no longer resolves: regenerate {kw.SIGNATURES.name}"
    disp, sig = r
    assert disp._cache is not None and type(disp._cache).__name__ == "FunctionCache", "kernel without cache=True"
    n_params = len(inspect.signature(disp.py_func).parameters)
    assert len(sig) == n_params, (f"{entry['qualname']}: recorded {len(sig)} argument types, the kernel has "
                                  f"{n_params} parameters: regenerate {kw.SIGNATURES.name}")


def test_flagship_module_set_has_a_kernel_list():
    deck = load_deck(PROJECT_ROOT / "examples" / "nrel5mw_tlp.yaml")
    assert kw.kernel_list(kw.deck_key(deck)), kw.deck_key(deck)



def test_helper_order_takes_the_run_phase_first_and_an_unphased_list_from_its_end():
    init = [{"qualname": f"i{k}", "phase": "init"} for k in range(3)]
    later = [{"qualname": f"r{k}", "phase": "run"} for k in range(4)]
    entries = init[:2] + later[:2] + init[2:] + later[2:]
    order = kw.helper_order(entries)
    assert [e["qualname"] for e in order] == ["r0", "r1", "r2", "r3", "i0", "i1", "i2"]
    unphased = [{"qualname": e["qualname"]} for e in entries]
    assert kw.helper_order(unphased) == unphased[::-1]


def test_flagship_list_marks_the_init_kernels_before_the_run_kernels():
    """The recorder marks each kernel with the phase of its first call; the module set-up comes first."""
    deck = load_deck(PROJECT_ROOT / "examples" / "nrel5mw_tlp.yaml")
    phases = [e.get("phase") for e in kw.kernel_list(kw.deck_key(deck))]
    assert set(phases) == {"init", "run"}, f"re-record {kw.SIGNATURES.name}: phases {set(phases)}"
    first_run = phases.index("run")
    assert all(p == "run" for p in phases[first_run:])


def _probe(x):
    return x + 1.0


_probe_kernel = numba.njit(_probe)     # compiled by the test below only (no disk cache)


def test_compile_kernels_skips_the_kernel_the_other_process_is_compiling(tmp_path):
    entry = {"module": __name__, "qualname": "_probe_kernel",
             "types": base64.b64encode(pickle.dumps((numba.types.float64,))).decode()}
    disp, sig = kw._resolve(entry)
    status = tmp_path / "helper"
    status.write_text(kw._name(disp))
    assert kw.compile_kernels([entry], reverse=True, skip_status=status) == 0
    assert sig not in disp.overloads
    status.write_text("")
    assert kw.compile_kernels([entry], reverse=True, skip_status=status) == 1
    assert sig in disp.overloads
