# OC3-Hywind spar with the NREL 5-MW turbine (rotor parked, flexible tower/blades/drivetrain), 320 m water, still
# water. Built on the complete OpenFAST v5 deck of ../shared/reference/oc3_hywind/openfast_fst/ (its README lists
# every file's source), imported unchanged: ElastoDyn platform/tower/blades, HydroDyn (WAMIT potential flow,
# the strip-theory drag members, AddCLin yaw spring of the delta connection and AddBLin damping), MAP++ lines.
# This deck only parks the rotor for the free decays: no wind, aero or controller, generator DOF off, rotor at
# rest, and a 0.025 s step (the .fst: 0.0125 s). deck_rigid.yaml is the earlier hand deck with a rigid tower and
# rotor (kept: a rigid-body 6-DOF model for linearisation cross-checks and benchmarks; no drag members).
openfloat: 1
openfast: "{reference}/oc3_hywind/openfast_fst/oc3_hywind_u11p4.fst"
name: oc3_hywind
description: OC3-Hywind spar + NREL 5-MW (parked, flexible), still water; OpenFAST deck oc3_hywind_u11p4.fst imported
simulation:
  dt: 0.025              # s
  t_max: 1000.0          # s
structure:
  dofs: {generator: false}         # rotor parked
  initial: {rotor_speed: 0.0}      # rpm
inflow: null
aero: null
servo: null
outputs: {channels: null, names: {}, unavailable: error}
