# What `openfloat validate openfast_mit_tlp` compares: the complete OpenFAST v5 deck of the NREL 5-MW on the
# MIT/NREL TLP (ROSCO, steady 11.4 m/s, still water, MAP++ tendons), imported unchanged, against OpenFAST
# v5.0.0's own output of the same deck (../shared/reference/openfast_outputs/README.md). Window: the last 150 s.
kind: openfast
deck: "{reference}/mit_nrel_tlp/openfast_fst/mit_tlp_still.fst"
openfast_output: "{reference}/openfast_outputs/mit_tlp_still.out"
deterministic: true          # steady wind, still water: the time series are compared too (reported)
channels: [RotSpeed, BldPitch1, GenPwr, GenTq, RotThrust, RotTorq, PtfmSurge, PtfmSway, PtfmHeave, PtfmRoll,
           PtfmPitch, PtfmYaw, TwrBsMxt, TwrBsMyt, TTDspFA, OoPDefl1, RootMxc1, RootMyc1, YawBrMyp, NcIMUTAxs,
           "T[1]", "T[2]", "T[3]", "T[4]", "T[5]", "T[6]", "T[7]", "T[8]"]
