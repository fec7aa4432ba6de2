#!/usr/bin/env python3
"""HRP OPPO choices, each human with its hidden robot (handles 0-2 and 1-3): who started its
movement first, whether the robot left its side under force (0.7 N held 0.2 s), and how long
after the first the second started (mean and range). Over `dyadsim trial` runs of seeds
1..N. Used in docs/robot_condition.md ("Issue 14, eighth step") and docs/robot_condition_dominance.md ("Session 32").

Usage: PYTHONPATH=build/python /usr/bin/python3 scripts/hrp_conflicts.py N SCENARIO.yaml [key=value ...]
SCENARIO.yaml: a reproduce folder's scenario.resolved.yaml, which holds the fitted robot.
"""
import collections, statistics
from hrp_trace import hrp_choices, scenario_from_argv

seeds, sc = scenario_from_argv()
count, lag = collections.Counter(), collections.defaultdict(list)
for c, modes in hrp_choices(sc, seeds):
    if c['decision_type'] != 'OPPO':
        continue
    for human, robot in ((0, 2), (1, 3)):
        moved = lambda h, to: next((e for e in modes if e['handle'] == h and e['to'] in to), None)
        h, r = moved(human, ('leading', 'following')), moved(robot, ('leader', 'follower'))
        if h is None or r is None:
            continue
        first = 'human' if h['time_s'] <= r['time_s'] else 'robot'
        switched = any(e['handle'] == robot and (e['cause'] or '').startswith('force') for e in modes)
        key = (f'{first} first', f"robot {r['to']} ({r['cause']})", 'robot left its side' if switched else 'no switch')
        count[key] += 1
        lag[key].append(abs(r['time_s'] - h['time_s']))
for k in sorted(count):
    v = lag.get(k)
    second = 'robot' if k[0] == 'human first' else 'human'
    print(' | '.join(k), '|', count[k],
          f'| the {second} starts {statistics.mean(v):.3f} s later ({min(v):.3f}-{max(v):.3f})')
