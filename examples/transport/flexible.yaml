# The example transport with a flexible structure: a fuselage and a wing elastic axis
# (the wing's image built by `mirror`), engines, payload and fuel as concentrated masses.
# Each condition is trimmed (alpha and elevator) at its altitude and Mach number, then
# analysed rigid, static-elastic free-free (mean axes) and static-elastic fixed-free
# (clamped at the wing root), with the roots of the controls-fixed dynamics.
# The residual-elastic dynamics (`dynamics:`) keep the six lowest free-free elastic modes
# as dynamic states, 2% damped, the others as residual flexibility.
# The fuselage axis carries the horizontal tail (both halves) and the fin: their points
# ride on the nearest fuselage station, so fuselage bending turns the tail and the tail's
# load bends the fuselage.
# Stiffness and mass are of the order of a 60-tonne narrow-body transport, made up for
# the example (not a real airplane).
title: Flexible transport, trimmed cruise and pull-up
units: SI
geometry: transport.avl
output:
  directory: results-flexible
structure:
  mass: consistent
  modes: 12
  dynamics: {modes: 6, damping: 0.02}   # residual-elastic dynamics: retained modes, zeta
  clamp: {axis: wing, point: 0}
  axes:
    - name: fuselage
      surface: [Horizontal tail, Fin]   # in the plane of symmetry: both tail halves
      plane_normal: [0, 1, 0]         # the plane of symmetry: EI is lateral, EI_inplane vertical bending
      points: [[0, 0, 0], [15.8, 0, 0], [31.0, 0, 0], [40.0, 0, 0]]
      segments:
        - {elements: 6, EI: 4.0e10, EI_inplane: 3.0e10, GJ: 2.0e10, mass_per_length: 560, pitch_inertia: 2500}
        - {elements: 6, EI: 3.0e10, EI_inplane: 2.5e10, GJ: 1.5e10, mass_per_length: 560, pitch_inertia: 2500}
        - {elements: 4, EI: 1.0e10, EI_inplane: 0.8e10, GJ: 0.5e10, mass_per_length: 300, pitch_inertia: 800}
    - name: wing
      surface: Wing
      mirror: true
      plane_normal: [0, 0, 1]
      points: [[15.8, 0, 0], [18.5, 5.5, 0.48], [20.2, 8.0, 0.70], [25.18, 17.05, 1.49]]
      segments:
        - {elements: 4, EI: 2.0e9, EI_inplane: 2.0e10, GJ: 1.2e9, mass_per_length: 650, cg_offset: [0.4, 0, 0], pitch_inertia: 900}
        - {elements: 2, EI: 1.2e9, EI_inplane: 1.2e10, GJ: 0.8e9, mass_per_length: 500, cg_offset: [0.3, 0, 0], pitch_inertia: 500}
        - {elements: 8, EI: 2.5e8, EI_inplane: 3.0e9, GJ: 1.6e8, mass_per_length: 220, cg_offset: [0.2, 0, 0], pitch_inertia: 90}
  joints:
    - {master: {axis: fuselage, point: 1}, slave: {axis: wing, point: 0}}
  masses:
    - {name: engine, at: {axis: wing, point: 1}, mass: 3500, offset: [-2.5, 0, -1.2], inertia: [800, 4000, 4000]}
    - {name: payload and fuel, at: {axis: fuselage, point: 1}, mass: 14000, offset: [4.0, 0, 0]}
conditions:
  - name: cruise
    mach: 0.70
    altitude: 10000
    trim: {pitch_control: elevator}
  - name: pullup_2g
    mach: 0.70
    altitude: 10000
    trim: {pitch_control: elevator, load_factor: 2.0}
  - name: low_altitude_dash
    mach: 0.70
    altitude: 1000
    trim: {pitch_control: elevator}
