#!/usr/bin/env python3
"""The Fig. 7 flight on SciPy (solve_ivp, DOP853, rtol 1e-6) against
skipjet's default call sj.simulate(sj.preset("fig7")), timed in the same
run: rounds of each in turn, the best of three kept, CPU time on both
sides. One key=value line (scripts/bench core runs it when python3-scipy
is installed).

  scipy_fig7.py SKIPJET      (the skipjet program of a build)

The model is skipjet's, written again here: U.S. Standard Atmosphere 1976
(the layers to 84.852 km geopotential; the flight stays below 80 km),
inverse-square gravity over a spherical Earth of 6371 km, drag and lift
K X on the mid-section, the kerosene ramjet with Isp from Table 1 by the
C1 bicubic Hermite patches (node slopes from the three-point parabola)
and the linear edge-cell extrapolation outside it, engine on/off at the
schedule's instants, fuel-out and ground impact as terminal events. The
scenario's numbers come from the preset through skipjet itself."""
import math
import subprocess
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

R_EARTH, G0 = 6371000.0, 9.80665
R0, RSTAR, MOL, GAMMA = 6356766.0, 8.31432, 0.0289644, 1.4
RAIR = RSTAR / MOL
HB = [0, 11000, 20000, 32000, 47000, 51000, 71000, 84852.0]
LB = [-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002]
TB, PB = [288.15], [101325.0]
for i in range(7):
    T1 = TB[i] + LB[i] * (HB[i + 1] - HB[i])
    if LB[i] == 0:
        P1 = PB[i] * math.exp(-G0 * MOL * (HB[i + 1] - HB[i]) / (RSTAR * TB[i]))
    else:
        P1 = PB[i] * (T1 / TB[i]) ** (-G0 * MOL / (RSTAR * LB[i]))
    TB.append(T1)
    PB.append(P1)


def air(z):
    """Density and speed of sound at geometric altitude z (m)."""
    h = R0 * z / (R0 + z)
    i = 0
    while i < 6 and h >= HB[i + 1]:
        i += 1
    T = TB[i] + LB[i] * (h - HB[i])
    if LB[i] == 0:
        p = PB[i] * math.exp(-G0 * MOL * (h - HB[i]) / (RSTAR * TB[i]))
    else:
        p = PB[i] * (T / TB[i]) ** (-G0 * MOL / (RSTAR * LB[i]))
    return p / (RAIR * T), math.sqrt(GAMMA * RAIR * T)


TAB_M = [3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0]
TAB_H = [2000, 5000, 11000, 25000, 30000, 35000, 40000]
TAB = np.array([
    [11300.0, 11493.0, 11848.0, 11729.0, 11554.0, 11363.0, 11000.0],
    [11492.0, 11760.0, 12322.0, 12230.0, 11969.0, 11700.0, 11430.0],
    [11338.0, 11610.0, 12253.0, 12176.0, 11870.0, 11563.0, 11258.0],
    [10926.0, 11302.0, 12018.0, 11925.0, 11592.0, 11251.0, 10914.0],
    [10322.0, 10704.0, 11511.0, 11423.0, 11053.0, 10687.0, 10321.0],
    [9583.2, 9984.9, 10858.0, 10744.0, 10348.0, 9957.4, 9568.3],
    [9000.0, 9200.7, 10105.0, 9989.6, 9568.6, 9141.1, 8729.9]])


def node_slopes(x, f):
    """Derivative at each node of the parabola through it and its
    neighbours (one-sided three-point at the ends)."""
    n, d = len(x), []
    for i in range(n):
        if i == 0:
            h0, h1 = x[1] - x[0], x[2] - x[1]
            d.append(-(2 * h0 + h1) / (h0 * (h0 + h1)) * f[0] + (h0 + h1) / (h0 * h1) * f[1]
                     - h0 / (h1 * (h0 + h1)) * f[2])
        elif i == n - 1:
            h0, h1 = x[n - 2] - x[n - 3], x[n - 1] - x[n - 2]
            d.append(h1 / (h0 * (h0 + h1)) * f[n - 3] - (h0 + h1) / (h0 * h1) * f[n - 2]
                     + (2 * h1 + h0) / (h1 * (h0 + h1)) * f[n - 1])
        else:
            hl, hr = x[i] - x[i - 1], x[i + 1] - x[i]
            d.append((hl * hl * (f[i + 1] - f[i]) + hr * hr * (f[i] - f[i - 1])) / (hl * hr * (hl + hr)))
    return np.array(d)


def build_patches():
    nM, nH = len(TAB_M), len(TAB_H)
    fx = np.array([node_slopes(TAB_M, TAB[:, j]) for j in range(nH)]).T
    fy = np.array([node_slopes(TAB_H, TAB[i, :]) for i in range(nM)])
    fxy = np.array([node_slopes(TAB_H, fx[i, :]) for i in range(nM)])
    Hm = np.array([[1, 0, 0, 0], [0, 0, 1, 0], [-3, 3, -2, -1], [2, -2, 1, 1]], float)
    patches = {}
    for i in range(nM - 1):
        for j in range(nH - 1):
            hu, hv = TAB_M[i + 1] - TAB_M[i], TAB_H[j + 1] - TAB_H[j]
            F = np.zeros((4, 4))
            for a in range(2):
                for b in range(2):
                    F[a, b] = TAB[i + a, j + b]
                    F[a, b + 2] = fy[i + a, j + b] * hv
                    F[a + 2, b] = fx[i + a, j + b] * hu
                    F[a + 2, b + 2] = fxy[i + a, j + b] * hu * hv
            patches[i, j] = (Hm @ F @ Hm.T).tolist()
    return patches


PATCH = build_patches()


