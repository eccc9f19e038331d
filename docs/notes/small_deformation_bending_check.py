#!/usr/bin/env python3
"""Verification of docs/small_deformation_bending.md.

Small-deformation (first order in G = mu k a / E_s) steady deformation of an initially
spherical capsule in simple shear u = (k y, 0, 0): membrane law (4.5) of Pozrikidis (2001)
and bending law (4.6), m = kappa_B (B - kappa_m^R P), flat (kappa_m^R = 0) or spherical
(kappa_m^R = 1/a) reference, transverse shear (3.10), traction jump (3.9).

Run:  python3 docs/notes/small_deformation_bending_check.py
Prints one PASS/FAIL line per check, exits 1 if any check fails.

Checks
  A  membrane law: code coefficients = paper (4.3)+(4.5); small-strain moduli G_s = E_s/3, K_s = E_s
  B  linearised loads of a 3D (non-axisymmetric) l = 2 displacement, computed from the paper's
     Cartesian definitions (F^S, V^2, tau (4.3), B, m (4.6), q (3.10), Delta f (3.9)) in exact
     rational arithmetic (truncated Taylor jets at surface points), for both bending references
  C  Stokes flows (sympy): torque-free rigid sphere in shear and its traction; Lamb solution for
     l = 2 and the surface mobility (A, B, C, D) of docs/bending_mode_theory.md
  D  steady tank-treading kinematics: co-rotational surface velocity of a stationary l = 2 field
  E  first-order steady solution: D = 25 G / [4 (1 + 24 kappa_hat)], theta = 45 deg, table
  F  end-to-end: the full linear steady problem solved with Lamb fields (no mobility matrix),
     compared with the matrix solution; O(G) inclination angle
  G  regression limits: bending-only l = 2 rate 72/35 (lambda = 1), Taylor drop D,
     Chaffey-Brenner drop angle, bending-only membrane (E_s = 0) in shear
"""
import itertools
import sys
import time
from fractions import Fraction as Fr

import sympy as sp

FAILED = []


def check(name, ok, detail=""):
    ok = bool(ok)
    print(("PASS" if ok else "FAIL") + ": " + name + (("  [" + detail + "]") if detail else ""))
    if not ok:
        FAILED.append(name)


def iszero(e):
    return sp.simplify(sp.sympify(e)) == 0


T0 = time.time()
lam, kh, G, Ca = sp.symbols('lambda kappa_hat G Ca', positive=True)
mu, a, k, Es, kB = sp.symbols('mu a k E_s kappa_B', positive=True)

# =====================================================================================
# A. Membrane law (4.5) and the code's coefficients
# =====================================================================================
l1, l2, e1, e2, t = sp.symbols('lambda_1 lambda_2 e_1 e_2 t')
J = l1 * l2
L1, L2 = sp.log(J), (l1**2 + l2**2) / 2 - 1
W = Es / 3 * (-L1 + L2 + L1**2)
Lam1, Lam2 = sp.symbols('Lambda_1 Lambda_2')
Wl = Es / 3 * (-Lam1 + Lam2 + Lam1**2)
W1 = sp.diff(Wl, Lam1).subs({Lam1: L1, Lam2: L2})
W2 = sp.diff(Wl, Lam2).subs({Lam1: L1, Lam2: L2})
tau1_paper = (W1 + W2 * l1**2) / J          # (4.3): tau = (1/h_S)(W_1 P + W_2 V^2), h_S = J
Gs_code = Es / 3
a_code, b_code = Gs_code * (2 * L1 - 1) / J, Gs_code / J   # common/membrane_laws.cpp
check("A1 code coefficients a P + b V^2 equal the paper's (4.3) with (4.5)",
      iszero(tau1_paper - (a_code + b_code * l1**2)))
ser = sp.series(tau1_paper.subs({l1: 1 + t * e1, l2: 1 + t * e2}), t, 0, 2).removeO().subs(t, 1)
check("A2 small strain: tau_1 = (E_s/3)(4 e_1 + 2 e_2)", iszero(ser - Es / 3 * (4 * e1 + 2 * e2)))
tau2 = ser.subs({e1: e2, e2: e1}, simultaneous=True)
check("A3 moduli: (tau_1+tau_2)/2 = K_s (e_1+e_2) with K_s = E_s; tau_1-tau_2 = 2 G_s (e_1-e_2) with G_s = E_s/3",
      iszero((ser + tau2) / 2 - Es * (e1 + e2)) and iszero(ser - tau2 - 2 * Es / 3 * (e1 - e2)))
# the linear tension tensor then is tau = 2 G_s e + (K_s - G_s) tr(e) P, the form used in bending_mode_theory.md section 8
Ks, Gsm = Es, Es / 3

# =====================================================================================
# B. Linearised membrane loads, 3D, exact rational Taylor jets
# =====================================================================================


