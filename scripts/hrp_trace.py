"""Shared by hrp_choices.py and hrp_conflicts.py: the scenario from the command line, and
each HRP choice of `dyadsim trial` runs of seeds 1..N with its mode events."""
import sys
import dyadsim


def scenario_from_argv():
    """argv: N SCENARIO.yaml [key=value ...]; returns (N, the scenario with the values set)."""
    sc = dyadsim.Scenario.from_yaml(open(sys.argv[2]).read())
    for kv in sys.argv[3:]:
        k, v = kv.split('=', 1)
        sc.set(k, v)
    return int(sys.argv[1]), sc


def hrp_choices(sc, seeds):
    """Yields (choice_start event, the mode events from it to the next choice's start)."""
    for seed in range(1, seeds + 1):
        events = dyadsim.run_trial(sc, 'HRP', seed=seed).events
        starts = [e for e in events if e['kind'] == 'choice_start']
        for i, c in enumerate(starts):
            t0, t1 = c['time_s'], starts[i + 1]['time_s'] if i + 1 < len(starts) else float('inf')
            yield c, [e for e in events if e['kind'] == 'mode' and t0 <= e['time_s'] < t1]
