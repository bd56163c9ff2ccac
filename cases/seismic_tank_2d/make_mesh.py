#!/usr/bin/env python3
"""Writes tank.msh: the steel tank of cases/seismic_tank_2d (Gmsh 4.1 ASCII), a U of 9-node
shells one element across y (the 2D fluid's out-of-plane axis, a strip in cylindrical bending)
with the wet ("top") side facing the water: the left wall's mid-surface at x = -t/2 (wet face
x = 0, normal +x), the right wall's at x = L + t/2 (wet face x = L, normal -x), n elements up
each; the floor's at z = -t/2 (wet face z = 0, normal +z), 3n/2 elements along x, held fixed (a
floor on its foundation: it carries the water's weight and closes the fluid's boundary).
Physical groups: "base" (the walls' nodes at z = 0, clamped), "floor" (the floor's nodes),
"probes" (the left wall's centre-line nodes at z = 0.5, 1.0, 1.5 and 2.0 m and the right wall's
at its top); node and element sets "left" and "right" (the walls).
Usage: make_mesh.py [n [file]] (elements up each wall, a multiple of 4; default 8)."""
import sys

L, HEIGHT, T, B = 3.0, 2.0, 0.020, 0.1  # tank length, wall height, thickness, strip width [m]
n = int(sys.argv[1]) if len(sys.argv) > 1 else 8
if n % 4:
    sys.exit("n must be a multiple of 4 (probes at quarter heights)")
rows = 2 * n + 1  # node rows up a wall
coords, quads, base, probes = {}, {"left": [], "right": [], "floor": []}, [], []


def node(wall, j, k):  # wall 0 (left) / 1 (right), row j up the wall, k = 0, 1, 2 across y
    tag = 1 + wall * rows * 3 + j * 3 + k
    x = -T / 2 if wall == 0 else L + T / 2
    y = (k - 1) * B / 2 if wall == 0 else (1 - k) * B / 2  # right wall: y reversed (normal -x)
    coords[tag] = (x, y, j * HEIGHT / (2 * n))
    return tag


for wall, name in ((0, "left"), (1, "right")):
    for e in range(n):
        j = 2 * e
        c = [node(wall, j, 0), node(wall, j, 2), node(wall, j + 2, 2), node(wall, j + 2, 0)]
        mid = [node(wall, j, 1), node(wall, j + 1, 2), node(wall, j + 2, 1), node(wall, j + 1, 0)]
        quads[name].append(c + mid + [node(wall, j + 1, 1)])
    base.append([node(wall, 0, 0), node(wall, 0, 2), node(wall, 0, 1)])
nf = 3 * n // 2  # floor elements along x (0.25 m long: a whole number of dp)


def floor_node(i, k):  # column i along x, k = 0, 1, 2 across y
    tag = 1 + 2 * rows * 3 + i * 3 + k
    coords[tag] = (i * L / (2 * nf), (k - 1) * B / 2, -T / 2)
    return tag


for e in range(nf):
    i = 2 * e
    c = [floor_node(i, 0), floor_node(i + 2, 0), floor_node(i + 2, 2), floor_node(i, 2)]
    mid = [floor_node(i + 1, 0), floor_node(i + 2, 1), floor_node(i + 1, 2), floor_node(i, 1)]
    quads["floor"].append(c + mid + [floor_node(i + 1, 1)])
probes = [node(0, j, 1) for j in (n // 2, n, 3 * n // 2, 2 * n)] + [node(1, 2 * n, 1)]

out = ["$MeshFormat", "4.1 0 8", "$EndMeshFormat", "$PhysicalNames", "5",
       '0 1 "probes"', '1 2 "base"', '2 3 "left"', '2 4 "right"', '2 5 "floor"',
       "$EndPhysicalNames", "$Entities", f"{len(probes)} 2 3 0"]
out += [f"{i + 1} {coords[p][0]:.6f} {coords[p][1]:.6f} {coords[p][2]:.6f} 1 1"
        for i, p in enumerate(probes)]
for i, b in enumerate(base):
    x = coords[b[0]][0]
    out.append(f"{i + 1} {x:.6f} {-B / 2:.6f} 0 {x:.6f} {B / 2:.6f} 0 1 2 0")
for i, name in enumerate(("left", "right")):
    x = -T / 2 if i == 0 else L + T / 2
    out.append(f"{i + 1} {x:.6f} {-B / 2:.6f} 0 {x:.6f} {B / 2:.6f} {HEIGHT:.6f} 1 {3 + i} 0")
out.append(f"3 0 {-B / 2:.6f} {-T / 2:.6f} {L:.6f} {B / 2:.6f} {-T / 2:.6f} 1 5 0")
out.append("$EndEntities")
# All nodes in one block (seiche reads node blocks without their entity).
out += ["$Nodes", f"1 {len(coords)} 1 {len(coords)}", f"2 1 0 {len(coords)}"]
out += [str(t) for t in sorted(coords)]
out += ["{:.9f} {:.9f} {:.9f}".format(*coords[t]) for t in sorted(coords)]
out.append("$EndNodes")
blocks = [(0, i + 1, 15, [[p]]) for i, p in enumerate(probes)]
blocks += [(1, 1, 8, [base[0]]), (1, 2, 8, [base[1]]),
           (2, 1, 10, quads["left"]), (2, 2, 10, quads["right"]), (2, 3, 10, quads["floor"])]
total = sum(len(b[3]) for b in blocks)
out += ["$Elements", f"{len(blocks)} {total} 1 {total}"]
k = 1
for dim, ent, typ, elems in blocks:
    out.append(f"{dim} {ent} {typ} {len(elems)}")
    for e in elems:
        out.append(" ".join(str(v) for v in [k] + e))
        k += 1
out.append("$EndElements")
with open(sys.argv[2] if len(sys.argv) > 2 else "tank.msh", "w") as f:
    f.write("\n".join(out) + "\n")
