#!/usr/bin/env python3
"""Cost of a Python partner against the paper's robot (C++), in one run: whole 120 s
trials of the default scenario, ROBOT_ALONE and HRP, with the built-in robot, a Python
partner that only returns 0 N (the call's own cost), and a Python spring to the
highlighted branch (reads its screen twice a tick). Runs them in turn, `--repeat` rounds,
and prints each one's median and its ratio to the robot's in the same rounds.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_partner.py [--repeat 5]
"""
import argparse
import statistics
import time

import dyadsim


def spring(obs):
    row = obs.screen.path(obs.time)
    side = obs.screen.highlight(obs.time)
    target = row.left if side == "left" else row.right if side == "right" else row.centre
    return 150.0 * (target - obs.hand_position) - 3.0 * obs.hand_velocity


PARTNERS = {"paper robot (C++)": None, "Python, returns 0": lambda obs: 0.0, "Python spring": spring}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    sc = dyadsim.Scenario.default()
    ticks = round(sc.get("task.trial_duration") / sc.get("rig.control_dt"))
    for condition, robots in (("ROBOT_ALONE", 1), ("HRP", 2)):
        times = {name: [] for name in PARTNERS}
        for _ in range(args.repeat):
            for name, partner in PARTNERS.items():
                start = time.perf_counter()
                dyadsim.run_trial(sc, condition, seed=1, partner=partner, samples=False)
                times[name].append(time.perf_counter() - start)
        base = times["paper robot (C++)"]
        print(f"{condition}: {ticks} ticks, {robots} robot handle(s), median of {args.repeat}")
        for name, t in times.items():
            ratio = statistics.median(a / b for a, b in zip(t, base))
            extra_us = (statistics.median(t) - statistics.median(base)) / (ticks * robots) * 1e6
            print(f"  {name:20s} {statistics.median(t):7.3f} s  x{ratio:5.2f}  "
                  f"{extra_us:+6.2f} us per partner call over the robot")


if __name__ == "__main__":
    main()
