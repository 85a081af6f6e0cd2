#!/usr/bin/python3
"""Vectorised NumPy implementation of fr9dof's forced response, the benchmarks' yardstick.

Same computation as fr9dof::analyse_speed (without the stability check), per speed, on all
frequencies at once:

    Z(w)  = K - w^2 M + j w C                              (nf, 9, 9)
    U4    = exp(s j w l_i / V),  U8 = U4 repeated twice     (s = delay_sign)
    b_a   = (Ba0 + j w Ba1) U8,  b_c = (Bc0 + j w Bc1) U4   (nf, 9, 2)
    X     = np.linalg.solve(Z, [b_a b_c])                  batched LAPACK zgesv
    q     = (R0 + w R1 + w^2 R2) X                         15 response quantities
    S_q   = |q|^2 S_input(f),  RMS = sqrt(trapezoid(S_q))  eq. (28), manual eqs. (15), (16)

The matrices come from the C++ side (examples/dump_model.cpp, JSON on stdin or a file),
so both sides compute exactly the same model; the RMS values are checked against the
ones analyse_speed() printed into the same JSON.

Usage (run with Debian's /usr/bin/python3, which has python3-numpy):
    example_dump_model --speeds 12.192 --grid log:1000 > model.json
    /usr/bin/python3 bench/numpy_reference.py model.json [--repeat 5] [--json]

Prints frequency points per second per CPU-second of the process (one core: BLAS/LAPACK
threads are limited to 1), as the C++ benchmarks count CPU time; wall time too.
"""
import os

# One core, as the C++ per-core figures: set before NumPy loads its BLAS.
for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "BLIS_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402


def load(path):
    with (sys.stdin if path == "-" else open(path)) as fh:
        d = json.load(fh)
    models = []
    for m in d["models"]:
        c = {k: np.array(m[k], dtype=float) for k in
             ("M", "C", "K", "Ba0", "Ba1", "Bc0", "Bc1", "axle_delay_distance",
              "rms_alignment", "rms_crosslevel")}
        for k in ("R0", "R1", "R2"):
            c[k] = np.array(m[k]["re"]) + 1j * np.array(m[k]["im"])
        c["speed"] = float(m["speed"])
        models.append(c)
    return d, models


def track_psd(track, V, f, cross_factor):
    """Temporal PSDs [m^2/Hz], [rad^2/Hz] at speed V (track_psd.hpp), w = 2 pi f."""
    w2 = (2 * np.pi * f) ** 2
    v2 = V * V
    oc2 = track["rolloff_frequency"] ** 2
    os2 = track["crosslevel_rolloff"] ** 2
    sa = 2 * np.pi * track["alignment_constant"] * V / w2 / (1 + w2 / v2 / oc2)
    sc = (cross_factor * np.pi * track["crosslevel_constant"] * V * v2 * oc2
          / (w2 + v2 * os2) / (w2 + v2 * oc2))
    return sa, sc


def trapezoid_rms(f, s):
    """sqrt of the trapezoid integral along axis 0 (s: (nf, ...))."""
    df = np.diff(f).reshape((-1,) + (1,) * (s.ndim - 1))
    return np.sqrt(np.sum(0.5 * df * (s[1:] + s[:-1]), axis=0))


