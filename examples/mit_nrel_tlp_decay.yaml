# Default example: the MIT/NREL TLP with the NREL 5-MW (parked, rigid) released from a combined
# surge and heave offset in still water. Reads the WAMIT and OpenFAST reference files from the
# reference-data path ({reference} = ../shared/reference, or $OPENFLOAT_REFERENCE).
openfloat: 1
name: mit_nrel_tlp_decay
description: MIT/NREL TLP free decay from 2 m surge and 0.1 m heave
simulation:
  dt: 0.025
  t_max: 300.0
  integrator: generalized_alpha
environment: {gravity: 9.80665, water_density: 1025.0, water_depth: 200.0}
structure:
  model: rigid
  reference_point: [0.0, 0.0, 0.0]
  initial: {surge: 2.0, heave: 0.1}
  bodies:
    - {name: platform, mass: 8600410.0, cm: [0.0, 0.0, -40.612], inertia: [571624000.0, 571624000.0, 361408000.0]}
    - {name: nacelle, mass: 240000.0, cm: [1.9, 0.0, 89.35], inertia: [0.0, 0.0, 1741490.0]}
    - {name: hub, mass: 56780.0, cm: [-5.0, 0.0, 90.0], inertia: [115926.0, 0.0, 0.0]}
    - {name: blades, mass: 53220.0, cm: [-5.955, 0.0, 90.08], inertia: [38640000.0, 19320000.0, 19320000.0]}
  tower:
    elastodyn_tower: "{reference}/mit_nrel_tlp/openfast/NRELOffshrBsline5MW_MIT_NREL_TLP_ElastoDyn_Tower.dat"
    base_height: 0.0
    top_height: 87.6
hydro:
  model: potential_flow
  wamit: "{reference}/mit_nrel_tlp/openfast/HydroData/tlpmit"
  displaced_volume: 12179.6
  radiation: {method: convolution, t_cut: 60.0}
mooring:
  model: tendons
  tendons:
    - {fairlead: [27.0, 0.0, -47.89], anchor: [27.0, 0.0, -200.0], unstretched_length: 151.73, ea: 1.5e9,
       mass_per_length: 116.027, diameter: 0.127, headings_deg: [0, 90, 180, 270, 0, 90, 180, 270]}
