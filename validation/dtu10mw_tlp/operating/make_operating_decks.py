"""Write the five operating decks deck_c1.yaml ... deck_c5.yaml (DTU 10-MW RWT on the DTU 10-MW TLP).

Every number of the decks is derived here from three sources, and the derivation is written into the
deck header:

- the user's OpenFAST v3.3 deck of the land-based DTU 10-MW RWT (../shared/reference/dtu10mw_rwt/, the
  turbine, its ROSCO controller, its AeroDyn/ElastoDyn files), imported by ``openfast:``;
- validation/dtu10mw_tlp/deck.yaml (hull parts, tendon fairleads, EA, C1 unstretched length, the total
  mass/COG/inertia of the validation model);
- ../shared/validation/published.yaml section ``dtu10mw_tlp`` (tendon inclinations of C1-C5, the
  irregular sea Hs, Tp, gamma), read at generation time.

Platform = published total (validation model) minus the turbine as modelled (the 6x6 rigid-body mass
matrix of the elastic DTU turbine about the MSL origin, from the structure module itself):
    m_p = m - m_t,   z_p = (m z_G - S_t) / m_p,   I_p = (I_G + m z_G^2) - I_t,O - m_p z_p^2
with S_t = M_t[0, 4] (first moment) and I_t,O = M_t[3, 3], M_t[4, 4], M_t[5, 5].

Inclined tendons (C2-C5): the fairleads of validation/dtu10mw_tlp (r_f, z_f) stay; each tendon runs at
the published inclination a from the horizontal, so the anchor radius is r_a = r_f + (z_f + h) / tan(a);
the vertical pretension per tendon T_v is C1's (buoyancy - weight unchanged), so the tendon tension is
T = T_v / sin(a) and the unstretched length L0 = L / (1 + T / EA), L = (z_f + h) / sin(a).

Sea: JONSWAP with the published gamma 0.9 (< 1, which the deck's ``jonswap`` refuses as non-standard)
given as a ``table`` spectrum: S(w) = A_g Hs^2 f(w / w_p) / w_p (openfloat.modules.hydro.spectra, exact
normalisation A_g so that m0 = Hs^2 / 16).

    python validation/dtu10mw_tlp/operating/make_operating_decks.py
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
FST = "{reference}/dtu10mw_rwt/openfast_v3/2_1SteadyWind10ms/DTU_10MW_RWT.fst"
TOWER_BASE = 20.0          # m: top of the transition piece (floater top -12 m + TP height 32 m)
WIND = 15.0                # m/s: the study's negative-damping wind speed
RAMP_START, RAMP_TIME = 8.0, 100.0
DT = 0.025                 # s
CD = "0.6"                 # transverse drag coefficient of the MIT/NREL TLP's HydroDyn cylinder (SimplCd)
OMEGA_TABLE = np.round(np.arange(0.20, 2.5001, 0.025), 4)


def validation_deck() -> dict:
    import yaml

    return yaml.safe_load((HERE.parent / "deck.yaml").read_text())


def published() -> dict:
    import yaml

    from openfloat.validate import published_file

    return yaml.safe_load(published_file().read_text())["dtu10mw_tlp"]


def turbine_mass_matrix() -> np.ndarray:
    """6x6 platform block of the elastic DTU turbine's mass matrix about the MSL origin (rotor at rest,
    undeflected), with a 1 kg probe platform removed."""
    import tempfile

    import yaml

    from openfloat.glue.simulation import Simulation
    from openfloat.io.deck import load_deck

    d = {"openfloat": 1, "openfast": FST, "simulation": {"t_max": 1.0}, "inflow": None, "aero": None,
         "servo": None, "outputs": {"channels": None},
         "structure": {"tower_base_height": TOWER_BASE, "reference_point": [0.0, 0.0, 0.0],
                       "dofs": {k: True for k in ("surge", "sway", "heave", "roll", "pitch", "yaw")},
                       "initial": {"rotor_speed": 0.0},
                       "platform": {"mass": 1.0, "cm": [0.0, 0.0, 0.0], "inertia": [1.0, 1.0, 1.0]}}}
    with tempfile.TemporaryDirectory() as tmp:
        p = Path(tmp) / "probe.yaml"
        p.write_text(yaml.safe_dump(d))
        sim = Simulation(load_deck(p))
    st = sim.structure
    M, _ = st.module.mass_and_forces(0.0, st.u, st.p, st.x, st.w)
    M = np.array(M, float)[:6, :6]
    M -= np.diag([1.0, 1.0, 1.0, 1.0, 1.0, 1.0])
    return M


def platform_properties(M_t: np.ndarray, total: dict) -> dict:
    m, zg = float(total["mass"]), float(total["cm"][2])
    ix, iy, iz = (float(v) for v in total["inertia"])    # YAML 1.1 reads 1.73e10 as a string
    m_t, s_t = M_t[0, 0], M_t[0, 4]
    m_p = m - m_t
    z_p = (m * zg - s_t) / m_p
    I = [ix + m * zg**2 - M_t[3, 3] - m_p * z_p**2, iy + m * zg**2 - M_t[4, 4] - m_p * z_p**2, iz - M_t[5, 5]]
    return {"mass": m_p, "cm": [0.0, 0.0, z_p], "inertia": I, "turbine_mass": m_t, "turbine_zcm": s_t / m_t,
            "turbine_I_O": [M_t[3, 3], M_t[4, 4], M_t[5, 5]]}


def tendon_geometry(ten: dict, depth: float, incl_deg: float) -> dict:
    rf, zf = ten["fairlead"][0], ten["fairlead"][2]
    ea, l0_c1 = float(ten["ea"]), float(ten["unstretched_length"])
    span = zf + depth
    tv = ea * (span / l0_c1 - 1.0)                  # vertical pretension per tendon of C1
    a = math.radians(incl_deg)
    ra = rf + (span / math.tan(a) if incl_deg < 90.0 else 0.0)
    length = span / math.sin(a)
    tension = tv / math.sin(a)
    return {"anchor_r": ra, "length": length, "tension": tension, "tv": tv, "l0": length / (1.0 + tension / ea),
            "rf": rf, "zf": zf, "convergence_z": (zf + rf * math.tan(a)) if incl_deg < 90.0 else None}


def jonswap_table(hs: float, tp: float, gamma: float) -> list:
    from openfloat.modules.hydro.spectra import _jonswap_shape, jonswap_normalisation

    wp = 2.0 * math.pi / tp
    a_g = jonswap_normalisation(gamma)
    s = a_g * hs**2 * _jonswap_shape(OMEGA_TABLE / wp, gamma, 0.07, 0.09) / wp
    return [[float(w), float(f"{v:.6g}")] for w, v in zip(OMEGA_TABLE, s)]


def _flow(v) -> str:
    import yaml

    text = yaml.safe_dump(v, default_flow_style=True, width=10000).strip()
    return text[:-3].strip() if text.endswith("\n...") else text


def write_deck(cfg: dict, plat: dict, geo: dict, vdeck: dict, sea: dict, table: list) -> Path:
    cid = cfg["id"]
    hull = vdeck["hydro"]["hull"]
    env = vdeck["environment"]
    ten = vdeck["mooring"]["tendons"][0]
    conv = (f"lines meet the tower axis at z = {geo['convergence_z']:.1f} m (published {cfg['convergence_m']} m)"
            if geo["convergence_z"] is not None else "vertical")
    lines = [
        f"# DTU 10-MW RWT (the user's OpenFAST v3.3 land-based deck, imported: elastic ElastoDyn turbine, AeroDyn 15,",
        f"# ROSCO with the deck's own DISCON.IN) on the DTU 10-MW TLP of validation/dtu10mw_tlp, tendon configuration",
        f"# {cid} ({cfg['description']}, inclination {cfg['inclination_deg']} deg; {conv}).",
        f"# Written by make_operating_decks.py (do not edit by hand); every number below is derived there:",
        f"# - structure.tower_base_height {TOWER_BASE} m: the DTU file's TowerBsHt is land-based (0 m); the tower base sits",
        f"#   on the transition piece top (floater top -12 m + TP height 32 m, published.yaml prototype). TowerHt stays",
        f"#   115.63 m so the hub stays at 119 m (published hub height); the tower file's distributed properties and",
        f"#   land-based mode shapes span the 95.63 m flexible length ({plat['turbine_mass'] / 1e3:.1f} t turbine as modelled).",
        f"# - structure.reference_point [0, 0, 0]: PtfmRef at MSL (hull coefficients are about the MSL origin).",
        f"# - structure.platform: published validation-model total (3791.6 t, COG +22.68 m, Ixx = Iyy = 1.73e10 kg m^2",
        f"#   about the COG; Izz 8.0e8 of the prototype) minus the elastic turbine's rigid-body mass matrix about MSL",
        f"#   (turbine {plat['turbine_mass'] / 1e3:.1f} t, CM z {plat['turbine_zcm']:.2f} m): the system's total mass,",
        f"#   COG and inertia are those of validation/dtu10mw_tlp/deck.yaml.",
        f"# - platform DOFs on (the ElastoDyn file has them off); yaw DOF off as the file.",
        f"# - hydro: the hull parts, frequencies and panel size of validation/dtu10mw_tlp/deck.yaml (same Capytaine cache).",
        f"# - mooring: fairlead r {geo['rf']} m, z {geo['zf']} m and EA of validation/dtu10mw_tlp; anchor radius",
        f"#   {geo['anchor_r']:.4f} m = r_f + (z_f + h) / tan(a); vertical pretension per tendon {geo['tv'] / 1e6:.4f} MN (C1's:",
        f"#   buoyancy - weight), tension {geo['tension'] / 1e6:.4f} MN, unstretched length L0 = L / (1 + T / EA).",
        f"# - sea: the study's irregular sea, JONSWAP Hs {sea['hs_m']} m, Tp {sea['tp_s']} s, gamma {sea['gamma']} as a table",
        f"#   (gamma < 1 is refused by `spectrum: jonswap`), 0.2-2.5 rad/s; waves along +x (with the wind).",
        f"# - wind: steady uniform {WIND} m/s at hub height (the study's negative-damping wind speed; the DTU",
        f"#   InflowWind file's shear exponent 0), ramped from {RAMP_START} m/s over {RAMP_TIME} s from the",
        f"#   file's initial rotor speed 9.6 rpm; steady, not turbulent, so that the surge oscillation the",
        f"#   controller drives is not masked by turbulence (README.md).",
        f"# - dt {DT} s (the .fst: 0.0125 s).",
        f"# - hull viscous drag (not in validation/dtu10mw_tlp, whose free decays do not need it): drag-only Morison",
        f"#   members on the floater (D 18 m) and the submerged transition piece (D 9 m), Cd {CD} as the MIT/NREL TLP's",
        f"#   HydroDyn cylinder (../shared/reference/mit_nrel_tlp, SimplCd); spokes without drag. Without it the C1",
        f"#   surge is damped by radiation only and the negative aerodynamic damping grows it to 58 m (README.md).",
        "openfloat: 1",
        f"openfast: \"{FST}\"",
        f"name: dtu10mw_tlp_operating_{cid.lower()}",
        f"description: DTU 10-MW RWT on the DTU 10-MW TLP, {cid} ({cfg['inclination_deg']} deg), steady {WIND} m/s, "
        f"JONSWAP Hs {sea['hs_m']} m Tp {sea['tp_s']} s gamma {sea['gamma']}",
        "simulation:",
        f"  dt: {DT}",
        "  t_max: 10800.0        # s: the study's 3 h; the reduced study runs shorter (run_operating_study.py)",
        "  integrator: generalized_alpha",
        "  rho_inf: 1.0",
        "environment:",
        f"  water_density: {env['water_density']}",
        f"  water_depth: {env['water_depth']}",
        "  sea_state:",
        "    waves: irregular",
        "    spectrum: table",
        f"    table: {_flow(table)}",
        "    heading_deg: 0.0",
        "    seed: 1",
        "    omega_min: 0.2",
        "    omega_max: 2.5",
        "    ramp_time: 30.0",
        "structure:",
        f"  tower_base_height: {TOWER_BASE}",
        "  reference_point: [0.0, 0.0, 0.0]",
        "  dofs: {surge: true, sway: true, heave: true, roll: true, pitch: true, yaw: true}",
        f"  platform: {{mass: {plat['mass']:.1f}, cm: [0.0, 0.0, {plat['cm'][2]:.5f}], "
        f"inertia: [{plat['inertia'][0]:.6e}, {plat['inertia'][1]:.6e}, {plat['inertia'][2]:.6e}]}}",
        "inflow:",
        f"  speed: {WIND}",
        f"  ramp_time: {RAMP_TIME}",
        f"  ramp_start_speed: {RAMP_START}",
        "hydro:",
        "  model: potential_flow",
        "  hull:",
        "    parts:",
    ]
    lines += [f"      - {_flow(p)}" for p in hull["parts"]]
    for k in ("panel_size", "omega_min", "omega_max", "n_omega", "headings_deg", "irregular_frequencies"):
        lines.append(f"    {k}: {_flow(hull[k])}")
    lines += [
        f"  hydrostatics: {vdeck['hydro']['hydrostatics']}",
        f"  added_mass: {vdeck['hydro']['added_mass']}",
        f"  radiation: {_flow(vdeck['hydro']['radiation'])}",
        "  members:              # viscous drag only (potential flow gives inertia/radiation); Cd of the MIT/NREL TLP",
        "    - {name: floater, joint1: [0.0, 0.0, -37.0], joint2: [0.0, 0.0, -12.0], diameter: 18.0, cd: " + CD + ", terms: drag_only}",
        "    - {name: transition_piece, joint1: [0.0, 0.0, -12.0], joint2: [0.0, 0.0, 0.0], diameter: 9.0, cd: " + CD + ", terms: drag_only}",
        "mooring:",
        "  model: tendons",
        "  tendons:",
        f"    - {{fairlead: [{geo['rf']}, 0.0, {geo['zf']}], anchor: [{geo['anchor_r']:.5f}, 0.0, {-env['water_depth']}], "
        f"unstretched_length: {geo['l0']:.5f}, ea: {float(ten['ea']):.4e}, mass_per_length: 0.0, diameter: 0.0, "
        "headings_deg: [0, 120, 240]}",
        "outputs:",
        "  channels: [Wind1VelX, RotSpeed, BldPitch1, GenPwr, GenTq, RotThrust, PtfmSurge, PtfmSway, PtfmHeave, PtfmRoll,",
        "             PtfmPitch, PtfmYaw, TTDspFA, TwrBsMyt, FAIRTEN1, FAIRTEN2, FAIRTEN3, Wave1Elev]",
        "  names: {}",
        "  outb: false",
        "  unavailable: error",
    ]
    path = HERE / f"deck_{cid.lower()}.yaml"
    path.write_text("\n".join(lines) + "\n")
    return path


def main() -> None:
    pub = published()
    vdeck = validation_deck()
    body = vdeck["structure"]["bodies"][0]
    plat = platform_properties(turbine_mass_matrix(), body)
    ten = vdeck["mooring"]["tendons"][0]
    sea = pub["irregular_sea"]
    table = jonswap_table(sea["hs_m"], sea["tp_s"], sea["gamma"])
    for cfg in pub["tendon_configurations"]:
        geo = tendon_geometry(ten, vdeck["environment"]["water_depth"], cfg["inclination_deg"])
        print(cfg["id"], write_deck(cfg, plat, geo, vdeck, sea, table).name,
              {k: (round(v, 4) if isinstance(v, float) else v) for k, v in geo.items()})
    print("platform", plat)


if __name__ == "__main__":
    main()