def analyse(m, d, f, w):
    """RMS (2, 16): rows alignment, crosslevel; 15 quantities + the track input."""
    V = m["speed"]
    nf = len(w)
    w2 = w * w
    # System matrices for all frequencies at once: Z = K - w^2 M + j w C.
    Z = np.empty((nf, 9, 9), dtype=complex)
    Z.real = m["K"][None] - w2[:, None, None] * m["M"][None]
    Z.imag = w[:, None, None] * m["C"][None]
    # Delay vectors and right-hand sides b = (B0 + j w B1) U.
    U4 = np.exp((d["delay_sign"] * 1j / V) * np.outer(w, m["axle_delay_distance"]))  # (nf, 4)
    U8 = np.repeat(U4, 2, axis=1)                                                    # (nf, 8)
    jw = (1j * w)[:, None]
    B = np.empty((nf, 9, 2), dtype=complex)
    B[:, :, 0] = U8 @ m["Ba0"].T + jw * (U8 @ m["Ba1"].T)
    B[:, :, 1] = U4 @ m["Bc0"].T + jw * (U4 @ m["Bc1"].T)
    X = np.linalg.solve(Z, B)                                                        # (nf, 9, 2)
    # Response quantities q = (R0 + w R1 + w^2 R2) X  -> (nf, 15, 2)
    Q = m["R0"] @ X + w[:, None, None] * (m["R1"] @ X) + w2[:, None, None] * (m["R2"] @ X)
    sa, sc = track_psd(d["track"], V, f, d["crosslevel_factor_over_pi"])
    S = np.stack([sa, sc], axis=-1)                                                  # (nf, 2)
    P = (Q.real ** 2 + Q.imag ** 2) * S[:, None, :]                                  # (nf, 15, 2)
    P = np.concatenate([P, S[:, None, :]], axis=1)                                   # (nf, 16, 2)
    return trapezoid_rms(f, P).T                                                     # (2, 16)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("model", help="JSON from example_dump_model, or - for stdin")
    ap.add_argument("--repeat", type=int, default=5, help="timed repetitions (best is reported)")
    ap.add_argument("--min-time", type=float, default=1.0, help="seconds per repetition at least")
    ap.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    args = ap.parse_args()

    d, models = load(args.model)
    f = np.array(d["f_hz"], dtype=float)
    w = np.array(d["omega"], dtype=float)

    # Correctness first: the same RMS values as analyse_speed() (relative to each column).
    worst = 0.0
    for m in models:
        rms = analyse(m, d, f, w)
        ref = np.stack([m["rms_alignment"], m["rms_crosslevel"]])
        err = np.max(np.abs(rms - ref) / np.maximum(np.abs(ref), 1e-300))
        worst = max(worst, float(err))
    if not worst < 1e-8:
        print(f"numpy_reference: RMS differs from fr9dof's by {worst:.3e} (relative)", file=sys.stderr)
        sys.exit(1)

    # Timing: all speeds of the file, each a batch of nf frequencies; repeat for min_time.
    # CPU time of the process (one thread) as the C++ benchmarks report it, and wall time.
    points_per_pass = len(models) * len(f)
    best_cpu = best_wall = float("inf")
    for _ in range(args.repeat):
        passes = 0
        c0, t0 = time.process_time(), time.perf_counter()
        while True:
            for m in models:
                analyse(m, d, f, w)
            passes += 1
            wall = time.perf_counter() - t0
            if wall >= args.min_time:
                break
        cpu = time.process_time() - c0
        best_cpu = min(best_cpu, cpu / passes)
        best_wall = min(best_wall, wall / passes)
    rate = points_per_pass / best_cpu
    result = {
        "numpy_version": np.__version__,
        "speeds": len(models),
        "frequencies": len(f),
        "cpu_seconds_per_pass": best_cpu,
        "wall_seconds_per_pass": best_wall,
        "points_per_s": rate,
        "points_per_s_wall": points_per_pass / best_wall,
        "us_per_point": 1e6 / rate,
        "max_rel_rms_error_vs_fr9dof": worst,
    }
    if args.json:
        print(json.dumps(result))
    else:
        print(f"numpy {np.__version__}: {len(models)} speeds x {len(f)} frequencies, "
              f"{best_cpu * 1e3:.2f} ms CPU ({best_wall * 1e3:.2f} ms wall) per pass, "
              f"{rate:,.0f} points/s on one core ({1e6 / rate:.2f} us/point); "
              f"RMS agree with fr9dof to {worst:.1e}")


if __name__ == "__main__":
    main()
