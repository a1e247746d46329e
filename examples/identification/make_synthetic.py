#!/usr/bin/python3
"""Synthetic uplift records for `ancat identify` (examples/identification/).

A documented, reproducible stand-in for field measurements (VIBLITE-like line tracking, seed
paper §II): four measurement points of one span, five train passages each. Every record is

  uplift(t) = quasi-static lift by two pantographs passing at t1 and t2 (Gaussian bumps)
            + the free vibration the passage leaves: six catenary-like modes (0.95-9 Hz), each
              started with a random phase and amplitude at the last passage, with the damping
              ratio of a Rayleigh law  zeta_j = alpha/(4 pi f_j) + pi beta f_j
            + a weak ambient excitation of every mode (white-noise forcing)
            + white measurement noise,

sampled at 100 Hz for 30 s. The (alpha, beta) of each point and passage are drawn around the
point's mean (the example damping data's contact SA/D3, messenger D3 and stitch D1 means) with
15 % scatter and written to truth.csv. The modes are integrated exactly (state-transition matrix
of each damped oscillator, forcing held over a step), so the records follow the Rayleigh law
exactly but for the noise.

Usage: /usr/bin/python3 make_synthetic.py [OUT_DIR]   (default: this script's folder)
Writes passage-1.csv ... passage-4.csv, passage-5.h5 (the same layout as HDF5 datasets), truth.csv.
"""
import math
import os
import sys

import numpy as np

RATE_HZ = 100.0
DURATION_S = 30.0
MODES_HZ = [0.95, 1.9, 2.8, 4.1, 6.5, 9.0]
POINTS = [  # column, wire, point, eta, mean alpha (1/s), mean beta (s)
    ("contact_SA", "contact", "SA", 0.0, 0.0287, 7.9e-5),
    ("contact_D3", "contact", "D3", 0.3976, 0.0180, 1.43e-4),
    ("messenger_D3", "messenger", "D3", 0.3976, 0.0160, 1.10e-4),
    ("stitch_D1", "stitch", "D1", 0.0502, 0.0236, 9.0e-5),
]
PASSAGES = 5
SCATTER = 0.15          # relative standard deviation of alpha, beta between passages
NOISE_M = 2e-5          # measurement noise (m, standard deviation)
AMBIENT = 2e-5          # ambient forcing: velocity increments per step (m/s, standard deviation)


def transition(f_hz, zeta, dt):
    """Exact state transition (q, v) -> Phi (q, v) of q'' + 2 zeta w q' + w^2 q = 0 over dt."""
    w = 2 * math.pi * f_hz
    s, wd = zeta * w, w * math.sqrt(1 - zeta * zeta)
    e, c, sn = math.exp(-s * dt), math.cos(wd * dt), math.sin(wd * dt)
    return np.array([[e * (c + s / wd * sn), e * sn / wd], [-e * w * w / wd * sn, e * (c - s / wd * sn)]])


def record(rng, alpha, beta):
    dt = 1.0 / RATE_HZ
    t = np.arange(int(DURATION_S * RATE_HZ)) * dt
    t1, t2 = 4.0 + rng.uniform(-0.5, 0.5), 6.0 + rng.uniform(-0.5, 0.5)  # pantograph passages (s)
    y = 0.06 * np.exp(-((t - t1) / 0.35) ** 2) + 0.055 * np.exp(-((t - t2) / 0.35) ** 2)
    for f in MODES_HZ:
        zeta = alpha / (4 * math.pi * f) + math.pi * beta * f
        phi = transition(f, zeta, dt)
        x = np.zeros(2)
        amplitude = 0.004 * rng.uniform(0.5, 1.5) / (f / MODES_HZ[0]) ** 0.5  # m, lower modes larger
        phase = rng.uniform(0, 2 * math.pi)
        start = int(t2 * RATE_HZ)
        q = np.zeros(len(t))
        for k in range(len(t)):
            if k == start:  # the last pantograph leaves the point vibrating
                x = np.array([amplitude * math.cos(phase), -amplitude * 2 * math.pi * f * math.sin(phase)])
            q[k] = x[0]
            x = phi @ x
            x[1] += AMBIENT * rng.standard_normal()
        y += q
    return t, y + NOISE_M * rng.standard_normal(len(t))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    os.makedirs(out, exist_ok=True)
    rng = np.random.default_rng(2024)
    truth = ["wire,point,eta,passage,alpha_per_s,beta_s"]
    for p in range(1, PASSAGES + 1):
        columns = {}
        for column, wire, point, eta, alpha_mean, beta_mean in POINTS:
            alpha = alpha_mean * (1 + SCATTER * rng.standard_normal())
            beta = beta_mean * (1 + SCATTER * rng.standard_normal())
            t, y = record(rng, alpha, beta)
            columns["time_s"] = t
            columns[column] = y
            truth.append(f"{wire},{point},{eta},{p},{alpha:.6g},{beta:.6g}")
        names = ["time_s"] + [c[0] for c in POINTS]
        if p < PASSAGES:
            with open(os.path.join(out, f"passage-{p}.csv"), "w") as f:
                f.write("# synthetic uplift (m), examples/identification/make_synthetic.py\n")
                f.write(",".join(names) + "\n")
                for k in range(len(columns["time_s"])):
                    f.write(",".join(f"{columns[n][k]:.9g}" for n in names) + "\n")
        else:
            import h5py
            with h5py.File(os.path.join(out, f"passage-{p}.h5"), "w") as f:
                for n in names:
                    f.create_dataset(n, data=columns[n])
    with open(os.path.join(out, "truth.csv"), "w") as f:
        f.write("\n".join(truth) + "\n")


if __name__ == "__main__":
    main()
