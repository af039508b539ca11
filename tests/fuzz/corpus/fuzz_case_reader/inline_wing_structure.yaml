title: corpus case
units: SI
geometry:
  sref: 4.0
  cref: 1.0
  bref: 4.0
  ref: [0.25, 0, 0]
  surfaces:
    - name: wing
      nchord: 4
      yduplicate: 0.0
      sections:
        - {xle: [0, 0, 0], chord: 1.0, nspan: 6, controls: [{name: flap, xhinge: 0.7}]}
        - {xle: [0, 2, 0], chord: 1.0, controls: [{name: flap, xhinge: 0.7}]}
paneling: {refine: 1.0}
conditions:
  - {name: a, mach: 0.3, alpha: 2.0, controls: {flap: 1.0}}
structure:
  clamp: {axis: wing, point: 0}
  axes:
    - name: wing
      surface: wing
      mirror: true
      points: [[0.45, 0, 0], [0.45, 2, 0]]
      segments:
        - {elements: 4, EI: 2.0e6, EI_inplane: 4.0e7, GJ: 1.0e5, mass_per_length: 15, pitch_inertia: 1.5}
mass: {mass: 100, cg: [0.3, 0, 0], inertia: {Ixx: 10, Iyy: 20, Izz: 25}}
