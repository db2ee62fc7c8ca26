# What `openfloat validate openfast_nrel5mw_land` compares: the rosco package's NREL-5MW OpenFAST deck as shipped
# (land-based, flexible, ROSCO, steady 8 m/s; the rotor slows from 12.1 rpm), imported unchanged, against OpenFAST
# v5.0.0's own output of the same deck (../shared/reference/openfast_outputs/README.md). Window: the whole 60 s.
kind: openfast
deck: "rosco:NREL-5MW/NREL-5MW.fst"
openfast_output: "{reference}/openfast_outputs/rosco_nrel5mw_land.out"
deterministic: true
channels: [RotSpeed, GenSpeed, BldPitch1, GenPwr, GenTq, RotTorq, RtFldCp, TwrBsMxt, TwrBsMyt, TTDspFA,
           OoPDefl1, RootMyc1, YawBrMyp, NcIMUTAxs]
