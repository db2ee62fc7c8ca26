"""Typed config of the hydrodynamics module and of the environment's sea state.

Hydro section (deck key ``hydro``): linear potential flow from WAMIT files or from a hull geometry
solved with Capytaine (``hull``), first-order wave excitation, optional second-order loads
(``second_order``: mean drift, Newman, full difference/sum QTFs; the older ``drift`` section still
works), Morison strip members (``members``) and HydroDyn-style additional loads. The sea state (waves, current, wave
elevation probes) is part of ``environment.sea_state`` (schema :data:`SEA_STATE`, used by
openfloat/io/deck.py) because every module that needs water kinematics shares it.
"""

from openfloat.core.schema import Field

ZERO6 = [[0.0] * 6 for _ in range(6)]

# ------------------------------------------------------------------------------ sea state
CURRENT = {
    "uniform_speed": Field("float", "m/s", default=0.0, description="depth-independent current (CurrDIV)"),
    "uniform_direction_deg": Field("float", "deg", default=0.0,
                                   description="direction the uniform current flows to, from +x towards +y"),
    "subsurface_speed": Field("float", "m/s", default=0.0,
                              description="sub-surface power-law current at the MWL (CurrSSV0)"),
    "subsurface_direction_deg": Field("float", "deg", default=0.0, description="direction of the sub-surface current"),
    "subsurface_exponent": Field("float", minimum=0.0, exclusive_minimum=True, default=1.0 / 7.0,
                                 description="power-law exponent of the sub-surface current"),
    "near_surface_speed": Field("float", "m/s", default=0.0,
                                description="near-surface linear current at the MWL (CurrNSV0)"),
    "near_surface_direction_deg": Field("float", "deg", default=0.0, description="direction of the near-surface current"),
    "near_surface_ref_depth": Field("float", "m", minimum=0.0, exclusive_minimum=True, default=20.0,
                                    description="depth where the near-surface current vanishes (CurrNSRef)"),
}

SEA_STATE = {
    "waves": Field("choice", choices=("still", "regular", "irregular"), default="still",
                   description="still water, a regular Airy wave or an irregular long-crested (or spread) sea"),
    "height": Field("float", "m", minimum=0.0, default=None, description="regular wave height H = 2a"),
    "period": Field("float", "s", minimum=0.0, exclusive_minimum=True, default=None,
                    description="regular wave period"),
    "phase_deg": Field("float", "deg", default=0.0, description="regular wave phase at the origin"),
    "spectrum": Field("choice", choices=("jonswap", "pierson-moskowitz", "issc", "table"), default="jonswap",
                      description="irregular-sea spectrum"),
    "hs": Field("float", "m", minimum=0.0, exclusive_minimum=True, default=None, description="significant wave height"),
    "tp": Field("float", "s", minimum=0.0, exclusive_minimum=True, default=None, description="peak period (jonswap, PM)"),
    "t1": Field("float", "s", minimum=0.0, exclusive_minimum=True, default=None, description="mean period (issc)"),
    "gamma": Field("float", minimum=1.0, default=None,
                   description="JONSWAP peak-enhancement factor (default: the IEC 61400-3 value from Hs, Tp)"),
    "table": Field("matrix", "rad/s, m^2 s/rad", default=None,
                   description="user spectrum: rows of (omega, S(omega)), linear interpolation"),
    "heading_deg": Field("float", "deg", default=0.0,
                         description="(mean) direction the waves travel to, from +x towards +y (WaveDir)"),
    "spreading": Field("choice", choices=("none", "cos2s", "cosn"), default="none",
                       description="directional spreading function"),
    "spreading_parameter": Field("float", minimum=0.0, exclusive_minimum=True, default=None,
                                 description="s of cos-2s or n of cos^n"),
    "n_directions": Field("int", minimum=1, default=1, description="equal-energy directions of a spread sea"),
    "seed": Field("int", minimum=0, default=1, description="random seed (same seed, same sea on any machine)"),
    "random_amplitudes": Field("bool", default=False,
                               description="Rayleigh-distributed amplitudes instead of deterministic ones"),
    "duration": Field("float", "s", minimum=0.0, exclusive_minimum=True, default=None,
                      description="repeat period of the irregular sea, d omega = 2 pi / duration "
                                  "(default: the simulation t_max, at least 600 s)"),
    "omega_max": Field("float", "rad/s", minimum=0.0, exclusive_minimum=True, default=2.5,
                       description="highest wave frequency kept (WvHiCOff)"),
    "omega_min": Field("float", "rad/s", minimum=0.0, default=0.0, description="lowest wave frequency kept (WvLowCOff)"),
    "ramp_time": Field("float", "s", minimum=0.0, default=0.0,
                       description="waves (excitation, drift, kinematics, elevation) ramped in smoothly over this "
                                   "time, r = (1 - cos(pi t / T)) / 2, to avoid start-up transients"),
    "stretching": Field("choice", choices=("none", "vertical", "extrapolation", "wheeler"), default="wheeler",
                        description="kinematics above the MWL for Morison members (WaveStMod)"),
    "current": Field("section", schema=CURRENT, default={}, description="steady current profile"),
    "elevation_points": Field("matrix", "m", default=[[0.0, 0.0]],
                              description="(x, y) points of the Wave1Elev, Wave2Elev, ... channels"),
}