class Jet:
    """Truncated Taylor polynomial in (du, dv) to total degree p, at most linear in (eps, eta)."""
    __slots__ = ('c', 'p')

    def __init__(s, c, p):
        s.c = {kk: v for kk, v in c.items() if v != 0 and kk[0] + kk[1] <= p}
        s.p = p

    @staticmethod
    def const(v, p=99):
        return Jet({(0, 0, 0, 0): Fr(v)}, p)

    def __add__(s, o):
        if not isinstance(o, Jet):
            o = Jet.const(o)
        c = dict(s.c)
        for kk, v in o.c.items():
            c[kk] = c.get(kk, 0) + v
        return Jet(c, min(s.p, o.p))
    __radd__ = __add__

    def __neg__(s):
        return Jet({kk: -v for kk, v in s.c.items()}, s.p)

    def __sub__(s, o):
        return s + (-o)

    def __rsub__(s, o):
        return (-s) + o

    def __mul__(s, o):
        if not isinstance(o, Jet):
            o = Fr(o)
            return Jet({kk: v * o for kk, v in s.c.items()}, s.p)
        p = min(s.p, o.p)
        c = {}
        for k1, v1 in s.c.items():
            for k2, v2 in o.c.items():
                e, h = k1[2] + k2[2], k1[3] + k2[3]
                if e + h > 1 or k1[0] + k2[0] + k1[1] + k2[1] > p:
                    continue
                kk = (k1[0] + k2[0], k1[1] + k2[1], e, h)
                c[kk] = c.get(kk, 0) + v1 * v2
        return Jet(c, p)
    __rmul__ = __mul__

    def d(s, var):
        c = {}
        for kk, v in s.c.items():
            if kk[var] > 0:
                k2 = list(kk)
                k2[var] -= 1
                c[tuple(k2)] = c.get(tuple(k2), 0) + v * kk[var]
        return Jet(c, s.p - 1)      # one order of validity is lost

    def c0(s):
        return s.c.get((0, 0, 0, 0), Fr(0))

    def _series(s, coef):
        c0 = s.c0()
        dd = (s - c0) * (Fr(1) / c0)
        out, pw = Jet.const(coef(0), s.p), Jet.const(1, s.p)
        for n in range(1, s.p + 3):
            pw = pw * dd
            out = out + pw * coef(n)
        return out, c0

    def inv(s):
        out, c0 = s._series(lambda n: (-1)**n)
        return out * (Fr(1) / c0)

    def sqrt(s, root):
        assert root * root == s.c0()

        def b(n):
            r = Fr(1)
            for i in range(n):
                r *= (Fr(1, 2) - i) / (i + 1)
            return r
        return s._series(b)[0] * root

    def log1(s):
        assert s.c0() == 1
        return s._series(lambda n: Fr(0) if n == 0 else Fr((-1)**(n + 1), n))[0]

    def coef(s, e=0, h=0):
        return s.c.get((0, 0, e, h), Fr(0))


def jdot(A, B):
    return sum((A[i] * B[i] for i in range(3)), Jet.const(0))


def jcross(A, B):
    return [A[1] * B[2] - A[2] * B[1], A[2] * B[0] - A[0] * B[2], A[0] * B[1] - A[1] * B[0]]


