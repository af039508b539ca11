# Independent check: the divergence dynamic pressure of a straight cantilevered wing from
# Prandtl's lifting line (symmetric loading as a Fourier sine series in phi, y = (b/2) cos
# phi, collocated at N points of the half span: the monoplane equation
# sum A_n sin(n phi) (mu n + sin phi) = mu alpha sin phi, mu = a0 c / (4 b), and
# c_l = (4 b / c) sum A_n sin(n phi); Katz & Plotkin, Low-Speed Aerodynamics, 2nd ed.,
# sec. 8.1) coupled with the torsion of a uniform cantilever (theta(y) = int_0^l min(y, eta)
# m(eta) d eta / GJ, m = q c e c_l about the elastic axis; Hodges & Pierce, Introduction to
# Structural Dynamics and Aeroelasticity, 2nd ed., sec. 4.1). q_D = 1 / (largest eigenvalue
# of theta -> theta / q), and the lift effectiveness CL_alpha(q) / CL_alpha(0) of the same
# model, theta = (I - q K)^-1 q K alpha. numpy only; no flexstab code.
# ctest runs it (fixture reference_divergence_lifting_line) with --json OUT.json; the wing of
# tests/analysis/test_static_elastic.cpp: chord 1 m, elastic axis 0.15 c behind the quarter
# chord, GJ = 2e5 N m^2, a0 = 2 pi, semi-spans 4, 8, 16 m.
import json
import sys

import numpy as np


def operators(l, GJ=2.0e5, c=1.0, e=0.15, a0=2 * np.pi, N=160):
    """K (theta = q K (theta + alpha)) and the half-span lift weights of c_l."""
    b = 2 * l
    phi = (np.arange(1, N + 1) - 0.5) * (np.pi / 2) / N
    n = 2 * np.arange(N) + 1
    y = (b / 2) * np.cos(phi)
    mu = a0 * c / (4 * b)
    S = np.sin(np.outer(phi, n))
    M = S * (mu * n[None, :] + np.sin(phi)[:, None])
    L = (4 * b / c) * S @ np.linalg.solve(M, np.diag(mu * np.sin(phi)))
    w = l * np.sin(phi) * (np.pi / 2) / N
    K = (np.minimum.outer(y, y) / GJ * w[None, :]) @ (c * e * L)
    return K, L, w


def lift_effectiveness(l, q, **kw):
    """CL_alpha elastic / rigid at dynamic pressure q (Pa): theta = (I - q K)^-1 q K 1."""
    K, L, w = operators(l, **kw)
    one = np.ones(K.shape[0])
    theta = np.linalg.solve(np.eye(K.shape[0]) - q * K, q * K @ one)
    return (w @ (L @ (one + theta))) / (w @ (L @ one))


def divergence_pressure(l, GJ=2.0e5, c=1.0, e=0.15, a0=2 * np.pi, N=160):
    b = 2 * l
    phi = (np.arange(1, N + 1) - 0.5) * (np.pi / 2) / N  # midpoints on (0, pi/2): tip to root
    n = 2 * np.arange(N) + 1                               # odd harmonics: symmetric load
    y = (b / 2) * np.cos(phi)
    mu = a0 * c / (4 * b)
    S = np.sin(np.outer(phi, n))
    M = S * (mu * n[None, :] + np.sin(phi)[:, None])
    L = (4 * b / c) * S @ np.linalg.solve(M, np.diag(mu * np.sin(phi)))  # c_l from alpha
    w = l * np.sin(phi) * (np.pi / 2) / N                                 # d eta = l sin phi d phi
    K = (np.minimum.outer(y, y) / GJ * w[None, :]) @ (c * e * L)
    lam = np.linalg.eigvals(K)
    lam = lam[np.abs(lam.imag) < 1e-9 * np.abs(lam).max()].real
    return 1.0 / lam.max()


if __name__ == "__main__":
    rows = []
    for l in (4.0, 8.0, 16.0):
        q = divergence_pressure(l)
        coarse = divergence_pressure(l, N=80)
        rows.append({"semi_span_m": l, "q_D_Pa": q, "q_D_N80_Pa": coarse})
    q16 = divergence_pressure(16.0)
    effectiveness = [{"semi_span_m": 16.0, "q_over_q_D": f, "q_Pa": f * q16, "ratio": lift_effectiveness(16.0, f * q16)}
                     for f in (0.1, 0.3, 0.5)]
    if len(sys.argv) > 2 and sys.argv[1] == "--json":
        with open(sys.argv[2], "w") as f:
            json.dump({"source": "tests/reference/divergence_lifting_line.py", "divergence": rows,
                       "lift_effectiveness": effectiveness}, f, indent=1)
    else:
        for r in rows + effectiveness:
            print(r)
