#!/usr/bin/env python3
"""analyse.py: per-episode failure features from a learn_in_process --trace CSV (d = 1 eval).

Usage: analyse.py trace-sS.csv run-sS.json > feat-sS.json
One JSON object per seed: the outcome counts (derived vs the run's outcomes_d1) and a list of
per-episode feature dicts that summarise.py sums over seeds. Geometry from common/field.h,
robot body from robot_agent/sim/sim_world.cpp (20 long, 16 wide), wall rule from
common/discretiser.cpp (edge along the robot axis nearer than 30).
"""
import csv, json, math, re, sys
from collections import Counter, defaultdict

SIDE, GOAL_Y, LPOST, RPOST, GCX = 200.0, 200.0, 75.0, 125.0, 100.0
HX, HY, BALL_R = 10.0, 8.0, 3.0
WALL_NEAR = 30.0
STATE_RE = re.compile(r"ball\(([^)]*)\) goal\(([^)]*)\)( wall\((ahead|behind)\))?")


def parse_state(text):
    m = STATE_RE.fullmatch(text)
    if not m:
        raise ValueError("unparsed state label: " + text)
    b, g, _, w = m.groups()
    bv = "," in b and not b.startswith("lost")
    gv = "," in g and not g.startswith("lost")
    return {"ball_vis": bv, "ball_pos": b.split(",")[0] if bv else None, "ball_txt": b,
            "goal_vis": gv, "goal_pos": g.split(",")[0] if gv else None, "goal_txt": g,
            "wall": w or "none", "aligned": bv and gv and b.split(",")[0] == g.split(",")[0]}


def on_field(x, y):
    return 0.0 <= x <= SIDE and 0.0 <= y <= SIDE


def to_edge(x, y, dx, dy):
    def axis(p, d):
        if abs(d) < 1e-12:
            return math.inf
        return ((SIDE if d > 0 else 0.0) - p) / d
    return max(0.0, min(axis(x, dx), axis(y, dy)))


def true_wall(r):
    t = math.radians(r["h"])
    c, s = math.cos(t), math.sin(t)
    a, b = to_edge(r["rx"], r["ry"], c, s), to_edge(r["rx"], r["ry"], -c, -s)
    if min(a, b) >= WALL_NEAR:
        return "none", a, b
    return ("ahead" if a <= b else "behind"), a, b


def ball_in_robot(r):
    t = math.radians(r["h"])
    c, s = math.cos(t), math.sin(t)
    dx, dy = r["bx"] - r["rx"], r["by"] - r["ry"]
    return c * dx + s * dy, -s * dx + c * dy


def contact(r):
    bx, by = ball_in_robot(r)
    px, py = min(max(bx, -HX), HX), min(max(by, -HY), HY)
    return math.hypot(bx - px, by - py) < BALL_R + 0.5


def front_contact(r):
    bx, by = ball_in_robot(r)
    return contact(r) and bx >= HX - 0.5 and abs(by) <= HY + 1.0


def contact_side(r):
    bx, by = ball_in_robot(r)
    if bx >= HX - 0.5:
        return "front"
    if bx <= -HX + 0.5:
        return "back"
    return "side"


def motion(a, b):
    """How the robot centre moved from row a to row b: forward, back or turn (in place / pivot)."""
    t = math.radians(a["h"])
    along = (b["rx"] - a["rx"]) * math.cos(t) + (b["ry"] - a["ry"]) * math.sin(t)
    if abs(along) < 0.3 * math.hypot(b["rx"] - a["rx"], b["ry"] - a["ry"]) or abs(along) < 1e-6:
        return "turn"
    return "forward" if along > 0 else "back"


def last_both_visible(rows, upto):
    """(aligned?, primitives before `upto`) of the last state with ball and goal in view."""
    for k in range(upto, -1, -1):
        if rows[k]["ball_vis"] and rows[k]["goal_vis"]:
            return rows[k]["aligned"], upto - k
    return None, None


def final_push(rows, contacts):
    lc = contacts[-1]
    s = lc
    j = lc - 1
    while j >= 0:
        if contact(rows[j]):
            s = j
        elif s - j > 5:
            break
        j -= 1
    return s, lc


