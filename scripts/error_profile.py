#!/usr/bin/env python3
"""Where in a CHOICE the error is: RMS of cursor - target (the centre before the fork, the
branch taken after it) in 100 ms bins of the 2 s window after each CHOICE start, per
condition and decision type (HRP ONE split by who was informed: ONE-h the human, ONE-r the
robot), over `dyadsim trial` runs of seeds 1..N.

Usage: PYTHONPATH=build/python /usr/bin/python3 scripts/error_profile.py N [SCENARIO.yaml] [key=value ...]
SCENARIO.yaml: e.g. a reproduce folder's scenario.resolved.yaml, which holds the fitted
robot (a plain trial runs the scenario's robot.* values).
"""
import sys, numpy as np, dyadsim
seeds = range(1, int(sys.argv[1]) + 1)
args = sys.argv[2:]
sc = dyadsim.Scenario.default()
if args and '=' not in args[0]:
    sc = dyadsim.Scenario.from_yaml(open(args.pop(0)).read())
for kv in args:
    k, v = kv.split('=', 1); sc.set(k, v)
dt = 0.001; W = 2000; B = 100
res = {}
for cond in ['ALONE', 'HFOP', 'HRP', 'ROBOT_ALONE']:
    for seed in seeds:
        r = dyadsim.run_trial(sc, cond, seed=seed)
        s = r.samples; n = len(s['time_s'])
        H = len(r.roles)
        groups = []
        for h in range(H):
            c = s['h%d_cursor_m' % h]
            for g in groups:
                if np.array_equal(s['h%d_cursor_m' % g[0]], c): g.append(h); break
            else: groups.append([h])
        for e in r.events:
            if e['kind'] != 'choice_start': continue
            k0 = int(np.floor(e['time_s'] / dt + 1e-9))
            if k0 + W > n: continue
            for g in groups:
                if r.roles[g[0]] != 'human' and cond != 'ROBOT_ALONE': continue
                cur = s['h%d_cursor_m' % g[0]][k0:k0 + W]
                forked = ~np.isclose(s['path_left_m'][k0:k0+W], s['path_right_m'][k0:k0+W])
                chosen = np.sign(cur[-1])
                tgt = np.where(forked, np.where(chosen < 0, s['path_left_m'][k0:k0+W], s['path_right_m'][k0:k0+W]), s['path_centre_m'][k0:k0+W])
                err = cur - tgt
                key = (cond, e['decision_type'])
                if cond == 'HRP' and e['decision_type'] == 'ONE':
                    hi = s['h%d_highlight' % g[0]][k0 + 1500]
                    key = (cond, 'ONE-h' if hi != 'none' else 'ONE-r')
                res.setdefault(key, []).append(err)
print('bins of 100 ms: RMS mm per bin; last col: window RMS mm')
for key in sorted(res):
    e = np.array(res[key])
    prof = np.sqrt((e ** 2).reshape(len(e), W // B, B).mean(axis=(0, 2))) * 1000
    tot = np.sqrt((e ** 2).mean(axis=1)).mean() * 1000
    print('%-12s %-6s n=%3d ' % (key[0], key[1], len(e)) + ' '.join('%4.1f' % v for v in prof) + '  | %.2f' % tot)