def membrane_loads(u0, v0, a_, Es_, kB_, kR_, harm, law='code'):
    """Traction jump (3.9) at the surface point with stereographic coordinates (u0, v0) of the
    material displacement w = a [eps Y e_r + eta grad_Omega Y] of the sphere of radius a_, to first
    order in (eps, eta). Reference sphere = stress-free elastic reference; bending (4.6) with
    reference curvature kR_. Returns (df, q, m, base) jets; coefficient (e, h) = d/d(eps, eta)."""
    ORD = 4      # Delta f needs 4 derivatives of the position
    u = Jet({(0, 0, 0, 0): Fr(u0), (1, 0, 0, 0): Fr(1)}, ORD)
    v = Jet({(0, 0, 0, 0): Fr(v0), (0, 1, 0, 0): Fr(1)}, ORD)
    eps = Jet({(0, 0, 1, 0): Fr(1)}, ORD)
    eta = Jet({(0, 0, 0, 1): Fr(1)}, ORD)
    Di = (1 + u * u + v * v).inv()
    er = [2 * u * Di, 2 * v * Di, (1 - u * u - v * v) * Di]      # unit normal of the sphere (rational chart)
    if harm == 's':   # Y_s = n_x n_y
        Y = er[0] * er[1]
        gH = [er[1], er[0], Jet.const(0)]
    else:             # Y_c = (n_x^2 - n_y^2)/2
        Y = (er[0] * er[0] - er[1] * er[1]) * Fr(1, 2)
        gH = [er[0], -er[1], Jet.const(0)]
    gY = [gH[i] - 2 * Y * er[i] for i in range(3)]               # grad_Omega Y = P . grad H on r = 1
    X = [er[i] * a_ for i in range(3)]
    x = [X[i] + (eps * Y * er[i] + eta * gY[i]) * a_ for i in range(3)]
    Xa = [[X[i].d(al) for i in range(3)] for al in range(2)]
    xa = [[x[i].d(al) for i in range(3)] for al in range(2)]

    def inv2(M):
        det = M[0][0] * M[1][1] - M[0][1] * M[1][0]
        di = det.inv()
        return [[M[1][1] * di, -M[0][1] * di], [-M[1][0] * di, M[0][0] * di]], det
    Gi, detG = inv2([[jdot(Xa[p], Xa[q]) for q in range(2)] for p in range(2)])
    gi, detg = inv2([[jdot(xa[p], xa[q]) for q in range(2)] for p in range(2)])
    aup = [[gi[al][0] * xa[0][i] + gi[al][1] * xa[1][i] for i in range(3)] for al in range(2)]  # a^alpha
    N = jcross(xa[0], xa[1])
    n = [N[i] * jdot(N, N).sqrt(Fr(4) * a_ * a_ / (1 + Fr(u0)**2 + Fr(v0)**2)**2).inv() for i in range(3)]
    P = [[(1 if i == j else 0) - n[i] * n[j] for j in range(3)] for i in range(3)]
    # F^S = x_alpha A^alpha (A^alpha: reference dual basis), V^2 = F^S F^S^T = G^{ab} x_a x_b  (4.1)-(4.2)
    V2 = [[sum((Gi[p][q] * xa[p][i] * xa[q][j] for p in range(2) for q in range(2)), Jet.const(0))
           for j in range(3)] for i in range(3)]
    Jj = (detg * detG.inv()).sqrt(Fr(1))
    L1j = Jj.log1()
    if law == 'code':      # common/membrane_laws.cpp
        ac, bc = (Es_ / 3) * (2 * L1j - 1) * Jj.inv(), Jj.inv() * (Es_ / 3)
    else:                  # paper (4.3) with W of (4.5): W_1 = (E/3)(2 L1 - 1), W_2 = E/3
        ac, bc = Jj.inv() * ((2 * L1j - 1) * (Es_ / 3)), Jj.inv() * (Es_ / 3)
    tau = [[ac * P[i][j] + bc * V2[i][j] for j in range(3)] for i in range(3)]

    def sdiv(T):           # (P . grad) . T = sum_alpha a^alpha_k d_alpha T_kj
        return [sum((aup[al][kk] * T[kk][j].d(al) for al in range(2) for kk in range(3)), Jet.const(0))
                for j in range(3)]
    B = [[sum((aup[al][i] * n[j].d(al) for al in range(2)), Jet.const(0)) for j in range(3)] for i in range(3)]
    m = [[(B[i][j] - P[i][j] * kR_) * kB_ for j in range(3)] for i in range(3)]        # (4.6)
    dm = sdiv(m)
    q = [sum((dm[l] * P[l][j] for l in range(3)), Jet.const(0)) for j in range(3)]       # (3.10)
    Tt = [[tau[kk][j] + q[kk] * n[j] for j in range(3)] for kk in range(3)]
    df = [-c for c in sdiv(Tt)]                                                          # (3.9)
    base = dict(n=[c.c0() for c in er], Y=Y.c0(), gY=[c.coef() for c in gY])
    return df, q, m, base


def predicted_F(e, h, a_, Es_, kB_, tangential_bending=True):
    """(F_n, F_t) of docs/small_deformation_bending.md eq. (L): load = F_n Y n + F_t grad_Omega Y."""
    K_, G_ = Es_, Es_ / 3
    Fn = 2 * K_ / a_ * (2 * e - 6 * h) + 24 * kB_ * e / a_**3
    Ft = (-2 * K_ * e + (6 * K_ + 4 * G_) * h) / a_ - (4 * kB_ * e / a_**3 if tangential_bending else 0)
    return Fn, Ft


pts = [(Fr(1, 3), Fr(-2, 5)), (Fr(-3, 4), Fr(1, 7)), (Fr(2, 1), Fr(5, 3))]
a_, Es_, kB_ = Fr(3, 2), Fr(7, 5), Fr(2, 9)
okB1 = okB2 = okB3 = okB4 = okneg = True
for (u0, v0), harm, kR_ in itertools.product(pts, 'sc', (Fr(0), 1 / a_, Fr(5, 7))):
    df, q, m, b = membrane_loads(u0, v0, a_, Es_, kB_, kR_, harm)
    okB1 &= all(c.c0() == 0 for c in df) and all(c.c0() == 0 for c in q)
    if kR_ == 0:   # the flat reference: the sphere carries m = kappa_B P / a
        Pn = [[(1 if i == j else 0) - b['n'][i] * b['n'][j] for j in range(3)] for i in range(3)]
        okB2 &= all(m[i][j].c0() == kB_ / a_ * Pn[i][j] for i in range(3) for j in range(3))
    for e, h in ((1, 0), (0, 1)):
        Fn, Ft = predicted_F(e, h, a_, Es_, kB_)
        okB3 &= all(df[i].coef(e, h) == Fn * b['Y'] * b['n'][i] + Ft * b['gY'][i] for i in range(3))
        qp = [kB_ * 4 / a_**2 * e * b['gY'][i] for i in range(3)]     # q = 2 kappa_B grad_s kappa_m
        okB4 &= all(q[i].coef(e, h) == qp[i] for i in range(3))
        Fn0, Ft0 = predicted_F(e, h, a_, Es_, kB_, tangential_bending=False)
        if e == 1:
            okneg &= all(df[i].coef(e, h) == Fn0 * b['Y'] * b['n'][i] + Ft0 * b['gY'][i] for i in range(3))
