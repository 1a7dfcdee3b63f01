#!/usr/bin/env python3
"""wallcheck.py: how often the state's wall key agrees with the key the same rule gives from the
true pose (discretiser.cpp: edge along the axis nearer than 30), over every primitive of the
traces, by primitives since the goal was last in view (the posts' dead reckoning runs that long).
Also the ball-memory error: the remembered side/sector against the true bearing of the ball.
Usage: wallcheck.py trace-s1.csv [trace-s2.csv ...]"""
import os, csv, math, sys
from collections import Counter, defaultdict
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from analyse import parse_state, true_wall

BINS = [(0, 0), (1, 30), (31, 100), (101, 300), (301, 10**9)]


def bin_of(n):
    for lo, hi in BINS:
        if lo <= n <= hi:
            return f"{lo}-{hi if hi < 10**9 else 'inf'}"


def true_ball_sector(r, k=6):
    t = math.radians(r["h"])
    c, s = math.cos(t), math.sin(t)
    dx, dy = r["bx"] - r["rx"], r["by"] - r["ry"]
    a, b = c * dx + s * dy, -s * dx + c * dy
    a -= 0.0  # bearing from the robot centre (the tracker's frame origin)
    ph = math.degrees(math.atan2(b, a))
    return ("L" if ph >= 0 else "R") + str(min(k - 1, int(abs(ph) * k / 180)) + 1)


def main():
    conf = defaultdict(Counter)  # since-goal bin -> (true, state) counts
    ball_mem = Counter()
    ball_mem_by_age = defaultdict(Counter)
    for path in sys.argv[1:]:
        cur, since_goal, since_ball, moved_since = None, 10**9, 10**9, False
        last_ball = None
        with open(path) as fh:
            for row in csv.DictReader(fh):
                if row["run_episode"] != cur:
                    cur, since_goal, since_ball, last_ball = row["run_episode"], 10**9, 10**9, None
                st = parse_state(row["state"])
                r = {"rx": float(row["robot_x"]), "ry": float(row["robot_y"]), "h": float(row["robot_heading_deg"]),
                     "bx": float(row["ball_x"]), "by": float(row["ball_y"])}
                since_goal = 0 if st["goal_vis"] else since_goal + 1
                if st["ball_vis"]:
                    since_ball, last_ball = 0, (r["bx"], r["by"])
                else:
                    since_ball += 1
                tw = true_wall(r)[0]
                if since_goal < 10**8:
                    conf[bin_of(since_goal)][(tw, st["wall"])] += 1
                if not st["ball_vis"] and st["ball_txt"] != "unseen":
                    rolled = last_ball is not None and math.hypot(r["bx"] - last_ball[0], r["by"] - last_ball[1]) > 3
                    mem = st["ball_txt"].replace("lost-", "")
                    tru = true_ball_sector(r)
                    ok = "same" if mem == tru else ("side ok, sector off by 1" if mem[0] == tru[0] and abs(int(mem[1]) - int(tru[1])) == 1 else "wrong")
                    ball_mem[("ball rolled since seen" if rolled else "ball still", ok)] += 1
                    if not rolled:
                        ball_mem_by_age[bin_of(since_ball)][ok] += 1
    print("wall key: rows = primitives since the goal was last in view; true-pose key -> state key counts")
    for b in [f"{lo}-{hi if hi < 10**9 else 'inf'}" for lo, hi in BINS]:
        c = conf[b]
        on = sum(v for (t, s), v in c.items() if t != "none")
        agree = sum(v for (t, s), v in c.items() if t != "none" and s == t)
        false_on = sum(v for (t, s), v in c.items() if t == "none" and s != "none")
        off = sum(v for (t, s), v in c.items() if t == "none")
        print(f"  {b:9s}: true key on {on:7d}, state agrees {agree / on if on else float('nan'):.2f}, state none {sum(v for (t, s), v in c.items() if t != 'none' and s == 'none') / on if on else float('nan'):.2f};"
              f" true none {off:7d}, state shows a key {false_on / off if off else float('nan'):.2f}")
    print("ball memory (ball lost but remembered) against the true bearing sector (6 per side):")
    for k, v in sorted(ball_mem.items()):
        print("  ", k, v)
    print("  ball still, by primitives since the ball was last in view:")
    for b in [f"{lo}-{hi if hi < 10**9 else 'inf'}" for lo, hi in BINS]:
        c = ball_mem_by_age[b]
        n = sum(c.values())
        if n:
            print(f"    {b:9s}: n {n:7d}  same {c['same'] / n:.2f}  off-by-1 {c['side ok, sector off by 1'] / n:.2f}  wrong {c['wrong'] / n:.2f}")


if __name__ == "__main__":
    main()
