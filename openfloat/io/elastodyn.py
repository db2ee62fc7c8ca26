"""Readers for OpenFAST ElastoDyn files: main input, tower file, blade file.

Two back ends:

* ``"keys"``: a key-based reader. Each ``value(s)  Key  - description`` line is stored under its
  key, so a line added or removed by another ElastoDyn version does not shift the others; tables
  are located by their section title and their columns by the header names. Errors name the file,
  key and line.
* ``"openfast_io"``: NREL's positional reader (``openfast_io.FAST_reader``), imported lazily
  (the import takes seconds).

``backend="auto"`` (default) reads with openfast_io when it is installed and cross-checks every
value it returns against the key-based parse; a positional reader silently misreads a file of a
different layout, so on any disagreement (or an openfast_io failure) the key-based result is used
and the difference is reported in ``notes``.

Units are those of the files (ElastoDyn: m, kg, deg, %, N*m^2); properties that the physics needs
in SI radians are converted by the helper methods that say so.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from openfloat.core.errors import DataFileError
from openfloat.io.openfast_keyfile import KeyFile, _canon, openfast_path
from openfloat.modules.structure.mode_shapes import MODE_SHAPE_SUM_TOL  # noqa: F401  (KeyFile re-exported)

def _check_fraction(kf: KeyFile, name: str, x: np.ndarray, line: int) -> None:
    if abs(x[0]) > 1e-6 or abs(x[-1] - 1.0) > 1e-6 or np.any(np.diff(x) <= 0):
        raise DataFileError(f"{name} must rise strictly from 0 to 1", file=str(kf.path), key=name,
                            line=line, value=x.tolist(), expected="0 = x0 < x1 < ... = 1")


def _check_positive(kf: KeyFile, name: str, x: np.ndarray, line: int) -> None:
    if not np.all(np.isfinite(x)) or np.any(x <= 0):
        raise DataFileError(f"{name} must be > 0 at every station", file=str(kf.path), key=name,
                            line=line, value=x.tolist(), expected="> 0")


def _coeffs(kf: KeyFile, stem: str) -> np.ndarray:
    c = np.array([kf.get(f"{stem}({i})") for i in range(2, 7)])
    if abs(c.sum() - 1.0) > MODE_SHAPE_SUM_TOL:
        raise DataFileError(f"mode-shape coefficients {stem}(2..6) must sum to 1",
                            file=str(kf.path), key=f"{stem}(2)", line=kf.line_of(f"{stem}(2)"),
                            value=float(c.sum()), expected=f"1 +/- {MODE_SHAPE_SUM_TOL:g} (ElastoDyn's own check)")
    return c


# ---------------------------------------------------------------------------------------------
# data classes
# ---------------------------------------------------------------------------------------------

@dataclass
class ElastoDynTower:
    """ElastoDyn tower file. Station arrays at ``ht_fract`` (fraction of the flexible tower
    length): ``mass_den`` kg/m, ``fa_stiff``/``ss_stiff`` N*m^2 (unadjusted, as in the file);
    ``fa_coeffs``/``ss_coeffs`` (2, 5) = coefficients of x^2..x^6 of modes 1 and 2; damping in %."""

    path: Path
    ht_fract: np.ndarray
    mass_den: np.ndarray
    fa_stiff: np.ndarray
    ss_stiff: np.ndarray
    fa_coeffs: np.ndarray
    ss_coeffs: np.ndarray
    fa_damping_pct: np.ndarray
    ss_damping_pct: np.ndarray
    fa_tuner: np.ndarray
    ss_tuner: np.ndarray
    adj_mass: float = 1.0
    adj_fa_stiff: float = 1.0
    adj_ss_stiff: float = 1.0
    backend: str = "keys"
    notes: list = field(default_factory=list)

    def sections(self, flex_length: float):
        """:class:`~openfloat.modules.structure.sections.BeamSections` of the flexible tower
        (adjustment factors applied; EI1 fore-aft, EI2 side-side)."""
        from openfloat.modules.structure.sections import sections_from_distributed
        return sections_from_distributed(self.ht_fract * flex_length, self.mass_den * self.adj_mass,
                                         self.fa_stiff * self.adj_fa_stiff,
                                         self.ss_stiff * self.adj_ss_stiff, name="tower")

    def modal_kwargs(self) -> dict:
        """Keyword arguments of :func:`openfloat.modules.structure.mode_shapes.tower_modal`
        taken from this file (add flex_length, tower_top_mass, n_nodes, gravity)."""
        return dict(ht_fract=self.ht_fract, mass_den=self.mass_den, fa_stiff=self.fa_stiff,
                    ss_stiff=self.ss_stiff, fa_coeffs=self.fa_coeffs, ss_coeffs=self.ss_coeffs,
                    adj_mass=self.adj_mass, adj_fa_stiff=self.adj_fa_stiff,
                    adj_ss_stiff=self.adj_ss_stiff, fa_tuner=self.fa_tuner, ss_tuner=self.ss_tuner)


@dataclass
class ElastoDynBlade:
    """ElastoDyn blade file. Station arrays at ``bl_fract`` (fraction of the flexible blade
    length): ``strc_twist_deg`` deg, ``mass_den`` kg/m, ``flap_stiff``/``edge_stiff`` N*m^2
    (unadjusted); ``flap_coeffs`` (2, 5) and ``edge_coeffs`` (5,) of x^2..x^6; ``extra_columns``
    any further table columns (e.g. PitchAxis of old files)."""

    path: Path
    bl_fract: np.ndarray
    strc_twist_deg: np.ndarray
    mass_den: np.ndarray
    flap_stiff: np.ndarray
    edge_stiff: np.ndarray
    flap_coeffs: np.ndarray
    edge_coeffs: np.ndarray
    flap_damping_pct: np.ndarray
    edge_damping_pct: np.ndarray
    flap_tuner: np.ndarray
    adj_mass: float = 1.0
    adj_flap_stiff: float = 1.0
    adj_edge_stiff: float = 1.0
    extra_columns: dict = field(default_factory=dict)
    backend: str = "keys"
    notes: list = field(default_factory=list)

    def sections(self, flex_length: float):
        """BeamSections of the flexible blade (adjustment factors applied; EI1 flap, EI2 edge,
        twist in rad)."""
        from openfloat.modules.structure.sections import sections_from_distributed
        return sections_from_distributed(self.bl_fract * flex_length, self.mass_den * self.adj_mass,
                                         self.flap_stiff * self.adj_flap_stiff,
                                         self.edge_stiff * self.adj_edge_stiff,
                                         twist=np.radians(self.strc_twist_deg), name="blade")

    def modal_kwargs(self) -> dict:
        """Keyword arguments of :func:`openfloat.modules.structure.mode_shapes.blade_modal`
        taken from this file, twist in rad (add flex_length, hub_radius, tip_mass, n_nodes,
        rot_speed)."""
        return dict(bl_fract=self.bl_fract, mass_den=self.mass_den, flap_stiff=self.flap_stiff,
                    edge_stiff=self.edge_stiff, twist=np.radians(self.strc_twist_deg),
                    flap_coeffs=self.flap_coeffs, edge_coeffs=self.edge_coeffs,
                    adj_mass=self.adj_mass, adj_flap_stiff=self.adj_flap_stiff,
                    adj_edge_stiff=self.adj_edge_stiff, flap_tuner=self.flap_tuner)


@dataclass
class ElastoDynMain:
    """ElastoDyn main input file: every ``value  Key`` line in ``values`` (key as written), the
    output channel list, and resolved paths of the blade and tower files. ``get(key)`` is
    case-insensitive and accepts 'PreCone(1)' or 'PreCone1'."""

    path: Path
    values: dict
    out_list: list
    blade_files: list
    tower_file: Path
    keyfile: KeyFile = field(repr=False, default=None)
    backend: str = "keys"
    notes: list = field(default_factory=list)

    def get(self, key: str, kind=float, default=...):
        return self.keyfile.get(key, kind, default)

    # frequently used quantities (SI; angles in rad where stated)
    @property
    def num_blades(self) -> int:
        return self.get("NumBl", int)

    @property
    def tower_flex_length(self) -> float:
        """TowerHt - TowerBsHt (m)."""
        return self.get("TowerHt") - self.get("TowerBsHt")

    @property
    def blade_flex_length(self) -> float:
        """TipRad - HubRad (m)."""
        return self.get("TipRad") - self.get("HubRad")

    def precone_rad(self) -> np.ndarray:
        return np.radians([self.get(f"PreCone({k})") for k in range(1, self.num_blades + 1)])

    def tip_masses(self) -> np.ndarray:
        return np.array([self.get(f"TipMass({k})") for k in range(1, self.num_blades + 1)])


# ---------------------------------------------------------------------------------------------
# key-based readers
# ---------------------------------------------------------------------------------------------

def _tower_keys(path) -> ElastoDynTower:
    kf = KeyFile.read(path)
    n = kf.get("NTwInpSt", int)
    if n < 2:
        raise DataFileError("need at least 2 tower stations", file=str(kf.path), key="NTwInpSt",
                            line=kf.line_of("NTwInpSt"), value=n, expected=">= 2")
    cols, line = kf.table("DISTRIBUTED TOWER PROPERTIES", n, ("HtFract", "TMassDen", "TwFAStif", "TwSSStif"))
    _check_fraction(kf, "HtFract", cols["HtFract"], line)
    for c in ("TMassDen", "TwFAStif", "TwSSStif"):
        _check_positive(kf, c, cols[c], line)
    return ElastoDynTower(
        path=kf.path, ht_fract=cols["HtFract"], mass_den=cols["TMassDen"], fa_stiff=cols["TwFAStif"],
        ss_stiff=cols["TwSSStif"],
        fa_coeffs=np.array([_coeffs(kf, "TwFAM1Sh"), _coeffs(kf, "TwFAM2Sh")]),
        ss_coeffs=np.array([_coeffs(kf, "TwSSM1Sh"), _coeffs(kf, "TwSSM2Sh")]),
        fa_damping_pct=np.array([kf.get("TwrFADmp(1)"), kf.get("TwrFADmp(2)")]),
        ss_damping_pct=np.array([kf.get("TwrSSDmp(1)"), kf.get("TwrSSDmp(2)")]),
        fa_tuner=np.array([kf.get("FAStTunr(1)", default=1.0), kf.get("FAStTunr(2)", default=1.0)]),
        ss_tuner=np.array([kf.get("SSStTunr(1)", default=1.0), kf.get("SSStTunr(2)", default=1.0)]),
        adj_mass=kf.get("AdjTwMa", default=1.0), adj_fa_stiff=kf.get("AdjFASt", default=1.0),
        adj_ss_stiff=kf.get("AdjSSSt", default=1.0), backend="keys")


def _blade_keys(path) -> ElastoDynBlade:
    kf = KeyFile.read(path)
    n = kf.get("NBlInpSt", int)
    if n < 2:
        raise DataFileError("need at least 2 blade stations", file=str(kf.path), key="NBlInpSt",
                            line=kf.line_of("NBlInpSt"), value=n, expected=">= 2")
    req = ("BlFract", "StrcTwst", "BMassDen", "FlpStff", "EdgStff")
    cols, line = kf.table("DISTRIBUTED BLADE PROPERTIES", n, req)
    _check_fraction(kf, "BlFract", cols["BlFract"], line)
    for c in ("BMassDen", "FlpStff", "EdgStff"):
        _check_positive(kf, c, cols[c], line)
    extra = {k: v for k, v in cols.items() if k not in req}
    return ElastoDynBlade(
        path=kf.path, bl_fract=cols["BlFract"], strc_twist_deg=cols["StrcTwst"],
        mass_den=cols["BMassDen"], flap_stiff=cols["FlpStff"], edge_stiff=cols["EdgStff"],
        flap_coeffs=np.array([_coeffs(kf, "BldFl1Sh"), _coeffs(kf, "BldFl2Sh")]),
        edge_coeffs=_coeffs(kf, "BldEdgSh"),
        flap_damping_pct=np.array([kf.get("BldFlDmp(1)"), kf.get("BldFlDmp(2)")]),
        edge_damping_pct=np.array([kf.get("BldEdDmp(1)")]),
        flap_tuner=np.array([kf.get("FlStTunr(1)", default=1.0), kf.get("FlStTunr(2)", default=1.0)]),
        adj_mass=kf.get("AdjBlMs", default=1.0), adj_flap_stiff=kf.get("AdjFlSt", default=1.0),
        adj_edge_stiff=kf.get("AdjEdSt", default=1.0), extra_columns=extra, backend="keys")


_MAIN_REQUIRED = ("NumBl", "TipRad", "HubRad", "OverHang", "ShftTilt", "NacCMxn", "NacCMyn",
                  "NacCMzn", "Twr2Shft", "TowerHt", "TowerBsHt", "HubMass", "HubIner", "GenIner",
                  "NacMass", "NacYIner", "YawBrMass", "BldNodes", "TwrNodes", "TwrFile")


def _main_keys(path) -> ElastoDynMain:
    kf = KeyFile.read(path)
    for k in _MAIN_REQUIRED:
        kf.get(k, list)  # raises with a did-you-mean when missing
    nbl = kf.get("NumBl", int)
    if nbl not in (1, 2, 3):
        raise DataFileError("ElastoDyn supports 1, 2 or 3 blades", file=str(kf.path), key="NumBl",
                            line=kf.line_of("NumBl"), value=nbl, expected="1, 2 or 3")
    if kf.get("TowerHt") <= kf.get("TowerBsHt"):
        raise DataFileError("TowerHt must exceed TowerBsHt", file=str(kf.path), key="TowerHt",
                            line=kf.line_of("TowerHt"),
                            value=(kf.get("TowerHt"), kf.get("TowerBsHt")), expected="TowerHt > TowerBsHt")
    if kf.get("TipRad") <= kf.get("HubRad"):
        raise DataFileError("TipRad must exceed HubRad", file=str(kf.path), key="TipRad",
                            line=kf.line_of("TipRad"), value=(kf.get("TipRad"), kf.get("HubRad")))
    base = kf.path.parent
    blade_files = [openfast_path(kf.get(f"BldFile({k})", str), base) if kf.has(f"BldFile({k})")
                   else openfast_path(kf.get(f"BldFile{k}", str), base) for k in range(1, nbl + 1)]
    tower_file = openfast_path(kf.get("TwrFile", str), base)
    out_list = []
    for i, line in enumerate(kf.lines):
        if re.search(r"\bOutList\b", line) and not line.strip().startswith('"'):
            for nxt in kf.lines[i + 1:]:
                s = nxt.strip()
                if s.upper().startswith("END"):
                    break
                if s.startswith('"'):
                    out_list += [c.strip() for c in s.split('"')[1].replace(",", " ").split()]
            break
    values = {v[2]: (v[0][0] if len(v[0]) == 1 else v[0]) for v in kf.values.values() if v[0]}
    return ElastoDynMain(path=kf.path, values=values, out_list=out_list, blade_files=blade_files,
                         tower_file=tower_file, keyfile=kf, backend="keys")


# ---------------------------------------------------------------------------------------------
# openfast_io back end and cross-check
# ---------------------------------------------------------------------------------------------

def _openfast_reader():
    from openfast_io.FAST_reader import InputReader_OpenFAST  # lazy: slow import
    return InputReader_OpenFAST()


def _tower_ofio(path) -> ElastoDynTower:
    r = _openfast_reader()
    r.read_ElastoDynTower(str(path))
    d = r.fst_vt["ElastoDynTower"]
    a = lambda k: np.asarray(d[k], float)  # noqa: E731
    return ElastoDynTower(
        path=Path(path), ht_fract=a("HtFract"), mass_den=a("TMassDen"), fa_stiff=a("TwFAStif"),
        ss_stiff=a("TwSSStif"), fa_coeffs=np.array([a("TwFAM1Sh"), a("TwFAM2Sh")]),
        ss_coeffs=np.array([a("TwSSM1Sh"), a("TwSSM2Sh")]),
        fa_damping_pct=np.array([d["TwrFADmp1"], d["TwrFADmp2"]], float),
        ss_damping_pct=np.array([d["TwrSSDmp1"], d["TwrSSDmp2"]], float),
        fa_tuner=np.array([d["FAStTunr1"], d["FAStTunr2"]], float),
        ss_tuner=np.array([d["SSStTunr1"], d["SSStTunr2"]], float),
        adj_mass=float(d["AdjTwMa"]), adj_fa_stiff=float(d["AdjFASt"]),
        adj_ss_stiff=float(d["AdjSSSt"]), backend="openfast_io")


def _blade_ofio(path) -> ElastoDynBlade:
    r = _openfast_reader()
    r.read_ElastoDynBlade(str(path), 0)
    d = r.fst_vt["ElastoDynBlade"][0]
    a = lambda k: np.asarray(d[k], float)  # noqa: E731
    return ElastoDynBlade(
        path=Path(path), bl_fract=a("BlFract"), strc_twist_deg=a("StrcTwst"), mass_den=a("BMassDen"),
        flap_stiff=a("FlpStff"), edge_stiff=a("EdgStff"),
        flap_coeffs=np.array([a("BldFl1Sh"), a("BldFl2Sh")]), edge_coeffs=a("BldEdgSh"),
        flap_damping_pct=np.array([d["BldFlDmp1"], d["BldFlDmp2"]], float),
        edge_damping_pct=np.array([d["BldEdDmp1"]], float),
        flap_tuner=np.array([d["FlStTunr1"], d["FlStTunr2"]], float),
        adj_mass=float(d["AdjBlMs"]), adj_flap_stiff=float(d["AdjFlSt"]),
        adj_edge_stiff=float(d["AdjEdSt"]), backend="openfast_io")


def _compare(a, b, names) -> list[str]:
    diffs = []
    for n in names:
        x, y = getattr(a, n), getattr(b, n)
        x, y = np.asarray(x, float), np.asarray(y, float)
        if x.shape != y.shape or not np.allclose(x, y, rtol=1e-10, atol=0.0):
            diffs.append(n)
    return diffs


_TOWER_FIELDS = ("ht_fract", "mass_den", "fa_stiff", "ss_stiff", "fa_coeffs", "ss_coeffs",
                 "fa_damping_pct", "ss_damping_pct", "fa_tuner", "ss_tuner", "adj_mass",
                 "adj_fa_stiff", "adj_ss_stiff")
_BLADE_FIELDS = ("bl_fract", "strc_twist_deg", "mass_den", "flap_stiff", "edge_stiff",
                 "flap_coeffs", "edge_coeffs", "flap_damping_pct", "edge_damping_pct",
                 "flap_tuner", "adj_mass", "adj_flap_stiff", "adj_edge_stiff")


def _read(path, backend, keys_fn, ofio_fn, fields):
    path = Path(path)
    if not path.is_file():
        raise DataFileError("ElastoDyn file not found", file=str(path))
    if backend not in ("auto", "keys", "openfast_io"):
        raise DataFileError("unknown reader backend", key="backend", value=backend,
                            expected="'auto', 'keys' or 'openfast_io'")
    if backend == "keys":
        return keys_fn(path)
    if backend == "openfast_io":
        return ofio_fn(path)
    keyed = keys_fn(path)  # validates and gives line-numbered errors
    try:
        ofio = ofio_fn(path)
    except ImportError:
        keyed.notes.append("openfast_io not installed: key-based reader used")
        return keyed
    except Exception as exc:  # positional reader failed on this layout
        keyed.notes.append(f"openfast_io failed ({type(exc).__name__}: {exc}); key-based reader used")
        return keyed
    diffs = _compare(keyed, ofio, fields)
    if diffs:
        keyed.notes.append("openfast_io disagrees with the key-based parse on "
                           + ", ".join(diffs) + " (different file layout?); key-based values used")
        return keyed
    ofio.notes.append("openfast_io result cross-checked against the key-based parse")
    if hasattr(keyed, "extra_columns"):
        ofio.extra_columns = keyed.extra_columns
    return ofio


def read_elastodyn_tower(path, *, backend: str = "auto") -> ElastoDynTower:
    """Read an ElastoDyn tower file (see module docstring for ``backend``)."""
    return _read(path, backend, _tower_keys, _tower_ofio, _TOWER_FIELDS)


def read_elastodyn_blade(path, *, backend: str = "auto") -> ElastoDynBlade:
    """Read an ElastoDyn blade file (see module docstring for ``backend``)."""
    return _read(path, backend, _blade_keys, _blade_ofio, _BLADE_FIELDS)


def read_elastodyn_main(path, *, backend: str = "auto") -> ElastoDynMain:
    """Read an ElastoDyn main input file.

    The key-based parse is authoritative for the main file (it keeps every key whatever the
    ElastoDyn version); with ``backend`` 'auto'/'openfast_io' the scalar values openfast_io
    returns are cross-checked and any disagreement is listed in ``notes``."""
    path = Path(path)
    if not path.is_file():
        raise DataFileError("ElastoDyn file not found", file=str(path))
    main = _main_keys(path)
    if backend == "keys":
        return main
    try:
        r = _openfast_reader()
        r.read_ElastoDyn(str(path))
        d = r.fst_vt["ElastoDyn"]
    except ImportError:
        main.notes.append("openfast_io not installed: key-based reader only")
        return main
    except Exception as exc:
        if backend == "openfast_io":
            raise DataFileError(f"openfast_io cannot read this file: {exc}", file=str(path)) from None
        main.notes.append(f"openfast_io failed ({type(exc).__name__}); key-based reader used")
        return main
    bad = []
    for k, v in d.items():
        if k in ("TwrGagNd", "BldGagNd"):
            continue  # openfast_io stores 0 for unused gauge lists
        if isinstance(v, (bool, int, float)) and not isinstance(v, str) and main.keyfile.has(k):
            mine = main.keyfile.values[_canon(k)][0][0]
            if isinstance(mine, (int, float)) and not np.isclose(float(mine), float(v), rtol=1e-12):
                bad.append(k)
    if bad:
        main.notes.append("openfast_io disagrees with the key-based parse on " + ", ".join(bad)
                          + "; key-based values used")
    else:
        main.notes.append("openfast_io values cross-checked against the key-based parse")
        main.backend = "openfast_io (checked)"
    return main


# ---------------------------------------------------------------------------------------------
# rosco test cases (located lazily; rosco is never imported)
# ---------------------------------------------------------------------------------------------

def rosco_test_case_path(*parts: str) -> Path:
    """Path inside the rosco distribution's ``Examples/Test_Cases`` (e.g. 'NREL-5MW',
    'NRELOffshrBsline5MW_Onshore_ElastoDyn.dat'); DataFileError when rosco is not installed."""
    from importlib import metadata
    try:
        dist = metadata.distribution("rosco")
    except metadata.PackageNotFoundError:
        raise DataFileError("the rosco package (which ships the reference turbine decks) is not "
                            "installed", key="rosco") from None
    root = Path(dist.locate_file("Examples/Test_Cases"))
    path = root.joinpath(*parts)
    if not path.exists():
        raise DataFileError("not found in the rosco test cases", file=str(path))
    return path
