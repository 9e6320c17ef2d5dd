"""Arrival pickers on numpy arrays (signal/pickers.hpp, signal/travel_times.hpp).

Times are seconds from the first sample (sample k at k*dt). dt, distance and frequency take a
plain SI number or a text with units ("10 ns", "20 mm", "600 kHz").
"""

from . import _core
from ._tables import tabulate

# +1 maxima, -1 minima; 0 takes the sign of the trace's first motion.
AUTO_POLARITY = 0


def picker_names():
    """first-peak, threshold, aic, sta-lta, cross-correlation, envelope-peak."""
    return _core.picker_names()


def pick(trace, dt, method="first-peak", polarity=AUTO_POLARITY):
    """One picker on one trace: (time in s, quality in [0, 1]); time NaN if nothing was found."""
    return _core.pick(method, trace, dt, polarity)


def cross_correlation_delay(source, receiver, dt):
    """Delay of receiver behind source (s) at the cross-correlation maximum, and its quality."""
    return _core.cross_correlation_delay(source, receiver, dt)


def travel_times(receiver, dt, source=None, distance=None, methods=None, frequency=None,
                 frame=None):
    """Every picker's travel time and velocity, judged as ``grainwave pick`` judges them.

    One row per picker: method, travel_time_s, velocity_m_s (NaN without a distance), quality,
    snr_quality, source_time_s, receiver_time_s, admissible, reason. Without a source the
    receiver's own pick times are returned (the source taken to fire at the first sample).
    frequency: the pulse's centre frequency (default: the source's dominant one).
    """
    return tabulate(_core.travel_times(source, receiver, dt, distance, list(methods or []),
                                       frequency), frame)


def pick_file(path, time="", source="", receiver="", distance=None, methods=None, frame=None):
    """``grainwave pick`` on a trace CSV: the columns by name or 1-based position (default: time
    first, then source and receiver; source="none" for a receiver alone), the header's
    distance, frequency and pulse (a probe trace's) unless distance is given."""
    return tabulate(_core.pick_file(str(path), time, source, receiver, distance,
                                    list(methods or [])), frame)


def read_traces(path):
    """A trace CSV: ({column: array}, {header key: (value, unit)})."""
    table = _core.read_trace_table(str(path))
    return table["columns"], table["header"]


def wavelet(kind, frequency, dt, count, onset=0.0, cycles=3.0):
    """Samples t = k dt of a source wavelet: 'ricker', 'single-cycle-sine', 'hann-tone-burst'."""
    return _core.wavelet(kind, frequency, dt, count, onset, cycles)


def noise_rms(trace):
    """The pickers' robust noise level of a trace (0 for a trace with a silent stretch)."""
    return _core.noise_rms(trace)
