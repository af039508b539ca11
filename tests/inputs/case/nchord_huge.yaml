title: corpus case
units: SI
geometry:
  sref: 4.0
  cref: 1.0
  bref: 4.0
  ref: [0.25, 0, 0]
  surfaces:
    - name: wing
      nchord: 1e30
      yduplicate: 0.0
      sections:
        - {xle: [0, 0, 0], chord: 1.0, nspan: 6, controls: [{name: flap, xhinge: 0.7}]}
        - {xle: [0, 2, 0], chord: 1.0, controls: [{name: flap, xhinge: 0.7}]}
paneling: {refine: 1.0}
conditions:
  - {name: a, mach: 0.3, alpha: 2.0, controls: {flap: 1.0}}
