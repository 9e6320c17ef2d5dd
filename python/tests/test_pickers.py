"""The pickers on synthetic Ricker arrivals whose times are known."""

import math

import numpy as np
import pytest

import grainwave as gw

F = 500e3          # Hz, Ricker peak frequency
DT = 10e-9         # s
N = 6000           # 60 us of record
DELAY = 12.34e-6   # s, the receiver's lag behind the source
DISTANCE = 0.02    # m


def ricker(centre):
    """(1 - 2 (pi f s)^2) exp(-(pi f s)^2), s = t - centre: peaks at `centre`."""
    s = np.arange(N) * DT - centre
    a = (math.pi * F * s) ** 2
    return (1 - 2 * a) * np.exp(-a)


SOURCE = ricker(1.5 / F)
RECEIVER = 0.4 * ricker(1.5 / F + DELAY)


def test_first_peak_finds_the_ricker_centre_to_a_hundredth_of_a_sample():
    # Maxima: the Ricker's first motion is its small negative side lobe.
    time, quality = gw.pick(RECEIVER, DT, "first-peak", polarity=+1)
    assert time == pytest.approx(1.5 / F + DELAY, abs=0.01 * DT)
    assert quality == pytest.approx(1.0)
    time, _ = gw.pick(-RECEIVER, "10 ns", "first-peak", polarity=-1)
    assert time == pytest.approx(1.5 / F + DELAY, abs=0.01 * DT)


def test_cross_correlation_gives_the_delay():
    delay, quality = gw.cross_correlation_delay(SOURCE, RECEIVER, DT)
    assert delay == pytest.approx(DELAY, abs=0.01 * DT)
    assert quality == pytest.approx(1.0, abs=1e-6)


def test_travel_times_by_every_picker_agree_on_the_velocity():
    table = gw.travel_times(RECEIVER, "10 ns", source=SOURCE, distance="20 mm", frame=False)
    assert table["method"] == gw.picker_names()
    picks = dict(zip(table["method"], table["travel_time_s"]))
    assert picks["first-peak"] == pytest.approx(DELAY, abs=0.01 * DT)
    assert picks["cross-correlation"] == pytest.approx(DELAY, abs=0.01 * DT)
    assert picks["envelope-peak"] == pytest.approx(DELAY, abs=0.05 * DT)
    # The onset pickers see the same shape on both traces: the same lag, to a few samples.
    for onset in ("threshold", "sta-lta"):
        assert picks[onset] == pytest.approx(DELAY, abs=5 * DT), onset
    # AIC splits each trace into noise and signal where there is no noise: its windows end at
    # each trace's first peak, so the two onsets differ by more than the lag (within the 25 %
    # agreement band of the admissibility rules).
    assert picks["aic"] == pytest.approx(DELAY, rel=0.2)
    velocity = dict(zip(table["method"], table["velocity_m_s"]))
    assert velocity["first-peak"] == pytest.approx(DISTANCE / DELAY, rel=1e-3)
    assert table["admissible"].all() and set(table["reason"]) == {"ok"}


def test_without_a_distance_there_are_no_velocities():
    table = gw.travel_times(RECEIVER, DT, source=SOURCE, methods=["first-peak"], frame=False)
    assert table["method"] == ["first-peak"]
    assert math.isnan(table["velocity_m_s"][0])


def test_a_trace_file_is_picked_as_grainwave_pick_picks_it(tmp_path):
    trace = tmp_path / "trace.csv"
    t = np.arange(N) * DT
    np.savetxt(trace, np.column_stack([t, SOURCE, RECEIVER]), delimiter=",",
               header="# distance: 0.02 m\ntime_s,source,receiver", comments="")
    columns, header = gw.read_traces(trace)
    assert list(columns) == ["time_s", "source", "receiver"]
    assert header["distance"] == ("0.02", "m")
    table = gw.pick_file(trace, methods=["first-peak"], frame=False)
    assert table["velocity_m_s"][0] == pytest.approx(DISTANCE / DELAY, rel=1e-3)


def test_the_project_wavelet_is_the_ricker_of_the_tests():
    samples = gw.wavelet("ricker", "500 kHz", DT, N)
    # The project's is cut to zero outside 3 periods, where the formula is below 1e-7.
    np.testing.assert_allclose(samples, SOURCE, atol=1e-7)


def test_bad_input_is_a_value_error():
    with pytest.raises(ValueError, match="differ in length"):
        gw.travel_times(RECEIVER[:100], DT, source=SOURCE)
    with pytest.raises(ValueError, match="unknown picker 'peak'"):
        gw.pick(RECEIVER, DT, "peak")
    with pytest.raises(ValueError, match="dt"):
        gw.pick(RECEIVER, "10 m", "first-peak")
    with pytest.raises(ValueError, match="one-dimensional"):
        gw.pick(np.zeros((3, 3)), DT)
    with pytest.raises(gw.TraceFileError, match="cannot open"):
        gw.pick_file("/nonexistent/trace.csv")
