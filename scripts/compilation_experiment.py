#!/usr/bin/env python3
"""The unseen-object experiment of docs/compilation.md (Aein, Aksoy, Woergoetter, IJRR 2019, scaled):
40 object classes the ADT database has never seen, in five of the thesis's categories (Figure
2.15) with shapes and sizes unlike the library's, two instructions each, three poses drawn at
random in the reachable region per instruction.

Writes into OUT: unseen.act (the classes), one scene file per instruction and pose, and
instructions.tsv (key, scene file, scene, instruction). Deterministic for a given seed.

  scripts/compilation_experiment.py OUT [SEED]
"""
import math
import os
import random
import sys

out = sys.argv[1]
rng = random.Random(int(sys.argv[2]) if len(sys.argv) > 2 else 2019)
os.makedirs(out, exist_ok=True)

# Eight classes in each of five categories; sizes in cm. The library's own: apples and oranges
# r 4, cucumbers and the like r 1.5-4 / 14-18 long, cups r 3 and 4.5, boxes 12 and 4 cm edges,
# a 22 cm bottle of r 3.5.
classes = []
for i, r in enumerate([2.6, 2.9, 3.2, 3.5, 4.6, 4.9, 5.2, 5.5]):
    classes.append((f"ball_{i + 1}", "round_fruit", f"sphere(radius = {r} cm)", 4 / 3 * math.pi * r**3 * 0.7, (r, r)))
for i, (a, b, c) in enumerate([(5, 5, 5), (6, 6, 6), (7, 5, 4), (8, 6, 5), (6, 4, 8), (5, 5, 9), (9, 6, 4), (7, 7, 7)]):
    classes.append((f"block_{i + 1}", "cube", f"box(size = ({a} cm, {b} cm, {c} cm))", a * b * c * 0.5, (a / 2, b / 2)))
for i, (r, h) in enumerate([(3.4, 6), (3.6, 10), (3.8, 7), (4.0, 11), (4.2, 6.5), (5.0, 8), (5.2, 12), (4.8, 9.5)]):
    classes.append((f"beaker_{i + 1}", "cup", f"vessel(radius = {r} cm, height = {h} cm, wall = 3 mm)", 80 + 2 * r * h, (r, r)))
for i, (r, l) in enumerate([(1.3, 9), (1.6, 11), (1.9, 20), (2.1, 12), (2.4, 10), (2.6, 13), (1.7, 21), (2.8, 9)]):
    classes.append((f"rod_{i + 1}", "long_fruit", f"capsule(radius = {r} cm, length = {l} cm)", math.pi * r * r * l * 0.6, (l / 2 + r, r)))
for i, (r, h) in enumerate([(3.0, 16), (3.2, 18), (3.8, 15), (4.0, 17), (4.2, 14), (2.8, 15), (3.6, 19), (4.4, 16)]):
    classes.append((f"flask_{i + 1}", "bottle", f"vessel(radius = {r} cm, height = {h} cm, wall = 3 mm)", 150 + 8 * r * h, (r, r)))

with open(os.path.join(out, "unseen.act"), "w") as f:
    f.write("# 40 object classes no ADT of the database has: five categories of thesis Figure 2.15,\n"
            "# sizes unlike the library's (scripts/compilation_experiment.py).\n")
    f.write('import "std.act"\n')
    for name, parent, shape, mass, _ in classes:
        f.write(f"class {name} : {parent} {{ shape = {shape}; mass = {mass:.0f} g }}\n")

# Each instruction: a template sentence, the other object it needs (class, footprint radius, how
# near main it goes: None for anywhere apart, else the gap between their edges).
templates = [
    ("Put the {o} on the plate", ("plate_white", 0.11, None)),
    ("Drop the {o} into the bucket", ("orange_bucket", 0.09, None)),  # main on a board: drop's primary_support
    ("Shake the {o} and put it on the plate", ("plate_white", 0.11, None)),
    ("Pick and place the {o}", None),
    ("Push the {o} away from the box", ("box", 0.06, 0.002)),
    ("Put the {o} on the box", ("box", 0.085, None)),
]


def reachable(x, y):
    return 0.33 <= math.hypot(x, y) <= 0.66 and x >= 0.3 and abs(y) <= 0.35


def draw(half, other):
    """Main's (x, y, yaw) and the other object's place: anywhere apart, or against main (x, y
    half extents `half` at yaw 0) on one of its sides, touching as push apart's first column needs."""
    radius = math.hypot(*half)
    while True:
        x, y = rng.uniform(0.33, 0.62), rng.uniform(-0.3, 0.3)
        if not reachable(x, y):
            continue
        if other is None:
            return (x, y, rng.uniform(-90, 90)), None
        cls, r2, gap = other
        if gap is None:
            ox, oy = rng.uniform(0.33, 0.62), rng.uniform(-0.3, 0.3)
            if reachable(ox, oy) and math.hypot(ox - x, oy - y) > radius + r2 + 0.06:
                return (x, y, rng.uniform(-90, 90)), (ox, oy)
        else:
            side = rng.choice([(1, 0), (-1, 0), (0, 1), (0, -1)])
            d = (half[0] if side[0] else half[1]) + r2 + gap
            ox, oy = x + d * side[0], y + d * side[1]
            if reachable(ox, oy):
                return (x, y, 0.0), (ox, oy)


rows = []
for k, (name, parent, shape, mass, half_cm) in enumerate(classes):
    for t in (2 * k % len(templates), (2 * k + 1) % len(templates)):
        sentence, other = templates[t]
        on_board = sentence.startswith("Drop")
        words = name.replace("_", " ")
        instruction = sentence.format(o=words)
        for pose in (1, 2, 3):
            key = f"{name}-{t + 1}-{pose}"
            half = (0.15, 0.15) if on_board else (half_cm[0] / 100, half_cm[1] / 100)
            (x, y, yaw), place = draw(half, other)
            scene = key.replace("-", "_")
            with open(os.path.join(out, f"{key}.act"), "w") as f:
                f.write('import "unseen.act"\n')
                f.write(f"scene {scene} {{ robot lwr_sdh; noise = 1 mm; seed = {pose}\n")
                if on_board:
                    f.write(f"  object board1 : gray_board at ({x:.3f}, {y:.3f})\n")
                f.write(f"  object obj1 : {name} at ({x:.3f}, {y:.3f}) yaw {yaw:.0f} deg\n")
                if other is not None:
                    f.write(f"  object other1 : {other[0]} at ({place[0]:.3f}, {place[1]:.3f})\n")
                f.write("}\n")
            rows.append((key, f"{key}.act", scene, instruction))

with open(os.path.join(out, "instructions.tsv"), "w") as f:
    for row in rows:
        f.write("\t".join(row) + "\n")
print(f"{len(classes)} classes, {len(rows) // 3} instructions, {len(rows)} scenes in {out}")
