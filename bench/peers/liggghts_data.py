#!/usr/bin/env python3
"""Convert a bench packing (# L <L> N <N> ...; then x y z r per line, metres) into a
LAMMPS/LIGGGHTS data file for atom_style sphere (id type diameter density x y z).
The simulation box is [-pad*L, (1+pad)*L]^3 so that particles overlapping the walls
(placed at 0 and L by the input script) are never lost at the fixed box boundary.
Usage: liggghts_data.py pack.txt out.data [density=2650] [pad=0.01]
Prints L and N on stdout."""
import sys
src, dst = sys.argv[1], sys.argv[2]
rho = float(sys.argv[3]) if len(sys.argv) > 3 else 2650.0
pad = float(sys.argv[4]) if len(sys.argv) > 4 else 0.01
with open(src) as f:
    head = f.readline().split()
    kv = dict(zip(head[1::2], head[2::2]))
    L, N = float(kv['L']), int(kv['N'])
    rows = [l.split() for l in f if l.strip() and not l.startswith('#')]
assert len(rows) == N, (len(rows), N)
lo, hi = -pad * L, (1.0 + pad) * L
with open(dst, 'w') as g:
    g.write(f"LIGGGHTS data from {src}\n\n{N} atoms\n1 atom types\n\n")
    for a in 'xyz':
        g.write(f"{lo:.12e} {hi:.12e} {a}lo {a}hi\n")
    g.write("\nAtoms\n\n")
    for i, (x, y, z, r) in enumerate(rows, 1):
        g.write(f"{i} 1 {2*float(r):.12e} {rho:g} {x} {y} {z}\n")
print(f"{L:.12e} {N}")
