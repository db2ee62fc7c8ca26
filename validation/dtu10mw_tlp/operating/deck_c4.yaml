# DTU 10-MW RWT (the user's OpenFAST v3.3 land-based deck, imported: elastic ElastoDyn turbine, AeroDyn 15,
# ROSCO with the deck's own DISCON.IN) on the DTU 10-MW TLP of validation/dtu10mw_tlp, tendon configuration
# C4 (converge at nacelle height, inclination 78.44 deg; lines meet the tower axis at z = 119.0 m (published 119.0 m)).
# Written by make_operating_decks.py (do not edit by hand); every number below is derived there:
# - structure.tower_base_height 20.0 m: the DTU file's TowerBsHt is land-based (0 m); the tower base sits
#   on the transition piece top (floater top -12 m + TP height 32 m, published.yaml prototype). TowerHt stays
#   115.63 m so the hub stays at 119 m (published hub height); the tower file's distributed properties and
#   land-based mode shapes span the 95.63 m flexible length (1197.3 t turbine as modelled).
# - structure.reference_point [0, 0, 0]: PtfmRef at MSL (hull coefficients are about the MSL origin).
# - structure.platform: published validation-model total (3791.6 t, COG +22.68 m, Ixx = Iyy = 1.73e10 kg m^2
#   about the COG; Izz 8.0e8 of the prototype) minus the elastic turbine's rigid-body mass matrix about MSL
#   (turbine 1197.3 t, CM z 92.74 m): the system's total mass,
#   COG and inertia are those of validation/dtu10mw_tlp/deck.yaml.
# - platform DOFs on (the ElastoDyn file has them off); yaw DOF off as the file.
# - hydro: the hull parts, frequencies and panel size of validation/dtu10mw_tlp/deck.yaml (same Capytaine cache).
# - mooring: fairlead r 32.15 m, z -38.2 m and EA of validation/dtu10mw_tlp; anchor radius
#   61.1542 m = r_f + (z_f + h) / tan(a); vertical pretension per tendon 11.9549 MN (C1's:
#   buoyancy - weight), tension 12.2024 MN, unstretched length L0 = L / (1 + T / EA).
# - sea: the study's irregular sea, JONSWAP Hs 10.74 m, Tp 12.4 s, gamma 0.9 as a table
#   (gamma < 1 is refused by `spectrum: jonswap`), 0.2-2.5 rad/s; waves along +x (with the wind).
# - wind: steady uniform 15.0 m/s at hub height (the study's negative-damping wind speed; the DTU
#   InflowWind file's shear exponent 0), ramped from 8.0 m/s over 100.0 s from the
#   file's initial rotor speed 9.6 rpm; steady, not turbulent, so that the surge oscillation the
#   controller drives is not masked by turbulence (README.md).
# - dt 0.025 s (the .fst: 0.0125 s).
# - hull viscous drag (not in validation/dtu10mw_tlp, whose free decays do not need it): drag-only Morison
#   members on the floater (D 18 m) and the submerged transition piece (D 9 m), Cd 0.6 as the MIT/NREL TLP's
#   HydroDyn cylinder (../shared/reference/mit_nrel_tlp, SimplCd); spokes without drag. Without it the C1
#   surge is damped by radiation only and the negative aerodynamic damping grows it to 58 m (README.md).
openfloat: 1
openfast: "{reference}/dtu10mw_rwt/openfast_v3/2_1SteadyWind10ms/DTU_10MW_RWT.fst"
name: dtu10mw_tlp_operating_c4
description: DTU 10-MW RWT on the DTU 10-MW TLP, C4 (78.44 deg), steady 15.0 m/s, JONSWAP Hs 10.74 m Tp 12.4 s gamma 0.9
simulation:
  dt: 0.025
  t_max: 10800.0        # s: the study's 3 h; the reduced study runs shorter (run_operating_study.py)
  integrator: generalized_alpha
  rho_inf: 1.0
