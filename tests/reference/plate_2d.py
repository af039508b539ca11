# The 2-D study behind the control-point chord fraction f = 0.85 (docs/theory.md, "Panels"):
# a flat plate of N uniform constant-strength vortex-sheet panels (the 2-D constant-pressure
# panel), uniform or full-cosine spacing, flow tangency at x_i + f h_i, closed-form sheet downwash
# w(x) = -(1/2 pi) sum gamma_j ln|(x - x_j) / (x - x_j+1)|. Exact: CL = 2 pi alpha, x_ac = c/4.
# numpy only; no flexstab code. ctest runs it with --check: it asserts the figures the
# documentation quotes (and fails when they stop being true); without --check it prints
# the table for f = 0.75 ... 0.95.
import sys

import numpy as np


def plate(N, f, cosine=False):
    t = np.linspace(0.0, 1.0, N + 1)
    x = 0.5 * (1.0 - np.cos(np.pi * t)) if cosine else t  # AVL Cspace 1 (full cosine) or 0
    h = np.diff(x)
    xc = x[:-1] + f * h
    A = -(1.0 / (2 * np.pi)) * np.log(np.abs((xc[:, None] - x[None, :-1]) / (xc[:, None] - x[None, 1:])))
    g = np.linalg.solve(A, -np.ones(N))  # alpha = 1 rad, V = 1: w = -1 at every control point
    lift = np.sum(g * h)
    cl_error = lift / np.pi - 1.0          # CL = 2 lift; exact 2 pi
    xac_error = np.sum(g * h * (x[:-1] + 0.5 * h)) / lift - 0.25
    return cl_error, xac_error


if len(sys.argv) > 1 and sys.argv[1] == "--check":
    checks = []
    cl8, xac8 = plate(8, 0.85)
    cl64, xac64 = plate(64, 0.85)
    cl64_95, _ = plate(64, 0.95)
    checks.append(("f 0.85, N 8: CL error 0.1%", abs(cl8 - 0.0011) < 0.0003, cl8))
    checks.append(("f 0.85, N 64: CL error below 0.1%", abs(cl64) < 0.001, cl64))
    checks.append(("f 0.95, N 64: CL error -2.1%", abs(cl64_95 + 0.021) < 0.001, cl64_95))
    checks.append(("f 0.85: x_ac error +0.023 c at N 8", abs(xac8 - 0.023) < 0.001, xac8))
    _, xac16 = plate(16, 0.85)
    _, xac32 = plate(32, 0.85)
    checks.append(("f 0.85: x_ac first order (ratio per halving 0.45-0.55)",
                   0.45 < xac32 / xac16 < 0.55 and 0.45 < xac16 / xac8 < 0.55, (xac16 / xac8, xac32 / xac16)))
    xc = [plate(N, 0.85, cosine=True)[1] for N in (8, 16, 32)]
    checks.append(("f 0.85, cosine: x_ac error +0.012, +0.004, +0.0015 c at N 8, 16, 32",
                   abs(xc[0] - 0.012) < 0.0005 and abs(xc[1] - 0.004) < 0.0005 and abs(xc[2] - 0.0015) < 0.0002, xc))
    cl8_75 = plate(8, 0.75)[0]
    checks.append(("f 0.75, N 8: CL error +5.9%", abs(cl8_75 - 0.059) < 0.001, cl8_75))
    x75 = [plate(N, 0.75)[1] for N in (32, 64)]
    checks.append(("f 0.75: x_ac second order (ratio per halving 0.2-0.3 at N 32 -> 64)",
                   0.2 < x75[1] / x75[0] < 0.3, x75))
    for f in (0.8, 0.9):
        a, b = plate(32, f)[0], plate(64, f)[0]
        checks.append((f"f {f}: CL converges at first order", 0.4 < b / a < 0.65, (a, b)))
    failed = [c for c in checks if not c[1]]
    for name, ok, value in checks:
        print(("ok    " if ok else "FAIL  ") + name + f"  (measured {value})")
    sys.exit(1 if failed else 0)

for f in (0.75, 0.8, 0.85, 0.9, 0.95):
    print(f, " ".join(f"N{N}: CL {100 * plate(N, f)[0]:+.3f}% x_ac {plate(N, f)[1]:+.4f}" for N in (8, 16, 32, 64, 128)))
