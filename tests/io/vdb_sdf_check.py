#!/usr/bin/python3
"""Reads a rivulet VDB with Debian's pyopenvdb (a client no one here wrote) and checks one drop.

usage: vdb_sdf_check.py FILE X Y H A VOXEL SIDE THICKNESS
  the drop's centre (X, Y), cap height H and base radius A (metres), the voxel size, the face
  the drops sit on (near|far) and the glass thickness. Exits 0 and prints what it measured, or
  prints the first mismatch and exits 1.
"""
import sys

import pyopenvdb as vdb


def main():
    path = sys.argv[1]
    x0, y0, h, a, vox = (float(v) for v in sys.argv[2:7])
    side, glass = sys.argv[7], float(sys.argv[8])
    grids, file_meta = vdb.readAll(path)
    by_name = {g.name: g for g in grids}
    if "droplets" not in by_name:
        return f"no droplets grid in {sorted(by_name)}"
    g = by_name["droplets"]
    if g.gridClass != vdb.GridClass.LEVEL_SET:
        return f"droplets has class {g.gridClass}"
    for meta in (file_meta, g.metadata):
        if meta.get("rivulet/dropsSide") != side:
            return f"rivulet/dropsSide is {meta.get('rivulet/dropsSide')}, expected {side}"
    acc, xf = g.getConstAccessor(), g.transform

    def world_z(zp):  # distance zp from the wet face, away from the glass
        return zp if side == "near" else -glass - zp

    def sdf(x, y, zp):
        i = xf.worldToIndexCellCentered((x, y, world_z(zp)))
        return acc.getValue(tuple(int(round(v)) for v in i))

    if not sdf(x0, y0, 0.2e-3) < 0:
        return f"signed distance {sdf(x0, y0, 0.2e-3)} at 0.2 mm above the centre is not negative"
    for where, value in (("beside the drop", sdf(x0 + 2 * a, y0, vox / 2)),
                         ("inside the glass", sdf(x0, y0, -glass / 2)),
                         ("above the apex", sdf(x0, y0, h + 2 * vox))):
        if not value > 0:
            return f"signed distance {value} {where} is not positive"
    zs = [k * vox / 4 for k in range(1, 200)]
    cross = next((z for z in zs if sdf(x0, y0, z) >= 0), None)
    if cross is None or abs(cross - h) > vox:
        return f"zero crossing above the centre at {cross} m, cap height {h} m"
    print(f"pyopenvdb: droplets level set, crossing {cross * 1e3:.3f} mm vs h {h * 1e3:.3f} mm")
    return None


if __name__ == "__main__":
    error = main()
    if error:
        print(error)
        sys.exit(1)
