# MIT/NREL TLP with the NREL 5-MW turbine (rotor parked, flexible tower/blades/drivetrain), 200 m water, still water.
# Sources: see README.md beside this file. Platform, tendon and WAMIT data are read from the
# OpenFAST reference deck files under {reference}/mit_nrel_tlp/openfast/ where that is possible.
openfloat: 1
name: mit_nrel_tlp
description: MIT/NREL TLP + NREL 5-MW (parked, flexible), still water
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
  model: elastic                       # flexible tower, blades and drivetrain (deck_rigid.yaml: rigid)
  elastodyn: "{reference}/mit_nrel_tlp/openfast/NRELOffshrBsline5MW_MIT_NREL_TLP_ElastoDyn.dat"
  blade_files: ["rosco:NREL-5MW/NRELOffshrBsline5MW_Blade.dat"]   # the blade file of the rosco NREL-5MW deck
  yaw_spring: 9.02832e9                # N m/rad, ServoDyn YawSpr of the NREL 5-MW
  yaw_damping: 1.916e7                 # N m s/rad, ServoDyn YawDamp
  dofs: {generator: false}             # rotor parked (no aero in this case)
  initial: {rotor_speed: 0.0}          # rpm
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
