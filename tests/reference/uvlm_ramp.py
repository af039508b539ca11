# Independent check of the low-frequency rate aerodynamics (aero/rate_influence.hpp) at
# M = 0: a time-marching vortex-ring lattice (Katz & Plotkin, Low-Speed Aerodynamics, 2nd
# ed., 2001, ch. 13: rings with their leading segment at the panel's quarter chord, control
# points at three quarters, the trailing-edge ring's circulation shed each step into a flat
# wake convected at V; pressure from the unsteady Bernoulli equation, their eq. 13.37
# linearized: dCp = (2/V^2) [V dGamma/dx + dGamma/dt]). Written separately from flexstab
# (numpy only, no flexstab code). A flat rectangular wing (chord 1, A = 4, 16 strips) is
# given the incidence ramp alpha(t) = alphadot t from rest; once the start has washed
# downstream, C_L(t) = C_L_alpha alpha(t) + C_L_alphadot alphadot c/(2V) + O(c/(V t)).
# C_L_alphadot splits as the pressure does: the dGamma/dt ("apparent mass") part and the
# deficit of the quasi-steady part V dGamma/dx, which is the shed wake's.
#
# The lattice converges slowly in this quantity: the shed vortex of each step sits at the
# front of its wake ring (an O(dt) lag error: 0.78 at dt = dx, A = 4) and the wake starts a
# quarter panel behind the trailing edge, next to the log-singular normalwash of the shed
# sheet (an error falling like dx^0.4 here). So each lattice is run at dt = 1/32 and 1/64
# chords, to t = 10 and 20 chords: limit t -> inf by extrapolation in 1/t, dt -> 0 linearly,
# then nchord 8, 16, 32 -> inf by Aitken's extrapolation. The recorded output,
# tests/data/aero/uvlm_ramp.json, is what tests/aero/test_rate_influence.cpp compares with;
# it is not run by ctest (about 2 minutes on 2 cores). Regenerate with
#
#   /usr/bin/python3 tests/reference/uvlm_ramp.py --json tests/data/aero/uvlm_ramp.json
#
import json
import sys

import numpy as np


def segments(P, A, B):
    """Velocity at points P (..., 3) of unit-strength straight vortex segments A -> B."""
    r1 = P - A
    r2 = P - B
    r0 = B - A
    c = np.cross(r1, r2)
    n2 = np.sum(c * c, axis=-1)
    l1 = np.linalg.norm(r1, axis=-1)
    l2 = np.linalg.norm(r2, axis=-1)
    ok = n2 > 1e-14
    f = np.where(ok, np.sum(r0 * (r1 / l1[..., None] - r2 / l2[..., None]), axis=-1) / (4 * np.pi * np.where(ok, n2, 1)), 0)
    return c * f[..., None]


def ring_w(P, x0, x1, y0, y1):
    """Normalwash (z) at P (N, 3) of rings [x0, x1] x [y0, y1] (arrays (M,)), unit strength,
    circulating x0y0 -> x0y1 -> x1y1 -> x1y0 (positive: lift)."""
    Pm = P[:, None, :]
    z = np.zeros_like(x0)
    c = [np.stack([x0, y0, z], -1), np.stack([x0, y1, z], -1), np.stack([x1, y1, z], -1), np.stack([x1, y0, z], -1)]
    w = np.zeros((P.shape[0], x0.shape[0]))
    for a, b in [(0, 1), (1, 2), (2, 3), (3, 0)]:
        w += segments(Pm, c[a][None], c[b][None])[..., 2]
    return w


