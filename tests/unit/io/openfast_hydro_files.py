"""Small synthetic HydroDyn / SeaState / .fst files for the importer tests (written to tmp_path)."""

from __future__ import annotations

from pathlib import Path

from openfloat.io.openfast_deck.context import FstContext, ModuleFile

ZERO_ROW = "0 0 0 0 0 0"


def matrix_lines(key: str, rows: list[str]) -> str:
    return "\n".join(f"{r}   {key} - matrix" if i == 0 else r for i, r in enumerate(rows))


def hydrodyn_text(*, pot_mod: int = 0, pot_file: str = "unused", nbody: int = 1, diff_qtf: int = 0,
                  add_bquad: list[str] | None = None, joints: list[str] | None = None,
                  props: list[str] | None = None, members: list[str] | None = None,
                  simple: str = "0.6 0.6 1.0 1.0 1.0 1.0 0.0 0.0 0.0 0.0 1.0 1.0 1.0 1.0",
                  axial: list[str] | None = None, depth_rows: list[str] | None = None,
                  member_coef_rows: list[str] | None = None, prop_rec: list[str] | None = None,
                  n_fill: int = 0, v3_env: str | None = None, v3_waves: str | None = None) -> str:
    """A v5-layout HydroDyn file (v3 variants: ``v3_env`` / ``v3_waves`` blocks inserted at the top)."""
    joints = joints if joints is not None else ["1 0 0 -20 1 0", "2 0 0 0 1 0"]
    props = props if props is not None else ["1 6.0 0.01"]
    members = members if members is not None else ["1 1 2 1 1 1 0 1.0 1 1 FALSE"]
    axial = axial if axial is not None else ["1 0.0 0.0 1.0 0 0.0 1.0"]
    add_bquad = add_bquad if add_bquad is not None else [ZERO_ROW] * 6
    depth_rows = depth_rows or []
    member_coef_rows = member_coef_rows or []
    prop_rec = prop_rec or []
    t = ["------- HydroDyn Input File ----", "synthetic test file", "False   Echo - echo"]
    if v3_env:
        t += ["---------------------- ENVIRONMENTAL CONDITIONS ----", v3_env]
    if v3_waves:
        t += ["---------------------- WAVES ----", v3_waves]
    t += ["---------------------- FLOATING PLATFORM ----",
          f"{pot_mod}   PotMod - potential flow", "1   ExctnMod - x", "0   ExctnDisp - x", "1   RdtnMod - x",
          "60   RdtnTMax - x", '"default"   RdtnDT - x', f"{nbody}   NBody - x", "1   NBodyMod - x",
          f'"{pot_file}"   PotFile - root', "1   WAMITULEN - x", "0   PtfmRefxt - x", "0   PtfmRefyt - x",
          "0   PtfmRefzt - x", "0   PtfmRefztRot - x", "1000   PtfmVol0 - x", "0   PtfmCOBxt - x",
          "0   PtfmCOByt - x", "0   NAddDOF - x",
          "---------------------- 2ND-ORDER FLOATING PLATFORM FORCES ----",
          "0   MnDrift - x", "0   NewmanApp - x", f"{diff_qtf}   DiffQTF - x", "0   SumQTF - x",
          "---------------------- PLATFORM ADDITIONAL STIFFNESS AND DAMPING ----",
          "0   AddF0 - preload", "0", "0", "0", "0", "0",
          matrix_lines("AddCLin", [ZERO_ROW] * 6), matrix_lines("AddBLin", [ZERO_ROW] * 6),
          matrix_lines("AddBQuad", add_bquad),
          "---------------------- STRIP THEORY OPTIONS ----",
          "0   WaveDisp - x", "0   AMMod - x", "0   HstMod - x",
          "---------------------- AXIAL COEFFICIENTS ----",
          f"{len(axial)}   NAxCoef - x", "AxCoefID AxCd AxCa AxCp AxFDMod AxVnCOff AxFDLoFSc",
          "(-) (-) (-) (-) (-) (-) (-)", *axial,
          "---------------------- MEMBER JOINTS ----",
          f"{len(joints)}   NJoints - x", "JointID Jointxi Jointyi Jointzi JointAxID JointOvrlp",
          "(-) (m) (m) (m) (-) (switch)", *joints,
          "---------------------- CYLINDRICAL MEMBER CROSS-SECTION PROPERTIES ----",
          f"{len(props)}   NPropSetsCyl - x", "PropSetID PropD PropThck", "(-) (m) (m)", *props,
          "---------------------- RECTANGULAR MEMBER CROSS-SECTION PROPERTIES ----",
          f"{len(prop_rec)}   NPropSetsRec - x", "PropSetID PropA PropB PropThck", "(-) (m) (m) (m)", *prop_rec,
          "---------------------- SIMPLE CYLINDRICAL-MEMBER HYDRODYNAMIC COEFFICIENTS (model 1) ----",
          "SimplCd SimplCdMG SimplCa SimplCaMG SimplCp SimplCpMG SimplAxCd SimplAxCdMG SimplAxCa SimplAxCaMG "
          "SimplAxCp SimplAxCpMG SimplCb SimplCbMG", "(-) " * 14, simple,
          "---------------------- DEPTH-BASED CYLINDRICAL-MEMBER HYDRODYNAMIC COEFFICIENTS (model 2) ----",
          f"{len(depth_rows)}   NCoefDpthCyl - x",
          "Dpth DpthCd DpthCdMG DpthCa DpthCaMG DpthCp DpthCpMG DpthAxCd DpthAxCdMG DpthAxCa DpthAxCaMG DpthAxCp "
          "DpthAxCpMG DpthCb DpthCbMG", "(m) " + "(-) " * 14, *depth_rows,
          "---------------------- MEMBER-BASED CYLINDRICAL-MEMBER HYDRODYNAMIC COEFFICIENTS (model 3) ----",
          f"{len(member_coef_rows)}   NCoefMembersCyl - x",
          "MemberID MemberCd1 MemberCd2 MemberCa1 MemberCa2 MemberCp1 MemberCp2", "(-) " * 7, *member_coef_rows,
          "-------------------- MEMBERS ----",
          f"{len(members)}   NMembers - x",
          "MemberID MJointID1 MJointID2 MPropSetID1 MPropSetID2 MSecGeom MSpinOrient MDivSize MCoefMod MHstLMod "
          "PropPot [MSecGeom=1: cylindrical]", "(-) " * 11, *members,
          "---------------------- FILLED MEMBERS ----",
          f"{n_fill}   NFillGroups - x", "FillNumM FillMList FillFSLoc FillDens", "(-) (-) (m) (kg/m^3)",
          *(["1 1 -5 1025"] * n_fill),
          "---------------------- MARINE GROWTH ----",
          "0   NMGDepths - x", "MGDpth MGThck MGDens", "(m) (m) (kg/m^3)",
          "---------------------- MEMBER OUTPUT LIST ----", "0   NMOutputs - x",
          "---------------------- JOINT OUTPUT LIST ----", "0   NJOutputs - x", "0   JOutLst - x",
          "---------------------- OUTPUT ----", "False   HDSum - x", "False   OutAll - x",
          "---------------------- OUTPUT CHANNELS ----", "END"]
    return "\n".join(t) + "\n"


