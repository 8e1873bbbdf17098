#!/usr/bin/env python3
"""Drive quadtwist's control law from a plant written in Python.

The plant is the paper's model (eq. 1) integrated with classical RK4 at the scenario's
sample time, with the scenario's deterministic disturbances (sine and step terms) evaluated
at the RK4 stage times — the same arithmetic as the C++ simulator, so with the ideal world
(no wind, rotors or sensor layers) this loop reproduces `quadtwist.run` to rounding.
Swap `QuadrotorPlant` for your own simulator (e.g. RotorPy's) to fly the law there.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/fly_controller.py
    ... --scenario paper-deadband --duration 5 --plot fly.png

Prints the final position error; draws a figure if matplotlib is installed.
"""

import argparse
import math
import sys

import numpy as np

import quadtwist


def _six(v):
    """A scenario value that is a scalar or a 6-vector, as 6 floats."""
    if isinstance(v, (list, tuple)):
        return [float(a) for a in v]
    return [float(v)] * 6


class QuadrotorPlant:
    """Eq. (1) of the paper with the thrust projection of the actual attitude
    (coupling: attitude) or the position controller's force (coupling: none)."""

    def __init__(self, scenario):
        wind = scenario["wind"]
        layers = {
            "wind": any(wind["mean"]) or wind["gusts"] or wind["turbulence"]["model"] != "none",
            "actuators": scenario["actuators"]["model"] != "ideal",
            "sensors": scenario["sensors"]["model"] != "ideal",
        }
        for layer, on in layers.items():
            if on:
                print(f"note: this plant ignores the scenario's {layer} layer", file=sys.stderr)
        v = scenario["vehicle"]
        self.m = float(v["mass"])
        self.kf = float(v["drag"])
        self.kr = float(v.get("rot_drag", v["drag"]))
        self.ix, self.iy, self.iz = (float(a) for a in v["inertia"])
        self.g = float(v["gravity"])
        self.coupling = v["coupling"]
        self.ts = float(scenario["sample_time"])
        self.substeps = int(scenario.get("substeps", 1))
        self.terms = []
        for term in scenario.get("disturbance") or []:
            if term["type"] == "sine":
                self.terms.append(("sine", _six(term["amplitude"]), _six(term["omega"]),
                                   _six(term.get("phase", 0)), _six(term.get("offset", 0))))
            else:
                t_off = term.get("t_off")  # null (or a null entry): never off
                t_off = [math.inf if a is None else float(a)
                         for a in (t_off if isinstance(t_off, list) else [t_off] * 6)]
                self.terms.append(("step", _six(term.get("t_on", 0)), t_off,
                                   _six(term.get("offset", 0))))
        init = scenario["initial_state"]
        self.x0 = np.array(list(init["position"]) + list(init["attitude"]) +
                           list(init["velocity"]) + list(init["rates"]), dtype=float)

    def disturbance(self, t):
        d = [0.0] * 6
        for term in self.terms:
            if term[0] == "sine":
                _, a, w, p, b = term
                for i in range(6):
                    if a[i] != 0.0:
                        d[i] += a[i] * math.sin(w[i] * t + p[i]) + b[i]
                    else:
                        d[i] += b[i]
            else:
                _, t_on, t_off, b = term
                for i in range(6):
                    if t_on[i] <= t < t_off[i]:
                        d[i] += b[i]
        return d

    def derivative(self, x, u, force, d):
        m, kf, kr = self.m, self.kf, self.kr
        ix, iy, iz = self.ix, self.iy, self.iz
        if self.coupling == "attitude":
            cf, sf = math.cos(x[3]), math.sin(x[3])
            ct, st = math.cos(x[4]), math.sin(x[4])
            cp, sp = math.cos(x[5]), math.sin(x[5])
            u1 = u[0]
            f = (u1 * (cf * st * cp + sf * sp), u1 * (cf * st * sp - sf * cp), u1 * cf * ct)
        else:
            f = force
        dphi, dtheta, dpsi = x[9], x[10], x[11]
        return np.array([
            x[6], x[7], x[8], x[9], x[10], x[11],
            -kf * x[6] / m + f[0] / m + d[0],
            -kf * x[7] / m + f[1] / m + d[1],
            -kf * x[8] / m + f[2] / m - self.g + d[2],
            (u[1] + dtheta * dpsi * (iy - iz) - kr * dphi) / ix + d[3],
            (u[2] + dphi * dpsi * (iz - ix) - kr * dtheta) / iy + d[4],
            (u[3] + dphi * dtheta * (ix - iy) - kr * dpsi) / iz + d[5],
        ])

    def step(self, x, t, u, force):
        """Integrates over one sample [t, t + Ts] with u held (zero-order hold)."""
        h = self.ts / self.substeps
        for j in range(self.substeps):
            tj = t + j * h
            d0, dh, d1 = self.disturbance(tj), self.disturbance(tj + 0.5 * h), self.disturbance(tj + h)
            k1 = self.derivative(x, u, force, d0)
            k2 = self.derivative(x + (0.5 * h) * k1, u, force, dh)
            k3 = self.derivative(x + (0.5 * h) * k2, u, force, dh)
            k4 = self.derivative(x + h * k3, u, force, d1)
            x = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        return x


def fly(source, duration, set=None, controller=None):
    """Flies the scenario's law on the Python plant; returns (times, states, inputs, desired)."""
    law = quadtwist.Controller(source, set=set, controller=controller)
    plant = QuadrotorPlant(law.scenario)
    ts = law.sample_time
    n = int(round(duration / ts))
    x = plant.x0.copy()
    times, states, inputs, desired = [], [], [], []
    for k in range(n):
        t = k * ts
        out = law.compute(t, x, t)  # ref = t: the scenario's own reference at t
        times.append(t)
        states.append(x)
        inputs.append(out["u"])
        desired.append(out["desired"])
        x = plant.step(x, t, out["u"], out["force"])
        law.advance()
    return np.array(times), np.array(states), np.array(inputs), np.array(desired)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default="paper-deadband", help="preset name or YAML file")
    ap.add_argument("--duration", type=float, default=5.0, help="seconds to fly")
    ap.add_argument("--controller", default=None, help="astsmc | stsmc | smc | pid")
    ap.add_argument("--plot", default="fly_controller.png", help="figure file (needs matplotlib)")
    args = ap.parse_args()
    t, x, u, xd = fly(args.scenario, args.duration, controller=args.controller)
    err = np.linalg.norm(x[-1, :3] - xd[-1, :3])
    print(f"{args.scenario}: flew {t[-1] + (t[1] - t[0]):g} s on the Python plant; "
          f"final position error {err:.6g} m")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no figure")
        return
    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for i, name in enumerate("xyz"):
        ax[0].plot(t, x[:, i], label=name)
        ax[0].plot(t, xd[:, i], "--", color=f"C{i}", label=f"{name}_d")
    ax[0].set_ylabel("position [m]")
    ax[0].legend(ncol=3)
    ax[1].plot(t, u[:, 0], label="u1 [N]")
    ax[1].set_ylabel("thrust [N]")
    ax[1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(args.plot)
    print(f"figure: {args.plot}")


if __name__ == "__main__":
    main()
