#!/usr/bin/env python3
"""Pen-up travel of flowfold's HPGL files against a slow, thorough reference ordering (outside the product).

    python3 bench/cutter_order.py OUT-1.plt [OUT-2.plt ...] [--restarts 20] [--seed 1]

Reads each .plt (our own subset: IN, SPn, PUx,y, PDx,y,...; 40 units per mm), takes its strokes as they are
(polylines, closed when a stroke ends where it starts) and reorders them with many randomised greedy starts,
each improved by 2-opt and Or-opt until nothing gains, loops entered at their best corner, under the one rule
the physical job has: a closed cut that is not inside another (a piece's outline) comes after every stroke that
starts inside it. Prints per file and in total: the travel as written, the reference's, and their ratio.
"""
import math
import random
import sys


def read_plt(path):
    strokes, pen, cur = [], 1, None
    for cmd in open(path).read().replace("\n", "").split(";"):
        if not cmd:
            continue
        op, args = cmd[:2], cmd[2:]
        nums = [float(x) / 40 for x in args.split(",")] if args else []
        if op == "SP":
            pen = int(float(args))
        elif op == "PU" and nums:
            cur = {"pen": pen, "pts": [(nums[0], nums[1])]}
            strokes.append(cur)
        elif op == "PD":
            cur["pts"] += list(zip(nums[0::2], nums[1::2]))
    for s in strokes:
        p = s["pts"]
        s["closed"] = len(p) > 3 and math.dist(p[0], p[-1]) < 1e-9
        if s["closed"]:
            p.pop()
    return strokes


def travel(strokes, start=(0.0, 0.0)):
    t, pos = 0.0, start
    for s in strokes:
        t += math.dist(pos, s["pts"][0])
        pos = s["pts"][0] if s["closed"] else s["pts"][-1]
    return t


def inside(pt, poly):
    x, y = pt
    c = False
    for i in range(len(poly)):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % len(poly)]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            c = not c
    return c


def constraints(strokes):
    """must_before[i]: strokes that must run before stroke i (i an outline)."""
    loops = [i for i, s in enumerate(strokes) if s["pen"] == 1 and s["closed"]]
    outer = [i for i in loops if not any(j != i and inside(strokes[i]["pts"][0], strokes[j]["pts"]) for j in loops)]
    before = {i: set() for i in range(len(strokes))}
    for o in outer:
        for i, s in enumerate(strokes):
            if i != o and inside(s["pts"][0], strokes[o]["pts"]):
                before[o].add(i)
    return before


def entry_exit(s):
    return s["pts"][0], (s["pts"][0] if s["closed"] else s["pts"][-1])


def turned(s, p):
    """s entered nearest p: an open stroke maybe reversed, a loop rotated."""
    pts = s["pts"]
    if s["closed"]:
        k = min(range(len(pts)), key=lambda i: math.dist(p, pts[i]))
        return dict(s, pts=pts[k:] + pts[:k])
    if math.dist(p, pts[-1]) < math.dist(p, pts[0]):
        return dict(s, pts=pts[::-1])
    return s


def feasible(order, before):
    pos = {id(s["key"]): i for i, s in enumerate(order)} if False else {s["key"]: i for i, s in enumerate(order)}
    return all(pos[b] < pos[a] for a, bs in before.items() for b in bs)


def improve(seq, before, start):
    improved = True
    while improved:
        improved = False
        n = len(seq)
        # 2-opt with reversal of seq[i..j], kept only when the precedence still holds.
        for i in range(n):
            a = start if i == 0 else entry_exit(seq[i - 1])[1]
            for j in range(i, n):
                bi, _ = entry_exit(seq[i])
                _, cj = entry_exit(seq[j])
                d = entry_exit(seq[j + 1])[0] if j + 1 < n else None
                old = math.dist(a, bi) + (math.dist(cj, d) if d else 0)
                new = math.dist(a, cj) + (math.dist(bi, d) if d else 0)
                if new < old - 1e-9:
                    cand = seq[:i] + [dict(s, pts=s["pts"] if s["closed"] else s["pts"][::-1]) for s in reversed(seq[i:j + 1])] + seq[j + 1:]
                    if feasible(cand, before):
                        seq[:] = cand
                        improved = True
        # Or-opt: one stroke to another place.
        for i in range(n):
            s = seq.pop(i)
            base = travel(seq[:], start) if False else None
            best, best_at = None, None
            cur_cost = travel(seq[:i] + [s] + seq[i:], start)
            for g in range(len(seq) + 1):
                if g == i:
                    continue
                cand = seq[:g] + [s] + seq[g:]
                c = travel(cand, start)
                if c < cur_cost - 1e-9 and (best is None or c < best) and feasible(cand, before):
                    best, best_at = c, g
            if best_at is None:
                seq.insert(i, s)
            else:
                seq.insert(best_at, s)
                improved = True
        # Loops entered at their cheapest corner between their neighbours.
        for i, s in enumerate(seq):
            if s["closed"]:
                p = start if i == 0 else entry_exit(seq[i - 1])[1]
                q = entry_exit(seq[i + 1])[0] if i + 1 < len(seq) else None
                pts = s["pts"]
                k = min(range(len(pts)), key=lambda k: math.dist(p, pts[k]) + (math.dist(pts[k], q) if q else 0))
                if k:
                    old = math.dist(p, pts[0]) + (math.dist(pts[0], q) if q else 0)
                    new = math.dist(p, pts[k]) + (math.dist(pts[k], q) if q else 0)
                    if new < old - 1e-9:
                        seq[i] = dict(s, pts=pts[k:] + pts[:k])
                        improved = True
    return seq


def reference(strokes, restarts, rng):
    for k, s in enumerate(strokes):
        s["key"] = k
    before = constraints(strokes)
    best = None
    for r in range(restarts):
        left, seq, pos = set(range(len(strokes))), [], (0.0, 0.0)
        while left:
            ready = [i for i in left if not (before[i] & left)]
            def near(i):
                s = strokes[i]
                pts = s["pts"] if s["closed"] else [s["pts"][0], s["pts"][-1]]
                return min(math.dist(pos, p) for p in pts)
            ready.sort(key=near)
            pick = ready[0] if r == 0 else ready[min(len(ready) - 1, int(rng.expovariate(1.5)))]
            left.remove(pick)
            s = turned(strokes[pick], pos)
            seq.append(s)
            pos = entry_exit(s)[1]
        seq = improve(seq, before, (0.0, 0.0))
        t = travel(seq)
        if best is None or t < best:
            best = t
    return best


def main():
    args = sys.argv[1:]
    restarts, seed = 20, 1
    if "--restarts" in args:
        i = args.index("--restarts")
        restarts = int(args[i + 1])
        del args[i:i + 2]
    if "--seed" in args:
        i = args.index("--seed")
        seed = int(args[i + 1])
        del args[i:i + 2]
    rng = random.Random(seed)
    total_ours = total_ref = 0.0
    for f in args:
        strokes = read_plt(f)
        ours = travel(strokes)
        ref = reference(strokes, restarts, rng)
        total_ours += ours
        total_ref += ref
        print(f"{f}: {len(strokes)} strokes, pen-up {ours / 1000:.3f} m, reference {ref / 1000:.3f} m, ratio {ours / ref:.3f}")
    if len(args) > 1:
        print(f"total: pen-up {total_ours / 1000:.3f} m, reference {total_ref / 1000:.3f} m, ratio {total_ours / total_ref:.3f}")


if __name__ == "__main__":
    main()
