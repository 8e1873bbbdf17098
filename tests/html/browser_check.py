#!/usr/bin/env python3
"""Opens report.html pages in Debian's headless Chromium and checks them (docs/report-html.md).

Talks the Chrome DevTools Protocol over --remote-debugging-pipe (file descriptors 3 and 4,
NUL-terminated JSON), so nothing but the Python standard library and chromium is needed.

For each --kind, the CLI writes a small output folder of that kind, `quadtwist report DIR`
writes its page, and the page is loaded from file:// with no network. Checks:
  - no console error, no uncaught exception, no failed resource load;
  - every plot the page lists (window.qtReport.plots) is in the DOM and drawn (an SVG or a
    WebGL canvas), and the expected plots of the kind are among them;
  - a zoom (Plotly.relayout of one time-series x axis) changes that axis' range and, through
    the linked axes, the range of every other time series; a camera change rotates the 3-D
    view; a click on a campaign point shows the flight's `quadtwist run` command;
  - a screenshot of the page top (and of the 3-D view) is written to --shots.
Exit code 77 (a CTest skip) when chromium or the plotting library is absent.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

SKIP = 77
HERE = os.path.dirname(os.path.abspath(__file__))


class Browser:
    def __init__(self, exe, profile):
        r_cmd, w_cmd = os.pipe()  # we write commands, chromium reads fd 3
        r_res, w_res = os.pipe()  # chromium writes fd 4, we read responses

        def child():  # runs before the child closes every descriptor not in pass_fds
            os.dup2(r_cmd, 100)
            os.dup2(w_res, 101)
            os.dup2(100, 3)
            os.dup2(101, 4)

        args = [exe, "--headless=new", "--remote-debugging-pipe", "--no-sandbox",
                "--no-first-run", "--no-default-browser-check", "--disable-extensions",
                "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--metrics-recording-only", "--mute-audio",
                "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                "--user-data-dir=" + profile, "--window-size=1280,1600", "about:blank"]
        self.proc = subprocess.Popen(args, pass_fds=(3, 4), preexec_fn=child,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(r_cmd)
        os.close(w_res)
        self.w = os.fdopen(w_cmd, "wb", buffering=0)
        self.r = os.fdopen(r_res, "rb", buffering=0)
        self.buf = b""
        self.next_id = 0
        self.events = []
        self.session = None

    def _read_message(self, deadline):
        while b"\0" not in self.buf:
            if time.time() > deadline:
                raise TimeoutError("no answer from chromium")
            chunk = self.r.read(65536)
            if not chunk:
                raise RuntimeError("chromium closed the pipe")
            self.buf += chunk
        msg, self.buf = self.buf.split(b"\0", 1)
        return json.loads(msg)

    def call(self, method, params=None, session=True, timeout=60):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            msg["sessionId"] = self.session
        self.w.write(json.dumps(msg).encode() + b"\0")
        deadline = time.time() + timeout
        while True:
            m = self._read_message(deadline)
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m.get("result", {})
            self.events.append(m)

    def open_page(self):
        target = self.call("Target.createTarget", {"url": "about:blank"}, session=False)
        att = self.call("Target.attachToTarget", {"targetId": target["targetId"], "flatten": True},
                        session=False)
        self.session = att["sessionId"]
        for m in ("Page.enable", "Runtime.enable", "Log.enable"):
            self.call(m)
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": 1280, "height": 1600, "deviceScaleFactor": 1, "mobile": False})

    def evaluate(self, expr, timeout=60):
        r = self.call("Runtime.evaluate", {"expression": expr, "awaitPromise": True,
                                           "returnByValue": True}, timeout=timeout)
        if "exceptionDetails" in r:
            raise RuntimeError(f"page script failed: {r['exceptionDetails']}")
        return r["result"].get("value")

    def errors(self):
        out = []
        for e in self.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append("console: " + " ".join(str(a.get("value", a.get("description", "")))
                                                  for a in p.get("args", [])))
            elif m == "Runtime.exceptionThrown":
                d = p.get("exceptionDetails", {})
                out.append("exception: " + str(d.get("exception", {}).get("description", d.get("text"))))
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                out.append("log: " + p["entry"].get("text", "") + " " + p["entry"].get("url", ""))
        return out

    def screenshot(self, path, clip=None):
        params = {"format": "png"}
        if clip:
            params["clip"] = dict(clip, scale=1)
            params["captureBeyondViewport"] = True
        data = self.call("Page.captureScreenshot", params)["data"]
        import base64
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))

    def close(self):
        try:
            self.call("Browser.close", session=False, timeout=10)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


def find_chromium():
    for name in (os.environ.get("CHROMIUM", ""), "chromium", "chromium-browser", "google-chrome"):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


T0 = time.time()


def log(msg):
    if os.environ.get("QT_HTML_VERBOSE"):
        print(f"[{time.time() - T0:6.2f} s] {msg}", file=sys.stderr)


def run(cmd, **kw):
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if p.returncode not in (0, 3):  # 3: a run that diverged still writes its outputs
        sys.exit(f"FAIL: {' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()}")
    return p


def make_folder(kind, q, work):
    """Writes a small output folder of `kind`; returns its path and the plots it must have."""
    d = os.path.join(work, kind)
    series = ["plot-position", "plot-attitude", "plot-thrust", "plot-torques", "plot-sliding"]
    if kind == "run":
        run([q, "run", "paper-realistic", "--set", "duration=2", "--out", d, "--no-plots", "--no-html"])
        return d, series + ["plot-lambda1", "plot-rotors", "plot-wind", "plot-trajectory3d"]
    if kind == "compare":
        run([q, "compare", "paper-deadband", "--controllers", "astsmc,pid", "--set", "duration=2",
             "--out", d, "--no-plots", "--no-html", "-j", "2"])
        return d, series + ["plot-lambda1", "plot-lambda2", "plot-trajectory3d"]
    if kind == "campaign":
        run([q, "campaign", os.path.join(HERE, "data", "tiny-campaign.yaml"), "--set", "duration=5.5",
             "--out", d, "-q",
             "--no-plots", "--no-html", "-j", "2"])
        # The envelope columns of a sweep campaign (docs/campaigns.md), as a fixture.
        shutil.copy(os.path.join(HERE, "data", "envelope.csv"), os.path.join(d, "envelope.csv"))
        return d, ["plot-campaign0-scatter0", "plot-campaign0-success0", "plot-campaign0-envelope0",
                   "plot-campaign0-envelope-rmse0"]
    if kind == "tune":
        run([q, "tune", os.path.join(HERE, "data", "tiny-tune.yaml"), "--set", "duration=3", "--out", d,
             "-q", "--no-plots", "--no-html",
             "-j", "2"])
        return d, ["plot-tuning-history"]
    if kind == "falsify":
        run([q, "falsify", os.path.join(HERE, "data", "tiny-falsify.yaml"), "--out", d, "-q",
             "--no-plots", "--no-html", "-j", "2"])
        # ρ per evaluation, the two searched values coloured by ρ, the worst point's flight and
        # the signal the requirement bounds, with its bound.
        return d, ["plot-falsify0-rho", "plot-falsify0-value0", "plot-falsify0-value1",
                   "plot-falsify0-bound0"] + series
    if kind == "no-assets":
        run([q, "run", "paper-deadband", "--set", "duration=1", "--out", d, "--no-plots", "--no-html"])
        return d, []
    sys.exit(f"unknown kind {kind}")


def rerun_flight(b, q, folder, work):
    """The page's command for a flight without a worst/ file re-runs it to its flights.csv row."""
    import csv
    import shlex
    with open(os.path.join(folder, "flights.csv")) as f:
        rows = list(csv.DictReader(f))
    for i, row in enumerate(rows):
        cmd = b.evaluate(f"window.qtReport.command(0, {i})")
        if "worst/" in cmd:
            continue
        argv = shlex.split(cmd)
        out = os.path.join(work, "rerun")
        p = subprocess.run([os.path.abspath(q)] + argv[1:] + ["--out", out, "--no-plots", "--no-html", "--no-timeseries"],
                           cwd=folder, capture_output=True, text=True)
        if p.returncode not in (0, 3):
            return [f"the page's command failed ({p.returncode}): {cmd}: {p.stderr.strip()}"]
        with open(os.path.join(out, "summary.json")) as f:
            m = json.load(f)["metrics"]["axes"]
        rmse = sum(m[a]["rmse"] ** 2 for a in ("x", "y", "z")) ** 0.5
        want = float(row["rmse_p"])
        log(f"re-ran flight {row['flight']} {row['controller']}: rmse_p {rmse} vs {want}")
        if abs(rmse - want) > 1e-12 * max(1.0, want):
            return [f"the page's command re-runs flight {row['flight']} ({row['controller']}) to "
                    f"rmse_p {rmse}, flights.csv has {want}: {cmd}"]
        return []
    return ["every flight has a worst/ file: the command for the others is untested"]


