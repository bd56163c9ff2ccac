#!/usr/bin/env python3
"""The flexible steel tank under El Centro (cases/seismic_tank_2d) against the Housner / Veletsos
mechanical model of the same tank and the linear sloshing of its first modes (README.md).

    compare.py RUN [--plot FILE.png] [--until T] [--westergaard RUN_W]

RUN is a run folder of case.toml (or of a shortened variant). Prints the peaks of the run and of
the models, and their ratios; the plot shows the wall deflection, the base shear (total and
impulsive), the overturning moment and the wave height at the left wall against the models;
RUN_W, a run of westergaard.toml (the walls alone with Westergaard's added mass), is set beside.
"""
import argparse
import csv
import math
from pathlib import Path

import numpy as np

G = 9.81
RHO = 1000.0
L, H = 3.0, 1.5                     # tank length along the motion, still-water depth [m]
WALL_H, T, B = 2.0, 0.020, 0.1      # wall height, thickness, strip width across y [m]
E, NU, RHO_S = 2.0e11, 0.3, 7850.0  # steel
BETA = 1.92e-3                      # the walls' stiffness-proportional damping [s] (case.toml)
ZETA_C = 0.005                      # convective damping (ACI 350.3's 0.5%)
GAUGE = 0.15                        # the wave gauge's distance from the left wall [m]
STRONG = 2.7                        # the end of the record's first strong pulses [s]


def table(path):
    with Path(path).open() as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def column(names, data, name):
    return data[:, names.index(name)]


def aci_lumped_period():
    """The impulsive period of ACI 350.3-06 §9.2.4 for a rectangular tank wall (Housner's masses,
    the wall and half the impulsive water lumped at their common centre h, k = 3 D / h^3):
    printed beside the Rayleigh-Ritz model to show why it is not used here (README.md)."""
    r = 0.866 * L / H
    m_i = RHO * L * H * math.tanh(r) / r                                      # ACI eq. 9-1
    h_i = H * (0.375 if L / H < 1.333 else 0.5 - 0.09375 * L / H)             # ACI eq. 9-3
    m_w = RHO_S * T * WALL_H
    mass = m_w + m_i / 2.0
    h = (m_w * WALL_H / 2.0 + m_i / 2.0 * h_i) / mass
    k = 3.0 * E * T ** 3 / (12.0 * (1.0 - NU * NU)) / h ** 3
    return 2.0 * math.pi * math.sqrt(mass / k)