# ------------------------------------------------------------------------------ hydro
RADIATION = {
    "method": Field("choice", choices=("convolution", "state_space", "none"), default="convolution",
                    description="radiation memory: convolution of the retardation kernel, its state-space fit, or none"),
    "t_cut": Field("float", "s", minimum=0.0, exclusive_minimum=True, default=60.0,
                   description="kernel cut-off time (HydroDyn RdtnTMax); the kernel step is the simulation dt"),
    "taper_fraction": Field("float", minimum=0.0, maximum=1.0, default=0.2,
                            description="cos^2 taper of B(w) beyond the last WAMIT frequency, as a fraction of it"),
}

GEOMETRY_HYDROSTATICS = {
    "volume": Field("float", "m^3", minimum=0.0, description="displaced volume"),
    "cob": Field("vector", "m", shape=(3,), description="centre of buoyancy"),
    "waterplane_area": Field("float", "m^2", minimum=0.0, description="water-plane area"),
    "waterplane_ixx": Field("float", "m^4", minimum=0.0, default=0.0, description="int y^2 dS about the reference point"),
    "waterplane_iyy": Field("float", "m^4", minimum=0.0, default=0.0, description="int x^2 dS about the reference point"),
}

ADDITIONAL = {
    "preload": Field("vector", "N, N m", shape=(6,), default=[0.0] * 6, description="additional preload (AddF0)"),
    "linear_stiffness": Field("matrix", "N/m, N/rad, N m/m, N m/rad", shape=(6, 6), default=ZERO6,
                              description="additional linear stiffness (AddCLin)"),
    "linear_damping": Field("matrix", "N/(m/s), N m/(rad/s)", shape=(6, 6), default=ZERO6,
                            description="additional linear damping (AddBLin)"),
    "added_mass": Field("matrix", "kg, kg m, kg m^2", shape=(6, 6), default=ZERO6,
                        description="additional added mass (e.g. heave plates), solved implicitly with the structure"),
    "quadratic_damping": Field("matrix", "N/(m/s)^2, N m/(rad/s)^2", shape=(6, 6), default=ZERO6,
                               description="additional quadratic drag (AddBQuad): F_i = -sum_j BQ_ij |v_j| v_j"),
}

HULL_PART = {
    "type": Field("choice", choices=("vertical_cylinder", "rectangular_column", "pontoon", "heave_plate",
                                     "horizontal_cylinder"),
                  description="kind of hull part"),
    "center": Field("vector", "m", shape=(3,), default=[0.0, 0.0, 0.0],
                    description="centre of the part (x, y) and, for pontoons/plates/horizontal cylinders, its z; "
                                "vertical cylinders and columns are placed by z_bottom/z_top"),
    "diameter": Field("float", "m", minimum=0.0, exclusive_minimum=True, default=None,
                      description="vertical cylinder, heave plate or horizontal cylinder diameter"),
    "size": Field("vector", "m", default=None,
                  description="rectangular column [lx, ly] or pontoon [length, width, height]"),
    "z_bottom": Field("float", "m", default=None, description="bottom of a vertical cylinder/column (z up from MSL)"),
    "z_top": Field("float", "m", default=0.0, description="top of a vertical cylinder/column (0 or above: pierces the MWL)"),
    "thickness": Field("float", "m", minimum=0.0, exclusive_minimum=True, default=0.5,
                       description="heave-plate thickness"),
    "length": Field("float", "m", minimum=0.0, exclusive_minimum=True, default=None,
                    description="horizontal cylinder / pontoon length"),
    "heading_deg": Field("float", "deg", default=0.0,
                         description="pontoon / horizontal cylinder axis direction from +x towards +y"),
}