def wait_ready(b, timeout=120):
    deadline = time.time() + timeout
    while not b.evaluate("!!(window.qtReport && window.qtReport.ready)"):
        if time.time() > deadline:
            sys.exit("FAIL: the page never reported ready")
        time.sleep(0.05)


def measure(exe, page, query, shot=None):
    with tempfile.TemporaryDirectory(prefix="qt-html-") as work:
        b = Browser(exe, os.path.join(work, "profile"))
        try:
            b.open_page()
            t = time.time()
            b.call("Page.navigate", {"url": "file://" + page + query})
            wait_ready(b)
            dt = time.time() - t
            errors = b.errors()
            if shot:
                b.screenshot(shot, {"x": 0, "y": 0, "width": 1280, "height": 1000})
        finally:
            b.close()
    print(f"{page}{query}: drawn {dt:.2f} s after navigation, {len(errors)} console errors")
    return 1 if errors else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quadtwist", required=True)
    ap.add_argument("--measure", metavar="PAGE",
                    help="only load PAGE (a report.html) and print the seconds until it is drawn")
    ap.add_argument("--screenshot", help="with --measure: write the page top as this PNG")
    ap.add_argument("--query", default="", help="with --measure: a query string such as ?gl=1")
    ap.add_argument("--kind",
                    choices=["run", "compare", "campaign", "tune", "falsify", "no-assets"])
    ap.add_argument("--shots", help="directory for the screenshots")
    a = ap.parse_args()
    exe = find_chromium()
    if not exe:
        print("SKIP: chromium not installed (bash scripts/setup.sh installs it)")
        return SKIP
    assets = os.path.join(os.path.dirname(os.path.abspath(a.quadtwist)), "assets", "plotly.min.js")
    if a.kind != "no-assets" and not os.path.exists(assets):
        print(f"SKIP: no plotting library at {assets} (bash scripts/setup.sh runs npm ci)")
        return SKIP
    if a.measure:
        return measure(exe, os.path.abspath(a.measure), a.query, a.screenshot)
    if not a.kind:
        ap.error("--kind or --measure is required")
    os.makedirs(a.shots, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="qt-html-") as work:
        folder, expected = make_folder(a.kind, a.quadtwist, work)
        env = dict(os.environ)
        if a.kind == "no-assets":
            env["QUADTWIST_ASSETS"] = os.path.join(work, "nowhere")
        p = subprocess.run([a.quadtwist, "report", folder], capture_output=True, text=True, env=env)
        if p.returncode != 0:
            sys.exit(f"FAIL: quadtwist report exited {p.returncode}: {p.stderr.strip()}")
        if a.kind == "no-assets":
            warnings = [l for l in p.stderr.splitlines() if "plotting library" in l]
            if len(warnings) != 1:
                sys.exit(f"FAIL: expected one warning line about the plotting library, got {p.stderr!r}")
            if os.path.exists(os.path.join(folder, "assets")):
                sys.exit("FAIL: assets/ written without a plotting library")
        page = os.path.join(folder, "report.html")
        size = os.path.getsize(page)
        log("page written")
        b = Browser(exe, os.path.join(work, "profile"))
        try:
            b.open_page()
            log("browser open")
            b.call("Page.navigate", {"url": "file://" + page})
            log("navigated")
            deadline = time.time() + 60
            while not b.evaluate("!!(window.qtReport && window.qtReport.ready)"):
                if time.time() > deadline:
                    sys.exit("FAIL: the page never reported ready")
                time.sleep(0.1)
            log("ready")
            state = b.evaluate("""(() => {
              const R = window.qtReport;
              return {plots: R.plots, timePlots: R.timePlots, errors: R.errors, gl: R.gl,
                banner: document.getElementById('qt-banner').textContent,
                tables: document.querySelectorAll('#qt-report table').length,
                drawn: R.plots.filter(id => { const d = document.getElementById(id);
                  return d && d.classList.contains('js-plotly-plot') &&
                    (d.querySelector('.main-svg .plot path, .main-svg .scatterlayer path, canvas')); })};
            })()""")
            failures = b.errors() + ["page: " + e for e in state["errors"]]
            missing = [e for e in expected if e not in state["plots"]]
            if missing:
                failures.append(f"plots missing from the DOM: {missing} (have {state['plots']})")
            undrawn = [p for p in state["plots"] if p not in state["drawn"]]
            if undrawn:
                failures.append(f"plots without a drawn trace: {undrawn}")
            result = {"kind": a.kind, "bytes": size, "plots": len(state["plots"]), "gl": state["gl"],
                      "tables": state["tables"]}
            if a.kind == "no-assets":
                if state["plots"] or "missing" not in state["banner"]:
                    failures.append(f"no-assets page: plots {state['plots']}, banner {state['banner']!r}")
                if state["tables"] < 1:
                    failures.append("no-assets page: the summary tables are missing")
            b.screenshot(os.path.join(a.shots, f"report-{a.kind}.png"))  # before any zoom
            if len(state["timePlots"]) >= 2:
                z = b.evaluate("""(async () => {
                  const ids = window.qtReport.timePlots;
                  const a = document.getElementById(ids[0]), o = document.getElementById(ids[ids.length - 1]);
                  const before = o._fullLayout.xaxis.range.slice();
                  await Plotly.relayout(a, {'xaxis.range': [1.0, 1.05]});
                  await new Promise(r => setTimeout(r, 300));
                  return {before: before, zoomed: a._fullLayout.xaxis.range, linked: o._fullLayout.xaxis.range,
                          linkedId: o.id};
                })()""")
                result["zoom"] = z
                if [round(v, 6) for v in z["zoomed"]] != [1.0, 1.05]:
                    failures.append(f"zoom did not set the x range: {z}")
                if [round(v, 6) for v in z["linked"]] != [1.0, 1.05] or z["linked"] == z["before"]:
                    failures.append(f"the linked x axis of {z['linkedId']} did not follow: {z}")
            if "plot-trajectory3d" in state["plots"]:
                r3 = b.evaluate("""(async () => {
                  const d = document.getElementById('plot-trajectory3d');
                  const before = Object.assign({}, d._fullLayout.scene.camera.eye);
                  await Plotly.relayout(d, {'scene.camera.eye': {x: -1.6, y: -1.2, z: 0.7}});
                  d.scrollIntoView();
                  await new Promise(r => setTimeout(r, 300));
                  const r = d.getBoundingClientRect();
                  return {before: before, after: d._fullLayout.scene.camera.eye,
                          canvas: !!d.querySelector('canvas'),
                          clip: {x: r.left + window.scrollX, y: r.top + window.scrollY, width: r.width, height: r.height}};
                })()""")
                result["camera"] = {"before": r3["before"], "after": r3["after"]}
                if not r3["canvas"] or abs(r3["after"]["x"] + 1.6) > 1e-9 or r3["before"] == r3["after"]:
                    failures.append(f"the 3-D view did not rotate: {r3}")
                b.screenshot(os.path.join(a.shots, f"report-{a.kind}-3d.png"), r3["clip"])
            if a.kind == "campaign":
                c = b.evaluate("""(async () => {
                  const d = document.getElementById('plot-campaign0-scatter0');
                  const t = d.data[0];
                  d.emit('plotly_click', {points: [{customdata: t.customdata[0]}]});
                  await new Promise(r => setTimeout(r, 50));
                  return {cmd: document.getElementById('cmd-campaign0').textContent, hover: t.text[0]};
                })()""")
                result["command"] = c["cmd"]
                if not c["cmd"].startswith("quadtwist run ") or "flight " not in c["hover"]:
                    failures.append(f"campaign point without its flight and command: {c}")
                if "quadtwist run worst/" not in c["cmd"] and "--set seed=" not in c["cmd"]:
                    failures.append(f"campaign command neither a worst/ file nor the flight's draws: {c}")
                failures += rerun_flight(b, a.quadtwist, folder, work)
            log("checked")
        finally:
            b.close()
            log("closed")
        print(json.dumps(result, indent=1))
        if failures:
            print("FAIL:\n  " + "\n  ".join(failures))
            return 1
        print(f"ok: {a.kind} report ({size / 1e6:.2f} MB), screenshots in {a.shots}")
        return 0


if __name__ == "__main__":
    sys.exit(main())
