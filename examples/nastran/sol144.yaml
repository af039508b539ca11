# A NASTRAN SOL 144 deck run as it is (examples/nastran/light_twin.bdf): the half model in
# inch-lbf-s with WTMASS, its CAERO1 panels, SPLINE1 splines and elevator AESURF. AEROS
# SYMXZ = 1 makes flexstab build the whole airplane (both halves, the symmetric and
# antisymmetric solutions split again by the aerodynamics). The conditions are written here
# with their altitude (a TRIM gives Mach and q only): trimmed cruise and a 2.5 g pull-up,
# rigid and elastic, with the residual-elastic dynamics (four elastic modes retained); and
# the deck's own TRIM 1 as it is (static: no airspeed, so no dynamics).
title: Light twin from its SOL 144 deck
units: in-lbf
geometry: {nastran: light_twin.bdf}
structure:
  nastran: light_twin.bdf
  modes: 8
  dynamics: {modes: 4, damping: 0.02}   # residual-elastic roots: 4 elastic modes, 2% damped
output:
  directory: results-sol144
  units: case        # report.txt in the case's in-lbf (results.h5 and summary.json stay SI)
conditions:
  - name: cruise
    mach: 0.45
    altitude: 118110     # inches: 3000 m
    trim: {pitch_control: ELEV}
  - name: pullup_2_5g
    mach: 0.45
    altitude: 118110
    trim: {pitch_control: ELEV, load_factor: 2.5}
  - nastran_trim: 1
