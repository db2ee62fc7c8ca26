"""Typed config of the inflow module (deck section ``inflow``), one schema per ``model``.

Inflow frame as in openfloat.modules.inflow.wind_field: x downwind (wind at zero direction), y
lateral, z up from the ground / mean sea level. ``reference_height`` is the hub height used for
the mean-speed reference, the IEC turbulence parameters and the default ``Wind1Vel*`` probe.

Models
    steady         uniform steady wind with power-law or log-law shear, optional linear ramp
    turbulent_box  IEC 61400-1 Kaimal turbulence (Veers method), cached on disk by a settings hash
    bts            a TurbSim full-field .bts file
    iec_event      IEC 61400-1 deterministic events EOG, EDC, ECD, EWS
    npd            NPD (Frøya) hub-height gust time series (uniform over the rotor)
    uniform_file   an InflowWind uniform wind file (WindType 2), parameters interpolated in time
"""

from __future__ import annotations

from openfloat.core.schema import Field

COMMON = {
    "probe": Field("vector", "m", shape=(3,), default=None,
                   description="point of the Wind1VelX/Y/Z channels (default: (0, 0, reference_height); "
                               "bts: the file's hub height)"),
}

_SHEAR = {
    "shear": Field("choice", choices=("power", "log"), default="power",
                   description="vertical profile: power law (shear_exponent) or log law (roughness)"),
    "shear_exponent": Field("float", default=0.0, minimum=-2.0, maximum=2.0,
                            description="power-law exponent alpha (IEC NWP 0.2, offshore 0.14; 0 = uniform)"),
    "roughness": Field("float", "m", default=None, minimum=0.0, exclusive_minimum=True,
                       description="log-law roughness length z0 (shear: log)"),
}

STEADY = {
    **COMMON, **_SHEAR,
    "speed": Field("float", "m/s", minimum=0.0, description="mean wind speed at reference_height"),
    "reference_height": Field("float", "m", minimum=0.0, exclusive_minimum=True,
                              description="height of the reference speed (hub height)"),
    "direction_deg": Field("float", "deg", default=0.0,
                           description="direction the wind comes from, + counter-clockwise seen from above"),
    "upflow_deg": Field("float", "deg", default=0.0, description="upflow (inclination) angle"),
    "ramp_time": Field("float", "s", default=0.0, minimum=0.0,
                       description="linear ramp of the speed from ramp_start_speed over [0, ramp_time] (power law only)"),
    "ramp_start_speed": Field("float", "m/s", default=0.0, minimum=0.0,
                              description="speed at t = 0 when ramp_time > 0"),
}

TURBULENT_BOX = {
    **COMMON,
    "mean_speed": Field("float", "m/s", minimum=0.0, exclusive_minimum=True,
                        description="mean hub-height speed V_hub (also the Taylor advection speed)"),
    "reference_height": Field("float", "m", minimum=0.0, exclusive_minimum=True, description="hub height"),
    "turbulence_class": Field("choice", choices=("A+", "A", "B", "C"), default="A",
                              description="IEC 61400-1 turbulence class (I_ref 0.18/0.16/0.14/0.12)"),
    "turbulence_model": Field("choice", choices=("NTM", "ETM", "EWM"), default="NTM",
                              description="normal / extreme turbulence model, or turbulent extreme wind"),
    "wind_class": Field("choice", choices=("I", "II", "III"), default="I",
                        description="IEC wind class (ETM uses V_ave = 0.2 V_ref)"),
    "sigma1": Field("float", "m/s", default=None, minimum=0.0, exclusive_minimum=True,
                    description="longitudinal standard deviation (overrides the class and model)"),
    "seed": Field("int", minimum=0, default=1, description="random seed (same seed, same field on any machine)"),
    "shear_exponent": Field("float", default=0.2, minimum=-2.0, maximum=2.0,
                            description="power-law exponent of the mean profile"),
    "ny": Field("int", minimum=2, default=16, description="grid points across (y)"),
    "nz": Field("int", minimum=2, default=16, description="grid points in height (z)"),
    "width": Field("float", "m", minimum=0.0, exclusive_minimum=True,
                   description="grid width in y (at least the rotor diameter plus a margin)"),
    "height": Field("float", "m", minimum=0.0, exclusive_minimum=True,
                    description="grid height in z, centred on reference_height"),
    "duration": Field("float", "s", default=None, minimum=0.0, exclusive_minimum=True,
                      description="length of the periodic field (default: the simulation t_max, at least 60 s)"),
    "dt": Field("float", "s", default=0.05, minimum=0.0, exclusive_minimum=True, description="time step of the field"),
    "edition": Field("int", default=3, minimum=2, maximum=4, description="IEC 61400-1 edition (length scales)"),
    "vw_coherence": Field("choice", choices=("none", "iec"), default="none",
                          description="v and w coherence: none (IEC/TurbSim default) or the IEC form with L_v, L_w"),
    "scale": Field("choice", choices=("none", "hub", "all"), default="none",
                   description="rescale to the target sigma: none, at the hub point, at every point (TurbSim ScaleIEC)"),
    "cache_dir": Field("path", default=None, must_exist=False,
                       description="folder of the generated-field cache (default: .openfloat_cache/wind next to the deck)"),
}

