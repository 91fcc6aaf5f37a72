#!/usr/bin/env python3
"""Writes loadcell.csv: a synthetic flat-bottomed-hopper platform signal (see README.md).

Deterministic (random.Random(20260301)); standard library only. Run from this folder.
"""
import math
import random

G = 9.80665            # m/s^2
W = 0.25               # kg/s, steady mass flow rate
M = 2.0                # kg, discharged mass (hopper empties at T_e = M / W = 8 s after the gate)
H = 0.200              # m, drop height outlet -> platform
T_F = math.sqrt(2 * H / G)   # s, free-fall time, 0.2019 s
GATE = 1.000           # s on the logger clock when the gate opens
RATE = 1000.0          # Hz
DURATION = 12.0        # s of recording
TARE = 3.20            # N, platform tare (the empty platform's reading)
NOISE = 0.05           # N, Gaussian noise sigma


def platform_force(t):
    """Noise-free force (N) at logger time t, per rigs.md."""
    s = t - GATE                      # time since the gate opened
    t_end = M / W                     # hopper empty
    if s < T_F:
        return 0.0
    if s < t_end + T_F:               # material landing: impact W g t_f + weight W g (s - t_f)
        return W * G * T_F + W * G * (s - T_F)
    return M * G                      # settled at the discharged weight


def main():
    rng = random.Random(20260301)
    with open("loadcell.csv", "w", newline="\n") as out:
        out.write("# synthetic hopper discharge, see README.md\n")
        out.write("# logger: 1 kHz, semicolon-delimited, decimal comma\n")
        out.write("Time (ms);Force (N)\n")
        n = int(round(DURATION * RATE))
        for i in range(n):
            t = i / RATE
            f = TARE + platform_force(t) + rng.gauss(0.0, NOISE)
            out.write(f"{i:d};{f:.4f}".replace(".", ",") + "\n")


if __name__ == "__main__":
    main()
