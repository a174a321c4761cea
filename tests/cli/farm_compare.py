#!/usr/bin/env python3
"""Compares two renders of a shot file by file, with readers no one here wrote: every EXR
(OpenImageIO: the same channels, the same pixels bit for bit, the same header attributes but
rivulet/commandLine) and every VDB (pyopenvdb: the same grids, metadata but rivulet/commandLine,
active voxels and values).

    farm_compare.py REFERENCE_DIR OTHER_DIR [SUBFOLDER ...]

Each SUBFOLDER (e.g. aov vdb comp) must hold the same file names on both sides. Prints one line
per folder and exits 1 on the first difference, naming the file and what differs."""
import os
import sys

import numpy as np
import OpenImageIO as oiio

IGNORED = {"rivulet/commandLine"}


def fail(message):
    print("DIFFERENT: " + message)
    sys.exit(1)


def exr_attributes(spec):
    return {a.name: str(a.value) for a in spec.extra_attribs if a.name not in IGNORED}


def compare_exr(a, b):
    ia, ib = oiio.ImageInput.open(a), oiio.ImageInput.open(b)
    if ia is None or ib is None:
        fail(f"{a} or {b} cannot be opened: {oiio.geterror()}")
    sa, sb = ia.spec(), ib.spec()
    if list(sa.channelnames) != list(sb.channelnames):
        fail(f"{b}: channels {list(sb.channelnames)} != {list(sa.channelnames)}")
    if (sa.width, sa.height, sa.x, sa.y, sa.full_width, sa.full_height) != (
            sb.width, sb.height, sb.x, sb.y, sb.full_width, sb.full_height):
        fail(f"{b}: windows differ")
    ta, tb = exr_attributes(sa), exr_attributes(sb)
    if ta != tb:
        keys = sorted(k for k in set(ta) | set(tb) if ta.get(k) != tb.get(k))
        fail(f"{b}: header attributes differ: {keys}")
    pa, pb = ia.read_image(oiio.UNKNOWN), ib.read_image(oiio.UNKNOWN)
    ia.close()
    ib.close()
    if pa.dtype != pb.dtype or pa.shape != pb.shape or pa.tobytes() != pb.tobytes():
        fail(f"{b}: pixels differ from {a}")


def vdb_metadata(meta):
    return {k: str(v) for k, v in dict(meta).items() if k not in IGNORED}


def compare_vdb(a, b):
    import pyopenvdb as vdb
    grids_a, meta_a = vdb.readAll(a)
    grids_b, meta_b = vdb.readAll(b)
    if vdb_metadata(meta_a) != vdb_metadata(meta_b):
        fail(f"{b}: file metadata differs")
    if [g.name for g in grids_a] != [g.name for g in grids_b]:
        fail(f"{b}: grids {[g.name for g in grids_b]} != {[g.name for g in grids_a]}")
    for ga, gb in zip(grids_a, grids_b):
        if vdb_metadata(ga.metadata) != vdb_metadata(gb.metadata):
            fail(f"{b}: metadata of grid {ga.name} differs")
        if ga.activeVoxelCount() != gb.activeVoxelCount() or ga.background != gb.background:
            fail(f"{b}: grid {ga.name}: active voxels or background differ")
        if ga.transform.voxelSize() != gb.transform.voxelSize():
            fail(f"{b}: grid {ga.name}: voxel size differs")
        box_a, box_b = ga.evalActiveVoxelBoundingBox(), gb.evalActiveVoxelBoundingBox()
        if box_a != box_b:
            fail(f"{b}: grid {ga.name}: bounding box {box_b} != {box_a}")
        if ga.activeVoxelCount() == 0:
            continue
        lo, hi = box_a
        shape = tuple(int(hi[i] - lo[i] + 1) for i in range(3))
        if ga.valueTypeName.startswith("vec3"):
            shape = shape + (3,)
        da, db = np.zeros(shape, np.float32), np.zeros(shape, np.float32)
        ga.copyToArray(da, ijk=lo)
        gb.copyToArray(db, ijk=lo)
        if da.tobytes() != db.tobytes():
            fail(f"{b}: grid {ga.name}: values differ")


def main():
    if len(sys.argv) < 4:
        print(__doc__)
        sys.exit(2)
    ref, other = sys.argv[1], sys.argv[2]
    for sub in sys.argv[3:]:
        names_a = sorted(os.listdir(os.path.join(ref, sub)))
        names_b = sorted(os.listdir(os.path.join(other, sub)))
        if names_a != names_b:
            fail(f"{sub}: files differ: {sorted(set(names_a) ^ set(names_b))}")
        for name in names_a:
            a, b = os.path.join(ref, sub, name), os.path.join(other, sub, name)
            if name.endswith(".exr"):
                compare_exr(a, b)
            elif name.endswith(".vdb"):
                compare_vdb(a, b)
            else:
                fail(f"{a}: not an EXR or a VDB")
        print(f"identical: {sub}: {len(names_a)} files")


if __name__ == "__main__":
    main()