BTS = {
    **COMMON,
    "file": Field("path", description="TurbSim full-field .bts file"),
    "x_offset": Field("float", "m", default=None,
                      description="override of the advection offset (default: InflowWind's: 0 periodic, half width otherwise)"),
}

IEC_EVENT = {
    **COMMON,
    "event": Field("choice", choices=("EOG", "EDC", "ECD", "EWS"),
                   description="extreme operating gust, direction change, coherent gust with direction change, wind shear"),
    "mean_speed": Field("float", "m/s", minimum=0.0, exclusive_minimum=True, description="hub-height speed V_hub"),
    "reference_height": Field("float", "m", minimum=0.0, exclusive_minimum=True, description="hub height"),
    "rotor_diameter": Field("float", "m", minimum=0.0, exclusive_minimum=True, description="rotor diameter D"),
    "turbulence_class": Field("choice", choices=("A+", "A", "B", "C"), default="A", description="IEC turbulence class"),
    "wind_class": Field("choice", choices=("I", "II", "III"), default="I", description="IEC wind class (EOG)"),
    "sigma1": Field("float", "m/s", default=None, minimum=0.0, exclusive_minimum=True,
                    description="NTM sigma_1 override"),
    "sign": Field("int", default=1, minimum=-1, maximum=1, description="+1 or -1 (direction of EDC/ECD/EWS)"),
    "orientation": Field("choice", choices=("vertical", "horizontal"), default="vertical", description="EWS shear"),
    "t_start": Field("float", "s", default=0.0, minimum=0.0, description="start of the transient"),
    "shear_exponent": Field("float", default=0.2, minimum=-2.0, maximum=2.0, description="power-law exponent (NWP 0.2)"),
    "edition": Field("int", default=3, minimum=3, maximum=4, description="IEC 61400-1 edition"),
    "dt": Field("float", "s", default=0.05, minimum=0.0, exclusive_minimum=True, description="time step of the series"),
}

NPD = {
    **COMMON,
    "mean_speed": Field("float", "m/s", default=None, minimum=0.0, exclusive_minimum=True,
                        description="1-hour mean speed at reference_height (or give u0)"),
    "u0": Field("float", "m/s", default=None, minimum=0.0, exclusive_minimum=True,
                description="1-hour mean speed at 10 m (NPD U0)"),
    "reference_height": Field("float", "m", minimum=0.0, exclusive_minimum=True, description="hub height"),
    "seed": Field("int", minimum=0, default=1, description="random seed"),
    "duration": Field("float", "s", default=None, minimum=0.0, exclusive_minimum=True,
                      description="length of the series (default: the simulation t_max, at least 60 s)"),
    "dt": Field("float", "s", default=0.05, minimum=0.0, exclusive_minimum=True, description="time step of the series"),
    "normalise": Field("bool", default=False,
                       description="rescale the NPD spectrum to the stated intensity (see npd.py)"),
    "amplitude": Field("choice", choices=("gaussian", "unit"), default="gaussian",
                       description="random Fourier amplitudes (Gaussian) or deterministic with random phases"),
}

UNIFORM_FILE = {
    **COMMON,
    "file": Field("path", description="InflowWind uniform wind file (WindType 2: time, speed, direction, vertical "
                                      "speed, horizontal/power-law/vertical-linear shear, gust[, upflow])"),
    "reference_height": Field("float", "m", minimum=0.0, exclusive_minimum=True,
                              description="height z_ref of the file's speed and power law (RefHt_Uni)"),
    "reference_length": Field("float", "m", minimum=0.0, exclusive_minimum=True,
                              description="length L_ref of the linear shears (RefLength)"),
    "direction_deg": Field("float", "deg", default=0.0,
                           description="added to the file's direction column (InflowWind PropagationDir)"),
    "upflow_deg": Field("float", "deg", default=0.0,
                        description="added to the file's upflow column (InflowWind VFlowAng)"),
}

SCHEMAS = {"steady": STEADY, "turbulent_box": TURBULENT_BOX, "bts": BTS, "iec_event": IEC_EVENT, "npd": NPD,
           "uniform_file": UNIFORM_FILE}
