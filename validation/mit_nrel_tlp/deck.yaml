# MIT/NREL TLP with the NREL 5-MW turbine (rotor parked, flexible tower/blades/drivetrain), 200 m water, still water.
# Built on the complete OpenFAST v5 deck of ../shared/reference/mit_nrel_tlp/openfast_fst/ (its README lists every
# file's source), imported unchanged: ElastoDyn platform/tower/blades, HydroDyn (WAMIT potential flow, the drag-only
# Morison member D 18 m of the hull, additional damping), MAP++ tendons (8 lines, clockwise repeats as MAP++).
# This deck only parks the rotor for the free decays: no wind, aero or controller, generator DOF off, rotor at rest,
# and the coarser step of the earlier hand deck (the decay periods do not depend on it: 0.025 s resolves the
# 4.5 s pitch mode with 180 steps per period). The hand-written deck this replaces lacked the Morison member
# (issue 14): surge decay damping ratio 9e-5 then, about 1 % now.
openfloat: 1
openfast: "{reference}/mit_nrel_tlp/openfast_fst/mit_tlp_still.fst"
name: mit_nrel_tlp
description: MIT/NREL TLP + NREL 5-MW (parked, flexible), still water; OpenFAST deck mit_tlp_still.fst imported
simulation:
  dt: 0.025              # s (the .fst: 0.0125 s)
  t_max: 600.0           # s
structure:
  dofs: {generator: false}         # rotor parked (no aero in this case)
  initial: {rotor_speed: 0.0}      # rpm (the .fst starts at 12.1 rpm)
inflow: null
aero: null
servo: null
outputs: {channels: null, names: {}, unavailable: error}