def push_features(rows, contacts):
    s, lc = final_push(rows, contacts)
    push = rows[s:lc + 1]
    lbv = last_both_visible(rows, s)
    a0 = lc
    while a0 > 0 and rows[a0 - 1]["action"] == rows[lc]["action"] and rows[a0 - 1]["dec"] == rows[lc]["dec"]:
        a0 -= 1
    drow = rows[a0 - 1] if a0 > 0 else rows[0]  # where the last-contact action was decided
    dst = parse_state(rows[lc]["dec"])
    return {
        "last_contact_dec_ball_txt": dst["ball_txt"],
        "last_contact_dec_true_sector": true_sector(drow),
        "last_contact_dec_mem_right": (not dst["ball_vis"]) and dst["ball_txt"].replace("lost-", "") == true_sector(drow),
        "last_contact_dec_rolled": ball_rolled_since_seen(rows, a0 - 1),
        "push_len": len(push),
        "prims_after_last_contact": len(rows) - 1 - lc,
        "push_start_aligned": rows[s]["aligned"],
        "push_pre30_aligned": any(r["aligned"] for r in rows[max(0, s - 30):s + 1]),
        "push_pre90_aligned": any(r["aligned"] for r in rows[max(0, s - 90):s + 1]),
        "last_both_vis_aligned": lbv[0], "last_both_vis_ago": lbv[1],
        "push_goal_vis_share": sum(r["goal_vis"] for r in push) / len(push),
        "push_ball_vis_share": sum(r["ball_vis"] for r in push) / len(push),
        "push_start_goal_vis": rows[s]["goal_vis"],
        "push_start_ball_vis": rows[s]["ball_vis"],
        "last_contact_side": contact_side(rows[lc]),
        "last_contact_action": rows[lc]["action"],
        "last_contact_dec": rows[lc]["dec"],
        "last_contact_dec_ball_vis": parse_state(rows[lc]["dec"])["ball_vis"],
        "last_contact_dec_goal_vis": parse_state(rows[lc]["dec"])["goal_vis"],
        "push_start_heading_err": heading_to_goal_err(rows[s]),
        "push_end_heading_err": heading_to_goal_err(rows[lc]),
        "push_end_cross_x": cross_x(rows[lc]),
        "push_start_behind_err": behind_err(rows[s]),
        "push_actions": dict(Counter(r["action"] for r in push)),
        "push_start_state": rows[s]["state"],
        "last_contact_state": rows[lc]["state"],
        "ball_edge_dist_push_start": min(rows[s]["bx"], SIDE - rows[s]["bx"], rows[s]["by"], SIDE - rows[s]["by"]),
    }


def true_sector(r, k=6):
    bx, by = ball_in_robot(r)
    ph = math.degrees(math.atan2(by, bx))
    return ("L" if ph >= 0 else "R") + str(min(k - 1, int(abs(ph) * k / 180)) + 1)


def ball_rolled_since_seen(rows, k):
    """Did the ball move since it was last in view, up to row k (the memory does not follow it)?"""
    j = k
    while j >= 0 and not rows[j]["ball_vis"]:
        j -= 1
    if j < 0 or j == k:
        return False
    return math.hypot(rows[k]["bx"] - rows[j]["bx"], rows[k]["by"] - rows[j]["by"]) > 3.0


def mem_right(rows):
    """Share of ball-lost primitives whose remembered sector is the true one (None: none lost)."""
    lost = [r for r in rows if not r["ball_vis"] and r["ball_txt"] != "unseen"]
    if not lost:
        return None
    return sum(r["ball_txt"].replace("lost-", "") == true_sector(r) for r in lost) / len(lost)


def dist(r):
    return math.hypot(r["bx"] - r["rx"], r["by"] - r["ry"])


def behind_err(r):
    """180 - angle at the ball between robot and goal centre: 0 = robot right behind the ball."""
    a1 = math.atan2(r["ry"] - r["by"], r["rx"] - r["bx"])
    a2 = math.atan2(GOAL_Y - r["by"], GCX - r["bx"])
    d = abs((math.degrees(a1 - a2) + 180) % 360 - 180)
    return 180.0 - d


