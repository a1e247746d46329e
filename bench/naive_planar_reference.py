#!/usr/bin/python3
"""A naive planar pantograph-catenary model in Python, the fixed yardstick of issue #14's EN 50318
target ("at least 15 times the naive planar Python reference per simulated second, on the same mesh
and time step"). Not a validated model and not ancat's method: the contact and messenger wires as
tensioned Euler-Bernoulli beams with vertical deflection and rotation only (Hermite cubic elements,
consistent mass; e.g. Przemieniecki, Theory of Matrix Structural Analysis, 1968, ch. 5 and 11 for
the bending, geometric and mass matrices), the droppers as linear springs that never slacken,
lumped clamp and steady-arm masses, spring supports, Rayleigh damping, the EN 50318:2002 two-mass
pantograph, penalty contact whose force is taken from the last step (explicit coupling), and
Newmark's average-acceleration scheme with one factorisation (scipy.sparse.linalg.splu) and per
step two sparse products and one solve -- what a first Python implementation would do.

The data are those of examples/en50318-2002.toml (EN 50318:2002 reference catenary, 10 spans of
60 m, 300 km/h). Prints one line: DOF, steps, wall time, simulated time, seconds of wall per
simulated second, and the 0-20 Hz contact force as a plausibility check only -- it is not the
standard's (its σ comes out about twice the 32-40 N range at 300 km/h: no gravity, so no dropper
preload, and droppers that never slacken): a yardstick of time per step, not of results.
Usage: bench/naive_planar_reference.py ELEMENT_LENGTH_M TIME_STEP_S DISTANCE_M
"""
import sys
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

SPANS, SPAN = 10, 60.0
DROPPERS = [5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]
CONTACT = dict(tension=20000.0, mass=1.35, ei=195.0)
MESSENGER = dict(tension=16000.0, mass=1.07, ei=131.7)
DROPPER_K, CLAMP_CONTACT, CLAMP_MESSENGER = 1.0e5, 0.165, 0.195
STEADY_ARM_K, STEADY_ARM_MASS, MESSENGER_SUPPORT_K = 300.0, 1.0, 50000.0
ALPHA, BETA = 0.0125, 1e-4
HEAD_M, FRAME_M, HEAD_K, FRAME_K, HEAD_C, FRAME_C, STATIC_N = 7.2, 15.0, 4200.0, 50.0, 10.0, 90.0, 120.0
CONTACT_K = 50000.0


def beam(length, wire):
    """Bending + tension stiffness and consistent mass of one element (w1, t1, w2, t2)."""
    L, ei, t, m = length, wire["ei"], wire["tension"], wire["mass"]
    kb = ei / L**3 * np.array([[12, 6 * L, -12, 6 * L], [6 * L, 4 * L * L, -6 * L, 2 * L * L],
                               [-12, -6 * L, 12, -6 * L], [6 * L, 2 * L * L, -6 * L, 4 * L * L]])
    kg = t / (30 * L) * np.array([[36, 3 * L, -36, 3 * L], [3 * L, 4 * L * L, -3 * L, -L * L],
                                  [-36, -3 * L, 36, -3 * L], [3 * L, -L * L, -3 * L, 4 * L * L]])
    me = m * L / 420 * np.array([[156, 22 * L, 54, -13 * L], [22 * L, 4 * L * L, 13 * L, -3 * L * L],
                                 [54, 13 * L, 156, -22 * L], [-13 * L, -3 * L * L, -22 * L, 4 * L * L]])
    return kb + kg, me


