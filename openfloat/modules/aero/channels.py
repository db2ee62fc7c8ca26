"""Output channels of the aerodynamics module (OpenFAST names and units).

RotThrust / RotTorq / RotPwr are the *aerodynamic* rotor loads along / about the shaft axis in kN,
kN-m, kW (AeroDyn's RtFldFxh, RtFldMxh, RtFldPwr, which are also written under those names in N,
N-m, W), not ElastoDyn's RotThrust / RotTorq (the low-speed-shaft loads, structure channels
LSShftFxa / LSShftTq: an imported OpenFAST deck's ElastoDyn OutList maps to those). Per-node channels
follow AeroDyn: ``AB<b>N<nnn><q>`` (blade b, node nnn counted from the root, 1-based).
"""

from __future__ import annotations

import math
import re

from openfloat.core.channels import ChannelSpec
from openfloat.core.errors import DeckError

ROTOR_CHANNELS = (
    ChannelSpec("RotThrust", "kN", "aerodynamic rotor thrust along the shaft (AeroDyn RtFldFxh)"),
    ChannelSpec("RotTorq", "kN-m", "aerodynamic rotor torque about the shaft (RtFldMxh)"),
    ChannelSpec("RotPwr", "kW", "aerodynamic rotor power, torque x rotor speed (RtFldPwr)"),
    ChannelSpec("RtAeroCp", "-", "power coefficient P / (rho/2 A U^3), U = RtVAvgxh, A = RtArea (AeroDyn)"),
    ChannelSpec("RtAeroCt", "-", "thrust coefficient T / (rho/2 A U^2)"),
    ChannelSpec("RtTSR", "-", "tip-speed ratio Omega rmax / U, rmax = sqrt(RtArea / pi)"),
    ChannelSpec("RtVAvgxh", "m/s", "disk-averaged relative inflow along the shaft: disturbed wind (tower dam "
                "included) minus blade-node velocity, mean over the aerodynamic nodes (AeroDyn V_dot_x)"),
    # AeroDyn v5 rotor channels (AeroDyn_IO Calc_WriteOutput_AD), in AeroDyn's units: blade loads
    # transferred to the hub point, in the hub frame (x along the shaft, y/z rotating with the rotor)
    ChannelSpec("RtFldFxh", "N", "aerodynamic rotor force along xh (thrust, from the blade-load transfer)"),
    ChannelSpec("RtFldFyh", "N", "aerodynamic rotor force along yh (rotating)"),
    ChannelSpec("RtFldFzh", "N", "aerodynamic rotor force along zh (rotating)"),
    ChannelSpec("RtFldMxh", "N-m", "aerodynamic rotor moment about xh (torque), about the hub"),
    ChannelSpec("RtFldMyh", "N-m", "aerodynamic rotor moment about yh (rotating), about the hub"),
    ChannelSpec("RtFldMzh", "N-m", "aerodynamic rotor moment about zh (rotating), about the hub"),
    ChannelSpec("RtFldPwr", "W", "aerodynamic rotor power, rotor speed x RtFldMxh"),
    ChannelSpec("RtArea", "m^2", "rotor swept area pi rmax^2, rmax = largest distance of an aerodynamic node "
                "from the shaft axis (deflected, coned)"),
    ChannelSpec("RtSpeed", "rpm", "rotor speed seen by the aerodynamics (hub angular velocity about the shaft)"),
)
N_ROTOR = len(ROTOR_CHANNELS)


# quantity -> (node column name in bem.N_*, unit, scale to the output unit, description)
NODE_QUANTITY_SPECS = {
    "Alpha": ("N_ALPHA", "deg", 180.0 / math.pi, "angle of attack"),
    "Phi": ("N_PHI", "deg", 180.0 / math.pi, "inflow angle"),
    "AxInd": ("N_A", "-", 1.0, "axial induction factor"),
    "TnInd": ("N_AP", "-", 1.0, "tangential induction factor"),
    "Cl": ("N_CL", "-", 1.0, "lift coefficient"),
    "Cd": ("N_CD", "-", 1.0, "drag coefficient"),
    "Cm": ("N_CM", "-", 1.0, "pitching-moment coefficient"),
    "Vrel": ("N_W", "m/s", 1.0, "relative speed"),
    "Re": ("N_RE", "-", 1e-6, "Reynolds number (millions)"),
    "Fx": ("N_FN", "N/m", 1.0, "force normal to the rotor plane per unit length"),
    "Fy": ("N_FT", "N/m", 1.0, "force tangential to the rotor plane per unit length"),
    "Theta": ("THETA", "deg", 180.0 / math.pi, "twist + pitch"),
}

_NODE_RE = re.compile(r"^AB(\d)N(\d{3})([A-Za-z]+)$")


def parse_node_channel(name: str, n_blades: int, n_nodes: int, *, file: str | None = None,
                       line: int | None = None) -> tuple[int, int, str]:
    """'AB1N005Alpha' -> (blade 0, node 4, 'Alpha'); DeckError on a bad name or index."""
    m = _NODE_RE.match(name)
    if not m or m.group(3) not in NODE_QUANTITY_SPECS:
        from openfloat.core.errors import did_you_mean

        q = m.group(3) if m else name
        raise DeckError(f"bad per-node aero channel '{name}'{did_you_mean(q, NODE_QUANTITY_SPECS)}",
                        file=file, key="aero.node_channels", line=line, value=name,
                        expected="AB<blade>N<nnn><quantity>, quantity in " + ", ".join(NODE_QUANTITY_SPECS))
    b, n = int(m.group(1)), int(m.group(2))
    if not (1 <= b <= n_blades) or not (1 <= n <= n_nodes):
        raise DeckError(f"per-node aero channel '{name}' out of range", file=file, key="aero.node_channels",
                        line=line, value=name, expected=f"blade 1..{n_blades}, node 001..{n_nodes:03d}")
    return b - 1, n - 1, m.group(3)


def node_channel_spec(name: str, quantity: str) -> ChannelSpec:
    _, unit, _, desc = NODE_QUANTITY_SPECS[quantity]
    return ChannelSpec(name, unit, desc)
