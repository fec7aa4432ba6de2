#!/usr/bin/env python3
"""A partner controller of one's own against the synthetic humans (docs/python.md).

1. One HRP trial with the paper's robot: its positions and forces, plotted with
   matplotlib when it is installed (else the plot is skipped, and said so).
2. A Python partner, an impedance follower that never leads: it tracks the path, and at a
   fork it goes only where its human partner has already taken the cursor.
3. The paper's protocol (reproduce) with the paper's robot and with the follower: their
   HRP findings side by side.

Run from the repository root after building:
    PYTHONPATH=build/python /usr/bin/python3 python/examples/partner_demo.py [--scenario F] [--out DIR]
"""
import argparse
import time
from pathlib import Path

import dyadsim


class Follower:
    """Never leads: an impedance to the path's centre line, moved to a branch only once the
    cursor (the shared object) has gone a fraction of the way there."""

    def __init__(self, stiffness=150.0, damping=3.0, lead=0.1, follow_fraction=0.3):
        self.k, self.b, self.lead, self.fraction = stiffness, damping, lead, follow_fraction
        self.mode = "track"

    def __call__(self, obs):
        path = obs.screen.path(obs.time + self.lead)
        target = path.centre
        self.mode = "track"
        if path.forked:
            half_gap = (path.right - path.left) / 2
            centre = (path.left + path.right) / 2
            if abs(obs.cursor - centre) > self.fraction * half_gap:  # the human has chosen
                target = path.left if obs.cursor < centre else path.right
                self.mode = "follow"
            else:
                target = centre
        return self.k * (target - obs.hand_position) - self.b * obs.hand_velocity


def plot_trial(result, out):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no plot (apt-get install python3-matplotlib)")
        return
    s = result.samples
    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(10, 6))
    ax1.plot(s["time_s"], s["path_centre_m"], "k:", label="path centre")
    for h, role in enumerate(result.roles):
        ax1.plot(s["time_s"], s[f"h{h}_position_m"], label=f"handle {h} ({role})")
        ax2.plot(s["time_s"], s[f"h{h}_finger_force_N"], label=f"handle {h} ({role})")
    ax1.set_ylabel("position (m)")
    ax2.set_ylabel("finger force (N)")
    ax2.set_xlabel("time (s)")
    ax1.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    path = out / "hrp_trial.png"
    fig.savefig(path, dpi=100)
    print(f"plot: {path}")


def hrp_findings(summary):
    perf = summary["performance"]["HRP"]
    dom = summary["dominance"]
    return {
        "HRP performance SAME": perf["SAME"]["mean"],
        "HRP performance ONE": perf["ONE"]["mean"],
        "HRP performance OPPO": perf["OPPO"]["mean"],
        "human lead fraction": dom["human_lead_fraction"],
        "conflicts won by the robot": dom["conflicts_won_by_robot_fraction"],
        "ROBOT_ALONE performance": summary["performance"]["ROBOT_ALONE"]["ALL"]["mean"],
    }


def number(v):
    return "n/a" if v is None else f"{v:.3f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", help="scenario YAML (default: the paper's)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="out/python-demo", help="folder for the plot")
    args = ap.parse_args()
    sc = dyadsim.Scenario.load(args.scenario) if args.scenario else dyadsim.Scenario.default()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    trial = dyadsim.run_trial(sc, "HRP", seed=1)
    print(f"HRP trial with the paper's robot: {trial.json['duration_s']} s, {len(trial.samples['tick'])} samples, "
          f"{sum(e['kind'] == 'mode' for e in trial.events)} robot and human mode changes, ok={trial.ok}")
    plot_trial(trial, out)

    start = time.perf_counter()
    paper = dyadsim.reproduce(sc, jobs=args.jobs)
    t_paper = time.perf_counter() - start
    start = time.perf_counter()
    follower = dyadsim.reproduce(sc, jobs=args.jobs, partner=lambda trial, handle: Follower())
    t_follower = time.perf_counter() - start
    a, b = hrp_findings(paper.summary), hrp_findings(follower.summary)
    print(f"\nreproduce, {follower.summary['choices_analysed']} analysed choices "
          f"(paper's robot {t_paper:.1f} s, Python follower {t_follower:.1f} s):")
    print(f"{'':30s}{'paper robot':>14s}{'follower':>14s}")
    for key in a:
        print(f"{key:30s}{number(a[key]):>14s}{number(b[key]):>14s}")


if __name__ == "__main__":
    main()
