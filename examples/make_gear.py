#!/usr/bin/env python3
"""Write examples/spur-gear.json: a spur-gear profile with a keyed bore, as a JSON polygon.

16 teeth, module 2 (pitch radius 16), 20 deg pressure angle: involute flanks from the base circle
(r = 15.04) to the tip circle (r = 18), radial flanks below the base circle down to the root
circle (r = 13.5), tip and root lands as sampled arcs. The bore has radius 5 and a 2 x 1.3 keyway.
The polygon is sampled coarsely on purpose (an edge shorter than the target size stays one
segment; longer edges are split by the reader), so the boundary has C1 corners at the tips and
reflex (about 270 deg) corners at the roots.

    /usr/bin/python3 examples/make_gear.py          # rewrites examples/spur-gear.json

Deterministic: the output depends only on the constants below.
"""
import json
import math
import os

TEETH = 16
MODULE = 2.0
PRESSURE_ANGLE = math.radians(20.0)
BORE = 5.0
KEY_HALF_WIDTH = 1.0
KEY_TOP = 6.2
SIZE = 0.5

rp = MODULE * TEETH / 2          # pitch radius
rb = rp * math.cos(PRESSURE_ANGLE)  # base radius
ra = rp + MODULE                 # tip (addendum) radius
rf = rp - 1.25 * MODULE          # root (dedendum) radius


def inv(alpha):
    return math.tan(alpha) - alpha


def half_angle(r):
    """Half the angular thickness of a tooth at radius r (radial flank below the base circle)."""
    r = max(r, rb)
    return math.pi / (2 * TEETH) + inv(PRESSURE_ANGLE) - inv(math.acos(rb / r))


def polar(r, a):
    return [round(r * math.cos(a), 6), round(r * math.sin(a), 6)]


def outer():
    pts = []
    flank = [rf, rb] + [rb + (ra - rb) * k / 3 for k in (1, 2, 3)]
    for k in range(TEETH):
        c = 2 * math.pi * k / TEETH
        for r in flank:                      # right flank, going out
            pts.append(polar(r, c - half_angle(r)))
        pts.append(polar(ra, c))             # tip land midpoint
        for r in reversed(flank):            # left flank, going in
            pts.append(polar(r, c + half_angle(r)))
        a0 = c + half_angle(rf)
        a1 = c + 2 * math.pi / TEETH - half_angle(rf)
        for j in (1, 2, 3):                  # root land
            pts.append(polar(rf, a0 + (a1 - a0) * j / 4))
    return pts


def bore():
    a_key = math.asin(KEY_HALF_WIDTH / BORE)  # keyway edges meet the circle here
    start = math.pi / 2 + a_key
    end = math.pi / 2 - a_key + 2 * math.pi
    n = 30
    pts = [polar(BORE, start + (end - start) * j / n) for j in range(n + 1)]
    pts += [[KEY_HALF_WIDTH, KEY_TOP], [-KEY_HALF_WIDTH, KEY_TOP]]
    return pts


def main():
    doc = {"outer": outer(), "holes": [bore()], "size": SIZE}
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "spur-gear.json")
    with open(out, "w") as f:
        f.write('{"size": %s,\n "outer": [\n' % SIZE)
        f.write(",\n".join("  " + json.dumps(p) for p in doc["outer"]))
        f.write('\n ],\n "holes": [[\n')
        f.write(",\n".join("  " + json.dumps(p) for p in doc["holes"][0]))
        f.write("\n ]]\n}\n")
    print(f"{out}: {len(doc['outer'])} outer points, {len(doc['holes'][0])} bore points")


if __name__ == "__main__":
    main()
