#!/usr/bin/env python3
"""tailwall.py: in the last 600 primitives of truncated episodes, the share with the true-pose wall
key on (robot within 30 of an edge along its axis) and the state's key. Usage: tailwall.py feat trace [...]"""
import os, csv, json, sys
from collections import defaultdict
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from analyse import parse_state, true_wall
a = sys.argv[1:]
on = st = n = 0
for fp, tp in zip(a[0::2], a[1::2]):
    tr = {str(e["ep"]) for e in json.load(open(fp))["episodes"] if e["outcome"] == "truncated"}
    rows = defaultdict(list)
    for r in csv.DictReader(open(tp)):
        if r["run_episode"] in tr:
            rows[r["run_episode"]].append(r)
    for ep, rs in rows.items():
        for r in rs[-600:]:
            p = {"rx": float(r["robot_x"]), "ry": float(r["robot_y"]), "h": float(r["robot_heading_deg"])}
            n += 1; on += true_wall(p)[0] != "none"; st += parse_state(r["state"])["wall"] != "none"
print(f"truncated tails: {n} prims, true wall key on {on / n:.2f}, state wall key on {st / n:.2f}")