def main():
    element, h, distance = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3])
    length = SPANS * SPAN
    per_wire = int(round(length / element)) + 1
    n_wire = 2 * per_wire
    n = 2 * n_wire + 2                    # contact (w, θ) nodes, messenger nodes, head, frame
    head, frame = n - 2, n - 1
    rows, cols, kv, mv = [], [], [], []

    def add(i, j, k, m=0.0):
        rows.append(i), cols.append(j), kv.append(k), mv.append(m)

    for w, wire in enumerate((CONTACT, MESSENGER)):
        ke, me = beam(element, wire)
        for e in range(per_wire - 1):
            dofs = [2 * (w * per_wire + e) + k for k in range(4)]
            for a in range(4):
                for b in range(4):
                    add(dofs[a], dofs[b], ke[a, b], me[a, b])
    node = lambda wire, x: wire * per_wire + int(round(x / element))
    for s in range(SPANS):
        for x in DROPPERS:
            c, m = 2 * node(0, s * SPAN + x), 2 * node(1, s * SPAN + x)
            add(c, c, DROPPER_K, CLAMP_CONTACT), add(m, m, DROPPER_K, CLAMP_MESSENGER)
            add(c, m, -DROPPER_K), add(m, c, -DROPPER_K)
    for s in range(SPANS + 1):
        add(2 * node(0, s * SPAN), 2 * node(0, s * SPAN), STEADY_ARM_K, STEADY_ARM_MASS)
        add(2 * node(1, s * SPAN), 2 * node(1, s * SPAN), MESSENGER_SUPPORT_K)
    add(head, head, HEAD_K, HEAD_M), add(frame, frame, HEAD_K + FRAME_K, FRAME_M)
    add(head, frame, -HEAD_K), add(frame, head, -HEAD_K)
    K = sp.csr_matrix((kv, (rows, cols)), shape=(n, n))
    M = sp.csr_matrix((mv, (rows, cols)), shape=(n, n))
    C = ALPHA * M + BETA * K
    pc = sp.csr_matrix(([HEAD_C, -HEAD_C, -HEAD_C, HEAD_C + FRAME_C],
                        ([head, head, frame, frame], [head, frame, head, frame])), shape=(n, n))
    C = (C + pc).tocsr()
    fixed = [0, 2 * (per_wire - 1), 2 * per_wire, 2 * (2 * per_wire - 1)]  # wire ends: w = 0
    keep = np.setdiff1d(np.arange(n), fixed)
    K, M, C = (A[keep][:, keep].tocsr() for A in (K, M, C))
    head, frame, nf = len(keep) - 2, len(keep) - 1, len(keep)
    index = -np.ones(n, dtype=int)
    index[keep] = np.arange(nf)

    def contact(x):
        """Free-DOF indices and Hermite weights of the contact wire's deflection at x."""
        e = min(int(x / element), per_wire - 2)
        xi = x / element - e
        shape = [1 - 3 * xi**2 + 2 * xi**3, element * (xi - 2 * xi**2 + xi**3), 3 * xi**2 - 2 * xi**3,
                 element * (-xi**2 + xi**3)]
        dofs = index[[2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3]]
        return [(d, s) for d, s in zip(dofs, shape) if d >= 0]

    speed, start = 300.0 / 3.6, SPAN
    F = np.zeros(nf)
    F[frame] = STATIC_N
    # Static state with the contact spring at the start point (one direct solve).
    ks = sp.lil_matrix((nf, nf))
    points = contact(start)
    for d, s in points:
        for e, t in points:
            ks[d, e] += CONTACT_K * s * t
        ks[d, head] -= CONTACT_K * s
        ks[head, d] -= CONTACT_K * s
    ks[head, head] += CONTACT_K
    q = spla.spsolve((K + ks.tocsr()).tocsc(), F)
    v, a = np.zeros(nf), np.zeros(nf)
    b, g = 0.25, 0.5
    A = (K + g / (b * h) * C + 1 / (b * h * h) * M).tocsc()
    t0 = time.perf_counter()
    lu = spla.splu(A)
    steps = int(round(distance / speed / h))
    forces = np.empty(steps)
    for step in range(steps):
        x = start + speed * step * h
        points = contact(x)
        delta = q[head] - sum(q[d] * s for d, s in points)
        fc = CONTACT_K * delta if delta > 0.0 else 0.0
        forces[step] = fc
        f = F.copy()
        f[head] -= fc
        for d, s in points:
            f[d] += fc * s
        rhs = f + M @ (q / (b * h * h) + v / (b * h) + (1 / (2 * b) - 1) * a) \
                + C @ (g / (b * h) * q + (g / b - 1) * v + h * (g / (2 * b) - 1) * a)
        q_new = lu.solve(rhs)
        a_new = (q_new - q) / (b * h * h) - v / (b * h) - (1 / (2 * b) - 1) * a
        v = v + h * ((1 - g) * a + g * a_new)
        q, a = q_new, a_new
    wall = time.perf_counter() - t0
    simulated = steps * h
    if not np.all(np.isfinite(q)):
        sys.exit("naive reference: the solution is not finite")
    import scipy.signal as ss  # a plausibility check of the model, not a result: the contact force, 20 Hz
    tail = ss.filtfilt(*ss.butter(4, 20.0, fs=1.0 / h), forces)[steps // 4:]
    print(f"naive planar Python reference: {nf} DOF, {steps} steps, wall {wall:.2f} s for {simulated:.3f} s "
          f"simulated, {wall / simulated:.3f} s per simulated s ({1e3 * wall / steps:.3f} ms/step); contact force "
          f"(0-20 Hz, after the first quarter) mean {tail.mean():.1f} N, std {tail.std():.1f} N, "
          f"min {tail.min():.1f} N, max {tail.max():.1f} N")


if __name__ == "__main__":
    main()
