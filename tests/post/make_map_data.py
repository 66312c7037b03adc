#!/usr/bin/env python3
"""Writes the stored test dumps of the crack map and the strength histogram (tests/post.cmake):
  data/wst_map.dump (+ data/wst_map_series.txt): a 24 x 24 x 12 mm WST-like block of bonds on a
    grid, z the thinnest axis; failed bonds on the plane x = 12 mm below the notch tip with known
    modes, and one broken-in-shear bond alone at (5, 20, 6) mm;
(data/weibull_bonds.dump is the add-on's own draw: tests/post/data/README.md).
Rerun it only to change the data: python3 tests/post/make_map_data.py"""
import os

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")
cols = " ".join("c_fjl[%d]" % k for k in list(range(1, 14)) + [15, 17])

def row(tag1, tag2, x, y, z, intact, ten, she, state, t=6e6):
    first = 100 if state > 0 else -1
    return "%d %d %.6g %.6g %.6g 1 0 0 %d %d %d %d %d %.9g 1e-4" % (tag1, tag2, x, y, z, intact, ten, she, state, first, t)

def dump(path, rows, box):
    with open(path, "w") as f:
        f.write("ITEM: TIMESTEP\n1000\nITEM: NUMBER OF ENTRIES\n%d\nITEM: BOX BOUNDS ff ff ff\n" % len(rows))
        for lo, hi in box:
            f.write("%g %g\n" % (lo, hi))
        f.write("ITEM: ENTRIES %s\n" % cols)
        f.write("\n".join(rows) + "\n")

# ---- WST-like block: intact grid every 2 mm (x 1..23, y 1..23, z 1..11), skipping x = 12 mm
rows, tag = [], 1
for i in range(12):
    for j in range(12):
        for k in range(6):
            x, y, z = 1e-3 + 2e-3 * i, 1e-3 + 2e-3 * j, 1e-3 + 2e-3 * k
            rows.append(row(tag, tag + 1, x, y, z, 16, 0, 0, 0)); tag += 2
# failed bonds on x = 12 mm, y from 1 to 14.5 mm (below the notch tip at 15.4 mm), z 1.5..10.5 mm
# broken (state 2): 16 failed elements; damaged (state 1): 4 failed
modes = []  # (state, tension, shear) cycling by position: counts known below
for j in range(8):            # y = 1.5 + 1.75 j mm
    for k in range(4):        # z = 1.5 + 3 k mm
        n = j * 4 + k
        if n < 20:   m = (2, 16, 0)   # 20 broken in tension
        elif n < 24: m = (2, 0, 16)   # 4 broken in shear
        elif n < 27: m = (2, 10, 6)   # 3 broken mixed
        elif n < 30: m = (1, 4, 0)    # 3 damaged in tension
        elif n < 31: m = (1, 0, 4)    # 1 damaged in shear
        else:        m = (1, 2, 2)    # 1 damaged mixed
        st, te, sh = m
        rows.append(row(tag, tag + 1, 12e-3, 1.5e-3 + 1.75e-3 * j, 1.5e-3 + 3e-3 * k, 16 - te - sh, te, sh, st)); tag += 2
rows.append(row(tag, tag + 1, 5e-3, 20e-3, 6e-3, 0, 0, 16, 2))  # the lone broken-in-shear bond
dump(os.path.join(here, "wst_map.dump"), rows, [(0, 0.024), (0, 0.024), (0, 0.012)])
with open(os.path.join(here, "wst_map_series.txt"), "w") as f:
    for k, v in [("ligament_width", 0.012), ("ligament_height", 0.0154), ("lever", 0.01), ("youngs_modulus", 5e10),
                 ("wedge_angle_deg", 10), ("wedge_friction", 0), ("notch_tip_x", 0.012), ("notch_tip_y", 0.0154),
                 ("notch_width", 0.0024), ("groove_width", 0.0077), ("groove_bottom_y", 0.0197), ("top_y", 0.024),
                 ("crack_axis", 0)]:
        f.write("# @%s %g\n" % (k, v))
    f.write("# wst step time opening fh\n")
    for n in range(21):  # a triangle: F_H rises to 100 N at 10 um, falls to 0 at 20 um
        d = 1e-6 * n
        f.write("%d %g %g %g\n" % (100 * n, 1e-5 * n, d, 10 * n if n <= 10 else 10 * (20 - n)))
