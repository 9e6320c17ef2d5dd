"""Cases run from dicts, YAML texts and files; results folders read back."""

import re
import subprocess

import numpy as np
import pytest

import grainwave as gw

# A ~120-element specimen that runs in seconds (tests/verification/test_case_run.cpp).
TINY = {
    "name": "tiny-hydrostatic",
    "specimen": {"count": 120, "porosity": 0.485, "seed": 11,
                 "genesis": {"friction": 0.5, "tune_friction": True,
                             "unbalanced_force_ratio": 0.02, "floater_iterations": 0}},
    "path": {"type": "hydrostatic", "stress": "4 MPa", "stress_rate": "400 MPa/s"},
    "stages": {"every_stress": "0.5 MPa"},
    "numerics": {"scaled_timestep": "1 us", "moduli_strain_window": 0.0004,
                 "strain_measure": "plates"},
}

TINY_YAML = """name: tiny-hydrostatic
specimen:
  count: 120
  porosity: 0.485
  seed: 11
  genesis: {friction: 0.5, tune_friction: true, unbalanced_force_ratio: 0.02,
            floater_iterations: 0}
path: {type: hydrostatic, stress: 4 MPa, stress_rate: 400 MPa/s}
stages: {every_stress: 0.5 MPa}
numerics: {scaled_timestep: 1 us, moduli_strain_window: 0.0004, strain_measure: plates}
"""


@pytest.fixture(scope="module")
def tiny_case(tmp_path_factory):
    folder = tmp_path_factory.mktemp("cases")
    messages = []
    case = gw.run(TINY, out=folder / "dict", cache=folder / "cache", threads=1,
                  log=messages.append)
    return case, folder, messages


def test_a_tiny_hydrostatic_case_writes_stages_in_si(tiny_case):
    case, _, messages = tiny_case
    assert messages, "the log callable heard nothing"
    stages = case.table("stages.csv", frame=False)
    for column in ("stage", "time_s", "sigma_m_Pa", "sigma_z_Pa", "eps_v", "K_static_Pa",
                   "coordination", "cracks_total"):
        assert column in stages.columns, column
    assert not any(name.endswith(("_MPa", "_GPa")) for name in stages.columns)
    assert stages.rows >= 8
    assert stages["sigma_m_Pa"][-1] == pytest.approx(4e6, abs=0.05e6)
    k = stages["K_static_Pa"][1:]
    assert (k[np.isfinite(k)] > 0).all() and np.isfinite(k).sum() >= 5
    raw = case.table("stages.csv", si=False, frame=False)
    np.testing.assert_array_equal(raw["sigma_m_MPa"] * 1e6, stages["sigma_m_Pa"])
    np.testing.assert_array_equal(raw["K_static_GPa"] * 1e9, stages["K_static_Pa"])
    assert case.table("record.csv", frame=False).rows > stages.rows


def test_the_summary_and_a_dataframe_when_pandas_is_there(tiny_case):
    case, _, _ = tiny_case
    summary = case.summary
    assert summary["specimen"]["count"] == 120
    assert summary["specimen"]["from_cache"] is False
    if gw.has_pandas():
        import pandas
        assert isinstance(case.stages, pandas.DataFrame)
        assert case.stages["sigma_m_Pa"].iloc[-1] == pytest.approx(4e6, abs=0.05e6)


def test_the_same_case_as_yaml_text_or_file_gives_the_same_stages(tiny_case):
    case, folder, _ = tiny_case
    again = gw.run(TINY_YAML, out=folder / "text", cache=folder / "cache", threads=1)
    assert again.summary["specimen"]["from_cache"] is True
    np.testing.assert_array_equal(again.table("stages.csv", frame=False)["sigma_z_Pa"],
                                  case.table("stages.csv", frame=False)["sigma_z_Pa"])
    file = folder / "tiny.yaml"
    file.write_text(TINY_YAML)
    info = gw.load_case(file)
    assert info["name"] == "tiny-hydrostatic" and info["path_type"] == "hydrostatic"
    assert gw.load_case(str(file))["yaml"] == TINY_YAML


def test_an_interrupted_run_resumes_to_the_same_stages(tiny_case, tmp_path):
    case, folder, _ = tiny_case

    def stop_at_stage_3(message):
        if message.startswith("stage 3 "):
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        gw.run(TINY, out=tmp_path / "run", cache=folder / "cache", threads=1,
               log=stop_at_stage_3)
    assert (tmp_path / "run" / "checkpoint.bin").is_file()
    heard = []
    resumed = gw.run(TINY, out=tmp_path / "run", cache=folder / "cache", threads=1,
                     resume=True, log=heard.append)
    assert any(m.startswith("resumed at stage") for m in heard), heard
    assert not (tmp_path / "run" / "checkpoint.bin").exists()
    np.testing.assert_array_equal(resumed.table("stages.csv", frame=False)["sigma_z_Pa"],
                                  case.table("stages.csv", frame=False)["sigma_z_Pa"])


def test_a_bad_key_is_a_value_error_naming_file_line_and_key(tmp_path):
    bad = dict(TINY, path={"type": "hydrostatic", "stress": "4 mm", "stress_rate": "1 MPa/s"})
    with pytest.raises(ValueError, match=r"<dict>:\d+: key 'path.stress'") as error:
        gw.load_case(bad)
    assert isinstance(error.value, gw.ConfigError)
    file = tmp_path / "typo.yaml"
    file.write_text(TINY_YAML.replace("strain_measure", "strain_measre"))
    with pytest.raises(gw.ConfigError,
                       match=re.escape(f"{file}:10: key 'numerics.strain_measre': unknown key")):
        gw.run(file, out=tmp_path / "never")
    assert not (tmp_path / "never").exists()
    text = gw.case_yaml({"a": np.float64(0.25), "b": np.int64(3), "c": [True, "5 MPa"]})
    assert text == "a: 0.25\nb: 3\nc:\n  - true\n  - 5 MPa\n"
    with pytest.raises(TypeError, match="case key 'specimen.count'"):
        gw.case_yaml({"specimen": {"count": object()}})


TINY_SUITE = """suite: tiny
description: two contact-loop cases
cases:
  - name: a
    kind: contact-loops
    steps_per_segment: 200
    checks:
      - {id: a.normal, category: software, quantity: max_normal_force_error, at_most: 0.05,
         detail: "coarse steps, loose bound"}
  - name: b
    kind: contact-loops
    steps_per_segment: 50
    checks:
      - {id: b.normal, category: software, quantity: max_normal_force_error, at_most: 1e-9,
         detail: "impossible at 50 steps, must fail"}
"""


def test_a_suite_folder_is_read_back(tmp_path, grainwave_binary):
    (tmp_path / "tiny.yaml").write_text(TINY_SUITE)
    run = subprocess.run([str(grainwave_binary), "verify", str(tmp_path / "tiny.yaml"),
                          "--out", str(tmp_path / "out"), "--threads", "1"],
                         capture_output=True, text=True)
    assert run.returncode == 1, run.stderr  # b must fail
    suite = gw.Suite(tmp_path / "out")
    assert suite.manifest["suite"] == "tiny"
    checks = suite.checks(frame=False)
    assert checks["id"] == ["a.normal", "b.normal"]
    assert checks["pass"] == [True, False]
    assert all(m >= 0 for m in checks["measured"])
    with pytest.raises(FileNotFoundError, match="no checks.json"):
        gw.Suite(tmp_path)
