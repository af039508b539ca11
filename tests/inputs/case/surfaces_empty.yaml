title: corpus case
units: SI
geometry:
  sref: 4.0
  cref: 1.0
  bref: 4.0
  ref: [0.25, 0, 0]
  surfaces: []
paneling: {refine: 1.0}
conditions:
  - {name: a, mach: 0.3, alpha: 2.0, controls: {flap: 1.0}}
