"""Comfort and road-holding figures of one co-simulation, from the vehicle's outputs by name.

- `rms[<output>]` of every acceleration (`*.a`, `*acceleration`), dynamic tire load
  (`tire*.force`) and tire moment (`tire*.moment`): sqrt of the time mean of the square
  (Eq. 26.6 in the time domain);
- `a_rms`: the r.m.s. of the model's comfort output, the same output `ride-comfort analyze`
  uses (seat.a for the half cars, body.a for the quarter cars, passenger.lateral_acceleration
  for the roll models);
- `load_ratio[<tire force>]`: r.m.s. dynamic tire load over the static load, where the static
  load follows from the vehicle's masses (static_load below), else absent;
- `max_abs[<suspension deflection>]`: the maximum suspension travel from static equilibrium;
- `a_w_rms`: ISO 2631-1 frequency-weighted r.m.s. of the comfort output over the evaluated
  window, from the FMU's own exact accumulator WEIGHTED[comfort output] + "_rms" (the r.m.s.
  since t = 0, exact over each step): with R(t) that output, the mean square over
  [settle, settle + duration] is (R(end)^2 (settle + duration) - R(settle)^2 settle) / duration.
  Where the FMU has the weighted signal but no accumulator, the sampled r.m.s. of the signal;
  NaN without one, or when comfort.enabled is false (the weighted outputs are 0 throughout).
  `ride-comfort analyze` reports the same figure in the frequency domain (`weighted_rms` of the
  comfort output).
"""
import math

import numpy as np

STANDARD_GRAVITY = 9.80665  # m/s^2

COMFORT_OUTPUTS = ("seat.a", "body.a", "passenger.lateral_acceleration")
# The ISO 2631-1 weighted output of each comfort output (the model XMLs' comfort.* names:
# W_k on seat.a and body.a, W_d on the roll models' passenger.lateral_acceleration).
WEIGHTED = {"seat.a": "comfort.seat.a_w", "body.a": "comfort.body.a_w",
            "passenger.lateral_acceleration": "comfort.passenger.lateral.a_w"}


def _is_rms_output(name):
    return (name.endswith(".a") or name.endswith("acceleration") or name in WEIGHTED.values()
            or (name.startswith("tire") and name.endswith((".force", ".moment"))))


def _is_weighted_rms(name):
    return name.endswith("_rms") and name[:-len("_rms")] in WEIGHTED.values()


def _is_travel(name):
    return name.startswith("suspension") and name.endswith(".deflection")


def recorded_outputs(md):
    """Names of the vehicle outputs the figures need."""
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"
            and (_is_rms_output(v.name) or _is_travel(v.name) or _is_weighted_rms(v.name))]


def rms(x):
    return float(np.sqrt(np.mean(np.square(x))))


def figures(md, vehicle, values, settle=None, duration=None):
    """The figures from the recorded output series `values` {name: array} at the communication
    points of [settle, settle + duration] (first and last row at those times)."""
    row = {}
    for name, x in values.items():
        if _is_rms_output(name):
            row[f"rms[{name}]"] = rms(x)
        if _is_travel(name):
            row[f"max_abs[{name}]"] = float(np.max(np.abs(x)))
    comfort = next((n for n in COMFORT_OUTPUTS if n in values), None)
    row["comfort_output"] = comfort
    row["a_rms"] = row[f"rms[{comfort}]"] if comfort else math.nan
    row["a_w_rms"] = _weighted_rms(values, WEIGHTED.get(comfort), settle, duration)
    for name, load in static_load(vehicle).items():
        if f"rms[{name}]" in row:
            row[f"load_ratio[{name}]"] = row[f"rms[{name}]"] / load
    return row


def _weighted_rms(values, weighted, settle, duration):
    """a_w_rms of the evaluated window (module doc), NaN without a weighted output."""
    if weighted not in values or not np.any(values[weighted]):
        return math.nan  # no weighted output, or 0 throughout: comfort.enabled is false
    accumulated = values.get(weighted + "_rms")
    if accumulated is None or settle is None or duration is None:
        return rms(values[weighted])
    if duration <= 0:
        raise ValueError(f"the evaluated window is {duration} s: give a positive duration")
    stop = settle + duration
    mean_square = (accumulated[-1] ** 2 * stop - accumulated[0] ** 2 * settle) / duration
    # Only round-off of a difference of squares may make it negative.
    assert mean_square > -1e-9 * accumulated[-1] ** 2 * stop / duration, mean_square
    return math.sqrt(max(mean_square, 0.0))


def static_load(vehicle):
    """Static tire load [N] per tire-force output, from the vehicle's start values."""
    p = {n: vehicle.get_real(n) for n, v in vehicle.var.items()
         if v.type == "Real" and v.causality in ("parameter", "calculatedParameter")}
    g = p.get("gravity", STANDARD_GRAVITY)
    if "front.axle_distance" in p:  # half car: the sprung weight shared by the lever rule
        a, b = p["front.axle_distance"], p["rear.axle_distance"]
        return {"tire.front.force": g * (p["sprung_mass"] * b / (a + b) + p.get("front.unsprung_mass", 0.0)),
                "tire.rear.force": g * (p["sprung_mass"] * a / (a + b) + p.get("rear.unsprung_mass", 0.0))}
    if "sprung_mass" in p and "roll_inertia" not in p:  # quarter cars: every mass on the tire
        # QuarterCarTire's ring masses (a few kg) are not included.
        masses = ("sprung_mass", "frame_mass", "absorber_mass", "unsprung_mass")
        return {"tire.force": g * sum(p.get(m, 0.0) for m in masses)}
    return {}
