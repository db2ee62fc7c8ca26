"""Typed config of the flexible turbine structure (``structure: {model: elastic, ...}``).

Geometry, masses, DOF switches, initial conditions and the tower/blade files come from an
ElastoDyn main input file; the deck may override DOF switches, initial conditions, the platform
mass/inertia/CM, the tower or blade files and add rigid bodies carried by the platform.

File references (``elastodyn``, ``tower_file``, ``blade_files``) may be relative to the deck,
start with ``{reference}`` (the shared reference data) or ``rosco:`` (a path below the rosco
package's Examples/Test_Cases, e.g. ``rosco:NREL-5MW/NRELOffshrBsline5MW_Onshore_ElastoDyn.dat``).
"""

from __future__ import annotations

from pathlib import Path

from openfloat.core.errors import DeckError
from openfloat.core.paths import reference_root
from openfloat.core.schema import Field
from openfloat.modules.structure.config import RIGID_BODY

# deck DOF name -> ElastoDyn flag
DOF_FLAGS = {
    "surge": "PtfmSgDOF", "sway": "PtfmSwDOF", "heave": "PtfmHvDOF", "roll": "PtfmRDOF",
    "pitch": "PtfmPDOF", "yaw": "PtfmYDOF",
    "tower_fa1": "TwFADOF1", "tower_fa2": "TwFADOF2", "tower_ss1": "TwSSDOF1", "tower_ss2": "TwSSDOF2",
    "nacelle_yaw": "YawDOF", "generator": "GenDOF", "drivetrain": "DrTrDOF",
    "flap1": "FlapDOF1", "flap2": "FlapDOF2", "edge1": "EdgeDOF",
}

INITIAL = {
    "surge": ("m", "PtfmSurge"), "sway": ("m", "PtfmSway"), "heave": ("m", "PtfmHeave"),
    "roll": ("deg", "PtfmRoll"), "pitch": ("deg", "PtfmPitch"), "yaw": ("deg", "PtfmYaw"),
    "tower_fa": ("m", "TTDspFA"), "tower_ss": ("m", "TTDspSS"), "nacelle_yaw": ("deg", "NacYaw"),
    "azimuth": ("deg", "Azimuth"), "rotor_speed": ("rpm", "RotSpeed"),
    "blade_oop": ("m", "OoPDefl"), "blade_ip": ("m", "IPDefl"), "blade_pitch": ("deg", "BlPitch(1)"),
}

PLATFORM = {
    "mass": Field("float", "kg", minimum=0.0, description="platform mass (PtfmMass)"),
    "cm": Field("vector", "m", shape=(3,), description="platform CM, undisplaced (PtfmCMxt, yt, zt)"),
    "inertia": Field("vector", "kg m^2", shape=(3,), minimum=0.0,
                     description="roll, pitch, yaw inertia about the platform CM (PtfmRIner, PIner, YIner)"),
}

TOWER_TABLE = {
    "columns": Field("list", item_kind="str", description="column names: elevation_m (above the tower base), "
                     "d_out_m (or _mm), thickness_mm (or _m), optional point_mass_t (or _kg)"),
    "rows": Field("list", item_kind="any", description="one list of numbers per station, base first"),
    "E": Field("float", "Pa", minimum=0.0, exclusive_minimum=True, description="Young's modulus of the tube"),
    "density": Field("float", "kg/m^3", minimum=0.0, exclusive_minimum=True, description="tube material density"),
    "base_height": Field("float", "m", description="tower base above MSL (replaces TowerBsHt)"),
    "top_height": Field("float", "m", description="tower top above MSL (replaces TowerHt)"),
    "damping_pct": Field("vector", "%", shape=(2,), default=None, minimum=0.0,
                         description="modal damping of modes 1, 2 (FA and SS; default: the ElastoDyn tower file's)"),
    "base_mass": Field("matrix", "kg, kg m, kg m^2", shape=(6, 6), default=None,
                       description="6x6 base mass for the mode-shape analysis (BModes floating base; default clamped)"),
    "base_stiffness": Field("matrix", "N/m, N, N m/rad", shape=(6, 6), default=None,
                            description="6x6 base stiffness for the mode-shape analysis (default clamped)"),
    "n_elements": Field("int", default=60, minimum=4, description="beam finite elements of the mode-shape analysis"),
}