check("B1 base state (sphere = elastic reference): Delta f = 0 and q = 0, for kappa_m^R = 0, 1/a, 5/7", okB1)
check("B2 flat reference: the sphere carries m = kappa_B P / a (nonzero), yet no load (B1)", okB2)
check("B3 linear load of w = a[eps Y e_r + eta grad_Omega Y], Y = n_x n_y and (n_x^2-n_y^2)/2, 3 points, "
      "3 reference curvatures: F_n = (2K/a)(2 eps - 6 eta) + 24 kB eps/a^3, "
      "F_t = [-2K eps + (6K+4G) eta]/a - 4 kB eps/a^3 (exact rationals; independent of kappa_m^R)", okB3)
check("B4 transverse shear q = 4 kappa_B eps grad_Omega Y / a^2 (= 2 kappa_B grad_s kappa_m), no eta part", okB4)
check("B5 negative control: dropping the tangential bending load -B.q contradicts the computed load", not okneg)
df1, _, _, b1 = membrane_loads(pts[0][0], pts[0][1], a_, Es_, kB_, Fr(0), 's', law='paper')
Fn, Ft = predicted_F(0, 1, a_, Es_, kB_)
check("B6 same load with the paper's form tau = (1/h_S)(W_1 P + W_2 V^2)",
      all(df1[i].coef(0, 1) == Fn * b1['Y'] * b1['n'][i] + Ft * b1['gY'][i] for i in range(3)))

# =====================================================================================
# C. Stokes flows (sympy, Cartesian)
# =====================================================================================
x, y, z = sp.symbols('x y z', real=True)
Xv = sp.Matrix([x, y, z])
r2 = x**2 + y**2 + z**2
r = sp.sqrt(r2)
V3 = (x, y, z)


def grad(f):
    return sp.Matrix([sp.diff(f, v) for v in V3])


def lap(f):
    return sum(sp.diff(f, v, 2) for v in V3)


def divv(u):
    return sum(sp.diff(u[i], v) for i, v in enumerate(V3))


def stokes_ok(u, p, m_):
    return iszero(divv(u)) and all(iszero(m_ * lap(u[i]) - sp.diff(p, v)) for i, v in enumerate(V3))


def traction(u, p, m_):   # e_r . sigma
    Jm = sp.Matrix(3, 3, lambda i, j: sp.diff(u[j], V3[i]))
    return ((Xv.T * (-p * sp.eye(3) + m_ * (Jm + Jm.T))).T) / r


Emat = k / 2 * sp.Matrix([[0, 1, 0], [1, 0, 0], [0, 0, 0]])
omega = sp.Matrix([0, 0, -k / 2])
uinf = sp.Matrix([k * y, 0, 0])
check("C0 u_inf = E.x + omega x x with E = (k/2)(e_x e_y + e_y e_x), omega = -(k/2) e_z",
      iszero((Emat * Xv + omega.cross(Xv) - uinf).norm()))
xEx = (Xv.T * Emat * Xv)[0]
u_rig = uinf - Emat * Xv * a**5 / r**5 - sp.Rational(5, 2) * Xv * xEx * (a**3 / r**5 - a**5 / r**7)
p_rig = -5 * mu * a**3 * xEx / r**5
u_in0 = omega.cross(Xv)
on_sphere = {z: sp.sqrt(a**2 - x**2 - y**2)}
check("C1 rigid sphere in shear: exterior flow satisfies Stokes; interior rigid rotation too",
      stokes_ok(u_rig, p_rig, mu) and stokes_ok(u_in0, 0, lam * mu))
check("C2 no slip: u = omega x x on r = a (free rotation with the vorticity)",
      iszero(((u_rig - u_in0).subs(on_sphere)).norm()))
check("C3 disturbance decays: r^2 |u - u_inf| bounded as r -> infinity",
      all(sp.limit(((u_rig - uinf)[i] * r2).subs({x: 2 * t / 7, y: 3 * t / 7, z: 6 * t / 7}), t, sp.oo).is_finite
          for i in range(3)))
nvec = Xv / r
Ys = x * y / r2
gYs = r * grad(Ys)                          # grad_Omega of the degree-0 extension
fjump0 = traction(u_rig, p_rig, mu) - traction(u_in0, 0, lam * mu)
pred0 = 5 * mu * k * (Ys * nvec + gYs / 2)
check("C4 traction jump of the rigid-sphere flow: f1 - f2 = 5 mu E.n = 5 mu k [Y_s n + (1/2) grad_Omega Y_s] on r = a",
      iszero(((fjump0 - pred0).subs(on_sphere)).norm())
      and iszero(((5 * mu * Emat * nvec - pred0).subs(on_sphere)).norm()))
th, ph = sp.symbols('theta phi', real=True)
sph = {x: a * sp.sin(th) * sp.cos(ph), y: a * sp.sin(th) * sp.sin(ph), z: a * sp.cos(th)}
torque = [sp.integrate(sp.integrate(sp.simplify((Xv.cross(pred0))[i].subs(sph)) * a**2 * sp.sin(th),
                                    (ph, 0, 2 * sp.pi)), (th, 0, sp.pi)) for i in range(3)]
check("C5 the rigid sphere is torque-free (integral of x x Delta f over r = a vanishes)", all(iszero(tq) for tq in torque))

