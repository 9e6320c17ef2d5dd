"""Reads a case's results folder as ParaView would: both .pvd series, every .vtu they list, and
cracks.vtu, each with meshio. Usage: check_paraview_folder.py DIR PARTICLES STAGES CRACKS

Checks that each series lists STAGES files at increasing times, that every listed file exists
and meshio reads it, that each particle file has PARTICLES points (one vertex each, with the
documented point data), that each contact file has one line per contact with its cell data, and
that cracks.vtu reads with CRACKS points and vertex cells (zero of each for a run without
cracks: the empty file must read).
Prints one line per problem and exits 1 if there is any.
"""
import sys
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import meshio

PARTICLE_FIELDS = ["radius_m", "velocity_m_per_s", "spin_rad_per_s", "force_N", "id",
                   "bonds_intact", "bonds_broken", "contacts_unbonded", "contacts_wall",
                   "contacts_load_bearing"]
CONTACT_FIELDS = ["normal_force_N", "shear_force_N", "overlap_m", "state"]


def read(path, problems):
    # meshio prints a warning for an empty set's placeholder poly-vertex, which it skips.
    try:
        return meshio.read(path)
    except Exception as error:  # meshio raises several kinds
        problems.append(f"{path}: meshio cannot read it: {type(error).__name__}: {error}")
        return None


def cell_count(mesh, kind):
    return sum(len(block.data) for block in mesh.cells if block.type == kind)


def series(folder, name, stages, problems):
    entries = ElementTree.parse(folder / name).getroot().findall("./Collection/DataSet")
    times = [float(e.get("timestep")) for e in entries]
    files = [e.get("file") for e in entries]
    if len(files) != stages:
        problems.append(f"{name}: {len(files)} files listed, expected {stages}")
    if len(set(files)) != len(files):
        problems.append(f"{name}: a file is listed twice")
    if any(b <= a for a, b in zip(times, times[1:])):
        problems.append(f"{name}: times do not increase: {times}")
    missing = [file for file in files if not (folder / file).is_file()]
    problems.extend(f"{name}: {file} does not exist" for file in missing)
    return [folder / file for file in files if file not in missing]


def check_particles(path, particles, problems):
    mesh = read(path, problems)
    if mesh is None:
        return
    if len(mesh.points) != particles or cell_count(mesh, "vertex") != particles:
        problems.append(f"{path}: {len(mesh.points)} points and {cell_count(mesh, 'vertex')} "
                        f"vertices, expected {particles}")
    for field in PARTICLE_FIELDS:
        if field not in mesh.point_data or len(mesh.point_data[field]) != particles:
            problems.append(f"{path}: point data {field} missing or of another length")


def check_contacts(path, particles, problems):
    mesh = read(path, problems)
    if mesh is None:
        return
    lines = cell_count(mesh, "line")
    if len(mesh.points) < particles:
        problems.append(f"{path}: {len(mesh.points)} points, fewer than the {particles} centres")
    for field in CONTACT_FIELDS:
        values = mesh.cell_data.get(field)
        if lines > 0 and (values is None or len(values[0]) != lines):
            problems.append(f"{path}: cell data {field} missing or not one per line")


def main():
    folder, particles, stages = Path(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
    expected_cracks = int(sys.argv[4])
    problems = []
    for path in series(folder, "particles.pvd", stages, problems):
        check_particles(path, particles, problems)
    for path in series(folder, "contacts.pvd", stages, problems):
        check_contacts(path, particles, problems)
    cracks = read(folder / "cracks.vtu", problems)
    if cracks is not None:
        cells = sum(len(block.data) for block in cracks.cells)
        if len(cracks.points) != expected_cracks or cells != expected_cracks:
            problems.append(f"cracks.vtu: {len(cracks.points)} points and {cells} cells, "
                            f"expected {expected_cracks} of each")
    for problem in problems:
        print(problem)
    print(f"{folder}: {stages} stages, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