SCHEMA = {
    "elastodyn": Field("str", description="ElastoDyn main input file (relative, {reference}/..., or rosco:...)"),
    "tower_table": Field("section", default=None, schema=TOWER_TABLE,
                         description="tower from outer diameter / wall thickness / point-mass stations instead of "
                         "the ElastoDyn tower file: properties and FA/SS mode shapes from a beam-FE eigen-analysis "
                         "with the RNA at the top (openfloat.modules.structure.tower_from_table)"),
    "tower_file": Field("str", default=None, description="ElastoDyn tower file (overrides TwrFile)"),
    "blade_files": Field("list", item_kind="str", default=None,
                         description="ElastoDyn blade file(s): one for all blades or one per blade (overrides BldFile)"),
    "tower_base_height": Field("float", "m", default=None,
                               description="tower base above MSL, replacing the file's TowerBsHt (e.g. a land-based "
                               "file on a floater); the tower file's distributed properties span TowerHt - this, "
                               "as in ElastoDyn"),
    "reference_point": Field("vector", "m", default=None, shape=(3,),
                             description="platform reference point (default PtfmRefxt, yt, zt of the file)"),
    "dofs": Field("section", default={}, schema={
        k: Field("bool", default=None, description=f"enable {k} (default: ElastoDyn {v})")
        for k, v in DOF_FLAGS.items()}, description="DOF switches overriding the ElastoDyn flags"),
    "initial": Field("section", default={}, schema={
        k: Field("float", u, default=None, description=f"initial {k} (default: ElastoDyn {v})")
        for k, (u, v) in INITIAL.items()}, description="initial conditions overriding the file"),
    "platform": Field("section", default=None, schema=PLATFORM,
                      description="platform mass, CM and inertia (overrides the file's Ptfm* values)"),
    "bodies": Field("list", schema=RIGID_BODY, default=[], description="extra rigid bodies carried by the platform"),
    "yaw_spring": Field("float", "N m/rad", default=0.0, minimum=0.0,
                        description="nacelle-yaw spring (ServoDyn YawSpr) when the yaw DOF is on"),
    "yaw_damping": Field("float", "N m s/rad", default=0.0, minimum=0.0,
                         description="nacelle-yaw damper (ServoDyn YawDamp)"),
    "yaw_neutral": Field("float", "deg", default=0.0, description="neutral yaw (ServoDyn YawNeut)"),
    "tower_nodes": Field("int", default=None, minimum=2, description="tower analysis nodes (default TwrNodes)"),
    "blade_nodes": Field("int", default=None, minimum=2, description="blade analysis nodes (default BldNodes)"),
    "structural_damping": Field("float", default=1.0, minimum=0.0,
                                description="factor on the ElastoDyn modal damping ratios (0 = undamped)"),
    "backend": Field("choice", choices=("keys", "auto", "openfast_io"), default="keys",
                     description="ElastoDyn reader back end (openfloat.io.elastodyn)"),
}


def resolve_file(value: str, deck_dir: str | Path, key: str, deck_file: str = "") -> Path:
    """Resolve a file reference of this section (see module docstring)."""
    if value.startswith("rosco:"):
        from openfloat.io.elastodyn import rosco_test_case_path

        parts = [p for p in value[len("rosco:"):].replace("\\", "/").split("/") if p]
        return rosco_test_case_path(*parts)
    if value.startswith("{reference}"):
        p = reference_root() / value[len("{reference}"):].lstrip("/\\")
    else:
        p = Path(value)
        if not p.is_absolute():
            p = Path(deck_dir) / p
    if not p.is_file():
        raise DeckError(f"file not found: {p}", file=deck_file, key=key, value=value,
                        expected="an existing ElastoDyn file")
    return p.resolve()