def ramp(aspect, nc, ns, t_end, dt):
    """C_L_alphadot parts (per alphadot c/2V) of one lattice: the apparent-mass part and the
    shed-wake deficit at t_end/2 and t_end, and their 1/t extrapolation."""
    dx = 1.0 / nc
    y = np.linspace(-0.5 * aspect, 0.5 * aspect, ns + 1)
    ii, jj = np.meshgrid(np.arange(nc), np.arange(ns), indexing="ij")
    ii = ii.ravel(); jj = jj.ravel()  # panel p = i * ns + j: chordwise row i, spanwise column j
    x0 = ii * dx + 0.25 * dx
    x1 = x0 + dx
    y0 = y[jj]; y1 = y[jj + 1]
    P = np.stack([ii * dx + 0.75 * dx, 0.5 * (y0 + y1), np.zeros_like(x0)], -1)
    A = ring_w(P, x0, x1, y0, y1)
    te = np.arange((nc - 1) * ns, nc * ns)  # trailing-edge rings, one per column
    xte = 1.0 + 0.25 * dx
    area = (dx * (y1 - y0)).reshape(nc, ns)
    S = aspect
    # Steady lift slope: every wake ring carries its column's trailing-edge circulation, so
    # their inner segments cancel and the wake is one ring 500 chords long.
    As = A.copy()
    As[:, te] += ring_w(P, np.full(ns, xte), np.full(ns, xte + 500.0), y[:-1], y[1:])
    g = np.linalg.solve(As, -np.ones(P.shape[0]))  # alpha = 1, V = 1

    def bound_lift(gam):
        gr = gam.reshape(nc, ns)
        return np.sum(2 * np.vstack([gr[:1], np.diff(gr, axis=0)]) / dx * area) / S

    cla = bound_lift(g)
    apparent = 2 * np.sum(2 * g.reshape(nc, ns) * area) / S  # dGamma/dt = Gamma_alpha alphadot
    # The ramp from rest; wake ring k (0 = newest, length V dt) carries the trailing-edge
    # circulation of k + 1 steps before.
    n_end = int(round(t_end / dt))
    k = np.repeat(np.arange(n_end), ns)
    j = np.tile(np.arange(ns), n_end)
    C = ring_w(P, xte + k * dt, xte + (k + 1) * dt, y[j], y[j + 1]).reshape(P.shape[0], n_end, ns).transpose(1, 0, 2)
    inv = np.linalg.inv(A)
    shed = np.zeros((n_end + 1, ns))
    deficit = {}
    for n in range(1, n_end + 1):
        t = n * dt
        gam = inv @ (-t * np.ones(P.shape[0]) - np.einsum("kij,kj->i", C[:n], shed[n - 1::-1][:n]))
        shed[n] = gam[te]
        if n in (n_end // 2, n_end):
            deficit[n] = 2 * (bound_lift(gam) - cla * t)
    d1, d2 = deficit[n_end // 2], deficit[n_end]
    return {"nchord": nc, "dt": dt, "CL_alpha": cla, "apparent": apparent, "wake_t_half": d1, "wake_t_end": d2,
            "wake": 2 * d2 - d1}


def aitken(a, b, c):
    d1, d2 = b - a, c - b
    return c - d2 * d2 / (d2 - d1)


if __name__ == "__main__":
    aspect, ns, t_end = 4.0, 16, 20.0
    runs = [ramp(aspect, nc, ns, t_end, dt) for nc in (8, 16, 32) for dt in (1 / 32, 1 / 64)]
    # dt -> 0 (first order) for each lattice, then nchord -> inf.
    wake = [2 * runs[2 * i + 1]["wake"] - runs[2 * i]["wake"] for i in range(3)]
    apparent = [runs[2 * i]["apparent"] for i in range(3)]
    out = {"source": "tests/reference/uvlm_ramp.py (time-marching vortex rings, numpy " + np.__version__ + ")",
           "aspect": aspect, "nspan": ns, "t_end": t_end, "runs": runs,
           "wake_dt0": wake, "apparent_by_nchord": apparent,
           "wake_limit": aitken(*wake), "apparent_limit": aitken(*apparent),
           "CL_alpha_limit": runs[-1]["CL_alpha"]}
    out["CL_alphadot_limit"] = out["wake_limit"] + out["apparent_limit"]
    if len(sys.argv) > 2 and sys.argv[1] == "--json":
        with open(sys.argv[2], "w") as f:
            json.dump(out, f, indent=1)
    else:
        print(json.dumps(out, indent=1))