class FlexibleWalls:
    """The impulsive part on flexible walls (Veletsos 1984, "Seismic response and design of
    liquid storage tanks", ASCE Guidelines for the seismic design of oil and gas pipeline
    systems, ch. 7; Haroun & Housner 1981): the two walls, cantilevers in cylindrical bending,
    deflect alike, psi(z) q(t) relative to the ground, into incompressible water with p = 0 at the
    surface (no waves: the impulsive limit). Rayleigh-Ritz with psi_j = (z/H_w)^(j+2),
    j = 0 .. N-1, and the water's added mass from the potential between the walls,
    phi = sum_n a_n sinh(l_n x') cos(l_n z) / (l_n cosh(l_n L/2)), l_n = (2n-1) pi / (2H),
    x' from the tank's centre, a_n = (2/H) int_0^H w cos(l_n z) dz for a wall motion w(z):
        p on the left wall = rho sum_n a_n tanh(l_n L/2) / l_n cos(l_n z) per unit acceleration.
    Per unit width and wall: K_ij = int D psi_i'' psi_j'', M_ij = int m_w psi_i psi_j +
    rho (H/2) sum_n a_n(psi_i) a_n(psi_j) tanh(l_n L/2) / l_n; modal SDOFs D_k'' + 2 zeta_k w_k
    D_k' + w_k^2 D_k = -a_g, zeta_k = beta w_k / 2 (the walls' stiffness-proportional damping);
    the base shear 2 [M_r a_g + sum_k (L_k^2 / M_k) D_k''] (M_r the rigid walls' and water's
    impulsive mass, L_k = psi_k . (M's rigid column)) and the overturning moment including the
    floor's pressure (IBP)."""

    def __init__(self, modes=6, terms=400):
        zq, wq = np.polynomial.legendre.leggauss(200)
        zw, ww = (zq + 1) / 2 * WALL_H, wq * WALL_H / 2
        self.zf, self.wf = (zq + 1) / 2 * H, wq * H / 2
        self.lam = (2 * np.arange(1, terms + 1) - 1) * math.pi / (2 * H)
        self.mw = RHO_S * T
        d = E * T ** 3 / (12.0 * (1.0 - NU * NU))
        j = np.arange(modes)[:, None]
        psi_w = (zw / WALL_H) ** (j + 2)
        d2 = (j + 2) * (j + 1) * zw ** j / WALL_H ** (j + 2)
        shapes = np.array([(self.zf / WALL_H) ** (i + 2) for i in range(modes)])
        a = np.array([self.coefficients(f) for f in shapes])
        a1 = self.coefficients(np.ones_like(self.zf))
        weight = RHO * (H / 2) * np.tanh(self.lam * L / 2) / self.lam
        k = d * (d2 * ww) @ d2.T
        m = (psi_w * ww * self.mw) @ psi_w.T + (a * weight) @ a.T
        rigid = (psi_w * ww * self.mw).sum(axis=1) + (a * weight) @ a1
        self.m_rigid = self.mw * WALL_H + (a1 * weight) @ a1
        w2, vec = np.linalg.eig(np.linalg.solve(m, k))
        order = np.argsort(w2.real)
        self.w, self.eff, self.mom = [], [], []
        for i in order:
            v = vec[:, i].real
            mk, lk = v @ m @ v, v @ rigid
            self.w.append(math.sqrt(w2[i].real))
            self.eff.append(lk * lk / mk)
            # the moment of one unit of the mode's acceleration (times its participation)
            wall_moment = v @ (psi_w * self.mw * zw * ww).sum(axis=1)
            self.mom.append(self.moment(v @ a, wall_moment) * lk / mk)
        self.mom_rigid = self.moment(a1, self.mw * WALL_H ** 2 / 2)

    def coefficients(self, f):
        return (2.0 / H) * np.array([np.sum(self.wf * f * np.cos(l * self.zf)) for l in self.lam])

    def moment(self, a, wall_moment):
        """The supports' moment about the base per unit acceleration of a wall motion with the
        coefficients a (both walls, their own inertia wall_moment = int z m_w w dz each):
        2 int z p_left dz - int x' p_floor dx' + 2 wall_moment."""
        lam, half = self.lam, L / 2
        iz = H * np.sin(lam * H) / lam + (np.cos(lam * H) - 1.0) / lam ** 2
        walls = 2.0 * RHO * np.sum(a * np.tanh(lam * half) / lam * iz)
        # int x' sinh(l x') dx' over the floor, over cosh(l L/2) (no overflow)
        ix = 2.0 * (half / lam - np.tanh(lam * half) / lam ** 2)
        floor = RHO * np.sum(a / lam * ix)
        return walls + floor + 2.0 * wall_moment

    def lines(self):
        f = ", ".join(f"{w / 2 / math.pi:.3f}" for w in self.w[:3])
        e = ", ".join(f"{x:.0f}" for x in self.eff[:3])
        return [f"flexible walls (Rayleigh-Ritz, {len(self.w)} shapes): wet modes {f} Hz, "
                f"effective masses {e} kg/m per wall; rigid impulsive mass {self.m_rigid:.0f} "
                f"kg/m per wall (water {self.m_rigid - self.mw * WALL_H:.0f})"]

    def response(self, t, a_g):
        """Base shear and overturning moment (IBP) per unit width of the whole tank."""
        shear = 2.0 * self.m_rigid * a_g
        moment = self.mom_rigid * a_g
        for w, eff, mom in zip(self.w, self.eff, self.mom):
            if BETA * w / 2.0 > 0.5:
                continue  # heavily damped: quasi-static, D_k'' ~ 0
            _, acc = sdof(t, a_g, w, BETA * w / 2.0)
            shear = shear + 2.0 * eff * (acc - a_g)      # acc - a_g = D_k''
            moment = moment + mom * (acc - a_g)
        return shear, moment


