#!/usr/bin/env python3
"""posts.py: was the goal ever seen whole (both posts inside the 36-degree view, the ball's image
not overlapping it), from the true geometry of each primitive? The tracker places the posts (and
so the field pose the wall key needs) only from such a view (last_seen_tracker.cpp see_goal).
Compares that with the state ever showing a wall key, per outcome.
Usage: posts.py feat-sS.json trace-sS.csv [feat trace ...]"""
import os, csv, json, math, sys
from collections import Counter, defaultdict
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from analyse import parse_state

HALF_FOV = math.radians(18.0)
CAM_FWD = 8.0  # camera ahead of the robot centre (camera.h forward_offset)


def cam_angles(r, px, py):
    t = math.radians(r["h"])
    c, s = math.cos(t), math.sin(t)
    cx, cy = r["rx"] + CAM_FWD * c, r["ry"] + CAM_FWD * s
    dx, dy = px - cx, py - cy
    z, x = c * dx + s * dy, s * dx - c * dy  # forward, right
    return z, x


def goal_whole(r):
    zl, xl = cam_angles(r, 75.0, 200.0)
    zr, xr = cam_angles(r, 125.0, 200.0)
    if zl <= 1 or zr <= 1:
        return False
    ul, ur = math.atan2(xl, zl), math.atan2(xr, zr)
    if max(abs(ul), abs(ur)) >= HALF_FOV * 0.995:
        return False
    zb, xb = cam_angles(r, r["bx"], r["by"])
    if zb > 1:
        ub = math.atan2(xb, zb)
        hw = math.asin(min(1.0, 3.0 / math.hypot(zb, xb)))
        if abs(ub) - hw < HALF_FOV:  # ball in view: does it overlap the goal's extent?
            lo, hi = min(ul, ur), max(ul, ur)
            if ub + hw > lo and ub - hw < hi:
                return False
    return True


def main():
    args = sys.argv[1:]
    table = defaultdict(Counter)
    for feat_path, trace_path in zip(args[0::2], args[1::2]):
        feats = {str(e["ep"]): e for e in json.load(open(feat_path))["episodes"]}
        whole, wall_ever = defaultdict(bool), defaultdict(bool)
        with open(trace_path) as fh:
            for row in csv.DictReader(fh):
                r = {"rx": float(row["robot_x"]), "ry": float(row["robot_y"]), "h": float(row["robot_heading_deg"]),
                     "bx": float(row["ball_x"]), "by": float(row["ball_y"])}
                ep = row["run_episode"]
                st = parse_state(row["state"])
                if st["goal_vis"] and goal_whole(r):
                    whole[ep] = True
                wall_ever[ep] |= st["wall"] != "none"
        for ep, e in feats.items():
            key = e["outcome"]
            table[key][("goal seen whole" if whole[ep] else "never whole", "wall key shown" if wall_ever[ep] else "no wall key ever")] += 1
            if key == "robot_out":
                table["robot_out, final decision without a wall key"][
                    ("goal seen whole" if whole[ep] else "never whole", "wall key shown" if wall_ever[ep] else "no wall key ever")] += e["final_dec_wall"] == "none"
    for k, c in table.items():
        print(k, dict(c))


if __name__ == "__main__":
    main()