# Lamb solution, l = 2, for both harmonics; mobility closed forms (bending_mode_theory.md, section 0)
Nl = 3 * (2 * lam + 3) * (19 * lam + 16)
A2, B2, C2, D2 = 30 * (1 + lam) / Nl, 18 * (2 + 3 * lam) / Nl, 3 * (2 + 3 * lam) / Nl, (36 + 39 * lam) / Nl
Mob = sp.Matrix([[A2, B2], [C2, D2]])


def lamb(H, n, m_, tag):
    Pc, Fc = sp.symbols('P_' + tag + ' Phi_' + tag)
    p = Pc * H
    u = grad(Fc * H) + sp.Rational(n + 3) / (2 * m_ * (n + 1) * (2 * n + 3)) * r2 * grad(p) \
        - sp.Rational(n) / (m_ * (n + 1) * (2 * n + 3)) * Xv * p
    return u, p, (Pc, Fc)


Hs, Hc = x * y, (x**2 - y**2) / 2
FIELDS = {}
okC6 = True
for name, H in (('s', Hs), ('c', Hc)):
    ui, pi_, ci = lamb(H, 2, lam * mu, 'i' + name)
    ue, pe, ce = lamb(H / r**5, -3, mu, 'e' + name)
    okC6 &= stokes_ok(ui, pi_, lam * mu) and stokes_ok(ue, pe, mu)
    FIELDS[name] = (ui, pi_, ci, ue, pe, ce, H)
check("C6 l = 2 Lamb fields (interior n = 2, exterior n = -3; H = xy, (x^2-y^2)/2) satisfy Stokes", okC6)

Fn_, Ft_, U_, V_ = sp.symbols('F_n F_t U V')
pt0 = (sp.Rational(2, 7), sp.Rational(3, 7), sp.Rational(6, 7))
okC7 = True
for name in 'sc':
    ui, pi_, ci, ue, pe, ce, H = FIELDS[name]
    s0 = dict(zip(V3, pt0))
    er0 = sp.Matrix(pt0)
    Y0 = H.subs(s0)
    g0 = grad(H).subs(s0)
    g0 = g0 - 2 * Y0 * er0
    eqs = []
    for u in (ui, ue):
        uu = u.subs(s0)
        eqs += [er0.dot(uu) - U_ * Y0, g0.dot(uu) - V_ * g0.dot(g0)]
    dfj = (traction(ue, pe, mu) - traction(ui, pi_, lam * mu)).subs(s0)
    eqs += [er0.dot(dfj) - Fn_ * Y0, g0.dot(dfj) - Ft_ * g0.dot(g0)]
    so = sp.solve(eqs, [U_, V_, *ci, *ce], dict=True)[0]
    okC7 &= iszero(so[U_] + (A2 * Fn_ + B2 * Ft_) / mu) and iszero(so[V_] + (C2 * Fn_ + D2 * Ft_) / mu)
check("C7 surface mobility at r = 1: U = -(a/mu)(A F_n + B F_t), V = -(a/mu)(C F_n + D F_t), "
      "A = 30(1+l)/N, B = 18(2+3l)/N, C = 3(2+3l)/N, D = (36+39l)/N, N = 3(2l+3)(19l+16)", okC7)

# =====================================================================================
# D. Steady tank-treading kinematics
# =====================================================================================
eps_, eta_ = sp.symbols('epsilon eta')
Yc = (x**2 - y**2) / (2 * r2)
gYc = r * grad(Yc)
er = Xv / r
w_s = a * (eps_ * Ys * er + eta_ * gYs)
w_c = a * (eps_ * Yc * er + eta_ * gYc)


def corot(w):   # (omega x xi) . grad w - omega x w
    ox = omega.cross(Xv)
    Jw = sp.Matrix(3, 3, lambda i, j: sp.diff(w[i], V3[j]))
    return Jw * ox - omega.cross(w)


check("D1 stationary field carried by the tank-treading membrane: D_t w_s = -a k [eps Y_c e_r + eta grad_Omega Y_c]",
      iszero(((corot(w_s) + a * k * (eps_ * Yc * er + eta_ * gYc)).subs(on_sphere)).norm()))
check("D2 and D_t w_c = +a k [eps Y_s e_r + eta grad_Omega Y_s]",
      iszero(((corot(w_c) - a * k * (eps_ * Ys * er + eta_ * gYs)).subs(on_sphere)).norm()))
# symmetry behind "only the rotation makes the Y_c part at O(G^2)": rotation by 90 deg about z
Q90 = sp.Matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
Xq = Q90.T * Xv
check("D3 90-degree rotation about z: E -> -E, omega -> omega, Y_s -> -Y_s, Y_c -> -Y_c",
      iszero((Q90 * Emat * Q90.T + Emat).norm()) and iszero((Q90 * omega - omega).norm())
      and iszero(Ys.subs(dict(zip(V3, Xq)), simultaneous=True) + Ys)
      and iszero(Yc.subs(dict(zip(V3, Xq)), simultaneous=True) + Yc))

# =====================================================================================
# E. First-order steady solution
# =====================================================================================
# dimensionless stiffness: load (F_n, F_t) = (E_s/a) Kmat (eps, eta) with kappa_hat = kappa_B/(a^2 E_s)
Kmat = sp.Matrix([[4 + 24 * kh, -12], [-2 - 4 * kh, sp.Rational(22, 3)]])
fn1, ft1 = predicted_F(1, 0, a, Es, kh * a**2 * Es)
fn2, ft2 = predicted_F(0, 1, a, Es, kh * a**2 * Es)
check("E0 stiffness matrix K (units E_s/a) from the loads of B3",
      iszero((Kmat - sp.Matrix([[fn1, fn2], [ft1, ft2]]) * a / Es).norm()))
