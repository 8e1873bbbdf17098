"""Faults (docs/realistic-world.md#faults) through the Python module: a scenario dict or
--set strings with faults run like the CLI, and report when each fault was active."""

import math

import pytest

import quadtwist

BASE = {"duration": 1.0, "actuators": {"model": "rotors", "time_constant": 0}}


def test_a_dead_rotor_from_a_dict_changes_the_delivered_thrust():
    nominal = quadtwist.run(BASE)
    d = dict(BASE, faults=[{"type": "rotor", "rotor": 3, "effectiveness": 0, "t_start": 0.5}])
    r = quadtwist.run(d)
    f3, f3n = r.timeseries["f3"], nominal.timeseries["f3"]
    t = r.timeseries["t"]
    k0 = int(round(0.5 / 0.001))
    assert t[k0] == 0.5
    assert (f3[:k0] == f3n[:k0]).all()  # identical before the fault
    assert (f3[k0:] == 0).all()  # a dead rotor delivers nothing
    assert r.summary["faults"] == [{
        "type": "rotor", "rotor": 3, "effectiveness": 0.0, "t_start": 0.5, "t_end": None,
        "active_from": 0.5, "active_until": None}]


def test_set_strings_reach_a_fault_by_index():
    r = quadtwist.run("paper-rotor-fault", set=["duration=6", "faults[0].effectiveness=0.5"],
                      controller="stsmc")
    fault = r.summary["faults"][0]
    assert fault["effectiveness"] == 0.5 and fault["rotor"] == 2
    assert fault["active_from"] == 5.0
    d = quadtwist.scenario("paper-rotor-fault", set=["faults[1]={type: thrust_limit, scale: 0.8}"])
    assert [f["type"] for f in d["faults"]] == ["rotor", "thrust_limit"]
    assert d["faults"][1]["t_end"] is None and d["faults"][1]["t_start"] == 0


def test_a_bad_fault_is_a_value_error_naming_the_key():
    with pytest.raises(ValueError, match=r"faults\[0\]\.type: .*needs actuators.model: rotors"):
        quadtwist.run({"faults": [{"type": "thrust_limit", "scale": 0.5}]})
    with pytest.raises(ValueError, match=r"faults\[0\]\.channel: unknown sensor channel 'gps'"):
        quadtwist.scenario({"faults": [{"type": "sensor_dropout", "channel": "gps"}]})


def test_a_dropout_from_sample_zero_holds_sample_zeros_measurement():
    d = {"duration": 0.05, "sensors": {"model": "noisy", "position": {"rate": 1000, "delay": 0}},
         "faults": [{"type": "sensor_dropout", "channel": "position", "t_end": 0.02}]}
    r = quadtwist.run(d)
    y = r.timeseries["y_x"]
    assert (y[:20] == y[0]).all()
    assert y[20] != y[0] and not math.isnan(y[20])