HULL = {
    "parts": Field("list", schema=HULL_PART, default=None,
                   description="hull made of simple parts (alternative to mesh_file)"),
    "mesh_file": Field("path", default=None, description="a mesh file Capytaine reads (.gdf, .dat, .msh, .stl, ...)"),
    "panel_size": Field("float", "m", minimum=0.0, exclusive_minimum=True, default=2.0,
                        description="target panel size of the generated mesh"),
    "omega_min": Field("float", "rad/s", minimum=0.0, exclusive_minimum=True, default=0.1,
                       description="lowest frequency solved"),
    "omega_max": Field("float", "rad/s", minimum=0.0, exclusive_minimum=True, default=3.0,
                       description="highest frequency solved"),
    "n_omega": Field("int", minimum=2, default=30, description="number of frequencies (evenly spaced)"),
    "headings_deg": Field("list", "deg", item_kind="float", default=[0.0],
                          description="wave headings of the diffraction problems (the sea's headings must be inside)"),
    "irregular_frequencies": Field("choice", choices=("lid", "none"), default="lid",
                                   description="remove irregular frequencies with a lid mesh in the water plane"),
    "cache": Field("bool", default=True, description="reuse results from the hydro cache (~/.cache/openfloat, $OPENFLOAT_CACHE)"),
}

MEMBER = {
    "name": Field("str", default="", description="member label"),
    "joint1": Field("vector", "m", shape=(3,), description="first end, platform frame (origin at the reference point)"),
    "joint2": Field("vector", "m", shape=(3,), description="second end"),
    "diameter": Field("float", "m", minimum=0.0, exclusive_minimum=True, description="diameter (at joint1)"),
    "diameter2": Field("float", "m", minimum=0.0, exclusive_minimum=True, default=None,
                       description="diameter at joint2 (tapered member)"),
    "cd": Field("float", minimum=0.0, default=1.0, description="transverse drag coefficient"),
    "ca": Field("float", minimum=0.0, default=1.0, description="transverse added-mass coefficient"),
    "cp": Field("float", minimum=0.0, default=1.0, description="Froude-Krylov (dynamic pressure) coefficient"),
    "axial_cd": Field("float", minimum=0.0, default=0.0, description="axial drag coefficient of the exposed ends / plates"),
    "axial_ca": Field("float", minimum=0.0, default=0.0, description="axial added-mass coefficient of the ends / plates"),
    "axial_cp": Field("float", minimum=0.0, default=0.0, description="axial dynamic-pressure coefficient of the ends"),
    "plate_diameter": Field("float", "m", minimum=0.0, exclusive_minimum=True, default=None,
                            description="heave-plate diameter at the exposed ends"),
    "exposed_ends": Field("list", item_kind="bool", default=[True, True], description="which ends carry axial loads"),
    "flooded": Field("bool", default=False, description="free-flooding member (no buoyancy, no Froude-Krylov)"),
    "terms": Field("choice", choices=("auto", "drag_only", "full"), default="auto",
                   description="drag only (with potential flow), or drag + inertia + buoyancy (Morison hull); "
                               "auto = drag_only when the hull has potential-flow coefficients"),
    "max_strip_length": Field("float", "m", minimum=0.0, exclusive_minimum=True, default=2.0,
                              description="strip length of the discretisation"),
}

