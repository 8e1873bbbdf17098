"""tune(), and write_report(dir) of compare(), campaign() and tune() results (docs/python.md):
the library's experiment layer from Python, checked against the CLI's files. Run by CTest as
part of python.bindings."""

import csv
import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

import quadtwist

CLI = os.environ.get("QUADTWIST_CLI")
SOURCE_DIR = pathlib.Path(os.environ.get("QUADTWIST_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
TUNING = SOURCE_DIR / "tunings" / "deadband-realistic.yaml"


def cli(*args, cwd):
    assert CLI, "QUADTWIST_CLI must name the quadtwist binary (CTest sets it)"
    p = subprocess.run([CLI, *args], cwd=cwd, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return p


@pytest.fixture
def stand_in_assets(tmp_path, monkeypatch):
    """A tiny stand-in for the plotting library, so report.html is written with its plots."""
    d = tmp_path / "lib"
    d.mkdir()
    (d / "plotly.min.js").write_text("/* stand-in */")
    monkeypatch.setenv("QUADTWIST_ASSETS", str(d))
    return d


def files_under(d):
    return sorted(str(p.relative_to(d)) for p in d.rglob("*") if p.is_file())


def cli_folder(tmp_path, args, name):
    """Runs the CLI into tmp_path/name and moves the folder to tmp_path/cli-name, so that the
    Python result can be written into the same path (paths appear in the files)."""
    out = tmp_path / name
    cli(*args, "--out", str(out), cwd=tmp_path)
    moved = tmp_path / f"cli-{name}"
    out.rename(moved)
    return out, moved


def history_rows(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def number(cell):
    return math.nan if cell == "" else float(cell)


# tune() ------------------------------------------------------------------------------------

def test_tune_equals_the_cli_history_and_summary(tmp_path):
    _, cli_dir = cli_folder(tmp_path, ["tune", str(TUNING), "--set", "duration=1", "--budget",
                                       "3", "-j", "2", "-q", "--no-plots", "--no-html"], "t")
    res = quadtwist.tune(str(TUNING), budget=3, jobs=2, set=["duration=1"])
    assert isinstance(res, dict) and res["controllers"] == ["astsmc"]
    header, rows = history_rows(cli_dir / "history.csv")
    h = res["history"]["astsmc"]
    assert list(h) == [c for c in header if c != "aggregate"]
    assert all(r[header.index("aggregate")] == "mean" for r in rows)
    for j, name in enumerate(header):
        if name == "aggregate":
            continue
        col = h[name]
        assert isinstance(col, np.ndarray) and col.dtype == np.float64 and len(col) == 3, name
        for i, r in enumerate(rows):
            want = number(r[j])
            assert (math.isnan(want) and math.isnan(col[i])) or col[i] == want, (name, i)
    # summary.json, the wall-clock time aside; the comparisons were measured.
    want = json.loads((cli_dir / "summary.json").read_text())
    got = res["summary"]["astsmc"]
    assert got.keys() == want.keys() and {"nominal", "evaluation", "validation"} <= got.keys()
    want.pop("seconds")
    got.pop("seconds")
    assert got == want


def test_tune_several_controllers_from_a_dict_and_on_any_thread_count(tmp_path):
    tuning = {"tune": {
        "base": "paper-deadband", "controller": "smc",
        "objective": {"metric": "itae_p"},
        "validate_on": {"flights": 2, "seed": 4, "vary": {
            "vehicle.mass": {"scale": {"uniform": [0.9, 1.1]}}}},
        "optimizer": {"algorithm": "bobyqa", "max_evaluations": 50}}}
    f = tmp_path / "t.yaml"
    f.write_text(json.dumps(tuning))  # JSON is YAML
    _, cli_dir = cli_folder(tmp_path, ["tune", str(f), "--set", "duration=0.5", "--budget", "2",
                                       "--controllers", "smc,pid", "-q", "--no-plots",
                                       "--no-html"], "t")
    a = quadtwist.tune(tuning["tune"], 2, ["smc", "pid"], 1, set=["duration=0.5"])
    b = quadtwist.tune(str(f), budget=2, controllers=["smc", "pid"], jobs=3, set=["duration=0.5"])
    assert a["controllers"] == b["controllers"] == ["smc", "pid"]
    want = json.loads((cli_dir / "summary.json").read_text())
    assert b["comparison"] == want
    assert a["comparison"] == dict(want, file="<dict>")
    for c in ("smc", "pid"):
        for name, col in a["history"][c].items():
            assert np.array_equal(col, b["history"][c][name], equal_nan=True), (c, name)
        _, rows = history_rows(cli_dir / c / "history.csv")
        assert len(a["history"][c]["objective"]) == len(rows) == 2


def test_tune_bad_input_is_a_value_error_with_the_cli_message(tmp_path):
    with pytest.raises(ValueError, match="budget"):
        quadtwist.tune(str(TUNING), budget=0)
    with pytest.raises(ValueError, match="unknown controller 'pdi'"):
        quadtwist.tune(str(TUNING), controllers=["pdi"])
    with pytest.raises(TypeError):
        quadtwist.tune(42)


def test_tune_write_report_writes_the_cli_files(tmp_path, stand_in_assets):
    out, cli_dir = cli_folder(tmp_path, ["tune", str(TUNING), "--set", "duration=1", "--budget",
                                         "2", "-q", "--no-plots"], "t")
    res = quadtwist.tune(str(TUNING), budget=2, set=["duration=1"])
    page = res.write_report(out, plots=False)
    assert pathlib.Path(page) == out / "report.html"
    assert files_under(out) == files_under(cli_dir)
    for f in files_under(out):
        if f in ("summary.json", "report.md", "report.html"):
            continue  # they hold the wall-clock time of the optimization
        assert (out / f).read_bytes() == (cli_dir / f).read_bytes(), f


# write_report of compare() and campaign() --------------------------------------------------

def test_comparison_write_report_writes_the_cli_folder_byte_for_byte(tmp_path, stand_in_assets):
    out, cli_dir = cli_folder(tmp_path, ["compare", "paper-deadband", "--set", "duration=0.5",
                                         "--controllers", "astsmc,pid,astsmc:paper", "-j", "2",
                                         "--no-plots"], "cmp")
    res = quadtwist.compare("paper-deadband", ["astsmc", "pid", "astsmc:paper"],
                            set=["duration=0.5"])
    assert isinstance(res, quadtwist.Comparison) and isinstance(res, dict)
    assert list(res) == ["astsmc", "pid", "astsmc:paper"]
    page = res.write_report(out, plots=False)
    assert pathlib.Path(page) == out / "report.html"
    assert files_under(out) == files_under(cli_dir)
    for f in files_under(out):
        assert (out / f).read_bytes() == (cli_dir / f).read_bytes(), f


SMOKE = {"campaign": {
    "base": "paper-wind", "flights": 4, "seed": 3, "controllers": ["astsmc", "pid"],
    "vary": {"vehicle.mass": {"normal": [1.0, 0.1], "min": 0.7},
             "initial_state.position": {"uniform": [-0.3, 0.3]}},
    "success": {"rmse_p": 0.5, "max_tilt_deg": 60}}}


def test_campaign_write_report_names_the_flights(tmp_path, stand_in_assets):
    f = tmp_path / "c.yaml"
    f.write_text(json.dumps(SMOKE))
    out, cli_dir = cli_folder(tmp_path, ["campaign", str(f), "--set", "duration=1", "-q",
                                         "--no-plots"], "camp")
    res = quadtwist.campaign(str(f), set=["duration=1"], jobs=2)
    assert isinstance(res, quadtwist.CampaignResult) and res["flights"] == 4
    page = pathlib.Path(res.write_report(out, plots=False))
    assert page == out / "report.html"
    # The CLI also keeps its resume manifest; every other file is the same, byte for byte.
    assert files_under(out) == [p for p in files_under(cli_dir) if p != "campaign.manifest.json"]
    for name in files_under(out):
        assert (out / name).read_bytes() == (cli_dir / name).read_bytes(), name
    html = page.read_text()
    with open(out / "flights.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 8
    for r in rows:  # every flight's seed is on the page (its points name their flight)
        assert r["seed"] in html
    assert "worst/astsmc/flight-" in html


FALSIFY = {"falsify": {
    "base": "paper-deadband",
    "set": {"duration": 8},
    "requirements": {"near": "always[5, 8] (e_p <= 0.016)", "calm": "always (tilt_deg <= 60)"},
    "requirement": "near",
    "search": {"controller.model.mass": [0.5, 1.5], "vehicle.drag": [0, 1.5]},
    "optimizer": {"algorithm": "auto", "max_evaluations": 12, "seed": 1},
    "runs": 2,
}}


def test_falsify_equals_the_cli_summary_and_history(tmp_path):
    f = tmp_path / "f.yaml"
    f.write_text(json.dumps(FALSIFY))  # JSON is YAML
    cli("falsify", str(f), "--out", str(tmp_path / "o"), "--quiet", "--no-plots", cwd=tmp_path)
    res = quadtwist.falsify(str(f), jobs=2)
    assert res["summary"] == json.load(open(tmp_path / "o" / "summary.json"))
    rows = list(csv.DictReader(open(tmp_path / "o" / "history.csv")))
    h = res["history"]
    assert len(rows) == len(h["evaluation"]) == len(h["controller"])
    for i, row in enumerate(rows):
        assert h["controller"][i] == row["controller"] and h["status"][i] == row["status"]
        assert h["run"][i] == int(row["run"]) and h["evaluation"][i] == int(row["evaluation"])
        for k in ("controller.model.mass", "vehicle.drag", "rho_near", "rho_calm"):
            assert h[k][i] == float(row[k]), k  # "inf"/"-inf"/"nan" read as floats too
    # The same from a dict, on one thread: the same result.
    again = quadtwist.falsify(FALSIFY, jobs=1)
    assert again["summary"] == res["summary"]


def test_campaign_records_hold_each_requirements_robustness(tmp_path):
    c = {"campaign": {"base": "paper-deadband", "set": {"duration": 8},
                      "requirements": {"near": "always[5, 8] (e_p <= 0.016)"},
                      "flights": 3, "controllers": ["astsmc"],
                      "vary": {"controller.model.mass": {"uniform": [0.5, 1.5]}},
                      "success": {"requirement": "near"}}}
    res = quadtwist.campaign(c, jobs=2)
    rho = res["records"]["astsmc"]["rho_near"]
    assert rho.dtype == np.float64 and len(rho) == 3
    assert list(res["records"]["astsmc"]["success"]) == [bool(v >= 0) for v in rho]