frig = sp.Matrix([5, sp.Rational(5, 2)])      # rigid-sphere traction jump / (mu k), check C4
v1 = sp.simplify(G * Kmat.inv() * frig)       # O(G): elastic + bending load balances the rigid-sphere traction
D1 = sp.simplify(v1[0] / 2)
check("E1 eps_s = 25 G / [2 (1 + 24 kappa_hat)], eta_s = 15 G (1 + 4 kappa_hat) / [4 (1 + 24 kappa_hat)]",
      iszero(v1[0] - 25 * G / (2 * (1 + 24 * kh))) and iszero(v1[1] - 15 * G * (1 + 4 * kh) / (4 * (1 + 24 * kh))))
es_, ec_, phv = sp.symbols('epsilon_s epsilon_c varphi', real=True)
rtrace = 1 + (es_ * sp.sin(2 * phv) + ec_ * sp.cos(2 * phv)) / 2   # z = 0 trace of r = a(1 + eps_s Y_s + eps_c Y_c)
amp = sp.sqrt(es_**2 + ec_**2)
phimax = sp.pi / 4 - sp.atan(ec_ / es_) / 2
check("E2 trace z = 0: r = a[1 + (1/2) hypot(eps_s, eps_c) sin(2 phi + delta)]: D_xy = hypot/2 (exact for this shape), "
      "max at theta = pi/4 - atan(eps_c/eps_s)/2",
      iszero(sp.expand_trig(rtrace.subs({es_: 3, ec_: 1}) - 1 - sp.sqrt(10) / 2
                            * sp.sin(2 * phv + sp.atan(sp.Rational(1, 3)))))
      and iszero(((rtrace.subs(phv, phimax) - 1) - amp / 2).subs({es_: 3, ec_: 1}))
      and iszero(sp.diff(rtrace, phv).subs(phv, phimax).subs({es_: 3, ec_: 1})))
check("E3 D = 25 G / [4 (1 + 24 kappa_hat)] (first order in G), the same for kappa_m^R = 0 and 1/a (B3)",
      iszero(D1 - 25 * G / (4 * (1 + 24 * kh))))
check("E4 no bending: D = (25/4) G (Barthes-Biesel & Rallison 1981); lambda does not enter at this order",
      iszero(D1.subs(kh, 0) - sp.Rational(25, 4) * G) and lam not in D1.free_symbols)
Kfree = sp.Matrix([[4 + 24 * kh, -12], [-2, sp.Rational(22, 3)]])   # without the tangential load -B.q
Dnot = sp.simplify((G * Kfree.inv() * frig)[0] / 2)
check("E5 without the tangential bending load the result would be 25 G / [4 (1 + 33 kappa_hat)]",
      iszero(Dnot - 25 * G / (4 * (1 + 33 * kh))))
Kg, Gg = sp.symbols('K_s G_s', positive=True)
Kgen = sp.Matrix([[4 * Kg + 24 * kB / a**2, -12 * Kg], [-2 * Kg - 4 * kB / a**2, 6 * Kg + 4 * Gg]])
Dgen = sp.simplify((mu * k * a * Kgen.inv() * frig)[0] / 2)
check("E6 general moduli: D = (5 mu k a/8)(1/K_s + 3/G_s) / [1 + 6 (kB/a^2)(1/K_s + 1/G_s)]",
      iszero(Dgen - sp.Rational(5, 8) * mu * k * a * (1 / Kg + 3 / Gg) / (1 + 6 * kB / a**2 * (1 / Kg + 1 / Gg))))
table = {sp.Rational(0): sp.Rational(25, 4), sp.Rational(1, 100): sp.Rational(625, 124),
         sp.Rational(3, 80): sp.Rational(125, 38), sp.Rational(1, 10): sp.Rational(125, 68)}
check("E7 table D/G at kappa_hat = 0, 0.01, 0.0375, 0.1: 25/4, 625/124, 125/38, 125/68",
      all(iszero(D1.subs(kh, kv) / G - val) for kv, val in table.items()))
for kv, val in table.items():
    print("      kappa_hat = %-7s D/G = %-8s = %.6f" % (kv, val, float(val)))

# =====================================================================================
# F. The full linear steady problem by Lamb fields; O(G) inclination
# =====================================================================================
# units a = mu = k = 1, E_s = 1/G, kappa_B = kappa_hat/G. Unknowns: Lamb coefficients of both
# harmonics inside/outside, (eps, eta) of both harmonics, interior pressure constant.
S = Mob * Kmat
vs_lin = G * (S * S + G**2 * sp.eye(2)).inv() * S * Mob * frig     # matrix solution (section 5 of the note)
vc_lin = G * S.inv() * vs_lin


