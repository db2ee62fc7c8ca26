"""InflowWind uniform wind files (WindType 2): the reader (openfloat.io.uniform_wind) and the inflow
model ``uniform_file`` against the InflowWind formula evaluated by hand at an interpolated time."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from openfloat.core.errors import DataFileError
from openfloat.io.uniform_wind import read_uniform_wind

HEADER = """! Uniform wind file for a test
! Time  Wind   Wind  Vert.  Horiz. Pwr.Law  Lin.Vert.  Gust
! (s)   Speed  Dir   Speed  Shear  Vert.Shr Shear      Speed
"""


def _write(tmp_path, rows, name="wind.hh", header=HEADER):
    p = tmp_path / name
    p.write_text(header + "\n".join(" ".join(f"{v:g}" for v in r) for r in rows) + "\n")
    return p


ROWS8 = [(0.0, 8.0, 0.0, 0.0, 0.0, 0.14, 0.0, 0.0),
         (10.0, 12.0, 20.0, 0.5, 0.2, 0.20, 0.1, 1.0),
         (20.0, 12.0, 20.0, 0.5, 0.2, 0.20, 0.1, 1.0)]


def test_reader_columns_units_and_first_line(tmp_path):
    d = read_uniform_wind(_write(tmp_path, ROWS8))
    assert d.n_columns == 8 and d.first_line == 4
    np.testing.assert_allclose(d.time, [0, 10, 20])
    np.testing.assert_allclose(d.direction, np.radians([0, 20, 20]))
    np.testing.assert_allclose(d.vz, [0, 0.5, 0.5])
    np.testing.assert_allclose(d.upflow, 0.0)
    rows9 = [r + (4.0,) for r in ROWS8]
    d9 = read_uniform_wind(_write(tmp_path, rows9, "w9.hh"))
    assert d9.n_columns == 9
    np.testing.assert_allclose(d9.upflow, math.radians(4.0))


def test_reader_unwraps_direction_as_inflowwind(tmp_path):
    rows = [(0.0, 8, 170, 0, 0, 0, 0, 0), (1.0, 8, -170, 0, 0, 0, 0, 0), (2.0, 8, 190, 0, 0, 0, 0, 0)]
    d = read_uniform_wind(_write(tmp_path, rows))
    np.testing.assert_allclose(np.degrees(d.direction), [170, 190, 190])


def test_reader_errors_name_file_line_and_value(tmp_path):
    rows = [(0.0, 8, 0, 0, 0, 0, 0, 0), (5.0, 8, 0, 0, 0, 0, 0, 0), (4.0, 9, 0, 0, 0, 0, 0, 0)]
    with pytest.raises(DataFileError) as e:
        read_uniform_wind(_write(tmp_path, rows))
    assert e.value.line == 6 and "decrease" in str(e.value) and "wind.hh" in str(e.value)
    p = tmp_path / "bad.hh"
    p.write_text(HEADER + "0 8 0 0 0\n")
    with pytest.raises(DataFileError) as e:
        read_uniform_wind(p)
    assert e.value.line == 4 and "8 or 9" in str(e.value)


def test_repeated_time_is_a_step(tmp_path):
    """rosco's example files repeat times: the later row applies from that time on (InflowWind's
    search for Tdata(i) <= t < Tdata(i+1) skips the zero-width interval)."""
    from openfloat.modules.inflow.wind_field import UniformWindField

    rows = [(0.0, 8, 0, 0, 0, 0, 0, 0), (0.0, 8, 0, 0, 0, 0, 0, 0), (10.0, 8, 0, 0, 0, 0, 0, 0),
            (10.0, 12, 0, 0, 0, 0, 0, 0), (20.0, 12, 0, 0, 0, 0, 0, 0)]
    d = read_uniform_wind(_write(tmp_path, rows))
    f = UniformWindField(time=d.time, speed=d.speed, ref_height=90.0, ref_length=100.0)
    hub = np.array([[0.0, 0.0, 90.0]])
    for t, v in ((0.0, 8.0), (5.0, 8.0), (10.0 - 1e-9, 8.0), (10.0, 12.0), (15.0, 12.0)):
        assert f.velocity_at(hub, t)[0, 0] == pytest.approx(v, rel=1e-9)


def _inflowwind_by_hand(t, pts, rows, z_ref, l_ref, prop_deg=0.0):
    """InflowWind IfW_UniformWind: columns interpolated linearly in time, then
    V1 = V ((z/z_ref)^a + (H (y cos d + x sin d) + G (z - z_ref)) / L) + V_g,
    (u, v, w) = (V1 cos d cos phi, -V1 sin d cos phi, V1 sin phi + VZ)."""
    a = np.array(rows, float)
    col = [np.interp(t, a[:, 0], a[:, j]) for j in range(a.shape[1])]
    V, d, vz, H, alpha, G, gust = col[1], math.radians(col[2] + prop_deg), col[3], col[4], col[5], col[6], col[7]
    phi = math.radians(col[8]) if a.shape[1] > 8 else 0.0
    out = []
    for x, y, z in pts:
        v1 = V * ((z / z_ref) ** alpha + (H * (y * math.cos(d) + x * math.sin(d)) + G * (z - z_ref)) / l_ref) + gust
        out.append([v1 * math.cos(d) * math.cos(phi), -v1 * math.sin(d) * math.cos(phi), v1 * math.sin(phi) + vz])
    return np.array(out)


@pytest.mark.parametrize("ncol", [8, 9])
def test_uniform_file_model_matches_hand_computed_field(tmp_path, ncol):
    from openfloat.core.contract import Context
    from openfloat.modules.inflow.module import build_field

    rows = ROWS8 if ncol == 8 else [r + (3.0 * i,) for i, r in enumerate(ROWS8)]
    path = _write(tmp_path, rows)
    cfg = {"file": str(path), "reference_height": 90.0, "reference_length": 126.0, "direction_deg": 5.0,
           "upflow_deg": 0.0, "probe": None}
    ctx = Context(dt=0.01, t_max=20.0, deck_file="", deck_dir=str(tmp_path))
    field, desc, _ = build_field("uniform_file", cfg, ctx)
    pts = np.array([[0.0, 0.0, 90.0], [-3.0, 40.0, 150.0], [2.0, -50.0, 30.0]])
    for t in (-1.0, 0.0, 3.7, 10.0, 14.2, 25.0):
        got = field.velocity_at(pts, t)
        np.testing.assert_allclose(got, _inflowwind_by_hand(t, pts, rows, 90.0, 126.0, prop_deg=5.0),
                                   rtol=1e-12, atol=1e-12)
    assert "3 rows" in desc


def test_uniform_file_section_validates_and_rejects_a_missing_file(tmp_path):
    """The deck section goes through the module's schema as a YAML deck's would (io.deck.validate_deck)."""
    from openfloat.core.errors import DeckError
    from openfloat.core.schema import Where, validate
    from openfloat.glue.registry import module_class

    schema = module_class("inflow", "uniform_file").config_schema
    path = _write(tmp_path, ROWS8)
    sec = {"file": str(path), "reference_height": 90.0, "reference_length": 126.0}
    d = validate(sec, schema, Where(str(tmp_path / "deck.yaml")), prefix="inflow",
                 resolve_path=lambda v, k: str(Path(v).resolve()))
    assert d["direction_deg"] == 0.0 and d["upflow_deg"] == 0.0
    with pytest.raises(DeckError) as e:
        validate(dict(sec, file=str(tmp_path / "nope.hh")), schema, Where(str(tmp_path / "deck.yaml")),
                 prefix="inflow", resolve_path=lambda v, k: str(Path(v).resolve()))
    assert "inflow.file" in str(e.value)


def test_rosco_example_uniform_wind_files_read_as_numpy_reads_them(tmp_path):
    """The uniform wind files shipped with rosco's OpenFAST examples (Test_Cases/.../*.wnd), imported
    through an InflowWind file (the IEA-15 one with WindType 2) and evaluated at the hub: the
    horizontal speed is numpy's linear interpolation of the file's columns (np.loadtxt)."""
    import re

    from openfloat.core.contract import Context
    from openfloat.io.openfast_deck.context import FstContext, ModuleFile
    from openfloat.io.openfast_deck.inflowwind import map_inflowwind
    from openfloat.io.rosco_data import rosco_available, rosco_test_cases_dir
    from openfloat.modules.inflow.module import build_field

    if not rosco_available():
        pytest.skip("the rosco package is not installed")
    cases = rosco_test_cases_dir()
    iea = cases / "IEA-15-240-RWT" / "IEA-15-240-RWT" / "IEA-15-240-RWT_InflowFile.dat"
    winds = sorted(cases.rglob("*.wnd"))
    if not iea.is_file() or not winds:
        pytest.skip("rosco's example wind files are not installed")
    fst = tmp_path / "case.fst"
    fst.write_text("--- OpenFAST ---\nsynthetic\n600  TMax  - s\n")
    for wnd in winds:
        text = re.sub(r"^\s*1(\s+WindType)", r"2\1", iea.read_text(), count=1, flags=re.M)
        text = re.sub(r'^.*(\s+Filename_Uni)', f'"{wnd}"\\1', text, count=1, flags=re.M)
        (tmp_path / "ifw.dat").write_text(text)
        iw = ModuleFile.read(tmp_path / "ifw.dat", "InflowWind")
        deck: dict = {}
        map_inflowwind(FstContext(fst=ModuleFile.read(fst, "OpenFAST")), iw, deck)
        cfg = deck["inflow"]
        assert cfg["model"] == "uniform_file" and cfg["file"] == str(wnd)
        assert cfg["reference_height"] == iw.get("RefHt_Uni") and cfg["reference_length"] == iw.get("RefLength")
        cfg.setdefault("probe", None)
        field, _, _ = build_field("uniform_file", cfg, Context(deck_file="", deck_dir=str(tmp_path), dt=0.1,
                                                                t_max=600.0))
        ref = np.loadtxt(wnd, comments="!")
        hub = np.array([[0.0, 0.0, cfg["reference_height"]]])
        for t in np.linspace(ref[0, 0], ref[-1, 0], 97):
            v = field.velocity_at(hub, t)[0]
            speed = np.interp(t, ref[:, 0], ref[:, 1]) + np.interp(t, ref[:, 0], ref[:, 7])
            d = np.radians(np.interp(t, ref[:, 0], ref[:, 2]))
            np.testing.assert_allclose(v, [speed * np.cos(d), -speed * np.sin(d), np.interp(t, ref[:, 0], ref[:, 3])],
                                       rtol=1e-12, atol=1e-12)
