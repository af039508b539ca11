# Independent check: the Boeing 747 at 40,000 ft, M 0.8 (Heffley &
# Jewell, NASA CR-2144, 1972, as tabulated by Etkin & Reid, Dynamics of Flight: Stability
# and Control, 3rd ed., 1996, Tables 6.1 and 6.5), its plant matrices built from the
# book's own body-force coefficients C_X, C_Z and its printed closed forms (eq. 4.9,18 with
# the dimensional derivatives of Table 4.4; eq. 4.9,19 with the primed inertias of
# eq. 4.9,20 and Table 4.5), written separately from flexstab, whose C++ code works from
# C_L, C_D and an LU solve instead. Prints the roots with numpy; with --json OUT.json writes
# them (ctest runs it so, fixture reference_aircraft_modes, for
# tests/analysis/test_dynamic_stability.cpp and tests/io/test_stability_command.cpp).
import json
import sys

import numpy as np

# Flight condition and airplane (SI, Etkin & Reid sec. 6.2 and 6.8).
rho, u0, g, th0 = 0.3045, 235.9, 9.81, 0.0
S, c, b = 511.0, 8.324, 59.64
W = 2.83176e6
m = W / g
Iy = 0.449e8
Ix, Iz, Izx = 0.247e8, 0.673e8, -0.212e7   # stability axes

# Longitudinal, Table 6.1 (per rad; u-hat = u/u0, q-hat = q c/2u0, alpha-dot-hat = alpha-dot c/2u0).
CXu, CXa, CXq, CXad = -0.1080, 0.2193, 0.0, 0.0
CZu, CZa, CZq, CZad = -0.1060, -4.920, -5.921, 5.896
Cmu, Cma, Cmq, Cmad = 0.1043, -1.023, -23.92, -6.314
CW0 = W / (0.5 * rho * u0**2 * S)
Xu = rho * u0 * S * CW0 * np.sin(th0) + 0.5 * rho * u0 * S * CXu
Xw = 0.5 * rho * u0 * S * CXa
Xq = 0.25 * rho * u0 * c * S * CXq
Zu = -rho * u0 * S * CW0 * np.cos(th0) + 0.5 * rho * u0 * S * CZu
Zw = 0.5 * rho * u0 * S * CZa
Zq = 0.25 * rho * u0 * c * S * CZq
Zwd = 0.25 * rho * c * S * CZad
Mu = 0.5 * rho * u0 * c * S * Cmu
Mw = 0.5 * rho * u0 * c * S * Cma
Mq = 0.25 * rho * u0 * c**2 * S * Cmq
Mwd = 0.25 * rho * c**2 * S * Cmad
d = m - Zwd
A_lon = np.array([
    [Xu / m, Xw / m, Xq / m, -g * np.cos(th0)],
    [Zu / d, Zw / d, (Zq + m * u0) / d, -m * g * np.sin(th0) / d],
    [(Mu + Mwd * Zu / d) / Iy, (Mw + Mwd * Zw / d) / Iy, (Mq + Mwd * (Zq + m * u0) / d) / Iy,
     -Mwd * m * g * np.sin(th0) / (Iy * d)],
    [0.0, 0.0, 1.0, 0.0]])

# Lateral, Table 6.5 (per rad; p-hat = p b/2u0, r-hat = r b/2u0), state (v, p, r, phi).
Cyb, Cyp, Cyr = -0.8771, 0.0, 0.0
Clb, Clp, Clr = -0.2797, -0.3295, 0.3040
Cnb, Cnp, Cnr = 0.1946, -0.04073, -0.2737
Yv = 0.5 * rho * u0 * S * Cyb
Yp = 0.25 * rho * u0 * b * S * Cyp
Yr = 0.25 * rho * u0 * b * S * Cyr
Lv = 0.5 * rho * u0 * b * S * Clb
Lp = 0.25 * rho * u0 * b**2 * S * Clp
Lr = 0.25 * rho * u0 * b**2 * S * Clr
Nv = 0.5 * rho * u0 * b * S * Cnb
Np = 0.25 * rho * u0 * b**2 * S * Cnp
Nr = 0.25 * rho * u0 * b**2 * S * Cnr
Ixp = (Ix * Iz - Izx**2) / Iz
Izp = (Ix * Iz - Izx**2) / Ix
Izxp = Izx / (Ix * Iz - Izx**2)
A_lat = np.array([
    [Yv / m, Yp / m, Yr / m - u0, g * np.cos(th0)],
    [Lv / Ixp + Izxp * Nv, Lp / Ixp + Izxp * Np, Lr / Ixp + Izxp * Nr, 0.0],
    [Izxp * Lv + Nv / Izp, Izxp * Lp + Np / Izp, Izxp * Lr + Nr / Izp, 0.0],
    [0.0, 1.0, np.tan(th0), 0.0]])

def modes(A, lateral):
    lam, vec = np.linalg.eig(A)
    out = {}
    pairs = sorted([k for k in range(4) if lam[k].imag > 1e-12], key=lambda k: -abs(lam[k]))
    reals = sorted([k for k in range(4) if abs(lam[k].imag) <= 1e-12], key=lambda k: -abs(lam[k]))
    names = (["dutch_roll"] if lateral else ["short_period", "phugoid"])
    for name, k in zip(names, pairs):
        l = lam[k]; wn = abs(l)
        m = {"re": l.real, "im": l.imag, "omega_n": wn, "zeta": -l.real / wn}
        if lateral:
            v = vec[:, k]; beta = v[0] / u0
            m["phi_over_beta"] = abs(v[3] / beta)
            m["phi_over_beta_phase_deg"] = float(np.degrees(np.angle(v[3] / beta)))
        out[name] = m
    if lateral:
        out["roll"] = {"re": lam[reals[0]].real}
        out["spiral"] = {"re": lam[reals[1]].real}
    return out


if len(sys.argv) > 2 and sys.argv[1] == "--json":
    with open(sys.argv[2], "w") as f:
        json.dump({"source": "tests/reference/aircraft_modes.py",
                   "longitudinal": modes(A_lon, False), "lateral": modes(A_lat, True)}, f, indent=1)
    sys.exit(0)

np.set_printoptions(precision=7, suppress=False)
for name, A in (("longitudinal (u, w, q, theta)", A_lon), ("lateral (v, p, r, phi)", A_lat)):
    lam, vec = np.linalg.eig(A)
    print(name)
    print(A)
    for k in np.argsort(-np.abs(lam)):
        l = lam[k]
        line = f"  root {l.real:+.6f} {l.imag:+.6f}i"
        if abs(l.imag) > 1e-12:
            wn = abs(l); z = -l.real / wn
            line += f"  omega_n {wn:.6f} rad/s  zeta {z:.6f}  period {2*np.pi/abs(l.imag):.4f} s"
        if l.real != 0:
            line += f"  T(1/2 or 2) {np.log(2)/abs(l.real):.4f} s"
        if name.startswith("lateral") and l.imag > 1e-12:
            v = vec[:, k]; beta = v[0] / u0
            line += f"  |phi/beta| {abs(v[3]/beta):.5f}  phase {np.degrees(np.angle(v[3]/beta)):.3f} deg"
        print(line)
