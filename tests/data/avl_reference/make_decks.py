#!/usr/bin/env python3
"""Writes the AVL decks and run scripts of tests/data/avl_reference/.

The geometry numbers (MAC, reference point, lofted sections of
twisted_taper_sections.avl) are computed here, so the derivation can be read
and rerun.  Usage:  python3 make_decks.py   (writes into this script's folder)
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
D2R = math.pi / 180.0


def f(x, n=8):
    s = f"{x:.{n}f}"
    return "0." + "0" * n if s.startswith("-") and float(s) == 0.0 else s


def header(title, sref, cref, bref, xref, zref=0.0, mach=0.0):
    return (f"{title}\n"
            f"#Mach\n{f(mach,1)}\n"
            f"#IYsym  IZsym  Zsym\n0  0  0.0\n"
            f"#Sref       Cref       Bref\n{f(sref)}  {f(cref)}  {f(bref)}\n"
            f"#Xref       Yref       Zref\n{f(xref)}  {f(0)}  {f(zref)}\n"
            f"#CDp\n0.0\n")


def section(x, y, z, c, ainc, nspan=None, sspace=None, extra=""):
    s = "SECTION\n#Xle       Yle        Zle        Chord      Ainc"
    if nspan is not None:
        s += "   Nspan Sspace"
    s += f"\n{f(x)}  {f(y)}  {f(z)}  {f(c)}  {f(ainc)}"
    if nspan is not None:
        s += f"  {nspan}  {sspace}"
    s += "\n" + extra
    return s


def control(name, gain, xh, hv, sgn):
    return ("CONTROL\n#Cname    Cgain  Xhinge  HingeVec       SgnDup\n"
            f"{name}  {gain}  {xh}  {hv[0]} {hv[1]} {hv[2]}  {sgn}\n")


def surface(name, nc, cs, ns=None, ss=None, ydup=True, comp=None):
    s = f"#{'=' * 60}\nSURFACE\n{name}\n#Nchord  Cspace"
    if ns is not None:
        s += "  Nspan  Sspace"
    s += f"\n{nc}  {cs}"
    if ns is not None:
        s += f"  {ns}  {ss}"
    s += "\n"
    if comp is not None:
        s += f"COMPONENT\n{comp}\n"
    if ydup:
        s += "YDUPLICATE\n0.0\n"
    return s


def mac_trap(cr, ct, semi):
    lam = ct / cr
    mac = 2.0 / 3.0 * cr * (1 + lam + lam * lam) / (1 + lam)
    ymac = semi / 3.0 * (1 + 2 * lam) / (1 + lam)
    return mac, ymac


# Paneling (AVL's stock array limits: NVMAX = 6000 vortices, NSMAX = 400 strips)
NC_W, NS_W = 30, 80        # single wings a, b, c, f: chordwise, spanwise per half
NC_CW = 20                 # canard_wing, chordwise on both surfaces
NC_E = 30                  # wing_ttail_fin, chordwise on all surfaces

decks = {}
info = {}

# a. rectangular wing, A = 10
decks["rect_a10"] = (
    header("rect_a10: rectangular flat wing, c = 1, b = 10, A = 10", 10, 1, 10, 0.25)
    + surface("Wing", NC_W, 1.0, NS_W, 1.0)
    + section(0, 0, 0, 1, 0) + section(0, 5, 0, 1, 0))

# b. swept tapered wing, A = 8, taper 0.5, quarter-chord sweep 30 deg
b, A, lam = 10.0, 8.0, 0.5
S = b * b / A
cr = 2 * S / (b * (1 + lam)); ct = lam * cr; semi = b / 2
xtip = 0.25 * cr + semi * math.tan(30 * D2R) - 0.25 * ct
mac, ymac = mac_trap(cr, ct, semi)
xle_mac = xtip * ymac / semi
xref = xle_mac + 0.25 * mac
info["swept_a8"] = dict(S=S, cr=cr, ct=ct, xtip=xtip, mac=mac, ymac=ymac, xref=xref,
                        le_sweep=math.degrees(math.atan(xtip / semi)))
decks["swept_a8"] = (
    header("swept_a8: flat swept tapered wing, A = 8, taper 0.5, c/4 sweep 30 deg",
           S, mac, b, xref)
    + surface("Wing", NC_W, 1.0, NS_W, 1.0)
    + section(0, 0, 0, cr, 0) + section(xtip, semi, 0, ct, 0))

# c. twisted tapered wing, A = 8, taper 0.4, unswept c/4 line, Ainc 2 -> -3 deg
lam = 0.4
S = b * b / A
cr = 2 * S / (b * (1 + lam)); ct = lam * cr
xtip = 0.25 * (cr - ct)
mac, ymac = mac_trap(cr, ct, semi)
xref = 0.25 * cr            # unswept quarter-chord line: the MAC's c/4 is there too
a_r, a_t = 2.0, -3.0
info["twisted_taper"] = dict(S=S, cr=cr, ct=ct, xtip=xtip, mac=mac, ymac=ymac, xref=xref)
NS_C = NS_W
hdr_c = header("twisted_taper: flat tapered wing, A = 8, taper 0.4, unswept c/4, twist +2 -> -3 deg",
               S, mac, b, xref)
decks["twisted_taper"] = (
    hdr_c + surface("Wing", NC_W, 1.0, NS_C, 1.0)
    + section(0, 0, 0, cr, a_r) + section(xtip, semi, 0, ct, a_t))


# AVL's lofting (amake.f MAKESURF): LE point and chord interpolate linearly in the
# span fraction; the incidence is ATAN2 of the linearly interpolated c*sin(Ainc)
# and c*cos(Ainc).
def loft(F):
    c = (1 - F) * cr + F * ct
    x = (1 - F) * 0.0 + F * xtip
    chs = (1 - F) * cr * math.sin(a_r * D2R) + F * ct * math.sin(a_t * D2R)
    chc = (1 - F) * cr * math.cos(a_r * D2R) + F * ct * math.cos(a_t * D2R)
    return x, c, math.degrees(math.atan2(chs, chc))


# 11 sections at every 8th strip edge of AVL's cosine spacing (SPACER, Sspace 1.0,
# 80 strips): node k at y = semi*(1 - cos(pi*k/80))/2, so the strips are the
# same as in twisted_taper.avl.
secs = ""
info["twisted_taper_sections"] = []
for k in range(0, NS_C + 1, NS_C // 10):
    F = (1 - math.cos(math.pi * k / NS_C)) / 2
    y = semi * F
    x, c, a = loft(F)
    info["twisted_taper_sections"].append((k, y, x, c, a))
    secs += section(x, y, 0, c, a)
decks["twisted_taper_sections"] = (
    hdr_c.replace("twisted_taper:", "twisted_taper_sections:", 1)
    .replace("deg\n", "deg, 11 lofted sections\n", 1)
    + surface("Wing", NC_W, 1.0, NS_C, 1.0) + secs)

# d. canard + wing, coplanar; uniform spanwise strips of width 0.05 on both
decks["canard_wing"] = (
    header("canard_wing: coplanar canard + wing, aileron and elevator", 10, 1, 10, -0.2)
    + surface("Wing", NC_CW, 1.0)
    + section(0, 0, 0, 1, 0, 60, 0.0)
    + section(0, 3, 0, 1, 0, 40, 0.0, control("aileron", 1.0, 0.75, (0., 0., 0.), -1.0))
    + section(0, 5, 0, 1, 0, extra=control("aileron", 1.0, 0.75, (0., 0., 0.), -1.0))
    + surface("Canard", NC_CW, 1.0, 30, 0.0)
    + section(-3, 0, 0, 0.6, 0, extra=control("elevator", 1.0, 0.7, (0., 0., 0.), 1.0))
    + section(-3, 1.5, 0, 0.6, 0, extra=control("elevator", 1.0, 0.7, (0., 0., 0.), 1.0)))

# e. wing + vertical fin + T-tail.  Fin and stabilizer share COMPONENT 2, as
# avl_doc.txt asks for a T-tail: no finite vortex core between them, so the
# stabilizer end-plates the fin.  The wing is COMPONENT 1.
semi = 6.0
tle, tdi = math.tan(10 * D2R), math.tan(4 * D2R)
yb = 0.65 * semi
cw = lambda y: 1.2 + (0.6 - 1.2) * y / semi
ail = control("aileron", 1.0, 0.75, (0., 0., 0.), -1.0)
info["wing_ttail_fin"] = dict(ybreak=yb, xb=yb * tle, zb=yb * tdi, cb=cw(yb),
                              xt=semi * tle, zt=semi * tdi, mac=mac_trap(1.2, 0.6, semi)[0])
decks["wing_ttail_fin"] = (
    header("wing_ttail_fin: swept dihedral wing, vertical fin, T-tail", 10.8, 0.933, 12, 0.45)
    + surface("Wing", NC_E, 1.0, comp=1)
    + section(0, 0, 0, 1.2, 0, 32, 1.0)
    + section(yb * tle, yb, yb * tdi, cw(yb), 0, 18, 1.0, ail)
    + section(semi * tle, semi, semi * tdi, 0.6, 0, extra=ail)
    + surface("Fin", NC_E, 1.0, 20, 1.0, ydup=False, comp=2)
    + section(4.0, 0, 0.2, 1.1, 0, extra=control("rudder", 1.0, 0.7, (0., 0., 0.), 1.0))
    + section(4.6, 0, 1.8, 0.7, 0, extra=control("rudder", 1.0, 0.7, (0., 0., 0.), 1.0))
    + surface("Stab", NC_E, 1.0, 20, 1.0, comp=2)
    + section(4.6, 0, 1.8, 0.7, 0, extra=control("elevator", 1.0, 0.7, (0., 0., 0.), 1.0))
    + section(4.9, 2.0, 1.8, 0.45, 0, extra=control("elevator", 1.0, 0.7, (0., 0., 0.), 1.0)))

# f. pointed delta wing, A = 2
decks["delta_pointed"] = (
    header("delta_pointed: flat delta wing, apex at origin, c_root 1, pointed tip, A = 2",
           0.5, 2.0 / 3.0, 1.0, 0.0)
    + surface("Wing", NC_W, 1.0, NS_W, 1.0)
    + section(0, 0, 0, 1, 0) + section(1, 0.5, 0, 0, 0))

# g. rect_a10 with a CDCL profile-drag polar on both sections (AVL 3.32 reads CDCL
# only after a SECTION).  The three points (CLneg, CDneg), (CLcdmin, CDmin),
# (CLpos, CDpos) put the minimum-drag point inside the range of strip cl, so the
# strips at alpha 2..8 use both parabolas of cdcl.f.
CDCL = "CDCL\n#CL1   CD1    CL2   CD2    CL3   CD3\n-0.5  0.012  0.3  0.008  1.2  0.02\n"
decks["rect_a10_cdcl"] = (
    header("rect_a10_cdcl: rect_a10 with a CDCL profile-drag polar", 10, 1, 10, 0.25)
    + surface("Wing", NC_W, 1.0, NS_W, 1.0)
    + section(0, 0, 0, 1, 0, extra=CDCL) + section(0, 5, 0, 1, 0, extra=CDCL))

# ---- run scripts --------------------------------------------------------------
ALPHAS = {"rect_a10": [0, 2, 4, 6, 8], "swept_a8": [0, 2, 4, 6, 8],
          "wing_ttail_fin": [0, 2, 4, 6, 8], "twisted_taper": [0, 4],
          "twisted_taper_sections": [0, 4], "canard_wing": [0, 4],
          "delta_pointed": [4], "rect_a10_cdcl": [2, 4, 6, 8]}
M05 = {"rect_a10", "swept_a8"}
CORE0 = {"canard_wing": [0, 4], "wing_ttail_fin": [4]}
# Decks whose points also write SB (body-axis derivatives, 6 decimals: the CX and CZ
# derivatives give CD_alpha, which ST does not print), and are then rerun with AVL's
# viscous forces switched off (OPER option V) for the inviscid part alone.
SB = {"rect_a10_cdcl": [2, 6]}


def point(deck, tag, a, sb=False):
    out = f"A A {a}\nX\nST {deck}{tag}_a{a}.st\nFT {deck}{tag}_a{a}.ft\n"
    if sb:
        out += f"SB {deck}{tag}_a{a}.sb\n"
    return out


for deck, text in decks.items():
    with open(os.path.join(HERE, deck + ".avl"), "w") as fh:
        fh.write(text)
    run = f"LOAD {deck}.avl\nOPER\n"
    for a in ALPHAS[deck]:
        run += point(deck, "", a, a in SB.get(deck, []))
    if deck in M05:
        # M: run-case parameter menu, MN: Mach number, blank line: back to OPER
        run += "M\nMN 0.5\n\n" + point(deck, "_M05", 4) + "M\nMN 0.0\n\n"
    if deck in CORE0:
        # O: options menu, C: vortex core radius / strip width (VRCORE), 0;
        # blank line: back to OPER
        run += "O\nC 0.0\n\n"
        for a in CORE0[deck]:
            run += point(deck, "_core0", a)
    if deck in SB:
        # O: options menu, V: toggle viscous (profile) forces off; blank line: back
        run += "O\nV\n\n"
        for a in SB[deck]:
            run += point(deck, "_inviscid", a, True)
    run += "\nQUIT\n"
    with open(os.path.join(HERE, deck + ".run"), "w") as fh:
        fh.write(run)

if __name__ == "__main__":
    for k, v in info.items():
        print(k, v)
