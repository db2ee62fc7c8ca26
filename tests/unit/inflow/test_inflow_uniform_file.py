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
    rows = [(0.0, 8, 0, 0, 0, 0, 0, 0), (5.0, 8, 0, 0, 0, 0, 0, 0), (5.0, 9, 0, 0, 0, 0, 0, 0)]
    with pytest.raises(DataFileError) as e:
        read_uniform_wind(_write(tmp_path, rows))
    assert e.value.line == 6 and "increase" in str(e.value) and "wind.hh" in str(e.value)
    p = tmp_path / "bad.hh"
    p.write_text(HEADER + "0 8 0 0 0\n")
    with pytest.raises(DataFileError) as e:
        read_uniform_wind(p)
    assert e.value.line == 4 and "8 or 9" in str(e.value)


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
    field, desc, _ = build_field("uniform_file", cfg, Context(dt=0.01, t_max=20.0, deck_file="", deck_dir=str(tmp_path)))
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
