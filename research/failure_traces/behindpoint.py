#!/usr/bin/env python3
"""behindpoint.py: for each failed episode, is the point 20 behind the ball (on the goal-ball line,
away from the goal centre) on the field with 10 to spare (robot half-length)? Ball at the episode's end.
Usage: behindpoint.py feat-sS.json [...]"""
import json, math, sys
from collections import Counter
c = Counter(); n = Counter()
for p in sys.argv[1:]:
    for e in json.load(open(p))["episodes"]:
        oc = e["outcome"]
        if oc != "truncated":
            continue
        bx, by = e["ball_pos_end"]
        dx, dy = 100 - bx, 200 - by
        d = math.hypot(dx, dy)
        px, py = bx - 20 * dx / d, by - 20 * dy / d
        ok = 10 <= px <= 190 and 10 <= py <= 190
        n[oc] += 1; c[oc] += not ok
for oc in n:
    print(f"{oc}: behind point off the field (or within 10 of an edge) in {c[oc]} of {n[oc]}")
