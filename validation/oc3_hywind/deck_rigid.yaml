# OC3-Hywind spar with the NREL 5-MW turbine (rotor parked, rigid), 320 m water, still water.
# Sources: README.md beside this file. Platform, tower, WAMIT and mooring data are read from the
# OpenFAST reference deck files under {reference}/oc3_hywind/openfast/.
openfloat: 1
name: oc3_hywind
description: OC3-Hywind spar + NREL 5-MW (parked, rigid), quasi-static catenary mooring (MAP++ file)
simulation:
  dt: 0.05               # s
  t_max: 1000.0          # s
  integrator: generalized_alpha
  rho_inf: 1.0
environment:
  gravity: 9.80665       # m/s^2
  water_density: 1025.0  # kg/m^3
  water_depth: 320.0     # m (HydroDyn/SeaState WtrDpth)
structure:
  model: rigid
  reference_point: [0.0, 0.0, 0.0]     # PtfmRef at MSL (ElastoDyn PtfmRefzt = 0)
  bodies:
    - name: platform
      mass: 7466330.0                  # kg, ElastoDyn PtfmMass
      cm: [0.0, 0.0, -89.9155]         # m, ElastoDyn PtfmCMzt
      inertia: [4229230000.0, 4229230000.0, 164230000.0]   # kg m^2, PtfmRIner/PIner/YIner about the CM
      source: "OC3Hywind ElastoDyn file (shared reference)"
    - name: nacelle
      mass: 240000.0                   # kg, ElastoDyn NacMass
      cm: [1.9, 0.0, 89.35]            # m, tower top 87.6 + (NacCMxn 1.9, NacCMzn 1.75)
      inertia: [0.0, 0.0, 1741490.0]   # kg m^2, NacYIner 2.60789e6 about the yaw axis minus 240 t x 1.9^2
      source: "ElastoDyn NacMass, NacCM*, NacYIner"
    - name: hub
      mass: 56780.0                    # kg, ElastoDyn HubMass
      cm: [-5.0000, 0.0, 90.0]         # m, rotor apex: OverHang -5.0191 along the 5 deg tilted shaft, Twr2Shft 1.96256
      inertia: [115926.0, 0.0, 0.0]    # kg m^2, HubIner about the shaft
      source: "ElastoDyn HubMass, HubIner, OverHang, ShftTilt, Twr2Shft"
    - name: blades
      mass: 53220.0                    # kg, 3 x 17,740 kg (Jonkman et al. 2009, Table 2-1)
      cm: [-5.955, 0.0, 90.08]         # m, blade CM 21.975 m from the apex, coned 2.5 deg upwind
      inertia: [38640000.0, 19320000.0, 19320000.0]   # kg m^2, 3 x 12.906e6 about the apex
      source: "Jonkman et al. (2009) NREL/TP-500-38060 Table 2-1"
  tower:
    elastodyn_tower: "{reference}/oc3_hywind/openfast/NRELOffshrBsline5MW_OC3Hywind_ElastoDyn_Tower.dat"
    base_height: 10.0                  # m, TowerBsHt
    top_height: 87.6                   # m, TowerHt
hydro:
  model: potential_flow
  wamit: "{reference}/oc3_hywind/openfast/HydroData/spar"
  wamit_ulen: 1.0
  displaced_volume: 8029.21            # m^3, HydroDyn PtfmVol0
  hydrostatics: wamit
  added_mass: wamit_infinite
  radiation: {method: convolution, t_cut: 60.0}
  additional:                          # HydroDyn AddCLin / AddBLin of the OC3 deck
    linear_stiffness:                  # yaw spring of the delta (crow-foot) connection, Jonkman (2010) sec. 3
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 98340000.0]    # N m/rad
    linear_damping:                    # N/(m/s), N m/(rad/s): Jonkman (2010) Table 5-1 additional damping
      - [100000.0, 0, 0, 0, 0, 0]
      - [0, 100000.0, 0, 0, 0, 0]
      - [0, 0, 130000.0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 13000000.0]
mooring:
  model: quasi_static
  file: "{reference}/oc3_hywind/openfast/NRELOffshrBsline5MW_OC3Hywind_MAP.dat"   # 3 lines, 902.2 m, repeat 240 120
