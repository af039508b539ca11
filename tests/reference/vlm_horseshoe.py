# Independent check: a classical horseshoe vortex lattice (1/4-3/4 rule, Falkner 1943;
# Bertin & Cummings ch. 7), written separately from flexstab (numpy only, no flexstab code).
# ctest runs it first (fixture reference_vlm_horseshoe, tests/validation/CMakeLists.txt) with
#   /usr/bin/python3 tests/reference/vlm_horseshoe.py --json OUT.json
# and tests/validation/test_subsonic_wings.cpp reads OUT.json: the roll damping of elliptic
# wings and the lift slope of constant-chord wings swept about their mid-chord line (at
# Mach M through the Prandtl-Glauert-Goethert rule: the incompressible wing stretched by
# 1/beta in x, CL_alpha(M) = CL'_alpha referenced to the unstretched area), each
# first-order Richardson-extrapolated from 4 x 24 and 8 x 48 lattices (full span, cosine in
# span, uniform in chord). Without --json it prints the values instead.
import json
import numpy as np, sys
# Classical horseshoe vortex lattice (1/4-3/4 rule), planar, incompressible, rectangular wing chord 1.
def seg(P, A, B):
    r1=P-A; r2=P-B; r0=B-A
    c=np.cross(r1,r2); n2=np.sum(c*c,axis=-1)
    n1=np.linalg.norm(r1,axis=-1); nn2=np.linalg.norm(r2,axis=-1)
    f=np.where(n2>1e-16, (np.sum(r0*(r1/n1[...,None]-r2/nn2[...,None]),axis=-1))/(4*np.pi*np.where(n2>1e-16,n2,1)),0)
    return c*f[...,None]
def semi(P, A, d):  # semi-infinite from A along d (unit x)
    r=P-A; c=np.cross(d,r); n2=np.sum(c*c,axis=-1); nr=np.linalg.norm(r,axis=-1)
    f=np.where(n2>1e-16,(1+np.sum(r*d,axis=-1)/nr)/(4*np.pi*np.where(n2>1e-16,n2,1)),0)
    return c*f[...,None]
def vlm_swept(A, nc, ns, sweep_deg=0.0, mach=0.0, with_xac=False):
    B = np.sqrt(1 - mach**2)
    t = np.tan(np.radians(sweep_deg))
    b = A; th = np.linspace(0, np.pi, ns+1); y = -0.5*b*np.cos(th)
    xs = np.linspace(0, 1, nc+1)
    P = []; HA = []; HB = []
    for j in range(ns):
        for i in range(nc):
            x0 = xs[i]; h = xs[i+1] - xs[i]
            ya, yb = y[j], y[j+1]; ym = 0.5*(ya + yb)
            HA.append([(x0 + 0.25*h + t*abs(ya))/B, ya, 0]); HB.append([(x0 + 0.25*h + t*abs(yb))/B, yb, 0])
            P.append([(x0 + 0.75*h + t*abs(ym))/B, ym, 0])
    P = np.array(P); HA = np.array(HA); HB = np.array(HB); d = np.array([1., 0, 0]); Pm = P[:, None, :]
    Am = (seg(Pm, HA[None], HB[None]) + semi(Pm, HB[None], d) - semi(Pm, HA[None], d))[..., 2]
    G = np.linalg.solve(Am, -np.ones(len(P)))  # alpha = 1 rad, V = 1
    L = G*(HB[:, 1] - HA[:, 1])  # each bound segment's lift, acting at its quarter chord
    if with_xac:  # unswept, incompressible: aerodynamic centre from the leading edge, chords
        return 2*np.sum(L)/A, np.sum(L*HA[:, 0])/np.sum(L)
    return 2*np.sum(L)/A
json_out = sys.argv[2] if len(sys.argv) > 2 and sys.argv[1] == "--json" else None
if json_out is None:
    for A in [4,6,10]:
        print(A,[round(vlm_swept(A,nc,ns),4) for nc,ns in [(4,20),(8,40),(8,80)]])
