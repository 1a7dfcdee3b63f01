#!/usr/bin/env python3
"""dump.py: one episode of a trace as its actions: decision state, action, primitives, pose at
the action's end, ball distance, true-pose wall key, contact.
Usage: dump.py trace-sS.csv EPISODE [LAST_N_ACTIONS]"""
import os, csv, math, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from analyse import true_wall, contact, dist, behind_err

trace, ep = sys.argv[1], sys.argv[2]
last_n = int(sys.argv[3]) if len(sys.argv) > 3 else 40
rows = []
with open(trace) as fh:
    for r in csv.DictReader(fh):
        if r["run_episode"] == ep:
            rows.append({"prim": int(r["primitive"]), "action": r["action"], "state": r["state"],
                         "rx": float(r["robot_x"]), "ry": float(r["robot_y"]), "h": float(r["robot_heading_deg"]),
                         "bx": float(r["ball_x"]), "by": float(r["ball_y"])})
acts = []  # [decided_in, action, first_row, last_row]
for i, r in enumerate(rows):
    dec = rows[i - 1]["state"] if i else "(start)"
    if acts and acts[-1][1] == r["action"] and acts[-1][0] == dec and i - acts[-1][2] < 30:
        acts[-1][3] = i
    else:
        acts.append([dec, r["action"], i, i])
print(f"episode {ep}: {len(rows)} primitives, {len(acts)} actions; ball start ({rows[0]['bx']:.0f},{rows[0]['by']:.0f})")
for dec, a, i, j in acts[-last_n:]:
    r = rows[j]
    tw = true_wall(r)
    print(f"  p{rows[i]['prim']:4d}-{r['prim']:4d} {a} x{j - i + 1:2d} in [{dec}] -> robot ({r['rx']:5.1f},{r['ry']:5.1f},{r['h']:5.0f}) "
          f"ball ({r['bx']:5.1f},{r['by']:5.1f}) d={dist(r):5.1f} behind_err={behind_err(r):4.0f} true_wall={tw[0]}({tw[1]:.0f}/{tw[2]:.0f})"
          f"{' CONTACT' if any(contact(rows[k]) for k in range(i, j + 1)) else ''}")
print("  final state:", rows[-1]["state"])
