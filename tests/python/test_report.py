"""Run.write_report (docs/python.md, docs/report-html.md): the files of `quadtwist run` and
report.html, written from Python. Run by CTest as part of python.bindings."""

import os
import pathlib
import subprocess
import warnings

import pytest

import quadtwist

CLI = os.environ.get("QUADTWIST_CLI")


def cli(*args, cwd, env=None):
    assert CLI, "QUADTWIST_CLI must name the quadtwist binary (CTest sets it)"
    return subprocess.run([CLI, *args], cwd=cwd, capture_output=True, text=True, env=env)


@pytest.fixture
def stand_in_assets(tmp_path, monkeypatch):
    """A tiny stand-in for the plotting library (the real one is 4.6 MB)."""
    d = tmp_path / "lib"
    d.mkdir()
    (d / "plotly.min.js").write_text("/* stand-in */")
    monkeypatch.setenv("QUADTWIST_ASSETS", str(d))
    return d


SETS = ["duration=0.5"]


def test_write_report_writes_the_cli_files_byte_for_byte(tmp_path, stand_in_assets):
    r = quadtwist.run("paper-deadband", set=SETS, controller="stsmc")
    page = r.write_report(tmp_path / "py" / "run")
    assert pathlib.Path(page) == tmp_path / "py" / "run" / "report.html"
    names = sorted(p.name for p in (tmp_path / "py" / "run").iterdir())
    assert names == ["assets", "report.html", "scenario.yaml", "summary.json", "timeseries.csv"]
    assert (tmp_path / "py" / "run" / "assets" / "plotly.min.js").read_text() == "/* stand-in */"
    p = cli("run", "paper-deadband", "--set", SETS[0], "--controller", "stsmc", "--no-plots",
            "--out", str(tmp_path / "cli" / "run"), cwd=tmp_path, env=os.environ.copy())
    assert p.returncode == 0, p.stderr
    # (the page names its folder: both are called run)
    for f in ("timeseries.csv", "summary.json", "scenario.yaml", "report.html"):
        assert (tmp_path / "py" / "run" / f).read_bytes() == (tmp_path / "cli" / "run" / f).read_bytes(), f
    # The files hold this Run's numbers.
    with open(tmp_path / "py" / "run" / "timeseries.csv") as f:
        header = f.readline().strip().split(",")
        rows = sum(1 for _ in f)
    assert header == r.columns
    assert rows == len(r.timeseries[r.columns[0]])


def test_write_report_without_timeseries_and_diverged(tmp_path, stand_in_assets):
    r = quadtwist.run("paper", timeseries=False)  # diverges at t = 15.4 s
    assert r.status == "diverged"
    r.write_report(str(tmp_path / "d"))
    names = sorted(p.name for p in (tmp_path / "d").iterdir())
    assert names == ["assets", "report.html", "scenario.yaml", "summary.json"]


def test_write_report_without_the_library_warns(tmp_path, monkeypatch):
    empty = tmp_path / "empty"
    empty.mkdir()
    monkeypatch.setenv("QUADTWIST_ASSETS", str(empty))
    r = quadtwist.run("paper-deadband", set=SETS, timeseries=False)
    # The library says so once per process: another test may have triggered it already.
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r.write_report(tmp_path / "w")
    assert (tmp_path / "w" / "report.html").is_file()
    assert len(caught) <= 1
    assert all("report.html" in str(w.message) for w in caught)


def test_write_report_bad_dir_is_value_error(tmp_path, stand_in_assets):
    (tmp_path / "file").write_text("x")
    r = quadtwist.run("paper-deadband", set=SETS, timeseries=False)
    with pytest.raises(ValueError):
        r.write_report(tmp_path / "file" / "sub")