def vlm_ell_roll(A, nc, ns):
    b=A; c0=4*b/(np.pi*A); th=np.linspace(0,np.pi,ns+1); y=-0.5*b*np.cos(th)
    P=[];HA=[];HB=[];
    for j in range(ns):
        ym=0.5*(y[j]+y[j+1]); c=c0*np.sqrt(max(1-(2*ym/b)**2,0)); xl=-0.25*c
        for i in range(nc):
            x0=xl+c*i/nc; h=c/nc
            HA.append([x0+0.25*h,y[j],0]); HB.append([x0+0.25*h,y[j+1],0]); P.append([x0+0.75*h,ym,0])
    P=np.array(P);HA=np.array(HA);HB=np.array(HB); d=np.array([1.,0,0]); Pm=P[:,None,:]
    Am=(seg(Pm,HA[None],HB[None]) + semi(Pm,HB[None],d) - semi(Pm,HA[None],d))[...,2]
    pb=2*0.01/b  # phat=0.01 ; right wing down => upwash on right: w_body = -p*y... normalwash needed = +p y
    G=np.linalg.solve(Am, pb*P[:,1])*(-1)
    dy=HB[:,1]-HA[:,1]; mid=0.5*(HA[:,1]+HB[:,1])
    Lroll=-np.sum(G*dy*mid)  # lift*y ; rolling moment (right wing down positive) = -sum L y
    S=np.pi*b*c0/4
    return (Lroll*2/(S*b))/0.01
rolls = []
for A in [4,6,10]:
    coarse, fine = vlm_ell_roll(A, 4, 24), vlm_ell_roll(A, 8, 48)
    rolls.append({"aspect": A, "Cl_p_4x24": coarse, "Cl_p_8x48": fine, "Cl_p_extrapolated": 2 * fine - coarse,
                  "Cl_p_lifting_line": -np.pi * A / (4 * (A + 4))})
    if json_out is None:
        print('ellroll', A, [round(coarse, 4), round(fine, 4)], -np.pi*A/(4*(A+4)))
slopes = []
for A, sweep, mach in [(2, 0, 0), (4, 0, 0), (6, 0, 0), (10, 0, 0), (6, 0, 0.6), (4, 45, 0), (4, 45, 0.7)]:
    coarse, fine = vlm_swept(A, 4, 24, sweep, mach), vlm_swept(A, 8, 48, sweep, mach)
    slopes.append({"aspect": A, "sweep_half_chord_deg": sweep, "mach": mach, "CL_alpha_4x24": coarse,
                   "CL_alpha_8x48": fine, "CL_alpha_extrapolated": 2 * fine - coarse})
    if json_out is None:
        print('lift slope', A, sweep, mach, [round(coarse, 4), round(fine, 4)], round(2 * fine - coarse, 4))
# Aerodynamic centre of the A = 8 rectangle (the chordwise-convergence claim of docs/theory.md,
# "Panels"): the 1/4-3/4 lattice puts the 2-D a.c. at c/4 at any chordwise count, so only the
# spanwise count matters; Richardson from 8 x 48 and 8 x 96 (cosine in span).
xac = [vlm_swept(8, 8, ns, with_xac=True)[1] for ns in (48, 96)]
aerodynamic_centre = {"aspect": 8, "x_ac_8x48": xac[0], "x_ac_8x96": xac[1], "x_ac_extrapolated": 2 * xac[1] - xac[0]}
if json_out is None:
    print('a.c. A 8', [round(v, 5) for v in xac], round(2 * xac[1] - xac[0], 5))
if json_out is not None:
    with open(json_out, "w") as f:
        json.dump({"source": "tests/reference/vlm_horseshoe.py", "elliptic_roll_damping": rolls,
                   "lift_slope": slopes, "aerodynamic_centre": [aerodynamic_centre]}, f, indent=1)