def lamb_steady(lv, kv, Gv):
    sub = {lam: lv, mu: 1, k: 1, a: 1}
    esv, etv, ecv, eqv, p0 = sp.symbols('e_s h_s e_c h_c p_0')
    amps = {'s': (esv, etv), 'c': (ecv, eqv)}
    Ysf, Ycf = Hs, Hc   # on r = 1
    unknowns = [esv, etv, ecv, eqv, p0]
    u_e = u_rig.subs(sub)
    p_e = p_rig.subs(sub)
    u_i = u_in0.subs(sub)
    p_i = p0
    load = sp.zeros(3, 1)
    for name in 'sc':
        ui, pi_, ci, ue, pe, ce, H = FIELDS[name]
        u_i += ui.subs(sub)
        p_i += pi_.subs(sub)
        u_e += ue.subs(sub)
        p_e += pe.subs(sub)
        unknowns += [*ci, *ce]
        gH = grad(H) - 2 * H * Xv       # grad_Omega on r = 1
        Fv = (1 / Gv) * Kmat.subs(kh, kv) * sp.Matrix(amps[name])
        load += Fv[0] * H * Xv + Fv[1] * gH
    gYs1, gYc1 = grad(Hs) - 2 * Hs * Xv, grad(Hc) - 2 * Hc * Xv
    us = omega.subs(k, 1).cross(Xv) + (ecv * Ysf - esv * Ycf) * Xv + (eqv * gYs1 - etv * gYc1)   # D1, D2
    jump = traction(u_e, p_e, 1) - traction(u_i, p_i, lv)
    eqs = []
    for ptv in [(sp.Rational(2, 7), sp.Rational(3, 7), sp.Rational(6, 7)), (sp.Rational(1, 3), sp.Rational(-2, 3), sp.Rational(2, 3)),
                (sp.Rational(-4, 9), sp.Rational(4, 9), sp.Rational(7, 9)), (sp.Rational(6, 7), sp.Rational(2, 7), sp.Rational(-3, 7))]:
        s0 = dict(zip(V3, ptv))
        eqs += list((u_e - us).subs(s0)) + list((u_i - us).subs(s0)) + list((jump - load).subs(s0))
    sol = sp.solve(eqs, unknowns, dict=True)
    assert len(sol) == 1
    return sol[0], (esv, etv, ecv, eqv, p0)


okF1 = True
for lv, kv, Gv in ((1, 0, sp.Rational(1, 20)), (5, sp.Rational(1, 10), sp.Rational(1, 5)), (sp.Rational(1, 3), sp.Rational(3, 80), sp.Rational(1, 7))):
    sol, (esv, etv, ecv, eqv, p0) = lamb_steady(sp.sympify(lv), kv, Gv)
    sv = {lam: lv, kh: kv, G: Gv}
    okF1 &= iszero(sol[esv] - vs_lin[0].subs(sv)) and iszero(sol[etv] - vs_lin[1].subs(sv)) \
        and iszero(sol[ecv] - vc_lin[0].subs(sv)) and iszero(sol[eqv] - vc_lin[1].subs(sv)) and iszero(sol[p0])
check("F1 Lamb-field solution of the linear steady problem (rigid-sphere flow + l = 2 disturbances, surface "
      "velocity omega x x + D_t w, jump = load) equals v_s = G (S^2 + G^2)^-1 S M f, v_c = G S^-1 v_s, S = M K "
      "(lambda, kappa_hat, G) = (1,0,1/20), (5,1/10,1/5), (1/3,3/80,1/7)", okF1)
v_s_lead = sp.Matrix([sp.simplify(sp.limit(sp.simplify(c / G), G, 0)) for c in vs_lin])
check("F2 G -> 0 limit of the linear steady problem reproduces E1 (quasi-static first order)",
      iszero((v_s_lead - v1 / G).norm()))
ratio = sp.simplify(sp.limit(sp.simplify(vc_lin[0] / vs_lin[0] / G), G, 0))
theta1 = sp.simplify(-ratio / 2)
th1_pred = -(209 * lam + 276 + (144 - 54 * lam) * kh) / (80 * (1 + 24 * kh))
check("F3 inclination: theta = pi/4 + theta_1 G + O(G^2), theta_1 = -[209 lambda + 276 + (144 - 54 lambda) kappa_hat] "
      "/ [80 (1 + 24 kappa_hat)] (radians)", iszero(theta1 - th1_pred))
check("F4 theta_1 without bending: -(209 lambda + 276)/80; lambda = 1: -97/16 rad = -347.4 deg per unit G",
      iszero(theta1.subs(kh, 0) + (209 * lam + 276) / 80) and iszero(theta1.subs({kh: 0, lam: 1}) + sp.Rational(97, 16)))
rates = S.subs({lam: 1, kh: 0}).eigenvals()
check("F5 consistency with bending_mode_theory.md section 8: at kappa_hat = 0, lambda = 1 the rates of S are "
      "(43 -+ sqrt(1177))/105 E_s/(mu a)",
      set(sp.nsimplify(sp.simplify(e)) for e in rates) == {(43 - sp.sqrt(1177)) / 105, (43 + sp.sqrt(1177)) / 105})