environment:
  water_density: 1025.0
  water_depth: 180.0
  sea_state:
    waves: irregular
    spectrum: table
    table: [[0.2, 3.28e-19], [0.225, 4.60776e-11], [0.25, 1.72496e-06], [0.275, 0.0008588], [0.3, 0.0383899], [0.325, 0.417709], [0.35, 1.91792], [0.375, 5.1063], [0.4, 9.53364], [0.425, 13.993], [0.45, 17.2368], [0.475, 18.657], [0.5, 18.8625], [0.525, 18.7887], [0.55, 18.4471], [0.575, 17.6749], [0.6, 16.423], [0.625, 14.8755], [0.65, 13.2621], [0.675, 11.7228], [0.7, 10.3144], [0.725, 9.05248], [0.75, 7.93557], [0.775, 6.95471], [0.8, 6.09774], [0.825, 5.3514], [0.85, 4.7026], [0.875, 4.13902], [0.9, 3.64949], [0.925, 3.22402], [0.95, 2.85387], [0.975, 2.53143], [1.0, 2.2501], [1.025, 2.00424], [1.05, 1.78896], [1.075, 1.60011], [1.1, 1.43411], [1.125, 1.28791], [1.15, 1.15888], [1.175, 1.04478], [1.2, 0.94368], [1.225, 0.853919], [1.25, 0.774071], [1.275, 0.702905], [1.3, 0.639356], [1.325, 0.582504], [1.35, 0.531553], [1.375, 0.485807], [1.4, 0.444666], [1.425, 0.407602], [1.45, 0.374157], [1.475, 0.343929], [1.5, 0.316566], [1.525, 0.291758], [1.55, 0.269235], [1.575, 0.248755], [1.6, 0.230107], [1.625, 0.213103], [1.65, 0.197579], [1.675, 0.183387], [1.7, 0.170396], [1.725, 0.15849], [1.75, 0.147565], [1.775, 0.137528], [1.8, 0.128297], [1.825, 0.119798], [1.85, 0.111963], [1.875, 0.104734], [1.9, 0.0980563], [1.925, 0.0918818], [1.95, 0.0861671], [1.975, 0.0808727], [2.0, 0.0759631], [2.025, 0.0714062], [2.05, 0.0671729], [2.075, 0.0632366], [2.1, 0.0595735], [2.125, 0.0561616], [2.15, 0.0529813], [2.175, 0.0500143], [2.2, 0.0472442], [2.225, 0.0446559], [2.25, 0.0422358], [2.275, 0.0399711], [2.3, 0.0378505], [2.325, 0.0358633], [2.35, 0.0339998], [2.375, 0.0322513], [2.4, 0.0306094], [2.425, 0.0290667], [2.45, 0.0276163], [2.475, 0.0262518], [2.5, 0.0249674]]
    heading_deg: 0.0
    seed: 1
    omega_min: 0.2
    omega_max: 2.5
    ramp_time: 30.0
structure:
  tower_base_height: 20.0
  reference_point: [0.0, 0.0, 0.0]
  dofs: {surge: true, sway: true, heave: true, roll: true, pitch: true, yaw: true}
  platform: {mass: 2594292.4, cm: [0.0, 0.0, -9.65174], inertia: [7.164284e+09, 7.224743e+09, 7.000033e+08]}
inflow:
  speed: 15.0
  ramp_time: 100.0
  ramp_start_speed: 8.0
hydro:
  model: potential_flow
  hull:
    parts:
      - {diameter: 18.0, type: vertical_cylinder, z_bottom: -37.0, z_top: -12.0}
      - {diameter: 9.0, type: vertical_cylinder, z_bottom: -12.0, z_top: 20.0}
      - {center: [20.55, 0.0, -36.29], heading_deg: 0.0, size: [23.1, 1.42, 1.42], type: pontoon}
      - {center: [-10.275, 17.797, -36.29], heading_deg: 120.0, size: [23.1, 1.42, 1.42], type: pontoon}
      - {center: [-10.275, -17.797, -36.29], heading_deg: 240.0, size: [23.1, 1.42, 1.42], type: pontoon}
    panel_size: 3.0
    omega_min: 0.1
    omega_max: 3.0
    n_omega: 15
    headings_deg: [0.0]
    irregular_frequencies: lid
  hydrostatics: wamit
  added_mass: wamit_infinite
  radiation: {method: convolution, t_cut: 60.0}
  members:              # viscous drag only (potential flow gives inertia/radiation); Cd of the MIT/NREL TLP
    - {name: floater, joint1: [0.0, 0.0, -37.0], joint2: [0.0, 0.0, -12.0], diameter: 18.0, cd: 0.6, terms: drag_only}
    - {name: transition_piece, joint1: [0.0, 0.0, -12.0], joint2: [0.0, 0.0, 0.0], diameter: 9.0, cd: 0.6, terms: drag_only}
mooring:
  model: tendons
  tendons:
    - {fairlead: [32.15, 0.0, -38.2], anchor: [61.15421, 0.0, -180.0], unstretched_length: 144.19452, ea: 3.2500e+09, mass_per_length: 0.0, diameter: 0.0, headings_deg: [0, 120, 240]}
outputs:
  channels: [Wind1VelX, RotSpeed, BldPitch1, GenPwr, GenTq, RotThrust, PtfmSurge, PtfmSway, PtfmHeave, PtfmRoll,
             PtfmPitch, PtfmYaw, TTDspFA, TwrBsMyt, FAIRTEN1, FAIRTEN2, FAIRTEN3, Wave1Elev]
  names: {}
  outb: false
  unavailable: error
