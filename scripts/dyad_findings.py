#!/usr/bin/env python3
"""The synthetic dyads against two published findings on physically coupled human dyads that
the paper does not test (docs/humans.md, "Beyond the paper"). BODY-only HFOP and ALONE trials
of the same two subjects, seeds 1..N:
  - two are better than one (Ganesh et al. 2014, Sci Rep 4:3824): coupled, both partners track
    better than each alone, the better one too;
  - dyads push against each other (Reed et al. 2005; van der Wel et al. 2011): the partners'
    forces partly cancel, so a dyad exerts more force than an individual for the same motion.

Usage: PYTHONPATH=build/python /usr/bin/python3 scripts/dyad_findings.py N [key=value ...]
"""
import sys
import numpy as np
import dyadsim

SETTLE_S = 2.0  # s: the start, while the hands find the path, is left out


def body(sc, condition, seed):
    s = dyadsim.run_trial(sc, condition, seed=seed).samples
    keep = s['time_s'] > SETTLE_S
    return {k: v[keep] for k, v in s.items()}


def rms_mm(s, h):
    return 1000 * np.sqrt(np.mean((s[f'h{h}_cursor_m'] - s['path_centre_m']) ** 2))


seeds = int(sys.argv[1])
sc = dyadsim.Scenario.default()
sc.set('task.choices_per_trial', '0')
for kv in sys.argv[2:]:
    sc.set(*kv.split('=', 1))

rows = []
for seed in range(1, seeds + 1):
    d, a = body(sc, 'HFOP', seed), body(sc, 'ALONE', seed)
    f0, f1 = d['h0_finger_force_N'], d['h1_finger_force_N']
    rows.append((rms_mm(d, 0), *sorted((rms_mm(a, 0), rms_mm(a, 1))),
                 np.mean(np.abs(f0) + np.abs(f1)), np.mean(np.abs(f0 + f1)),
                 np.mean(np.abs(a['h0_finger_force_N'])) + np.mean(np.abs(a['h1_finger_force_N']))))
r = np.array(rows)
dyad, better, worse = r[:, 0], r[:, 1], r[:, 2]
print(f"BODY tracking RMS over {seeds} dyads, mm (mean ± SD): dyad {dyad.mean():.2f} ± {dyad.std(ddof=1):.2f}, "
      f"each subject alone: better {better.mean():.2f} ± {better.std(ddof=1):.2f}, worse {worse.mean():.2f} ± {worse.std(ddof=1):.2f}")
print(f"  dyad / worse alone: median {np.median(dyad / worse):.2f}, below 1 in {np.sum(dyad < worse)} of {seeds}")
print(f"  dyad / better alone: median {np.median(dyad / better):.2f}, below 1 in {np.sum(dyad < better)} of {seeds}")
print(f"Forces, N (mean over the trial): dyad |F0| + |F1| {r[:, 3].mean():.3f}, of which net |F0 + F1| {r[:, 4].mean():.3f}; "
      f"the same two alone |F0| + |F1| {r[:, 5].mean():.3f}")
print(f"  dyad / alone: median {np.median(r[:, 3] / r[:, 5]):.1f}; net / total in the dyad {np.median(r[:, 4] / r[:, 3]):.2f}")
