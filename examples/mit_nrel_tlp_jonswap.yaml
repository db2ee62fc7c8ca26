# MIT/NREL TLP with the NREL 5-MW (parked, rigid) in an irregular sea: JONSWAP Hs 6 m, Tp 10 s,
# long-crested, head seas, 3600 s. Potential-flow coefficients from the WAMIT reference files
# ({reference}/mit_nrel_tlp, as validation/mit_nrel_tlp/deck_rigid.yaml), first-order excitation at the
# displaced position, radiation memory (no viscous drag: Morison strips in a 1000-component sea cost
# ~0.5 ms per strip per evaluation today, see benchmarks/bench_hydro_step.py). Figures: examples/mit_nrel_tlp_jonswap.py
openfloat: 1
name: mit_nrel_tlp_jonswap
description: MIT/NREL TLP + NREL 5-MW (parked, rigid), JONSWAP Hs 6 m Tp 10 s, 3600 s
simulation:
  dt: 0.05               # s (heave period 2.3 s: 46 steps per period, midpoint rule)
  t_max: 3600.0          # s
  integrator: generalized_alpha
  rho_inf: 1.0
environment:
  gravity: 9.80665       # m/s^2
  water_density: 1025.0  # kg/m^3
  water_depth: 200.0     # m
  sea_state:
    waves: irregular
    spectrum: jonswap
    hs: 6.0              # m
    tp: 10.0             # s
    # gamma not given: the IEC 61400-3 value from Hs and Tp (Tp / sqrt(Hs) = 4.08 -> gamma = 2.9)
    heading_deg: 0.0     # waves travel towards +x
    seed: 1
    duration: 3600.0     # s, repeat period of the sea (d omega = 2 pi / 3600)
    omega_min: 0.2       # rad/s (JONSWAP Tp 10 s: S(0.2) / S_peak < 1e-50)
    omega_max: 2.0       # rad/s (S(2.0) / S_peak = 0.4 %)
    ramp_time: 30.0      # s
    elevation_points: [[0.0, 0.0]]
outputs: {figures: true}
structure:
  model: rigid
  reference_point: [0.0, 0.0, 0.0]     # PtfmRef at MSL (ElastoDyn PtfmRefzt = 0)
  bodies:
    - name: platform
      mass: 8600410.0                  # kg, ElastoDyn PtfmMass
      cm: [0.0, 0.0, -40.612]          # m, ElastoDyn PtfmCMzt
      inertia: [571624000.0, 571624000.0, 361408000.0]   # kg m^2, PtfmRIner/PIner/YIner about the CM
      source: "MIT_NREL_TLP ElastoDyn file (shared reference)"
    - name: nacelle
      mass: 240000.0                   # kg, ElastoDyn NacMass
      cm: [1.9, 0.0, 89.35]            # m, tower top 87.6 + (NacCMxn 1.9, NacCMzn 1.75)
      inertia: [0.0, 0.0, 1741490.0]   # kg m^2, NacYIner 2.60789e6 about the yaw axis minus 240 t x 1.9^2 (ElastoDyn has no nacelle roll/pitch inertia)
      source: "ElastoDyn NacMass, NacCM*, NacYIner"
    - name: hub
      mass: 56780.0                    # kg, ElastoDyn HubMass
      cm: [-5.0000, 0.0, 90.0]         # m, rotor apex: OverHang -5.0191 along the 5 deg tilted shaft, Twr2Shft 1.96256 above the 87.6 m tower top
      inertia: [115926.0, 0.0, 0.0]    # kg m^2, HubIner about the shaft
      source: "ElastoDyn HubMass, HubIner, OverHang, ShftTilt, Twr2Shft"
    - name: blades
      mass: 53220.0                    # kg, 3 x 17,740 kg (Jonkman et al. 2009, Table 2-1)
      cm: [-5.955, 0.0, 90.08]         # m, blade CM 21.975 m from the apex, coned 2.5 deg upwind
      inertia: [38640000.0, 19320000.0, 19320000.0]   # kg m^2, 3 x 12.906e6 about the apex (second mass moment 11,776,047 about the root, shifted 1.5 m); transverse = half the polar value for a 3-bladed rotor
      source: "Jonkman et al. (2009) NREL/TP-500-38060 Table 2-1"
  tower:
    elastodyn_tower: "{reference}/mit_nrel_tlp/openfast/NRELOffshrBsline5MW_MIT_NREL_TLP_ElastoDyn_Tower.dat"
    base_height: 0.0                   # m, TowerBsHt
    top_height: 87.6                   # m, TowerHt
hydro:
  model: potential_flow
  wamit: "{reference}/mit_nrel_tlp/openfast/HydroData/tlpmit"
  wamit_ulen: 1.0
  displaced_volume: 12179.6            # m^3, HydroDyn PtfmVol0
  hydrostatics: wamit
  added_mass: wamit_infinite
  radiation: {method: convolution, t_cut: 60.0}
mooring:
  model: tendons
  tendons:                             # MAP++ file: 8 lines = 1 + 7 repeats at 270 180 90 0 270 180 90 deg, turned clockwise (heading = -angle)
    - fairlead: [27.0, 0.0, -47.89]
      anchor: [27.0, 0.0, -200.0]
      unstretched_length: 151.73       # m
      ea: 1.5e9                        # N
      mass_per_length: 116.027         # kg/m in air
      diameter: 0.127                  # m
      headings_deg: [0, 90, 180, 270, 0, 90, 180, 270]