MORISON = {
    "kinematics_at": Field("choice", choices=("undisplaced", "displaced"), default="undisplaced",
                           description="HydroDyn WaveDisp: 'undisplaced' (WaveDisp = 0, the value of OpenFAST's "
                                       "HydroDyn template and r-test decks) = wave kinematics at the strips' rest "
                                       "positions, precomputed at init as time series and interpolated; "
                                       "'displaced' (WaveDisp = 1) = summed over all wave components at the "
                                       "displaced strips at every evaluation (cost ~ components x strips)"),
    "wave_dt": Field("float", "s", minimum=0.0, exclusive_minimum=True, default=None,
                     description="sample step of the precomputed kinematics (undisplaced; default: the simulation dt; "
                                 "rounded down so that the sea's repeat period is a whole number of samples)"),
    "interpolation": Field("choice", choices=("linear", "cubic"), default="linear",
                           description="time interpolation of the precomputed kinematics: linear (exact at the "
                                       "samples) or cubic Catmull-Rom (for a coarser wave_dt)"),
    "max_memory_mb": Field("float", "MB", minimum=0.0, exclusive_minimum=True, default=2048.0,
                           description="limit on the precomputed series (samples x (7 strips + 8 ends) x 4 bytes); "
                                       "a warning is issued above 256 MB"),
}

DRIFT = {
    "method": Field("choice", choices=("none", "newman", "newman_geometric", "mean"), default="none",
                    description="second-order drift: Newman slow drift (arithmetic or geometric mean QTF) or mean only"),
    "file_ext": Field("str", default=".12d", description="WAMIT drift file next to the WAMIT root (.12d, .8, .9)"),
    "motion": Field("choice", choices=("free", "fixed"), default="free",
                    description="Capytaine hull (far-field drift from its Kochin functions): body motion in the drift, "
                                "'free' = the floating body's RAOs from the hull's A, B, X and restoring with mass_matrix, "
                                "stiffness, damping and hydro.additional (the .12d convention), 'fixed' = diffraction only"),
    "mass_matrix": Field("matrix", "kg, kg m, kg m^2", shape=(6, 6), default=None,
                         description="rigid-body mass matrix of the whole floating system about the reference point "
                                     "(motion: free, Capytaine hull); its centre of mass also gives the weight restoring"),
    "stiffness": Field("matrix", "N/m, N/rad, N m/m, N m/rad", shape=(6, 6), default=ZERO6,
                       description="linearized mooring / tendon stiffness about the mean position used in the drift RAOs "
                                   "(motion: free; hydrostatics and hydro.additional.linear_stiffness are added)"),
    "damping": Field("matrix", "N/(m/s), N m/(rad/s)", shape=(6, 6), default=ZERO6,
                     description="extra linear damping in the drift RAOs (motion: free; radiation damping and "
                                 "hydro.additional.linear_damping are added)"),
}

