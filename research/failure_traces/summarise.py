#!/usr/bin/env python3
"""summarise.py: the failure-class figures over seeds, from analyse.py's feat-sS.json files.

Usage: summarise.py feat-s1.json feat-s2.json [...]   (prints the tables; per seed in brackets)
"""
import json, sys
from collections import Counter, defaultdict


def load(paths):
    seeds = []
    for p in paths:
        with open(p) as fh:
            seeds.append(json.load(fh))
    return seeds


def per(seeds, cls):
    for s in seeds:
        for e in s["episodes"]:
            e["seed"] = s["trace"].split("trace-s")[-1].split(".")[0]
    return [[e for e in s["episodes"] if e["outcome"] == cls] for s in seeds]


def fmt_count(lists, pred):
    per_seed = [sum(1 for e in l if pred(e)) for l in lists]
    return f"{sum(per_seed)} [{'/'.join(map(str, per_seed))}]"


def mean(xs):
    xs = list(xs)
    return sum(xs) / len(xs) if xs else float("nan")


def hist(lists, key):
    c = Counter()
    for l in lists:
        for e in l:
            v = e.get(key)
            c[str(v)] += 1
    return dict(c.most_common())


def main():
    seeds = load(sys.argv[1:])
    print("== check: outcomes derived from the trace vs the run's outcomes_d1; aligned episodes")
    for s in seeds:
        print(" ", s["trace"], "trace", s["outcomes_trace"], "json", s["outcomes_json"],
              "| aligned trace", s["aligned_trace"], "json", s["aligned_json"], "| d1", s["success"]["1"],
              "learned d1", (s.get("learned_success") or {}).get("1"))
    print("\n== Q1: episodes, ever aligned, ever touched the ball (sum [per seed])")
    for cls in ["goal", "robot_out", "ball_out", "truncated"]:
        L = per(seeds, cls)
        print(f"  {cls:10s} n={fmt_count(L, lambda e: True):14s} aligned={fmt_count(L, lambda e: e['aligned']):14s}"
              f" touched={fmt_count(L, lambda e: e['touched']):14s} goal_ever_seen={fmt_count(L, lambda e: e['goal_ever_seen'])}"
              f" ball_ever_seen={fmt_count(L, lambda e: e['ball_ever_seen'])}")

    L = per(seeds, "robot_out")
    A = [e for l in L for e in l]
    print("\n== Q2 robot_out (n=%d)" % len(A))
    print("  exit edge:", hist(L, "exit_edge"))
    print("  last 30 prims: mean share ball visible %.2f, goal visible %.2f, neither %.2f" %
          (mean(e["tail_ball_vis"] for e in A), mean(e["tail_goal_vis"] for e in A), mean(e["tail_neither"] for e in A)))
    print("  at exit: ball visible", fmt_count(L, lambda e: e["last_ball_vis"]), "goal visible", fmt_count(L, lambda e: e["last_goal_vis"]),
          "neither", fmt_count(L, lambda e: not e["last_ball_vis"] and not e["last_goal_vis"]))
    print("  ball label at exit:", dict(Counter(e["last_ball_txt"].split(",")[0] if not e["last_ball_vis"] else "visible" for e in A)))
    print("  goal label at exit:", dict(Counter(e["last_goal_txt"] if not e["last_goal_vis"] else "visible" for e in A)))
    acts = Counter()
    for e in A:
        acts.update(e["tail_actions"])
    print("  actions in last 30 prims:", dict(acts.most_common()))
    print("  last action:", dict(Counter(e["last_action"] for e in A).most_common()),
          "; last action's run length mean %.1f" % mean(e["last_seg_len"] for e in A))
    bd = sorted(e["ball_dist_end"] for e in A)
    print("  ball distance at exit: median %.0f, <30: %d, 30-80: %d, >80: %d" %
          (bd[len(bd) // 2], sum(d < 30 for d in bd), sum(30 <= d < 80 for d in bd), sum(d >= 80 for d in bd)))
    print("  touching the ball in last 30 prims:", fmt_count(L, lambda e: e["tail_contact"] > 0),
          "; ball within 20 of an edge at exit:", fmt_count(L, lambda e: e["ball_edge_dist_end"] < 20),
          "; both:", fmt_count(L, lambda e: e["tail_contact"] > 0 and e["ball_edge_dist_end"] < 20))
    print("  state wall key at the exit primitive:", hist(L, "state_wall_last"))
    print("  state showed a wall key in last 30:", fmt_count(L, lambda e: e["state_wall_tail_any"]),
          "; true-pose wall key in last 30:", fmt_count(L, lambda e: e["true_wall_tail_any"]))
    print("  true-pose wall key just before exit:", hist(L, "true_wall_before_exit"))
    print("  prims with the true-pose key on before exit: mean %.1f; of them the state showed a wall key: %d of %d" %
          (mean(e["true_near_prims"] for e in A), sum(e["state_wall_during_true_near"] for e in A), sum(e["true_near_prims"] for e in A)))
    print("  goal never seen in the episode (posts unknown => no wall key):", fmt_count(L, lambda e: not e["goal_ever_seen"]))
    na = Counter()
    ns = Counter()
    for e in A:
        na.update(e["near_actions"])
        ns.update(e["near_states"])
    print("  final action decided in a state with: wall key", hist(L, "final_dec_wall"), "; true-pose key", hist(L, "final_dec_true_wall"))
    print("  final action's motion:", hist(L, "final_motion"), "; final action:", hist(L, "final_action"))
    c = Counter((e["final_dec_wall"], e["final_dec_true_wall"], e["final_motion"]) for e in A)
    print("  (state key, true key, motion) of the final action:", dict(c.most_common()))
    known = lambda e: (e["final_dec_wall"] == "ahead" and e["final_motion"] == "forward") or (e["final_dec_wall"] == "behind" and e["final_motion"] == "back")
    print("  drove into the wall its state named (ahead+forward or behind+back):", fmt_count(L, known),
          "; state named no wall:", fmt_count(L, lambda e: e["final_dec_wall"] == "none"),
          "; state named the other end:", fmt_count(L, lambda e: e["final_dec_wall"] != "none" and not known(e)))
    print("  final action right after a capped (30-primitive) action in the same state:", fmt_count(L, lambda e: e["after_capped_any"]),
          "; of them after capped SS:", fmt_count(L, lambda e: e["after_capped_ss"]))
    nk = [[e for e in l if e["final_dec_wall"] == "none"] for l in L]
    print("  of the final decisions with no wall key: the state never showed any wall key in the episode (posts likely never seen whole):",
          fmt_count(nk, lambda e: not e["state_wall_ever"]), "; it had shown one earlier:", fmt_count(nk, lambda e: e["state_wall_ever"]))
    sg = sorted(e["since_goal_seen"] for e in A if e["since_goal_seen"] is not None)
    print("  primitives since the goal was last in view at exit: median %d, >100: %d of %d" % (sg[len(sg) // 2], sum(x > 100 for x in sg), len(sg)))
    print("  final state decided earlier in the episode:", fmt_count(L, lambda e: e["final_state_earlier_answers"] > 0),
          "; final answer differs from the first answer there (a rule, not greedy):", fmt_count(L, lambda e: e["final_differs_from_first_answer"]))
    print("  final decision: ball visible", fmt_count(L, lambda e: e["final_dec_ball_vis"]), "goal visible", fmt_count(L, lambda e: e["final_dec_goal_vis"]))
    print("  final decision states (top 8):", Counter(e["final_dec_state"] for e in A).most_common(8))
    print("  actions while the true key was on:", dict(na.most_common()))
    print("  states while the true key was on (top 8):", ns.most_common(8))

    L = per(seeds, "ball_out")
    A = [e for l in L for e in l]
    print("\n== Q3 ball_out (n=%d)" % len(A))
    print("  exit edge:", hist(L, "exit_edge"))
    print("  exits on the goal line: x<75:", sum(e["exit_edge"] == "goal_line_beside_goal" and e["exit_x"] < 75 for e in A),
          "x>125:", sum(e["exit_edge"] == "goal_line_beside_goal" and e["exit_x"] > 125 for e in A),
          "| within 25 of a post:", sum(e["exit_edge"] == "goal_line_beside_goal" and min(abs(e["exit_x"] - 75), abs(e["exit_x"] - 125)) < 25 for e in A))
    P = [e for e in A if "push_len" in e]
    G = [e for l in per(seeds, "goal") for e in l if "push_len" in e]
    med = lambda xs: sorted(xs)[len(xs) // 2] if xs else None
    print("  %-44s %-22s %s" % ("final push (contacts, gaps <= 5 prims)", "ball_out (sum [seeds])", "goals (sum)"))
    rows = [
        ("n with a push", lambda e: True),
        ("push start aligned", lambda e: e["push_start_aligned"]),
        ("aligned within 30 prims before the push", lambda e: e["push_pre30_aligned"]),
        ("aligned within 90 prims before the push", lambda e: e["push_pre90_aligned"]),
        ("last ball+goal view before the push aligned", lambda e: e["last_both_vis_aligned"] is True),
        ("last ball+goal view before: not aligned", lambda e: e["last_both_vis_aligned"] is False),
        ("no ball+goal view before the push at all", lambda e: e["last_both_vis_aligned"] is None),
        ("goal visible at push start", lambda e: e["push_start_goal_vis"]),
        ("goal in view < 50% of the push", lambda e: e["push_goal_vis_share"] < 0.5),
        ("ball visible at push start", lambda e: e["push_start_ball_vis"]),
        ("last contact decided with ball visible", lambda e: e["last_contact_dec_ball_vis"]),
        ("last contact decided with goal visible", lambda e: e["last_contact_dec_goal_vis"]),
        ("last contact at the robot's front", lambda e: e["last_contact_side"] == "front"),
        ("last contact at its side", lambda e: e["last_contact_side"] == "side"),
        ("last contact at its back", lambda e: e["last_contact_side"] == "back"),
        ("robot behind ball at push start (err<30)", lambda e: e["push_start_behind_err"] < 30),
        ("ball within 20 of an edge at push start", lambda e: e["ball_edge_dist_push_start"] < 20),
        ("push <= 3 prims (a bump, not a dribble)", lambda e: e["push_len"] <= 3),
    ]
    for name, pred in rows:
        print("  %-44s %-22s %d of %d" % (name, fmt_count([[e for e in l if "push_len" in e] for l in L], pred), sum(1 for e in G if pred(e)), len(G)))
    print("  push length median: ball_out %s, goals %s; prims from last contact to out: median %s" %
          (med([e["push_len"] for e in P]), med([e["push_len"] for e in G]), med([e["prims_after_last_contact"] for e in P])))
    print("  heading vs ball->goal at last contact: median ball_out %.0f deg, goals %.0f deg" %
          (med([e["push_end_heading_err"] for e in P]), med([e["push_end_heading_err"] for e in G])))
    B = [[e for e in l if "push_len" in e and e["last_contact_side"] == "back"] for l in L]
    Bf = [e for l in B for e in l]
    print("  back bumps (%d): decided with ball visible %d; memory said behind (sector 4-6) %d; memory right %d; ball had rolled since last seen %d; actions %s" %
          (len(Bf), sum(not e["last_contact_dec_ball_txt"].startswith(("lost", "unseen")) for e in Bf),
           sum(e["last_contact_dec_ball_txt"][-1] in "456" and e["last_contact_dec_ball_txt"].startswith("lost") for e in Bf),
           sum(e["last_contact_dec_mem_right"] for e in Bf), sum(e["last_contact_dec_rolled"] for e in Bf),
           dict(Counter(e["last_contact_action"] for e in Bf))))
    print("    their decision labels vs true sector:", [(e["last_contact_dec_ball_txt"], e["last_contact_dec_true_sector"]) for e in Bf])
    print("    exit edge of back bumps:", dict(Counter(e["exit_edge"] for e in Bf)), "; of front pushes:",
          dict(Counter(e["exit_edge"] for e in P if e["last_contact_side"] == "front")))
    Fr = [e for e in P if e["last_contact_side"] == "front"]
    print("  front pushes (%d): goal visible at the last contact's decision %d; ball visible %d; heading err at last contact median %s" %
          (len(Fr), sum(e["last_contact_dec_goal_vis"] for e in Fr), sum(e["last_contact_dec_ball_vis"] for e in Fr),
           med([round(e["push_end_heading_err"]) for e in Fr])))
    print("  last-contact action:", dict(Counter(e["last_contact_action"] for e in P).most_common()))
    print("  last-contact decision states (top 8):", Counter(e["last_contact_dec"] for e in P).most_common(8))
    print("  exit x on the goal line:", sorted(round(e["exit_x"]) for e in A if e["exit_edge"] == "goal_line_beside_goal"))

    L = per(seeds, "truncated")
    A = [e for l in L for e in l]
    print("\n== Q4 truncated (n=%d), last 600 prims" % len(A))
    print("  mean over episodes: ball unseen %.2f, goal unseen %.2f, both visible %.2f, aligned %.2f, SS share %.2f, capped-action share %.2f,"
          " distinct states %.1f, distinct (state,action) %.1f, actions %.0f, robot bbox %.0fx%.0f, ball dist mean %.0f, ball moved %.0f, orbit sweep |%.0f| deg" %
          (mean(e["tail_ball_unseen"] for e in A), mean(e["tail_goal_unseen"] for e in A), mean(e["tail_both_vis"] for e in A),
           mean(e["tail_aligned"] for e in A), mean(e["tail_ss_share"] for e in A), mean(e["tail_capped_share"] for e in A),
           mean(e["tail_distinct_states"] for e in A), mean(e["tail_distinct_state_actions"] for e in A), mean(e["tail_segments"] for e in A),
           mean(e["tail_bbox"][0] for e in A), mean(e["tail_bbox"][1] for e in A), mean(e["tail_ball_dist_mean"] for e in A),
           mean(e["tail_ball_moved"] for e in A), mean(abs(e["tail_orbit_sweep_deg"]) for e in A)))
    print("  decisions per distinct decision state in the tail: mean %.1f; share of tail decisions whose answer differs from the episode's first answer in that state (loop/deadlock/chatter rules): %.2f" %
          (mean(e["tail_decisions_per_state"] for e in A), mean(e["tail_rule_share"] for e in A)))
    mr = [e["tail_ball_mem_right"] for e in A if e["tail_ball_mem_right"] is not None]
    print("  ball lost in the tail: the remembered sector is the true one in %.2f of those primitives (mean over episodes; min %.2f)" % (mean(mr), min(mr)))
    print("  ball unseen > 80% of the tail:", fmt_count(L, lambda e: e["tail_ball_unseen"] > 0.8),
          "; goal unseen > 80%:", fmt_count(L, lambda e: e["tail_goal_unseen"] > 0.8),
          "; SS > 50% of prims:", fmt_count(L, lambda e: e["tail_ss_share"] > 0.5),
          "; ball never touched in the tail:", fmt_count(L, lambda e: e["tail_contact"] == 0),
          "; robot bbox < 40x40:", fmt_count(L, lambda e: max(e["tail_bbox"]) < 40),
          "; |orbit sweep| > 360:", fmt_count(L, lambda e: abs(e["tail_orbit_sweep_deg"]) > 360),
          "; near-behind (<30 deg, <40 away) > 20%:", fmt_count(L, lambda e: e["tail_behind_near_share"] > 0.2))
    for e in A:
        print("  s%s ep %3d: ball unseen %.2f (never-seen %.2f) goal unseen %.2f both %.2f aligned %.2f | states %d, (s,a) %d, actions %d,"
              " period %d match %.2f | robot path %.0f bbox %.0fx%.0f | ball dist mean %.0f min %.0f, contact %d, ball moved %.0f,"
              " edge %.0f | behind-err min %.0f, near-behind %.2f, orbit sweep %.0f deg"
              % (e["seed"], e["ep"], e["tail_ball_unseen"], e["tail_ball_never_seen_label"], e["tail_goal_unseen"], e["tail_both_vis"],
                 e["tail_aligned"], e["tail_distinct_states"], e["tail_distinct_state_actions"], e["tail_segments"],
                 e["tail_period"], e["tail_period_match"], e["tail_path"], *e["tail_bbox"], e["tail_ball_dist_mean"],
                 e["tail_ball_dist_min"], e["tail_contact"], e["tail_ball_moved"], e["ball_edge_dist_end"],
                 e["tail_behind_err_min"], e["tail_behind_near_share"], e["tail_orbit_sweep_deg"]))
        print("          SS share %.2f, capped share %.2f, SS actions %d (capped %d)" % (e["tail_ss_share"], e["tail_capped_share"], e["tail_ss_actions"], e["tail_capped_ss_actions"]))
        print("          top states:", e["tail_top_states"], "actions:", e["tail_actions"])


if __name__ == "__main__":
    main()
