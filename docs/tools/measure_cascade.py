#!/usr/bin/env python3
"""Regenerates every number of docs/cascade-finding.md (docs/controller.md#astsmc as this implementation
measures it). Python 3 standard library only.

    python3 docs/tools/measure_cascade.py build/quadtwist [WORKDIR]

Runs the presets `paper`, `paper-eq1`, `paper-deadband`, a sweep of the fixed-gain `stsmc`
position lambda1 and a sweep of the dead band mu of `paper-deadband`, reads their
timeseries.csv / summary.json and prints the tables of the page. WORKDIR (default: a fresh
temporary directory) receives one output directory per run.
"""
import csv
import json
import math
import os
import shlex
import subprocess
import sys
import tempfile

DEG = math.pi / 180.0


def run(binary, workdir, tag, args, timeseries=True):
    out = os.path.join(workdir, tag)
    cmd = [binary, "run"] + args + ["--out", out, "--no-plots"]
    if not timeseries:
        cmd.append("--no-timeseries")
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode not in (0, 3):
        sys.exit(f"{shlex.join(cmd)} failed with exit {p.returncode}: {p.stderr.strip()}")
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    rows = None
    if timeseries:
        with open(os.path.join(out, "timeseries.csv"), newline="") as f:
            rows = [{k: (float(v) if v != "" else None) for k, v in r.items()}
                    for r in csv.DictReader(f)]
    display = "quadtwist run " + " ".join(shlex.quote(a) for a in args) + " --out " + out
    return {"rc": p.returncode, "summary": summary, "rows": rows, "cmd": display}


def at(rows, t):
    """Row at sample time t (nearest sample)."""
    best = min(rows, key=lambda r: abs(r["t"] - t))
    return best if abs(best["t"] - t) < 1e-9 + 0.5e-3 else None


def windows(rows, width=1.0):
    """Rows grouped by window [j·width, (j+1)·width)."""
    groups = {}
    for r in rows:
        groups.setdefault(int(math.floor(r["t"] / width + 1e-9)), []).append(r)
    return [groups[j] for j in sorted(groups)]


def tilt(r):
    return max(abs(r["phi"]), abs(r["theta"]))


def chattering(rows_w, key):
    """Total variation per second of a column within one window."""
    tv = sum(abs(b[key] - a[key]) for a, b in zip(rows_w, rows_w[1:]))
    span = len(rows_w) * 1e-3 if len(rows_w) else 1.0  # Ts = 1 ms in every preset
    return tv / span


def fmt(v, spec=".4g"):
    if v is None:
        return "null"
    return format(v, spec)


def status(res):
    s = res["summary"]
    if s["status"] == "ok":
        return "ok"
    return f"diverged at {s['divergence']['time']:.3f} s"