def cell(x, v):
    i = 0
    while i < len(x) - 2 and v >= x[i + 1]:
        i += 1
    return i


def isp_in(M, H):
    i, j = cell(TAB_M, M), cell(TAB_H, H)
    u = (M - TAB_M[i]) / (TAB_M[i + 1] - TAB_M[i])
    v = (H - TAB_H[j]) / (TAB_H[j + 1] - TAB_H[j])
    c = PATCH[i, j]
    r = [c[a][0] + v * (c[a][1] + v * (c[a][2] + v * c[a][3])) for a in range(4)]
    return r[0] + u * (r[1] + u * (r[2] + u * r[3]))


def isp(M, H):
    """Table 1, bicubic inside, the edge cells' secants continued outside,
    floored at zero."""
    M0, M1, H0, H1 = TAB_M[0], TAB_M[-1], TAB_H[0], TAB_H[-1]
    Mc, Hc = min(max(M, M0), M1), min(max(H, H0), H1)
    if Mc == M and Hc == H:
        return isp_in(M, H)
    f = isp_in(Mc, Hc)
    dM, dH = M - Mc, H - Hc
    Ma = TAB_M[-2] if dM > 0 else TAB_M[1]
    Ha = TAB_H[-2] if dH > 0 else TAB_H[1]
    if dM:
        f += dM * (f - isp_in(Ma, Hc)) / (Mc - Ma)
    if dH:
        f += dH * (isp_in(Mc, Hc) - isp_in(Mc, Ha)) / (Hc - Ha)
    if dM and dH:
        f += dM * dH * (isp_in(Mc, Hc) - isp_in(Ma, Hc) - isp_in(Mc, Ha) + isp_in(Ma, Ha)) / ((Mc - Ma) * (Hc - Ha))
    return max(f, 0.0)


def make_rhs(p, engine_on):
    S = math.pi * p['diameter'] ** 2 / 4
    Ac = p['capture'] if p['capture'] > 0 else S
    flow = Ac / (p['alpha'] * p['L0'])
    cx, K = p['cx'], p['K']

    def rhs(t, y):
        L, H, V, th, m, Q = y
        rho, a = air(H)
        r = R_EARTH + H
        g = G0 * (R_EARTH / r) ** 2
        q = 0.5 * rho * V * V
        X = cx * q * S
        P = G = 0.0
        if engine_on:
            I = isp(V / a, H)
            G = rho * max(V, 0.0) * flow if I > 0 else 0.0
            P = I * G
        s, c = math.sin(th), math.cos(th)
        return [V * c * R_EARTH / r, V * s, (P - X) / m - g * s,
                (K * X / m - g * c) / V + V * c / r, -G, q * V]
    return rhs


def fly(p, schedule, rtol=1e-6, atol=1e-6):
    """The Fig. 7 flight; its range (m)."""
    y = [0.0, p['H0'], p['V0'], p['theta0'], p['mass'], 0.0]
    m_out = p['mass'] - p['fuel']
    ground = lambda t, y: y[1]
    ground.terminal, ground.direction = True, -1
    fuel = lambda t, y: y[4] - m_out
    fuel.terminal, fuel.direction = True, -1
    t, t_max, fuel_left = 0.0, 30000.0, True
    for on, off in schedule:
        for engine_on, t1 in ((False, on), (True, off)):
            if t1 <= t or (engine_on and not fuel_left):
                continue
            ev = [ground, fuel] if engine_on else [ground]
            s = solve_ivp(make_rhs(p, engine_on), (t, t1), y, method='DOP853', rtol=rtol, atol=atol, events=ev)
            t, y = s.t[-1], s.y[:, -1].tolist()
            if s.status == 1 and s.t_events[0].size:
                return y[0]
            if engine_on and s.status == 1:
                fuel_left = False
        if not fuel_left:
            break
    s = solve_ivp(make_rhs(p, False), (t, t_max), y, method='DOP853', rtol=rtol, atol=atol, events=[ground])
    return s.y[0, -1]


def skipjet_side(exe, budget):
    out = subprocess.run([exe, 'run', __file__.replace('scipy_fig7.py', 'scipy_side.lua'), str(budget)],
                         check=True, capture_output=True, text=True).stdout
    res = {}
    for line in out.splitlines():
        tag, _, rest = line.partition(' ')
        if tag == 'schedule':
            res[tag] = [tuple(float(v) for v in b.split(':')) for b in rest.split(',')]
        else:
            res[tag] = {k: (float(v) if v[0] in '-.0123456789' else v)
                        for k, v in (kv.split('=') for kv in rest.split())}
    return res


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    exe = sys.argv[1]
    side = skipjet_side(exe, 0.05)
    p = side['params']
    if (p['interp'], p['envelope'], p['isp']) != ('cubic', 'extrapolate', 'table'):
        sys.exit('scipy_fig7.py: the preset no longer flies the bicubic Table 1 with extrapolation')
    ref = side['reference']['range_m']
    best_py, best_sj, L = math.inf, math.inf, math.nan
    for _ in range(3):
        t0 = time.process_time()
        L = fly(p, side['schedule'])
        best_py = min(best_py, time.process_time() - t0)
        best_sj = min(best_sj, skipjet_side(exe, 0.3)['default']['us_per_call'] * 1e-6)
    print(f'bench=core case=scipy method="solve_ivp DOP853 rtol=1e-6" ms_per_traj={best_py * 1e3:.1f} '
          f'range_km={L / 1e3:.3f} range_rel_err={abs(L - ref) / ref:.2e} '
          f'sj_simulate_default_us={best_sj * 1e6:.1f} speedup_sj_simulate_vs_scipy={best_py / best_sj:.0f}')


if __name__ == '__main__':
    main()
