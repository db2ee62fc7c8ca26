"""HydroDyn strip-theory member input -> ``hydro.members`` (circular Morison members of openfloat).

HydroDyn describes members by joints, property sets and one of three coefficient models per member
(MCoefMod 1 simple table, 2 depth-based table, 3 member-based end values). openfloat's members carry
one set of coefficients each, so they are resolved here:

* simple coefficients: taken as they are;
* depth-based (interpolated linearly in depth, depth = -z, as HydroDyn's SetDepthBasedCoefs) and
  member-based (linear from end 1 to end 2): when the coefficients that matter differ along the member, it
  is split into pieces no longer than MDivSize (HydroDyn's own node spacing), each with the coefficients
  interpolated at its mid-point (HydroDyn interpolates node by node); otherwise it stays one member;
* PropPot TRUE -> ``terms: drag_only`` (potential flow carries inertia, Froude-Krylov and buoyancy;
  Morison adds viscous drag), FALSE -> ``terms: full``;
* joint axial coefficients (JointAxID -> AxCd/AxCa/AxCp, HydroDyn's end-effect loads at joints) ->
  ``axial_*`` on the member ends that carry them (``exposed_ends``); a joint whose coefficients that
  matter are all zero leaves its end unexposed (the same loads). Member-level axial coefficients
  (SimplAxCd, ...) act on tapered sections only in HydroDyn's Morison equations: dropped with the
  reason for untapered members, refused on tapered ones (openfloat has no distributed taper loads).

Refused with the key and value (UnsupportedInput): rectangular members (MSecGeom 2), fill groups,
marine growth, joint overlap (JointOvrlp 1), axial drag models AxFDMod > 0, buoyancy factors Cb /= 1
on full Morison members, axial coefficients at a joint shared by several members of different diameters.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from openfloat.core.errors import DataFileError

from .context import FstContext, ModuleFile
from .hydrodyn_tables import Row, Table, counted_table, titled_row
from .record import Source, UnsupportedInput

COEFS = ("Cd", "Ca", "Cp", "AxCd", "AxCa", "AxCp", "Cb")
_DEFAULT = {"Cd": 0.0, "Ca": 0.0, "Cp": 0.0, "AxCd": 0.0, "AxCa": 0.0, "AxCp": 0.0, "Cb": 1.0}


@dataclass
class MemberDeck:
    """One openfloat member and where its values came from (deck key -> Source)."""

    values: dict
    sources: dict = field(default_factory=dict)


def _first_key(hd: ModuleFile, *keys: str) -> str | None:
    for k in keys:
        if hd.has(k):
            return k
    return None


def _src(hd: ModuleFile, row: Row | None, key: str, line: int | None = None) -> Source:
    return Source(hd.path, row.line if row is not None else line, key)


def _unsupported(hd, row, key, value, supported, message="not supported"):
    return UnsupportedInput(_src(hd, row, key), value, supported, message)


class _Coefficients:
    """Coefficient model of the file: value of each coefficient along a member."""

    def __init__(self, hd: ModuleFile):
        self.hd = hd
        self.simple = titled_row(hd, "SIMPLE", exclude=("RECTANGULAR",))
        k = _first_key(hd, "NCoefDpthCyl", "NCoefDpth")
        self.depth = counted_table(hd, k) if k else None
        if self.depth is not None and self.depth.rows:
            d = [r["Dpth"] for r in self.depth.rows]
            if any(b <= a for a, b in zip(d, d[1:])):
                raise DataFileError("depth-based coefficient table must have increasing Dpth", file=str(hd.path),
                                    key="Dpth", line=self.depth.rows[0].line, value=d, expected="increasing depths")
        k = _first_key(hd, "NCoefMembersCyl", "NCoefMembers")
        self.member = counted_table(hd, k) if k else None
        self.by_member = {int(r["MemberID"]): r for r in (self.member.rows if self.member else [])}

    def source(self, mod: int, name: str, member_id: int) -> Source:
        if mod == 1 and self.simple is not None:
            return Source(self.hd.path, self.simple.rows[0].line, f"Simpl{name}")
        if mod == 2 and self.depth is not None:
            return Source(self.hd.path, self.depth.line, f"Dpth{name}")
        row = self.by_member.get(member_id)
        return Source(self.hd.path, row.line if row else None, f"Member{name}1")

    def at(self, mod: int, name: str, member_id: int, row: Row, z: float, s: float) -> float:
        """Coefficient ``name`` of member ``member_id`` at depth -z / fraction s along it."""
        hd = self.hd
        if mod == 1:
            if self.simple is None:
                raise _unsupported(hd, row, "MCoefMod", mod, "a file with the SIMPLE coefficient table")
            return float(self.simple.rows[0].get(f"Simpl{name}", _DEFAULT[name]))
        if mod == 2:
            t = self.depth
            if t is None or not t.rows:
                raise _unsupported(hd, row, "MCoefMod", mod, "a depth-based coefficient table with rows (NCoefDpthCyl)",
                                   "MCoefMod 2 but the depth-based table is empty")
            col = f"Dpth{name}"
            if not t.has(col):
                return _DEFAULT[name]
            return float(np.interp(-z, [r["Dpth"] for r in t.rows], [r[col] for r in t.rows]))
        if mod == 3:
            r = self.by_member.get(member_id)
            if r is None:
                raise _unsupported(hd, row, "MCoefMod", mod,
                                   "a row for this MemberID in the member-based coefficient table",
                                   f"member {member_id} has MCoefMod 3 but no member-based coefficients")
            c1, c2 = f"Member{name}1", f"Member{name}2"
            if c1 not in r.values:
                return _DEFAULT[name]
            return float(r[c1]) * (1.0 - s) + float(r[c2]) * s
        raise _unsupported(hd, row, "MCoefMod", mod, "1 (simple), 2 (depth-based) or 3 (member-based)")


def _by_id(hd: ModuleFile, table: Table, id_col: str) -> dict:
    out = {}
    for r in table.rows:
        i = r[id_col]
        if isinstance(i, bool) or int(i) != i:
            raise DataFileError(f"{id_col} must be an integer", file=str(hd.path), line=r.line, key=id_col, value=i)
        if int(i) in out:
            raise DataFileError(f"duplicate {id_col} {int(i)}", file=str(hd.path), line=r.line, key=id_col, value=i,
                                expected=f"unique {id_col}s")
        out[int(i)] = r
    return out


def _ref(hd, row, col, table: dict, what: str) -> Row:
    v = row[col]
    if isinstance(v, bool) or int(v) != v or int(v) not in table:
        raise DataFileError(f"{col} names {what} {v} that does not exist", file=str(hd.path), line=row.line, key=col,
                            value=v, expected=f"one of the {what} IDs {sorted(table)}")
    return table[int(v)]


def hydrodyn_members(ctx: FstContext, hd: ModuleFile, reference_point=(0.0, 0.0, 0.0)) -> list[MemberDeck]:
    """Members of a HydroDyn file as openfloat deck members (see the module doc for the mapping)."""
    rec = ctx.record
    n_members = hd.get("NMembers", int) if hd.has("NMembers") else 0
    if n_members == 0:
        return []
    members = counted_table(hd, "NMembers")
    joints = _by_id(hd, counted_table(hd, "NJoints"), "JointID")
    axial = _by_id(hd, counted_table(hd, "NAxCoef"), "AxCoefID") if hd.has("NAxCoef") else {}
    kp = _first_key(hd, "NPropSetsCyl", "NPropSets")
    props = _by_id(hd, counted_table(hd, kp), "PropSetID") if kp else {}
    for key in ("NFillGroups", "NMGDepths"):
        if hd.has(key) and hd.get(key, int) > 0:
            raise hd.unsupported(key, hd.get(key, int), "0 (openfloat's Morison members have no "
                                 + ("fluid fill groups" if key == "NFillGroups" else "marine growth") + ")")
    coefs = _Coefficients(hd)
    ref = np.asarray(reference_point, float)
    # members per joint (for end exposure)
    use: dict[int, list[int]] = {}
    for r in members.rows:
        for col in ("MJointID1", "MJointID2"):
            j = _ref(hd, r, col, joints, "joint")
            use.setdefault(int(j["JointID"]), []).append(int(r["MemberID"]))
    for j in joints.values():
        if int(j.get("JointOvrlp", 0) or 0) != 0:
            raise _unsupported(hd, j, "JointOvrlp", j["JointOvrlp"], "0 (HydroDyn itself has no overlap elimination)")
    out: list[MemberDeck] = []
    seen = set()
    for r in members.rows:
        mid = int(r["MemberID"])
        if mid in seen:
            raise DataFileError(f"duplicate MemberID {mid}", file=str(hd.path), line=r.line, key="MemberID", value=mid)
        seen.add(mid)
        geom = int(r.get("MSecGeom", 1))
        if geom != 1:
            raise _unsupported(hd, r, "MSecGeom", geom, "1 (cylindrical members; rectangular members are not "
                               "supported by openfloat's Morison module)")
        j1 = _ref(hd, r, "MJointID1", joints, "joint")
        j2 = _ref(hd, r, "MJointID2", joints, "joint")
        p1 = _ref(hd, r, "MPropSetID1", props, "cylindrical property set")
        p2 = _ref(hd, r, "MPropSetID2", props, "cylindrical property set")
        x1 = np.array([j1["Jointxi"], j1["Jointyi"], j1["Jointzi"]], float)
        x2 = np.array([j2["Jointxi"], j2["Jointyi"], j2["Jointzi"]], float)
        if np.linalg.norm(x2 - x1) < 1e-9:
            raise DataFileError(f"member {mid} has coincident joints", file=str(hd.path), line=r.line, key="MJointID2",
                                value=r["MJointID2"], expected="two joints at different positions")
        d1, d2 = float(p1["PropD"]), float(p2["PropD"])
        if not (d1 > 0 and d2 > 0):
            raise DataFileError(f"member {mid} has a non-positive diameter", file=str(hd.path), line=r.line,
                                key="MPropSetID1", value=(d1, d2), expected="PropD > 0")
        prop_pot = r.get("PropPot", False)
        if not isinstance(prop_pot, bool):
            prop_pot = bool(prop_pot)
        terms = "drag_only" if prop_pot else "full"
        mod = int(r.get("MCoefMod", 1))
        div = float(r.get("MDivSize", 1.0))
        if not div > 0:
            raise DataFileError("MDivSize must be positive", file=str(hd.path), line=r.line, key="MDivSize",
                                value=div, expected="> 0 m")
        relevant = ("Cd",) if prop_pot else ("Cd", "Ca", "Cp")
        tapered = abs(d2 - d1) > 1e-9 * max(d1, d2)

        def c_at(name, s, _mod=mod, _mid=mid, _r=r, _x1=x1, _x2=x2):
            z = _x1[2] + s * (_x2[2] - _x1[2])
            return coefs.at(_mod, name, _mid, _r, z, s)

        # member-level axial coefficients: taper loads in HydroDyn
        ax_member = ("AxCd",) if prop_pot else ("AxCd", "AxCa", "AxCp")
        samples = np.linspace(0.0, 1.0, 5)
        for name in ax_member:
            vals = [c_at(name, s) for s in samples]
            if any(abs(v) > 0 for v in vals):
                if tapered:
                    raise UnsupportedInput(coefs.source(mod, name, mid), max(vals, key=abs),
                                           "0 on tapered members (openfloat has no distributed axial loads on tapers)",
                                           f"member {mid} is tapered ({d1:g} -> {d2:g} m)")
        if not prop_pot:
            cb = [c_at("Cb", s) for s in samples]
            if any(abs(v - 1.0) > 1e-12 for v in cb):
                raise UnsupportedInput(coefs.source(mod, "Cb", mid), cb[0], "1 (full buoyancy) on full Morison members")
        # end (joint) axial coefficients
        ends, axial_vals, ax_src = [], {}, None
        for jrow in (j1, j2):
            jid = int(jrow["JointID"])
            aid = jrow.get("JointAxID")
            names = ("AxCd",) if prop_pot else ("AxCd", "AxCa", "AxCp")
            if aid is None or not axial:
                ends.append(False)
                continue
            arow = _ref(hd, jrow, "JointAxID", axial, "axial coefficient set")
            vals = {n: float(arow.get(n, 0.0)) for n in names}
            if not any(abs(v) > 0 for v in vals.values()):
                ends.append(False)
                continue
            if "AxCd" in vals and vals["AxCd"] and int(arow.get("AxFDMod", 0) or 0) != 0:
                raise _unsupported(hd, arow, "AxFDMod", arow["AxFDMod"], "0 (quadratic axial drag on the end area)")
            if len(use.get(jid, [])) > 1:
                if _net_end_area(jid, members.rows, joints, props) <= 1e-6 * (0.25 * math.pi * max(d1, d2) ** 2):
                    ends.append(False)  # e.g. collinear members of one diameter: the end faces cancel (HydroDyn)
                    continue
                others = use[jid]
                raise _unsupported(hd, jrow, "JointAxID", aid, "axial coefficients at a joint of one member or "
                                   "where the members' end faces cancel",
                                   f"joint {jid} joins members {others} with a net end area (e.g. a step in "
                                   "diameter): not supported")
            if axial_vals and axial_vals != vals:
                raise _unsupported(hd, jrow, "JointAxID", aid, "the same axial coefficient set at both exposed ends",
                                   f"member {mid} has different axial coefficients at its two ends")
            axial_vals = vals
            ax_src = Source(hd.path, arow.line, "AxCoefID")
            ends.append(True)
        # pieces (split when the coefficients that matter vary along the member)
        length = float(np.linalg.norm(x2 - x1))
        varies = mod != 1 and any(
            max(v) - min(v) > 1e-12 for v in ([c_at(n, s) for s in _breaks(coefs, mod, x1, x2)] for n in relevant))
        n_pieces = int(math.ceil(length / div - 1e-9)) if varies else 1
        if varies:
            rec.note(f"{_src(hd, r, 'MCoefMod')}: member {mid}'s coefficients vary along it (MCoefMod {mod}): "
                     "split into "
                     f"{n_pieces} members of <= MDivSize = {div:g} m, each with the coefficients at its mid-point")
        for k in range(n_pieces):
            sa, sb = k / n_pieces, (k + 1) / n_pieces
            sm = 0.5 * (sa + sb)
            a = x1 + sa * (x2 - x1) - ref
            b = x1 + sb * (x2 - x1) - ref
            da, db = d1 + sa * (d2 - d1), d1 + sb * (d2 - d1)
            name = str(mid) if n_pieces == 1 else f"{mid}.{k + 1}"
            v = {"name": name, "joint1": [float(c) for c in a], "joint2": [float(c) for c in b],
                 "diameter": float(da), "cd": c_at("Cd", sm), "terms": terms, "max_strip_length": div}
            src = {"name": _src(hd, r, "MemberID"), "joint1": _src(hd, j1, "Jointxi"),
                   "joint2": _src(hd, j2, "Jointxi"), "diameter": _src(hd, p1, "PropD"),
                   "cd": coefs.source(mod, "Cd", mid), "terms": _src(hd, r, "PropPot"),
                   "max_strip_length": _src(hd, r, "MDivSize")}
            if tapered:
                v["diameter2"] = float(db)
                src["diameter2"] = _src(hd, p2, "PropD")
            if not prop_pot:
                v["ca"] = c_at("Ca", sm)
                v["cp"] = c_at("Cp", sm)
                src["ca"] = coefs.source(mod, "Ca", mid)
                src["cp"] = coefs.source(mod, "Cp", mid)
            piece_ends = [ends[0] and k == 0, ends[1] and k == n_pieces - 1]
            v["exposed_ends"] = piece_ends
            if any(piece_ends):
                v["axial_cd"] = axial_vals.get("AxCd", 0.0)
                src["axial_cd"] = ax_src
                if not prop_pot:
                    v["axial_ca"] = axial_vals.get("AxCa", 0.0)
                    v["axial_cp"] = axial_vals.get("AxCp", 0.0)
                    src["axial_ca"] = src["axial_cp"] = ax_src
            src["exposed_ends"] = _src(hd, j1, "JointAxID")
            out.append(MemberDeck(v, src))
        _drop_member_extras(ctx, hd, r, coefs, mod, mid, prop_pot, tapered, c_at)
    return out


def _net_end_area(jid: int, rows, joints: dict, props: dict) -> float:
    """|sum_i A_i e_i| over the members meeting at joint ``jid``: A_i = pi D_i^2 / 4 of member i's end
    there, e_i the unit vector from the joint into member i (HydroDyn's net end area of a joint) [m^2]."""
    net = np.zeros(3)
    for r in rows:
        for here, there, prop in (("MJointID1", "MJointID2", "MPropSetID1"), ("MJointID2", "MJointID1", "MPropSetID2")):
            if int(r[here]) != jid:
                continue
            a, b = joints[int(r[here])], joints[int(r[there])]
            e = np.array([b["Jointxi"] - a["Jointxi"], b["Jointyi"] - a["Jointyi"], b["Jointzi"] - a["Jointzi"]], float)
            d = float(props[int(r[prop])]["PropD"])
            net += 0.25 * math.pi * d * d * e / np.linalg.norm(e)
    return float(np.linalg.norm(net))


def _breaks(coefs: _Coefficients, mod: int, x1, x2) -> list[float]:
    """Fractions along the member where its coefficients are sampled to see whether they vary."""
    s = list(np.linspace(0.0, 1.0, 9))
    if mod == 2 and coefs.depth is not None and abs(x2[2] - x1[2]) > 0:
        for r in coefs.depth.rows:
            f = (-r["Dpth"] - x1[2]) / (x2[2] - x1[2])
            if 0.0 < f < 1.0:
                s.append(float(f))
    return sorted(s)


def _drop_member_extras(ctx, hd, r, coefs, mod, mid, prop_pot, tapered, c_at):
    """Member inputs without effect here, dropped with the reason."""
    rec = ctx.record
    if prop_pot:
        ignored = [n for n in ("Ca", "Cp", "AxCa", "AxCp", "Cb") if abs(c_at(n, 0.5)) > 0]
        if ignored:
            rec.drop(coefs.source(mod, ignored[0], mid), {n: c_at(n, 0.5) for n in ignored},
                     f"member {mid} has PropPot TRUE: potential flow carries its inertia, pressure and buoyancy, "
                     "Morison only its viscous drag (as HydroDyn)", significant=False)
    if not tapered:
        names = ("AxCd",) if prop_pot else ("AxCd", "AxCa", "AxCp")
        vals = {n: c_at(n, 0.5) for n in names if abs(c_at(n, 0.5)) > 0}
        if vals:
            rec.drop(coefs.source(mod, next(iter(vals)), mid), vals,
                     f"member-level axial coefficients act on tapered sections; member {mid} is not tapered",
                     significant=False)
    if "MHstLMod" in r.values and not prop_pot:
        rec.drop(_src(hd, r, "MHstLMod"), r["MHstLMod"], "openfloat integrates the submerged volume of each member "
                 "exactly (hydrostatics up to the still-water level)")
    if "MSpinOrient" in r.values and r["MSpinOrient"]:
        rec.drop(_src(hd, r, "MSpinOrient"), r["MSpinOrient"], "spin orientation matters for rectangular members only",
                 significant=False)