def steady_rmse(s):
    ax = s["metrics"]["axes"]
    return [ax[a]["rmse_steady"] for a in ("x", "y", "z")]


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    binary = sys.argv[1]
    workdir = sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="quadtwist-cascade-")
    os.makedirs(workdir, exist_ok=True)
    print(f"# quadtwist cascade measurements (binary {binary}, outputs in {workdir})\n")

    paper = run(binary, workdir, "paper", ["paper"])
    eq1 = run(binary, workdir, "paper-eq1", ["paper-eq1"])
    db = run(binary, workdir, "paper-deadband", ["paper-deadband"])
    for res in (paper, eq1, db):
        print(f"- `{res['cmd']}` -> exit {res['rc']}, {status(res)}")
    print()

    # 1. lambda1 on x at fixed times.
    times = [1, 2, 3, 5, 10, 15]
    print("## lambda1_x(t) [-], rate omega1*sqrt(gamma1/2) = 5 /s on x\n")
    print("| run | " + " | ".join(f"t = {t} s" for t in times) + " |")
    print("|---|" + "---|" * len(times))
    for res in (paper, eq1, db):
        vals = []
        for t in times:
            r = at(res["rows"], t)
            vals.append(fmt(r["lambda1_x"], ".4f") if r else "—")
        print(f"| {res['summary']['scenario_name']} | " + " | ".join(vals) + " |")
    print()

    # 2. tilt, flooring and divergence of `paper`.
    rows = paper["rows"]
    s = paper["summary"]
    floor = s["scenario"]["controller"]["thrust_floor"]
    first_30 = next((r["t"] for r in rows if tilt(r) > 30 * DEG), None)
    first_floor = next((r["t"] for r in rows if r["u_z"] <= floor * (1 + 1e-12)), None)
    floored_rows = sum(1 for r in rows if r["u_z"] <= floor * (1 + 1e-12))
    print("## paper: tilt, thrust floor, divergence\n")
    print(f"- first sample with max(|phi|, |theta|) > 30 deg: t = {fmt(first_30, '.3f')} s")
    print(f"- thrust-floor events (summary.events.thrust_floor): {s['events']['thrust_floor']}"
          f" (logged rows with u_z at the floor {floor:.6g} N: {floored_rows});"
          f" first floored sample t = {fmt(first_floor, '.3f')} s")
    print(f"- asin clamps: {s['events']['asin_clamp']}")
    print(f"- status: {s['status']}, divergence: {s['divergence']}")
    print(f"- samples run {s['samples_run']} of {s['samples']}; final state z = "
          f"{s['final_state']['z']:.6g} m, vz = {s['final_state']['vz']:.6g} m/s")
    print()
    print("| window [s] | max tilt [deg] | theta oscillation [Hz] | floored samples | lambda1_x at end | "
          "mean u1 [N] | mean u1·cφ·cθ [N] | z − z_d at end [m] | chattering u1 [N/s] | chattering u3 [N·m/s] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for w in windows(rows):
        t0 = math.floor(w[0]["t"] + 1e-9)
        nf = sum(1 for r in w if r["u_z"] <= floor * (1 + 1e-12))
        n = len(w)
        mean_th = sum(r["theta"] for r in w) / n
        dev = [r["theta"] - mean_th for r in w]
        hz = sum(1 for a, b in zip(dev, dev[1:]) if a * b < 0) / 2 / (n * 1e-3)
        u1 = sum(r["u1"] for r in w) / n
        lift = sum(r["u1"] * math.cos(r["phi"]) * math.cos(r["theta"]) for r in w) / n
        print(f"| {t0}–{t0 + 1} | {max(tilt(r) for r in w) / DEG:.1f} | {hz:.1f} | {nf} | "
              f"{w[-1]['lambda1_x']:.2f} | {u1:.2f} | {lift:.2f} | {w[-1]['z'] - w[-1]['z_d']:.3g} | "
              f"{chattering(w, 'u1'):.4g} | {chattering(w, 'u3'):.4g} |")
    print()

    # 3. chattering of paper-eq1 per window.
    print("## paper-eq1: chattering index per 1-s window (total variation / s)\n")
    print("| window [s] | u1 [N/s] | u2 [N·m/s] | u3 [N·m/s] | u4 [N·m/s] | lambda1_x at end | max |s_x| |")
    print("|---|---|---|---|---|---|---|")
    for w in windows(eq1["rows"]):
        t0 = math.floor(w[0]["t"] + 1e-9)
        cs = [chattering(w, k) for k in ("u1", "u2", "u3", "u4")]
        print(f"| {t0}–{t0 + 1} | " + " | ".join(f"{c:.4g}" for c in cs) +
              f" | {w[-1]['lambda1_x']:.2f} | {max(abs(r['s_x']) for r in w):.3g} |")
    es = eq1["summary"]
    print(f"\nwhole run (summary.metrics.chattering): {es['metrics']['chattering']}")
    print(f"settling {fmt(es['metrics']['settling_time'], '.3f')} s, steady RMSE x,y,z "
          + ", ".join(fmt(v, '.3g') for v in steady_rmse(es)) + " m")
    print()

    # 4. the dead-band fix.
    ds = db["summary"]
    m = ds["metrics"]
    print("## paper-deadband\n")
    print(f"- status {ds['status']}, settling time {fmt(m['settling_time'], '.3f')} s")
    print("- steady RMSE (t >= 5 s) x, y, z: " + ", ".join(fmt(v, '.4g') for v in steady_rmse(ds)) + " m")
    print("- lambda1 final: " + ", ".join(f"{a} {v:.4f}" for a, v in m["lambda1"]["final"].items()))
    print("- lambda1 max:   " + ", ".join(f"{a} {v:.4f}" for a, v in m["lambda1"]["max"].items()))
    print(f"- chattering: {m['chattering']}")
    print(f"- events: {ds['events']}")
    print(f"- max tilt: {max(tilt(r) for r in db['rows']) / DEG:.2f} deg")
    print()

    # 5. sweeps.
    def tilt_after(res, t0=5.0):
        rs = [r for r in res["rows"] if r["t"] >= t0]
        return max(tilt(r) for r in rs) / DEG if rs else None

    print("## stsmc, position lambda1 = L (attitude 10), lambda2 default [1 1 1 20 20 20]\n")
    print("| L | exit | status | settling [s] | steady RMSE x, y, z [m] | max tilt t >= 5 s [deg] | floor events |")
    print("|---|---|---|---|---|---|---|")
    for L in (2, 5, 7, 8, 10, 12, 15, 20, 25, 30, 35, 40):
        res = run(binary, workdir, f"stsmc-L{L}",
                  ["paper", "--controller", "stsmc", "--set",
                   f"controller.lambda1=[{L},{L},{L},10,10,10]"])
        ss = res["summary"]
        print(f"| {L} | {res['rc']} | {status(res)} | {fmt(ss['metrics']['settling_time'], '.3f')} | "
              + ", ".join(fmt(v, '.3g') for v in steady_rmse(ss))
              + f" | {fmt(tilt_after(res), '.1f')} | {ss['events']['thrust_floor']} |")
    print("\ncommand: quadtwist run paper --controller stsmc --set 'controller.lambda1=[L,L,L,10,10,10]'\n")

    print("## stsmc with the position lambda2 of eq. (22): lambda2 = 7.25 + 1.25 L\n")
    print("| L | lambda2 | exit | status | settling [s] | max tilt t >= 5 s [deg] | floor events |")
    print("|---|---|---|---|---|---|---|")
    for L in (15, 20, 30, 40):
        l2 = 7.25 + 1.25 * L
        res = run(binary, workdir, f"stsmc-eq22-L{L}",
                  ["paper", "--controller", "stsmc",
                   "--set", f"controller.lambda1=[{L},{L},{L},10,10,10]",
                   "--set", f"controller.lambda2=[{l2:g},{l2:g},{l2:g},20,20,20]"])
        ss = res["summary"]
        print(f"| {L} | {l2:g} | {res['rc']} | {status(res)} | {fmt(ss['metrics']['settling_time'], '.3f')} | "
              f"{fmt(tilt_after(res), '.1f')} | {ss['events']['thrust_floor']} |")
    print("\ncommand: quadtwist run paper --controller stsmc --set 'controller.lambda1=[L,L,L,10,10,10]'"
          " --set 'controller.lambda2=[L2,L2,L2,20,20,20]'\n")

    print("## paper-deadband, mu swept\n")
    print("| mu | exit | status | settling [s] | steady RMSE x, y, z [m] | lambda1_x final | max tilt t >= 5 s [deg] | floor events |")
    print("|---|---|---|---|---|---|---|---|")
    for mu in (0.005, 0.01, 0.02, 0.05, 0.1, 0.2):
        res = run(binary, workdir, f"deadband-mu{mu}",
                  ["paper-deadband", "--set", f"controller.mu={mu}"])
        ss = res["summary"]
        l1 = ss["metrics"]["lambda1"]["final"]["x"]
        print(f"| {mu} | {res['rc']} | {status(res)} | {fmt(ss['metrics']['settling_time'], '.3f')} | "
              + ", ".join(fmt(v, '.3g') for v in steady_rmse(ss))
              + f" | {l1:.3f} | {fmt(tilt_after(res), '.1f')} | {ss['events']['thrust_floor']} |")
    print("\ncommand: quadtwist run paper-deadband --set controller.mu=MU\n")

    # 6. which adaptive gain breaks the cascade, and at what level.
    print("## which gain: adapt only the position or only the attitude axes\n")
    print("| variant | exit | status | settling [s] | lambda1 final x / phi | max tilt t >= 5 s [deg] |")
    print("|---|---|---|---|---|---|")
    variants = [
        ("position adapts, attitude fixed at 10",
         ["paper", "--set", "controller.omega1=[5,5,5,0,0,0]",
          "--set", "controller.lambda1_init=[0,0,0,10,10,10]"]),
        ("attitude adapts, position fixed at 2",
         ["paper", "--set", "controller.omega1=[0,0,0,10,10,5]",
          "--set", "controller.lambda1_init=[2,2,2,0,0,0]"]),
    ]
    for name, args in variants:
        res = run(binary, workdir, "var-" + name.split()[0], args)
        ss = res["summary"]
        l1 = ss["metrics"]["lambda1"]["final"]
        print(f"| {name} | {res['rc']} | {status(res)} | {fmt(ss['metrics']['settling_time'], '.3f')} | "
              f"{l1['x']:.2f} / {l1['phi']:.2f} | {fmt(tilt_after(res), '.1f')} |")
    print("\ncommands: " + "; ".join("quadtwist run " + " ".join(shlex.quote(a) for a in a_)
                                     for _, a_ in variants) + "\n")

    print("## onset vs adaptation rate: position omega1 = w (60 s runs)\n")
    print("| w | rate [1/s] | first tilt > 30 deg after t = 1 s | lambda1_x there | diverged at [s] |")
    print("|---|---|---|---|---|")
    for w in (1, 2, 5, 10):
        res = run(binary, workdir, f"omega-{w}",
                  ["paper", "--set", f"controller.omega1=[{w},{w},{w},10,10,5]", "--set", "duration=60"])
        hit = next((r for r in res["rows"] if r["t"] >= 1.0 and tilt(r) > 30 * DEG), None)
        div = res["summary"]["divergence"]
        print(f"| {w} | {w:g} | {fmt(hit['t'] if hit else None, '.3f')} | "
              f"{fmt(hit['lambda1_x'] if hit else None, '.2f')} | {fmt(div['time'] if div else None, '.3f')} |")
    print("\ncommand: quadtwist run paper --set 'controller.omega1=[W,W,W,10,10,5]' --set duration=60\n")

    print("## onset vs command-filter bandwidth omega_n (paper, 20 s)\n")
    print("| omega_n [rad/s] | exit | first tilt > 30 deg after t = 1 s | lambda1_x there | diverged at [s] |")
    print("|---|---|---|---|---|")
    for wn in (20, 50, 100, 200, 500):
        res = run(binary, workdir, f"wn-{wn}",
                  ["paper", "--set", f"controller.command_filter.omega_n={wn}"])
        hit = next((r for r in res["rows"] if r["t"] >= 1.0 and tilt(r) > 30 * DEG), None)
        div = res["summary"]["divergence"]
        print(f"| {wn} | {res['rc']} | {fmt(hit['t'] if hit else None, '.3f')} | "
              f"{fmt(hit['lambda1_x'] if hit else None, '.2f')} | {fmt(div['time'] if div else None, '.3f')} |")
    print("\ncommand: quadtwist run paper --set controller.command_filter.omega_n=WN\n")

    # 7. the paper's adaptation with the same dead band (lambda1 frozen, never decreases).
    print("## adaptation paper with a dead band mu (lambda1 frozen inside it, never decreases)\n")
    print("| mu | exit | status | settling [s] | steady RMSE x, y, z [m] | lambda1_x final |")
    print("|---|---|---|---|---|---|")
    for mu in (0.05, 0.1):
        res = run(binary, workdir, f"paper-mu{mu}", ["paper", "--set", f"controller.mu={mu}"],
                  timeseries=False)
        ss = res["summary"]
        print(f"| {mu} | {res['rc']} | {status(res)} | {fmt(ss['metrics']['settling_time'], '.3f')} | "
              + ", ".join(fmt(v, '.3g') for v in steady_rmse(ss))
              + f" | {ss['metrics']['lambda1']['final']['x']:.3f} |")
    print("\ncommand: quadtwist run paper --set controller.mu=MU\n")


if __name__ == "__main__":
    main()