def sdof(t, a_g, w, zeta):
    """u'' + 2 zeta w u' + w^2 u = -a_g(t), from rest, exact for a_g linear between the samples
    (Nigam & Jennings 1969; Chopra, Dynamics of Structures, Table 5.2.1). Returns the relative
    displacement and the absolute acceleration u'' + a_g = -(2 zeta w u' + w^2 u)."""
    wd = w * math.sqrt(1.0 - zeta * zeta)
    u, v = np.zeros_like(t), np.zeros_like(t)
    for i in range(len(t) - 1):
        h = t[i + 1] - t[i]
        p0, p1 = -a_g[i], -a_g[i + 1]
        slope = (p1 - p0) / h
        # particular solution of the linear load: u_p = (p0 + slope s) / w^2 - 2 zeta slope / w^3
        up0 = p0 / w ** 2 - 2.0 * zeta * slope / w ** 3
        vp = slope / w ** 2
        c0, d0 = u[i] - up0, v[i] - vp
        e = math.exp(-zeta * w * h)
        cs, sn = math.cos(wd * h), math.sin(wd * h)
        bcoef = (d0 + zeta * w * c0) / wd
        u[i + 1] = e * (c0 * cs + bcoef * sn) + up0 + vp * h
        v[i + 1] = e * (-zeta * w * (c0 * cs + bcoef * sn) + (-c0 * wd * sn + bcoef * wd * cs)) + vp
    return u, -(2.0 * zeta * w * v + w * w * u)


def linear_wave(t, a_g, x, zeta, modes=41):
    """Linear sloshing elevation at x (tank frame, x in [0, L]) from rest under a_g(t): the odd
    modes cos(k_n x), k_n = n pi / L, each beta_n'' + 2 zeta w_n beta_n' + w_n^2 beta_n =
    (w_n^2 / g) (4 L / (n^2 pi^2)) a_g (cases/sloshing_2d/README.md eq. 2, with damping):
    beta_n = -(4 L / (n^2 pi^2 g)) w_n^2 u_n with u_n the SDOF response to -a_g."""
    eta = np.zeros_like(t)
    for n in range(1, modes + 1, 2):
        k = n * math.pi / L
        w = math.sqrt(G * k * math.tanh(k * H))
        u, _ = sdof(t, a_g, w, zeta)
        eta += -(4.0 * L / (n * n * math.pi ** 2 * G)) * w * w * u * math.cos(k * x)
    return eta


def structure_histories(run, until):
    """t, a_g, the walls' base shear (the supports' reaction less the fixed floor's own inertia),
    the overturning moment and the left wall top's deflection, each from its t = 0 value (the
    still water's load and weight)."""
    en, energy = table(run / "structure_energy.csv")
    t = column(en, energy, "t [s]")
    keep = t <= until + 1e-9
    a_g = column(en, energy, "ag_x [m/s^2]")[keep]
    shear = column(en, energy, "reaction Fx [N]")[keep] - RHO_S * T * L * B * a_g
    moment = column(en, energy, "reaction My [N m]")[keep]
    nn, nodes = table(run / "structure_nodes.csv")
    top = nodes[keep, nn.index([c for c in nn if c.startswith("ux_")][3])]
    return dict(t=t[keep], a_g=a_g, shear=shear, moment=moment - moment[0], top=top - top[0])