def seastate_text(body: str) -> str:
    return "------- SeaState Input File ----\nsynthetic\nFalse  Echo - x\n" + body + "\nEND\n"


def fst_file(tmp_path: Path, *, env: bool = True, depth: float = 150.0, density: float = 1025.0,
             extra: str = "") -> ModuleFile:
    lines = ["------- OpenFAST INPUT FILE ----", "synthetic", "10   TMax - x", "0.01   DT - x"]
    if env:
        lines += ["9.80665   Gravity - x", f"{density}   WtrDens - x", f"{depth}   WtrDpth - x", "0   MSL2SWL - x"]
    p = tmp_path / "case.fst"
    p.write_text("\n".join(lines) + "\n" + extra)
    return ModuleFile.read(p, "OpenFAST")


def context(tmp_path: Path, **kw) -> FstContext:
    options = kw.pop("options", {})
    f = fst_file(tmp_path, **kw)
    return FstContext(f, dt=0.01, t_max=10.0, water_depth=150.0, options=options)


def module_file(tmp_path: Path, text: str, name: str = "hd.dat", label: str = "HydroDyn") -> ModuleFile:
    p = tmp_path / name
    p.write_text(text)
    return ModuleFile.read(p, label)


def hydrodyn_v3_text(*, force_flags: str = "True", member_row: str = "1 1 2 1 1 0.5 1 TRUE", pot_mod: int = 0,
                     pot_file: str = "unused") -> str:
    """A HydroDyn v2.03 (OpenFAST v3) layout: environment and waves in the file, fewer table columns."""
    t = ["------- HydroDyn v2.03.* Input File ----", "v3 layout", "False   Echo - x",
         "---------------------- ENVIRONMENTAL CONDITIONS ----",
         "1025   WtrDens - x", "200   WtrDpth - x", "0   MSL2SWL - x",
         "---------------------- WAVES ----",
         "1   WaveMod - x", "0   WaveStMod - x", "630   WaveTMax - x", "0.25   WaveDT - x", "4   WaveHs - x",
         "12   WaveTp - x", "DEFAULT   WavePkShp - x", "0   WvLowCOff - x", "500   WvHiCOff - x", "0   WaveDir - x",
         "0   WaveDirMod - x", "1   WaveDirSpread - x", "1   WaveNDir - x", "90   WaveDirRange - x",
         "123456789   WaveSeed(1) - x", "1011121314   WaveSeed(2) - x", "TRUE   WaveNDAmp - x",
         '""   WvKinFile - x', "1   NWaveElev - x", "0   WaveElevxi - x", "0   WaveElevyi - x",
         "---------------------- CURRENT ----", "0   CurrMod - x",
         "---------------------- FLOATING PLATFORM ----",
         f"{pot_mod}   PotMod - x", f'"{pot_file}"   PotFile - x', "1   WAMITULEN - x", "5000   PtfmVol0 - x",
         "---------------------- FLOATING PLATFORM FORCE FLAGS ----",
         f"{force_flags}   PtfmSgF - x", "True   PtfmSwF - x", "True   PtfmHvF - x", "True   PtfmRF - x",
         "True   PtfmPF - x", "True   PtfmYF - x",
         "---------------------- AXIAL COEFFICIENTS ----",
         "1   NAxCoef - x", "AxCoefID AxCd AxCa AxCp", "(-) (-) (-) (-)", "1 0.0 0.0 1.0",
         "---------------------- MEMBER JOINTS ----",
         "2   NJoints - x", "JointID Jointxi Jointyi Jointzi JointAxID JointOvrlp [JointOvrlp= 0: do nothing]",
         "(-) (m) (m) (m) (-) (switch)", "1 0 0 -30 1 0", "2 0 0 5 1 0",
         "---------------------- MEMBER CROSS-SECTION PROPERTIES ----",
         "1   NPropSets - x", "PropSetID PropD PropThck", "(-) (m) (m)", "1 8.0 0.05",
         "---------------------- SIMPLE HYDRODYNAMIC COEFFICIENTS (model 1) ----",
         "SimplCd SimplCdMG SimplCa SimplCaMG SimplCp SimplCpMG SimplAxCa SimplAxCaMG SimplAxCp SimplAxCpMG",
         "(-) " * 10, "0.8 0.8 1.0 1.0 1.0 1.0 1.0 1.0 1.0 1.0",
         "---------------------- DEPTH-BASED HYDRODYNAMIC COEFFICIENTS (model 2) ----",
         "0   NCoefDpth - x", "Dpth DpthCd DpthCdMG DpthCa DpthCaMG DpthCp DpthCpMG DpthAxCa DpthAxCaMG DpthAxCp "
         "DpthAxCpMG", "(m) " + "(-) " * 10,
         "---------------------- MEMBER-BASED HYDRODYNAMIC COEFFICIENTS (model 3) ----",
         "0   NCoefMembers - x", "MemberID MemberCd1 MemberCd2", "(-) (-) (-)",
         "-------------------- MEMBERS ----",
         "1   NMembers - x", "MemberID MJointID1 MJointID2 MPropSetID1 MPropSetID2 MDivSize MCoefMod PropPot "
         "[MCoefMod=1: use simple coeff table]", "(-) " * 8, member_row,
         "---------------------- FILLED MEMBERS ----", "0   NFillGroups - x",
         "---------------------- MARINE GROWTH ----", "0   NMGDepths - x",
         "---------------------- OUTPUT ----", "False   HDSum - x", "False   OutAll - x", "END"]
    return "\n".join(t) + "\n"
