#!/usr/bin/env python3
"""stops.py: the stop-stop (SS) answer. Per outcome, the share of primitives spent in SS and in
capped SS (30 primitives without a state change, then the deadlock rule answers the best other
action); and the greedy answer per state, estimated as the first answer in that state in each
episode (before the loop/deadlock/chatter rules can act there), majority over episodes.
Usage: stops.py feat-sS.json trace-sS.csv [...]"""
import os, csv, json, sys
from collections import Counter, defaultdict
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from analyse import parse_state


def actions(rows):
    acts = []  # [dec_state, action, n]
    for i, r in enumerate(rows):
        dec = rows[i - 1]["state"] if i else r["state"]
        if acts and acts[-1][0] == dec and acts[-1][1] == r["action"] and acts[-1][2] < 30:
            acts[-1][2] += 1
        else:
            acts.append([dec, r["action"], 1])
    return acts


def main():
    args = sys.argv[1:]
    prim = defaultdict(Counter)
    first_answer = defaultdict(Counter)  # (seed, state) -> first answer per episode
    visits_by_outcome = defaultdict(Counter)  # outcome -> state-visit counts by the state's greedy answer
    per_ep_states = []
    for feat_path, trace_path in zip(args[0::2], args[1::2]):
        seed = feat_path
        out = {str(e["ep"]): e["outcome"] for e in json.load(open(feat_path))["episodes"]}
        eps = defaultdict(list)
        with open(trace_path) as fh:
            for row in csv.DictReader(fh):
                eps[row["run_episode"]].append({"state": row["state"], "action": row["action"]})
        for ep, rows in eps.items():
            oc = out[ep]
            acts = actions(rows)
            seen = set()
            for dec, a, n in acts:
                prim[oc]["all"] += n
                if a == "SS":
                    prim[oc]["SS"] += n
                    prim[oc]["SS capped"] += n if n == 30 else 0
                if dec not in seen:
                    seen.add(dec)
                    first_answer[(seed, dec)][a] += 1
            per_ep_states.append((seed, oc, [dec for dec, a, n in acts]))
    greedy = {k: c.most_common(1)[0][0] for k, c in first_answer.items()}
    for seed, oc, decs in per_ep_states:
        for d in decs:
            visits_by_outcome[oc]["SS-greedy state" if greedy[(seed, d)] == "SS" else "other"] += 1
    print("primitives per outcome: share in SS, share in capped SS")
    for oc, c in prim.items():
        print(f"  {oc:10s} all {c['all']:7d}  SS {c['SS'] / c['all']:.2f}  capped SS {c['SS capped'] / c['all']:.2f}")
    n_states = Counter(s for s, _ in greedy)
    n_ss = Counter(s for (s, st), a in greedy.items() if a == "SS")
    for s in n_states:
        print(f"  {s}: states decided in {n_states[s]}, whose first answer is mostly SS {n_ss[s]}")
    lost_both = Counter()
    for (s, st), a in greedy.items():
        p = parse_state(st)
        kind = ("ball vis" if p["ball_vis"] else "ball lost") + "/" + ("goal vis" if p["goal_vis"] else "goal lost")
        lost_both[(kind, a == "SS")] += 1
    print("  greedy-SS states by view (kind, is SS): ", dict(sorted(lost_both.items())))
    print("decisions per outcome taken in a state whose first answer is SS:")
    for oc, c in visits_by_outcome.items():
        n = sum(c.values())
        print(f"  {oc:10s} {c['SS-greedy state'] / n:.2f} of {n}")


if __name__ == "__main__":
    main()