def measured(run, until):
    """structure_histories and the wave height at the left gauge."""
    r = structure_histories(run, until)
    _, surface = table(run / "probes_surface.csv")
    keep = surface[:, 0] <= until + 1e-9
    r.update(ts=surface[keep, 0], eta=surface[keep, 1] - surface[0, 1])
    return r


def convective_modes(modes=21):
    """The sloshing modes that a horizontal motion excites, n odd, k_n = n pi / L (rigid walls,
    linear potential theory; Graham & Rodriguez 1952, Trans. ASME J. Appl. Mech. 19:381-388):
    w_n^2 = g k_n tanh(k_n H), modal mass m_n = m_L 8 tanh(k_n H) / (n^3 pi^3 H / L) and its arm
    including the base pressure h_n' = H [1 - (cosh(k_n H) - 2) / (k_n H sinh(k_n H))]."""
    out = []
    for n in range(1, modes + 1, 2):
        k = n * math.pi / L
        kh = k * H
        mass = RHO * L * H * 8.0 * math.tanh(kh) / (n ** 3 * math.pi ** 3 * H / L)
        arm = H * (1.0 - (math.cosh(kh) - 2.0) / (kh * math.sinh(kh)))
        out.append((math.sqrt(G * k * math.tanh(kh)), mass, arm))
    return out


def model(walls, t, a_g, ts):
    """The mechanical model's histories for the strip of width B: the flexible walls' impulsive
    part and the convective modes (each a mass m_n on a spring, its absolute acceleration A_n),
    and the linear wave height at the gauge."""
    v_i, m_i = walls.response(t, a_g)
    v_c, m_c = np.zeros_like(t), np.zeros_like(t)
    for w, mass, arm in convective_modes():
        _, acc = sdof(t, a_g, w, ZETA_C)
        v_c += mass * acc
        m_c += mass * arm * acc
    eta = linear_wave(ts, np.interp(ts, t, a_g), GAUGE, ZETA_C)
    return dict(v_i=B * v_i, v_c=B * v_c, shear=B * (v_i + v_c), moment=B * (m_i + m_c), eta=eta)


def peak(y):
    return float(np.max(np.abs(y)))


def figures(run, until=1e9):
    """The run's peaks beside the model's: (name, run, model) rows."""
    walls = FlexibleWalls()
    r = measured(run, until)
    mo = model(walls, r["t"], r["a_g"], r["ts"])
    impulsive = r["shear"] - mo["v_c"]  # the run's base shear less the model's convective part
    rows = [("base shear, impulsive [N]", peak(impulsive), peak(mo["v_i"])),
            ("base shear, total [N]", peak(r["shear"]), peak(mo["shear"])),
            ("overturning moment [N m]", peak(r["moment"]), peak(mo["moment"])),
            (f"wave height at x = {GAUGE} m [m]", peak(r["eta"]), peak(mo["eta"]))]
    return walls, r, mo, rows


def spectral_wave(t, a_g):
    """The first sloshing mode's peak elevation at the gauge from its spectral response
    (cases/sloshing_2d/README.md eq. 2): (4 L / (pi^2 g)) S_a(T_1, zeta_c) cos(k_1 x), S_a the
    peak absolute acceleration of the mode's SDOF under the record."""
    k = math.pi / L
    _, acc = sdof(t, a_g, math.sqrt(G * k * math.tanh(k * H)), ZETA_C)
    return 4.0 * L / (math.pi ** 2 * G) * peak(acc) * abs(math.cos(k * GAUGE))


def history_agreement(t, run, ref, until=STRONG):
    """How the history run follows ref over the strong motion's start (t <= until): their
    correlation coefficient and the RMS of the difference over ref's RMS."""
    keep = t <= until
    run, ref = run[keep], ref[keep]
    rms = math.sqrt(np.mean((run - ref) ** 2) / np.mean(ref ** 2))
    return float(np.corrcoef(run, ref)[0, 1]), rms