def heading_to_goal_err(r):
    """Angle between the robot's heading and the direction ball -> goal centre (push quality)."""
    a = math.degrees(math.atan2(GOAL_Y - r["by"], GCX - r["bx"]))
    return abs((r["h"] - a + 180) % 360 - 180)


def cross_x(r):
    """Where a ball pushed along the heading meets y = 200 (None: heading away from the goal line)."""
    t = math.radians(r["h"])
    if math.sin(t) <= 1e-6:
        return None
    return r["bx"] + (GOAL_Y - r["by"]) * math.cos(t) / math.sin(t)


def edge_of(x, y):
    if y > SIDE:
        return "goal_line_in_mouth" if LPOST < x < RPOST else "goal_line_beside_goal"
    if y < 0:
        return "own_line_behind"
    if x < 0:
        return "side_x0"
    if x > SIDE:
        return "side_x200"
    return "inside"


def classify(rows):
    last = rows[-1]
    prev = rows[-2] if len(rows) > 1 else rows[-1]
    # the CSV prints 6 significant digits: a ball just past the line can read y = 200 exactly
    if last["by"] >= GOAL_Y - 1e-3 and prev["by"] < GOAL_Y and last["prim"] < 1800:
        t = (GOAL_Y - prev["by"]) / max(1e-9, last["by"] - prev["by"])
        cx = prev["bx"] + min(1.0, t) * (last["bx"] - prev["bx"])
        # the per-primitive interpolation is coarse; the simulator interpolates per substep
        if LPOST < cx < RPOST:
            return "goal"
    if not on_field(last["bx"], last["by"]) or (last["prim"] < 1800 and on_field(last["rx"], last["ry"])):
        return "ball_out"
    if not on_field(last["rx"], last["ry"]):
        return "robot_out"
    if last["prim"] >= 1800:
        return "truncated"
    return "unknown"


def segments(rows):
    """The actions the policy took: runs of primitives with the same action decided in the same
    state (r["dec"], the state before the primitive), at most 30 (the repetition cap)."""
    segs = []
    for r in rows:
        key = (r["dec"], r["action"])
        if segs and segs[-1][0] == key and segs[-1][1] < 30:
            segs[-1][1] += 1
        else:
            segs.append([key, 1])
    return segs


def best_period(tokens, max_p=40):
    best = (0, 0.0)
    for p in range(1, min(max_p, len(tokens) - 1) + 1):
        n = len(tokens) - p
        f = sum(tokens[i] == tokens[i + p] for i in range(n)) / n
        if f > best[1] + 1e-9:
            best = (p, f)
    return best


