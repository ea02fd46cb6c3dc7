"""A small co-simulation master on FMU2Slave that feeds road inputs as lines between
communication points (the road-input semantics of the FMUs), in three ways:

- "derivative": heights as values plus their chord slope via fmi2SetRealInputDerivatives;
- "rate":       heights and their paired rate inputs (road.h_dot) = chord slope, as values;
- "height":     heights only; the rate inputs stay 0 (a master that connects only road.h).
"""
import ctypes

import numpy as np

from fmu_info import Info

MODES = ("derivative", "rate", "height")


def piecewise_linear(knots_t, knots_h):
    """h(t) through the knots, constant outside: a road with kinks at the knots."""
    return lambda t: np.interp(t, knots_t, knots_h)


def kinked_roads(info, scale=0.05):
    """One kinked profile per height input (shifted and scaled so they differ). Kinks at
    multiples of 0.05 s, i.e. on every grid used by the tests."""
    roads = []
    for j, _ in enumerate(info.heights):
        t = np.array([0.0, 0.1, 0.25, 0.3, 0.45, 0.6, 2.0]) + 0.05 * j
        h = scale * (1 + 0.3 * j) * np.array([0.0, 0.0, 1.0, 0.4, -0.6, 0.0, 0.0])
        roads.append(piecewise_linear(t, h))
    return roads


def _array(ctype, values):
    return (ctype * len(values))(*values)


def run(slave, roads, times, mode, outputs, rates=None):
    """Initializes `slave` (already instantiated, parameters set) at times[0] and steps
    through `times`, with heights roads[j](t) on the info.heights inputs.

    `rates`, if given, are functions giving the slope to use over [t_k, t_k+1] (default:
    the chord). Returns the outputs (rows: times, columns: `outputs`)."""
    info = Info(slave.md.coSimulation.modelIdentifier)
    fmu = slave.fmu
    heights = info.heights
    rate_names = [info.rate_of(h) for h in heights]
    values = np.array([[road(t) for road in roads] for t in times])
    slopes = np.diff(values, axis=0) / np.diff(times)[:, None]
    if rates is not None:
        slopes = np.array([[r(t) for r in rates] for t in times[:-1]])
    h_vr = _array(ctypes.c_uint, [slave.vr[n] for n in heights])
    r_vr = _array(ctypes.c_uint, [slave.vr[n] for n in rate_names if n])
    r_cols = [j for j, n in enumerate(rate_names) if n]
    out_vr = _array(ctypes.c_uint, [slave.vr[n] for n in outputs])
    order = _array(ctypes.c_int, [1] * len(heights))
    buf = (ctypes.c_double * len(outputs))()
    m = len(heights)

    def set_inputs(k):
        fmu.fmi2SetReal(fmu.component, h_vr, m, _array(ctypes.c_double, values[k]))
        if k >= len(slopes):
            return
        if mode == "derivative":
            d = _array(ctypes.c_double, slopes[k])
            fmu.fmi2SetRealInputDerivatives(fmu.component, h_vr, m, order, d)
        elif mode == "rate" and r_cols:
            r = _array(ctypes.c_double, slopes[k, r_cols])
            fmu.fmi2SetReal(fmu.component, r_vr, len(r_cols), r)

    fmu.setupExperiment(startTime=times[0])
    set_inputs(0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    set_inputs(0)
    result = np.empty((len(times), len(outputs)))
    fmu.fmi2GetReal(fmu.component, out_vr, len(outputs), buf)
    result[0] = buf
    for k in range(len(times) - 1):
        fmu.fmi2DoStep(fmu.component, times[k], times[k + 1] - times[k], 1)
        set_inputs(k + 1)
        fmu.fmi2GetReal(fmu.component, out_vr, len(outputs), buf)
        result[k + 1] = buf
    slave.time = times[-1]
    return result


def grid(t_end, dt):
    """Communication points 0, dt, ..., t_end computed as k*dt (no accumulated round-off)."""
    n = int(round(t_end / dt))
    return np.arange(n + 1) * dt