def impulsive_agreement(r, mo):
    """history_agreement of the run's impulsive base shear (its total less the model's
    convective part) with the model's."""
    return history_agreement(r["t"], r["shear"] - mo["v_c"], mo["v_i"])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("--plot")
    ap.add_argument("--until", type=float, default=1e9)
    ap.add_argument("--westergaard", help="a run folder of westergaard.toml (structure only)")
    args = ap.parse_args()
    walls, r, mo, rows = figures(Path(args.run), args.until)
    for line in walls.lines():
        print(line)
    print(f"(ACI 350.3's lumped impulsive period: {aci_lumped_period():.4f} s; README.md)")
    print(f"{'':32s} {'run':>10s} {'model':>10s} {'run/model':>9s}")
    for name, a, b in rows:
        print(f"{name:32s} {a:10.4g} {b:10.4g} {a / b:9.3f}")
    print(f"the first sloshing mode's spectral response: {spectral_wave(r['t'], r['a_g']):.4g} m "
          f"(the run's peak {peak(r['eta']):.4g} m)")
    corr, rms = impulsive_agreement(r, mo)
    print(f"impulsive base shear over t <= {STRONG} s: correlation with the model {corr:.3f}, "
          f"RMS difference {100 * rms:.1f}% of the model's RMS")
    print(f"peak wall-top deflection relative to the still water's {1000 * peak(r['top']):.2f} mm")
    wg = None
    if args.westergaard:
        wg = structure_histories(Path(args.westergaard), args.until)
        corr, rms = history_agreement(wg["t"], wg["shear"], r["shear"])
        print(f"Westergaard's added mass (structure only): peak base shear {peak(wg['shear']):.4g} N "
              f"({peak(wg['shear']) / peak(r['shear']):.3f} of the coupled run's), moment "
              f"{peak(wg['moment']):.4g} N m ({peak(wg['moment']) / peak(r['moment']):.3f}); "
              f"t <= {STRONG} s against the coupled run's total: correlation {corr:.3f}, RMS "
              f"difference {100 * rms:.1f}%")
    if args.plot:
        plot(r, mo, args.plot, wg)


def plot(r, mo, path, wg=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(4, 1, figsize=(9, 11), sharex=True)
    t = r["t"]
    ax[0].plot(t, 1000 * r["top"], lw=0.8, label="left wall top, ux − ux(0)")
    ax[0].set_ylabel("deflection [mm]")
    ax[1].plot(t, r["shear"], lw=0.8, label="SPH–FEM, total")
    ax[1].plot(t, mo["shear"], lw=0.8, ls="--", label="mechanical model, total")
    ax[1].plot(t, mo["v_c"], lw=0.8, label="mechanical model, convective")
    if wg is not None:
        ax[1].plot(wg["t"], wg["shear"], lw=0.8, ls=":", label="Westergaard added mass (no fluid)")
    ax[1].set_ylabel(f"base shear [N] ({B} m strip)")
    ax[2].plot(t, r["moment"], lw=0.8, label="SPH–FEM (about the base, incl. base pressure)")
    ax[2].plot(t, mo["moment"], lw=0.8, ls="--", label="mechanical model (incl. base pressure)")
    ax[2].set_ylabel("overturning moment [N m]")
    ax[3].plot(r["ts"], r["eta"], lw=0.8, label=f"SPH, {GAUGE} m from the left wall")
    ax[3].plot(r["ts"], mo["eta"], lw=0.8, ls="--", label="linear sloshing (41 modes)")
    ax[3].set_ylabel("wave height [m]")
    ax[3].set_xlabel("t [s]")
    for a in ax:
        a.legend(fontsize=8, loc="upper right")
        a.grid(alpha=0.3)
    fig.suptitle("Flexible steel tank under El Centro 1940 N–S (cases/seismic_tank_2d)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
