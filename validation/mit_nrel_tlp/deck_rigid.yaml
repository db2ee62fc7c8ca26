# MIT/NREL TLP with the NREL 5-MW turbine (rotor parked, RIGID tower and rotor: kept for comparison;
# deck.yaml is the flexible model), 200 m water, still water.
# Sources: see README.md beside this file. Platform, tendon and WAMIT data are read from the
# OpenFAST reference deck files under {reference}/mit_nrel_tlp/openfast/ where that is possible.
openfloat: 1
name: mit_nrel_tlp_rigid
description: MIT/NREL TLP + NREL 5-MW (parked, rigid), still water
simulation:
  dt: 0.025              # s
  t_max: 600.0           # s
  integrator: generalized_alpha
  rho_inf: 1.0
environment:
  gravity: 9.80665       # m/s^2
  water_density: 1025.0  # kg/m^3
  water_depth: 200.0     # m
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
