#!/usr/bin/env python3
"""Thesis Fig. 22-23 from Python: the right knee under the knee reflex (eq. 20, 300 ms) at speed
1.1, its CPG output alpha, the desired theta = alpha + beta and the measured angle, and beta
below: the figure `walker reproduce` draws as results/figures/knee.svg, here with matplotlib.

    PYTHONPATH=build/python python3 experiments/data/examples/notebook.py --out knee.png

Each step is a notebook cell: run the trial, take the arrays, plot.
"""
import argparse

import matplotlib
import matplotlib.pyplot as plt

import walker

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="knee.png", help="the figure to write (PNG, SVG, PDF by its ending)")
parser.add_argument("--seconds", type=float, default=12.0, help="trial length (the report's figure: 12 s)")
args = parser.parse_args()

# The trial: as write_trajectory_figures runs it (experiments/report/trajectory_figures.cpp).
trial = walker.run({"condition": {"speed": 1.1, "duration_s": args.seconds},
                    "reflexes": {"knee": True}, "gains": {"B_knee": 300}}, record=True)
rec = trial["recording"]
knee = rec["dofs"].index("r_knee")
t = rec["t_s"]

fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 6), sharex=True, height_ratios=[2, 1])
top.plot(t, rec["alpha_rad"][:, knee], color="#7f7f7f", linestyle="--", linewidth=1.0, label="CPG")
top.plot(t, rec["theta_rad"][:, knee], color="#d62728", linewidth=1.2, label="desired")
top.plot(t, rec["angle_rad"][:, knee], color="#1f77b4", linewidth=1.2, label="real")
top.set_ylabel("r_knee [rad]")
top.set_title("right knee, knee reflex 300 ms (thesis Fig. 22-23), speed 1.1: "
              f"{trial['result']['status']} after {trial['result']['walk_time_s']:.2f} s")
top.legend(loc="upper right")
bottom.plot(t, rec["theta_rad"][:, knee] - rec["alpha_rad"][:, knee], color="#2ca02c", linewidth=1.2)
bottom.set_ylabel("beta [rad]")
bottom.set_xlabel("t [s]")
bottom.set_title("reflex beta = desired - CPG")
fig.tight_layout()
fig.savefig(args.out, dpi=100)
print(f"wrote {args.out}")
if matplotlib.get_backend().lower() not in ("agg", "pdf", "svg", "ps"):
    plt.show()
