title: corpus case
units: SI
paneling: {refine: 1.0}
conditions:
  - {name: a, mach: 0.3, alpha: 2.0, controls: {flap: 1.0}}
