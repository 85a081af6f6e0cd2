#!/usr/bin/env python3
"""RMS response versus speed for a config (default examples/hopper.json), plotted with
matplotlib (Agg backend, no display) into a PNG.

    PYTHONPATH=build/python python3 examples/python/rms_vs_speed.py \
        examples/hopper.json --from 20 --to 120 --step 5 -o rms_vs_speed.png

Speeds are in the config's units (ft/s for hopper.json); the plot shows the car body and
front truck lateral RMS [ft or m] and the car body roll RMS [rad] for alignment and
crosslevel, and marks the speeds the eigenvalue guard finds unstable.
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import fr9dof  # noqa: E402

QUANTITIES = ["front_truck_lateral", "car_body_lateral", "car_body_roll"]


def rms_vs_speed(study, speeds):
    """(speeds, {input: (len(speeds), 16) RMS in the study's units}, stable flags)."""
    results = fr9dof.analyse(study, speeds=speeds, threads=0)
    rms = {name: np.array([getattr(r, name).rms_in(study) for r in results])
           for name in ("alignment", "crosslevel")}
    stable = np.array([r.stable is not False for r in results])
    return np.asarray(speeds, dtype=float), rms, stable


def plot(study, speeds, rms, stable, path):
    unit_speed = "ft/s" if study.unit_system == "US" else "m/s"
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharex=True)
    for ax, name in zip(axes, ("alignment", "crosslevel")):
        units = fr9dof.rms_units(name, study)
        for q in QUANTITIES:
            c = fr9dof.quantities.index(q)
            ax.semilogy(speeds, rms[name][:, c], marker="o", ms=3, label=f"{q} [{units[c]}]")
        if not stable.all():
            ax.axvspan(speeds[~stable].min(), speeds[~stable].max(), color="red", alpha=0.1,
                       label="unstable (guard)")
        ax.set_title(f"{study.label or study.source}\nresponse to {name}", fontsize=9)
        ax.set_xlabel(f"speed [{unit_speed}]")
        ax.set_ylabel("RMS")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None):
    here = pathlib.Path(__file__).resolve().parent
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("config", nargs="?", default=str(here.parent / "hopper.json"))
    p.add_argument("--from", dest="v_from", type=float, default=20.0)
    p.add_argument("--to", dest="v_to", type=float, default=120.0)
    p.add_argument("--step", type=float, default=5.0)
    p.add_argument("-o", "--output", default="rms_vs_speed.png")
    args = p.parse_args(argv)
    study = fr9dof.load(args.config)
    speeds = np.arange(args.v_from, args.v_to + 0.5 * args.step, args.step)
    speeds, rms, stable = rms_vs_speed(study, speeds)
    plot(study, speeds, rms, stable, args.output)
    print(f"rms_vs_speed: {len(speeds)} speeds -> {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
