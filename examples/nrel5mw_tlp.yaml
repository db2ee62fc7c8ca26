# THE FLAGSHIP: NREL 5-MW on the WindStar tension-leg platform in turbulent wind and irregular waves,
# all modules on (turbulent inflow, BEM aero with dynamic stall, flexible structure with 6 platform DOFs,
# potential-flow hydro from Capytaine, six tendons, NREL 5-MW baseline controller).
#   openfloat run examples/nrel5mw_tlp.yaml -o out
# Runs from the installed packages alone (no ../shared): the turbine comes from the rosco package's
# NREL-5MW OpenFAST deck, the hull is geometry only (Capytaine solves it on the first run, ~1-2 min, and
# caches the coefficients in ~/.cache/openfloat/hydro), the wind box is generated and cached next to
# the deck (.openfloat_cache/wind). Sea state: WindStar DLC07 (Hs 2.7 m, Tp 12.7 s; published.yaml
# windstar_tlp.dlc), wind 11.4 m/s (rated) instead of DLC07's 12.6 m/s to sit at the controller's
# region 2.5/3 transition, where the turbine is busiest.
#
# ASSUMPTIONS (see also validation/windstar_tlp/README.md for the hull):
# - Tower: the land-based NREL 5-MW tower of the rosco ElastoDyn file (87.6 m from MSL, 347.5 t),
#   not WindStar's 65.6 m / 266 t tower on top of the 21.3 m columns: same hub height (90 m vs 89.3 m),
#   heavier and softer tower. The platform (hull + ballast) mass is lowered from WindStar's 2450 t by the
#   81.5 t the heavier tower adds, so the total mass (3066 t) and the tendon pretension are WindStar's.
# - Platform inertia about its CM: WindStar's published 1.142e9 / 1.142e9 / 1.373e9 kg m^2.
# - Turbulence: IEC class B NTM (I_ref 0.14), Kaimal (IEC 61400-1 ed. 3), 16 x 16 grid, 150 m square.
openfloat: 1
name: nrel5mw_tlp
description: NREL 5-MW on the WindStar TLP, turbulent 11.4 m/s, JONSWAP Hs 2.7 m Tp 12.7 s
simulation:
  dt: 0.02               # s
  t_max: 600.0           # s
  integrator: generalized_alpha
  rho_inf: 1.0
environment:
  gravity: 9.80665       # m/s^2
  air_density: 1.225     # kg/m^3
  water_density: 1025.0  # kg/m^3
  water_depth: 160.0     # m
  sea_state:
    waves: irregular
    spectrum: jonswap    # gamma from Hs/Tp (IEC 61400-3) unless given
    hs: 2.7              # m
    tp: 12.7             # s
    heading_deg: 0.0     # waves aligned with the wind
    seed: 7
    ramp_time: 20.0      # s
structure:
  model: elastic
  elastodyn: "rosco:NREL-5MW/NRELOffshrBsline5MW_Onshore_ElastoDyn.dat"
  yaw_spring: 9.02832e9        # N m/rad, ServoDyn YawSpr
  yaw_damping: 1.916e7         # N m s/rad, ServoDyn YawDamp
  reference_point: [0.0, 0.0, 0.0]
  dofs: {surge: true, sway: true, heave: true, roll: true, pitch: true, yaw: true}
  platform:                    # hull + outfitting + ballast, WindStar (see ASSUMPTIONS above)
    mass: 2368500.0            # kg
    cm: [0.0, 0.0, -10.0]      # m, 20 m above the keel
    inertia: [1.142e9, 1.142e9, 1.373e9]   # kg m^2 about the CM
  initial: {rotor_speed: 12.1, blade_pitch: 0.0}   # rpm, deg
inflow:
  model: turbulent_box
  mean_speed: 11.4       # m/s at hub height
  reference_height: 90.0 # m
  turbulence_class: B
  turbulence_model: NTM
  shear_exponent: 0.14   # IEC 61400-3 offshore normal wind profile
  ny: 16
  nz: 16
  width: 150.0           # m (rotor 126 m)
  height: 150.0          # m
  seed: 11
aero:
  model: bem
  rosco: NREL-5MW        # AeroDyn 15 files of the rosco deck; switches (dynamic stall, tower, DBEMT_Mod 2
                         # dynamic inflow: docs/theory/aero.md) from the file
servo:
  model: baseline
  baseline: {preset: nrel5mw}
  generator: {gearbox_ratio: 97.0, efficiency: 0.944}
  initial_pitch: 0.0     # deg
hydro:
  model: potential_flow
  hull:                  # WindStar hull, geometry only (same parts as validation/windstar_tlp/deck.yaml)
    parts:
      - {type: vertical_cylinder, center: [0.0, 0.0, 0.0], diameter: 4.5, z_bottom: -30.0, z_top: 21.3}
      - {type: rectangular_column, center: [20.8, 0.0, 0.0], size: [5.4, 4.2], z_bottom: -30.0, z_top: 21.3}
      - {type: rectangular_column, center: [-10.4, 18.013, 0.0], size: [5.4, 4.2], z_bottom: -30.0, z_top: 21.3}
      - {type: rectangular_column, center: [-10.4, -18.013, 0.0], size: [5.4, 4.2], z_bottom: -30.0, z_top: 21.3}
      # pontoons centre -> corner columns and tendon-support arms corner -> r = 40.7 m (sections assumed)
      - {type: pontoon, center: [10.4, 0.0, -27.475], size: [20.8, 5.0, 5.05], heading_deg: 0.0}
      - {type: pontoon, center: [-5.2, 9.007, -27.475], size: [20.8, 5.0, 5.05], heading_deg: 120.0}
      - {type: pontoon, center: [-5.2, -9.007, -27.475], size: [20.8, 5.0, 5.05], heading_deg: 240.0}
      - {type: pontoon, center: [31.75, 0.0, -27.475], size: [21.9, 5.0, 5.05], heading_deg: 0.0}
      - {type: pontoon, center: [-15.875, 27.496, -27.475], size: [21.9, 5.0, 5.05], heading_deg: 120.0}
      - {type: pontoon, center: [-15.875, -27.496, -27.475], size: [21.9, 5.0, 5.05], heading_deg: 240.0}
    panel_size: 3.0      # m: ~800 panels, the first-run Capytaine solve takes ~1-2 min on 2 cores
    omega_min: 0.05      # rad/s
    omega_max: 3.0       # rad/s (JONSWAP Tp 12.7 s peaks at 0.49 rad/s; the wave spectrum is cut at 2.5)
    n_omega: 20
    headings_deg: [0.0]
  radiation: {method: convolution, t_cut: 60.0}
mooring:
  model: tendons
  tendons:
    # 3 pairs of polyester tendons at the ends of the support arms (r = 40.7 m), EA = 391 MN each
    - {fairlead: [40.7, 0.0, -27.475], anchor: [40.7, 0.0, -160.0], unstretched_length: 131.23073, ea: 3.91e8,
       mass_per_length: 0.0, diameter: 0.0, mbl: 14.72e6, headings_deg: [0, 0, 120, 120, 240, 240]}
outputs:
  figures: true
  channels: [Wind1VelX, RotSpeed, GenSpeed, BldPitch1, GenPwr, GenTq, RotThrust, RtAeroCp,
             PtfmSurge, PtfmSway, PtfmHeave, PtfmRoll, PtfmPitch, PtfmYaw, Wave1Elev,
             TwrBsMyt, TwrBsMxt, TTDspFA, OoPDefl1, NcIMUTAxs, FAIRTEN1, FAIRTEN3, FAIRTEN5]