def episode_features(ep, rows):
    for i, r in enumerate(rows):
        r.update(parse_state(r["state"]))
        r["dec"] = rows[i - 1]["state"] if i else r["state"]  # first primitive: its own state
    oc = classify(rows)
    start = rows[0]
    moved = [i for i, r in enumerate(rows) if abs(r["bx"] - start["bx"]) > 1e-6 or abs(r["by"] - start["by"]) > 1e-6]
    f = {"ep": ep, "outcome": oc, "n": len(rows),
         "aligned": any(r["aligned"] for r in rows),
         "touched": bool(moved),
         "goal_ever_seen": any(r["goal_vis"] for r in rows),
         "ball_ever_seen": any(r["ball_vis"] for r in rows),
         "misdetected": sum(r["mis"] for r in rows),
         "state_wall_ever": any(r["wall"] != "none" for r in rows)}
    contacts = [i for i, r in enumerate(rows) if contact(r)]
    last = rows[-1]
    if oc == "robot_out":
        tail = rows[-30:]
        tw, ahead, behind = true_wall(rows[-2] if len(rows) > 1 else last)
        acts = Counter(r["action"] for r in tail)
        f.update({
            "exit_edge": edge_of(last["rx"], last["ry"]),
            "tail_ball_vis": sum(r["ball_vis"] for r in tail) / len(tail),
            "tail_goal_vis": sum(r["goal_vis"] for r in tail) / len(tail),
            "tail_neither": sum((not r["ball_vis"]) and (not r["goal_vis"]) for r in tail) / len(tail),
            "last_ball_vis": last["ball_vis"], "last_goal_vis": last["goal_vis"],
            "last_ball_txt": last["ball_txt"], "last_goal_txt": last["goal_txt"],
            "tail_actions": dict(acts), "last_action": last["action"],
            "last_seg_len": segments(rows)[-1][1],
            "ball_dist_end": dist(last), "ball_dist_min_tail": min(dist(r) for r in tail),
            "tail_contact": sum(contact(r) for r in tail),
            "ball_edge_dist_end": min(last["bx"], SIDE - last["bx"], last["by"], SIDE - last["by"]),
            "state_wall_last": last["wall"], "state_wall_tail_any": sorted({r["wall"] for r in tail} - {"none"}),
            "true_wall_before_exit": tw,
            "true_wall_tail_any": sorted({true_wall(r)[0] for r in tail} - {"none"}),
            "last_state": last["state"],
        })
        # Since when was the true wall key (ahead/behind) on, and did the state show it then?
        k = len(rows) - 2
        while k >= 0 and true_wall(rows[k])[0] != "none":
            k -= 1
        near = rows[k + 1:-1] if k + 1 < len(rows) - 1 else []
        f["true_near_prims"] = len(near)
        f["state_wall_during_true_near"] = sum(r["wall"] != "none" for r in near)
        f["near_actions"] = dict(Counter(r["action"] for r in near))
        f["near_states"] = dict(Counter(r["state"] for r in near))
        segs = segments(rows)
        n_last = segs[-1][1]
        first = len(rows) - n_last  # first row of the final action
        before = rows[first - 1] if first > 0 else rows[0]
        dec = parse_state(segs[-1][0][0])
        f["final_dec_state"] = segs[-1][0][0]
        f["final_dec_wall"] = dec["wall"]
        f["final_dec_ball_vis"], f["final_dec_goal_vis"] = dec["ball_vis"], dec["goal_vis"]
        f["final_dec_true_wall"] = true_wall(before)[0]
        f["final_motion"] = motion(before, last)
        f["final_action"] = segs[-1][0][1]
        prev_seg = segs[-2] if len(segs) > 1 else None
        f["after_capped_ss"] = bool(prev_seg and prev_seg[0][1] == "SS" and prev_seg[1] == 30 and prev_seg[0][0] == segs[-1][0][0])
        f["after_capped_any"] = bool(prev_seg and prev_seg[1] == 30 and prev_seg[0][0] == segs[-1][0][0])
        f["prev_action"] = prev_seg[0][1] if prev_seg else None
        f["last_actions"] = [(k[1], n) for k, n in segs[-6:]]
        # earlier answers in the final decision state (the first is the greedy one unless a rule acted)
        earlier = [k[1] for k, n in segs[:-1] if k[0] == segs[-1][0][0]]
        f["final_state_earlier_answers"] = len(earlier)
        f["final_differs_from_first_answer"] = bool(earlier) and earlier[0] != segs[-1][0][1]
        f["since_goal_seen"] = next((len(rows) - 1 - k for k in range(len(rows) - 1, -1, -1) if rows[k]["goal_vis"]), None)
    if oc == "ball_out":
        f["exit_edge"] = edge_of(last["bx"], last["by"])
        f["exit_x"], f["exit_y"] = last["bx"], last["by"]
        if contacts:
            f.update(push_features(rows, contacts))
    if oc == "goal" and contacts:
        f.update(push_features(rows, contacts))
    if oc == "truncated":
        tail = rows[-600:]
        segs = segments(tail)
        all_segs = segments(rows)
        first = {}
        for k, n in all_segs:
            first.setdefault(k[0], k[1])
        tail_start = len(all_segs) - len(segs)
        f["tail_rule_share"] = sum(k[1] != first[k[0]] for k, n in all_segs[tail_start:]) / max(1, len(segs))
        f["tail_decisions_per_state"] = len(segs) / max(1, len({k[0] for k, n in segs}))
        toks = [k for k, _ in segs]
        p, frac = best_period(toks)
        rx = [r["rx"] for r in tail]
        ry = [r["ry"] for r in tail]
        path = sum(math.hypot(tail[i]["rx"] - tail[i - 1]["rx"], tail[i]["ry"] - tail[i - 1]["ry"]) for i in range(1, len(tail)))
        # unwrapped sweep of the robot's polar angle around the ball while within 60 of it
        sweep, prev = 0.0, None
        for r in tail:
            if dist(r) < 60:
                a = math.degrees(math.atan2(r["ry"] - r["by"], r["rx"] - r["bx"]))
                if prev is not None:
                    sweep += (a - prev + 180) % 360 - 180
                prev = a
            else:
                prev = None
        f.update({
            "tail_ball_unseen": sum(not r["ball_vis"] for r in tail) / len(tail),
            "tail_ball_never_seen_label": sum(r["ball_txt"] == "unseen" for r in tail) / len(tail),
            "tail_goal_unseen": sum(not r["goal_vis"] for r in tail) / len(tail),
            "tail_both_vis": sum(r["ball_vis"] and r["goal_vis"] for r in tail) / len(tail),
            "tail_aligned": sum(r["aligned"] for r in tail) / len(tail),
            "tail_distinct_states": len({r["state"] for r in tail}),
            "tail_ss_share": sum(r["action"] == "SS" for r in tail) / len(tail),
            "tail_ball_mem_right": mem_right(tail),
            "tail_capped_share": sum(n for k, n in segs if n == 30) / len(tail),
            "tail_capped_ss_actions": sum(1 for k, n in segs if n == 30 and k[1] == "SS"),
            "tail_ss_actions": sum(1 for k, n in segs if k[1] == "SS"),
            "tail_distinct_state_actions": len(set(toks)),
            "tail_segments": len(segs),
            "tail_period": p, "tail_period_match": frac,
            "tail_top_states": Counter(r["state"] for r in tail).most_common(4),
            "tail_actions": dict(Counter(r["action"] for r in tail)),
            "tail_path": path,
            "tail_bbox": (max(rx) - min(rx), max(ry) - min(ry)),
            "tail_ball_dist_mean": sum(dist(r) for r in tail) / len(tail),
            "tail_ball_dist_min": min(dist(r) for r in tail),
            "tail_contact": sum(contact(r) for r in tail),
            "tail_ball_moved": math.hypot(tail[-1]["bx"] - tail[0]["bx"], tail[-1]["by"] - tail[0]["by"]),
            "tail_behind_err_min": min(behind_err(r) for r in tail),
            "tail_behind_near_share": sum(behind_err(r) < 30 and dist(r) < 40 for r in tail) / len(tail),
            "tail_orbit_sweep_deg": sweep,
            "ball_pos_end": (last["bx"], last["by"]),
            "ball_edge_dist_end": min(last["bx"], SIDE - last["bx"], last["by"], SIDE - last["by"]),
        })
    return f


def main():
    trace, run = sys.argv[1], sys.argv[2]
    eps = defaultdict(list)
    with open(trace) as fh:
        rd = csv.DictReader(fh)
        for row in rd:
            eps[int(row["run_episode"])].append({
                "prim": int(row["primitive"]), "action": row["action"], "state": row["state"],
                "mis": int(row["misdetected"]), "rx": float(row["robot_x"]), "ry": float(row["robot_y"]),
                "h": float(row["robot_heading_deg"]), "bx": float(row["ball_x"]), "by": float(row["ball_y"])})
    feats = [episode_features(ep, sorted(rows, key=lambda r: r["prim"])) for ep, rows in sorted(eps.items())]
    with open(run) as fh:
        js = json.loads(fh.readline())
    derived = Counter(f["outcome"] for f in feats)
    out = {"trace": trace, "outcomes_json": js["outcomes_d1"], "outcomes_trace": dict(derived),
           "aligned_json": js["aligned_d1"],
           "aligned_trace": {"episodes": sum(f["aligned"] for f in feats),
                             "goals": sum(f["aligned"] and f["outcome"] == "goal" for f in feats)},
           "success": js["success"], "learned_success": js.get("learned_success"), "search": js.get("search"),
           "episodes": feats}
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