# =====================================================================================
# G. Regression limits
# =====================================================================================
s2b = sp.simplify((Mob * sp.Matrix([24, -4]))[0])      # bending load per eps, units kappa_B/a^3
check("G1 bending-only l = 2 relaxation rate (A F_n + B F_t)/mu = 24(7 lambda+8)/[(2 lambda+3)(19 lambda+16)] "
      "kappa_B/(mu a^3); 72/35 at lambda = 1, 344/481 at lambda = 5",
      iszero(s2b - 24 * (7 * lam + 8) / ((2 * lam + 3) * (19 * lam + 16)))
      and s2b.subs(lam, 1) == sp.Rational(72, 35) and s2b.subs(lam, 5) == sp.Rational(344, 481))


def drop_like(Fn_per_eps, Ft_per_eps, c):
    """Interface whose load depends on the shape only, load = c (F_n, F_t) eps (units mu k); the tangential
    surface velocity is free, the radial one obeys the steady kinematics of D1/D2 (as for any material or
    fluid interface). Returns (eps_s, eps_c)."""
    es, ec = sp.symbols('es ec')
    Ur = lambda F: -(A2 * F[0] + B2 * F[1])         # radial velocity / (a k) for a jump F (units mu k)
    eq1 = sp.Eq(ec, Ur([c * Fn_per_eps * es - 5, c * Ft_per_eps * es - sp.Rational(5, 2)]))
    eq2 = sp.Eq(-es, Ur([c * Fn_per_eps * ec, c * Ft_per_eps * ec]))
    so = sp.solve([eq1, eq2], [es, ec], dict=True)[0]
    return so[es], so[ec]


es_d, ec_d = drop_like(4, 0, 1 / Ca)                # drop: Delta f = 2 gamma kappa_m n, F_n = 4 gamma eps / a
Dd = sp.limit(es_d / 2 / Ca, Ca, 0)
thd = sp.limit(-(ec_d / es_d) / 2 / Ca, Ca, 0)
check("G2 drop, same machinery: Taylor D = (19 lambda + 16)/(16 lambda + 16) Ca", iszero(Dd - (19 * lam + 16) / (16 * (lam + 1))))
check("G3 drop: Chaffey-Brenner theta = pi/4 - (2 lambda + 3)(19 lambda + 16) Ca / [80 (lambda + 1)]",
      iszero(thd + (2 * lam + 3) * (19 * lam + 16) / (80 * (lam + 1))))
CaB = sp.symbols('Ca_B', positive=True)           # mu k a^3 / kappa_B
es_b, ec_b = drop_like(24, -4, 1 / CaB)
DbE0 = sp.simplify(sp.limit(es_b / 2 / CaB, CaB, 0))
thbE0 = sp.simplify(sp.limit(-(ec_b / es_b) / 2 / CaB, CaB, 0))
check("G4 membrane with bending only (E_s = 0): D = 5(19 lambda + 16)/[48 (7 lambda + 8)] mu k a^3/kappa_B; "
      "35/144 at lambda = 1", iszero(DbE0 - 5 * (19 * lam + 16) / (48 * (7 * lam + 8))) and DbE0.subs(lam, 1) == sp.Rational(35, 144))
check("G5 E_s = 0: theta = pi/4 - k/(2 s_2), s_2 the bending rate of G1",
      iszero(thbE0 + 1 / (2 * s2b)))
lim_cap = sp.limit(D1 / G * kh, kh, sp.oo)          # D / (mu k a^3/kappa_B) of the capsule formula as kappa_hat -> oo
check("G6 non-uniform limit: capsule formula at kappa_hat >> 1 gives D -> (25/96) mu k a^3/kappa_B, "
      "not the E_s = 0 value 35/144 (lambda = 1): the capsule result needs G << 1 itself",
      lim_cap == sp.Rational(25, 96) and lim_cap != DbE0.subs(lam, 1))

# =====================================================================================
# INFO: the linear model at finite G against the project's level-3/4 runs (docs/paper.md)
# =====================================================================================
print("INFO linear rotating model (not a check; O(G^3) nonlinear elastic terms are missing), lambda = 1:")
print("INFO   G     kappa_hat  D_1st   D_lin   D_bendcap  theta_1st  theta_lin  theta_bendcap")
runs = [(0.05, 0, 0.2666, 29.95), (0.05, 0.01, 0.2253, 33.44), (0.05, 0.025, 0.1789, 35.59), (0.05, 0.0375, 0.1542, 36.66),
        (0.20, 0, 0.5163, 19.70), (0.20, 0.04, 0.4091, 25.02), (0.20, 0.10, 0.3197, 28.47), (0.20, 0.15, 0.2655, 30.66)]
for Gv, kv, Dnum, thnum in runs:
    sv = {lam: 1, kh: sp.nsimplify(kv), G: sp.nsimplify(Gv)}
    es, ec = float(vs_lin[0].subs(sv)), float(vc_lin[0].subs(sv))
    import math
    print("INFO   %.2f  %-9s  %.4f  %.4f  %.4f     %6.2f     %6.2f     %6.2f" % (
        Gv, kv, float(D1.subs(sv)), 0.5 * math.hypot(es, ec), Dnum,
        45 + math.degrees(float(theta1.subs(sv)) * Gv), 45 - 0.5 * math.degrees(math.atan2(ec, es)), thnum))

print("%d checks failed; %.1f s" % (len(FAILED), time.time() - T0) if FAILED else "all checks passed; %.1f s" % (time.time() - T0))
sys.exit(1 if FAILED else 0)
