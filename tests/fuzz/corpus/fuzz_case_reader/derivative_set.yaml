# Boeing 747, cruise at 40,000 ft, M 0.8: the flight-test-based data set of Heffley & Jewell,
# "Aircraft Handling Qualities Data", NASA CR-2144 (1972), as tabulated in SI by Etkin &
# Reid, "Dynamics of Flight: Stability and Control", 3rd ed. (1996), Table 6.1
# (longitudinal) and Table 6.5 (lateral), with the book's density and speed.
# The book prints the longitudinal roots (sec. 6.2): short period -0.3719 +/- 0.8875i,
# phugoid -0.003289 +/- 0.06723i.
#
# Etkin & Reid tabulate body-force coefficients C_X, C_Z; this file takes C_L, C_D forms
# (docs/input.md), converted with C_L = -C_Z, C_L_alpha = -C_Z_alpha - C_D,
# C_D_alpha = C_L - C_X_alpha, C_L_u = -C_Z_u, C_D_u = -C_X_u - 2 C_D (constant thrust),
# C_L_q = -C_Z_q, C_L_alphadot = -C_Z_alphadot, from C_X_u -0.1080, C_X_alpha 0.2193,
# C_Z_u -0.1060, C_Z_alpha -4.920, C_Z_q -5.921, C_Z_alphadot 5.896, C_D 0.043.
# Run: build/bin/flexstab stability examples/derivatives/b747_cruise.yaml
title: Boeing 747, 40,000 ft, M 0.8 (Etkin & Reid, Tables 6.1 and 6.5)
units: SI
angles: rad
reference: {S: 511.0, c: 8.324, b: 59.64}
mass:
  weight: 2.83176e6          # N (636,636 lb)
  Ixx: 0.247e8               # kg m^2, stability axes
  Iyy: 0.449e8
  Izz: 0.673e8
  Ixz: -0.212e7
  axes: stability
flight:
  density: 0.3045            # kg/m^3, as in the book (the 1976 atmosphere gives 0.3027 at 12,192 m)
  speed_of_sound: 294.9      # m/s, so that M = 0.8 at the book's 235.9 m/s
  tas: 235.9                 # m/s
  flight_path_deg: 0
  g: 9.81
derivatives:
  CL: 0.654
  CD: 0.043
  CL_alpha: 4.877
  CD_alpha: 0.4347
  Cm_alpha: -1.023
  CL_q: 5.921
  CD_q: 0.0
  Cm_q: -23.92
  CL_u: 0.1060
  CD_u: 0.0220
  Cm_u: 0.1043
  CL_alphadot: -5.896
  Cm_alphadot: -6.314
  CY_beta: -0.8771
  Cl_beta: -0.2797
  Cn_beta: 0.1946
  CY_p: 0.0
  Cl_p: -0.3295
  Cn_p: -0.04073
  CY_r: 0.0
  Cl_r: 0.3040
  Cn_r: -0.2737