SECOND_ORDER = {
    "difference": Field("choice", choices=("none", "mean", "newman", "full_qtf"), default=None,
                        description="difference-frequency load: none, mean drift only, Newman's approximation "
                                    "(diagonal of the QTF), or the full difference-frequency QTF (double sum, "
                                    "precomputed at init for the undisplaced body). Unset: taken from the older "
                                    "hydro.drift section (method none/mean/newman/newman_geometric). HydroDyn: "
                                    "DiffQTF 0 + MnDrift/NewmanApp 0 -> none; MnDrift 7/8/9/10/11/12 -> mean; "
                                    "NewmanApp 7/8/9/10/11/12 -> newman (from .7/.8/.9/.10d/.11d/.12d); "
                                    "DiffQTF 10/11/12 -> full_qtf (12 = .12d file)"),
    "newman_form": Field("choice", choices=("arithmetic", "geometric"), default="geometric",
                         description="Newman's off-diagonal QTF from the diagonal: (D_j + D_k)/2 or the "
                                     "sign-weighted sqrt(abs(D_j D_k)) of HydroDyn's NewmanApp"),
    "sum": Field("choice", choices=("none", "full_qtf"), default="none",
                 description="sum-frequency load: none or the full sum-frequency QTF (HydroDyn SumQTF 10/11/12 "
                             "-> full_qtf with the .12s file)"),
    "difference_file": Field("path", must_exist=False, default=None,
                             description="difference-frequency QTF / mean-drift file (default: the WAMIT root + "
                                         "'.12d' for full_qtf, + hydro.drift.file_ext for mean/newman)"),
    "sum_file": Field("path", must_exist=False, default=None,
                      description="sum-frequency QTF file (default: the WAMIT root + '.12s')"),
    "difference_omega_min": Field("float", "rad/s", minimum=0.0, default=0.0,
                                  description="lowest difference frequency kept (HydroDyn WvLowCOffD; > 0 also drops "
                                              "the mean drift, as HydroDyn; full_qtf only, HydroDyn's NewmanApp "
                                              "ignores it)"),
    "difference_omega_max": Field("float", "rad/s", minimum=0.0, exclusive_minimum=True, default=3.5,
                                  description="highest difference frequency kept (HydroDyn WvHiCOffD)"),
    "sum_omega_min": Field("float", "rad/s", minimum=0.0, default=0.0,
                           description="lowest sum frequency kept (HydroDyn WvLowCOffS)"),
    "sum_omega_max": Field("float", "rad/s", minimum=0.0, exclusive_minimum=True, default=3.5,
                           description="highest sum frequency kept (HydroDyn WvHiCOffS)"),
    "wave_dt": Field("float", "s", minimum=0.0, exclusive_minimum=True, default=None,
                     description="sample step of the precomputed full-QTF load series (default: the simulation "
                                 "dt; rounded down so that the sea's repeat period is a whole number of samples)"),
}

SCHEMA = {
    "wamit": Field("path", must_exist=False, default=None,
                   description="root name of the WAMIT files (.1, .3, .hst), as HydroDyn's PotFile"),
    "wamit_ulen": Field("float", "m", minimum=0.0, exclusive_minimum=True, default=1.0,
                        description="WAMIT characteristic length ULEN"),
    "hull": Field("section", schema=HULL, default=None,
                  description="hull geometry whose coefficients Capytaine computes (used when no wamit root is given)"),
    "displaced_volume": Field("float", "m^3", minimum=0.0, default=None,
                              description="PtfmVol0: displaced volume at rest (default: from the hull / geometry / 0)"),
    "cob_xy": Field("vector", "m", shape=(2,), default=None,
                    description="centre of buoyancy x, y (default: from the hull, else 0, 0)"),
    "hydrostatics": Field("choice", choices=("wamit", "geometry", "none"), default="wamit",
                          description="linear restoring from the potential-flow data (.hst or Capytaine), "
                                      "the geometry section, or none"),
    "geometry": Field("section", schema=GEOMETRY_HYDROSTATICS, default=None,
                      description="water-plane and volume properties (hydrostatics: geometry)"),
    "added_mass": Field("choice", choices=("wamit_infinite", "none"), default="wamit_infinite",
                        description="infinite-frequency added mass of the potential-flow data"),
    "radiation": Field("section", schema=RADIATION, default={}, description="radiation memory"),
    "excitation": Field("choice", choices=("potential_flow", "none"), default="potential_flow",
                        description="first-order wave excitation from the potential-flow data (.3 or Capytaine)"),
    "excitation_at": Field("choice", choices=("displaced", "undisplaced"), default="displaced",
                           description="HydroDyn ExctnDisp: 'displaced' (ExctnDisp = 1) = incident-wave phase at the "
                                       "displaced (x, y), summed per evaluation; 'undisplaced' (ExctnDisp = 0) = at "
                                       "the rest position, precomputed as a time series and interpolated"),
    "drift": Field("section", schema=DRIFT, default={}, description="second-order mean / slow drift"),
    "second_order": Field("section", schema=SECOND_ORDER, default={},
                          description="second-order wave loads: difference (mean / Newman / full QTF) and sum "
                                      "frequency (full QTF), as HydroDyn's WAMIT2; hydro.drift.method must be none "
                                      "or agree with it"),
    "members": Field("list", schema=MEMBER, default=None, description="Morison strip-theory members"),
    "morison": Field("section", schema=MORISON, default={}, description="Morison options"),
    "additional": Field("section", schema=ADDITIONAL, default={}, description="additional loads (HydroDyn Add*)"),
}
