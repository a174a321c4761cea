# The pane a plane object stands for (docs/blender.md "Pane"), in rivulet's conventions (DESIGN.md
# "Units and coordinates": x right and y up as the camera sees the pane, z towards the camera,
# the pane [0, W] x [0, H], the wet face's surface at z = 0 (near) or z = -thickness (far)):
#   tilt = angle between the wet face's normal and world +Z (against gravity, world -Z): 0 for a
#          wet face looking up, 90 for a window, > 90 for an overhang;
#   side = near when the scene camera is on the wet side, else far;
#   y    = world up projected onto the pane (the plane's local +Y on a level pane);
#   size = the object's extent along x and y.
# `matrix` maps rivulet's pane space (metres) onto the world, with the wet surface on the plane.
import math
from dataclasses import dataclass

from mathutils import Matrix, Vector


@dataclass
class Pane:
    width_m: float
    height_m: float
    tilt_deg: float
    drops_side: str  # "far" or "near"
    matrix: Matrix  # rivulet pane space -> world


def wet_normal(obj, wet_face):
    """World-space unit normal of the wet face of a plane object (local +Z, or -Z for BACK)."""
    normal_matrix = obj.matrix_world.to_3x3().inverted_safe().transposed()
    n = (normal_matrix @ Vector((0.0, 0.0, 1.0))).normalized()
    return -n if wet_face == "BACK" else n


def pane_of(obj, wet_face, camera_location=None, glass_thickness_m=0.005):
    """The Pane of plane object `obj`; `camera_location` (world) decides near or far."""
    n = wet_normal(obj, wet_face)
    tilt_deg = math.degrees(math.acos(max(-1.0, min(1.0, n.z))))
    corners = [obj.matrix_world @ Vector(c) for c in obj.bound_box]
    centre = sum(corners, Vector()) / len(corners)
    side = "far"
    if camera_location is not None and (Vector(camera_location) - centre).dot(n) > 0:
        side = "near"
    ez = n if side == "near" else -n  # towards the camera
    up = Vector((0.0, 0.0, 1.0))
    ey = up - up.dot(n) * n
    if ey.length < 1e-6:  # a level pane: the object's own +Y
        local_y = obj.matrix_world.to_3x3() @ Vector((0.0, 1.0, 0.0))
        ey = local_y - local_y.dot(n) * n
    ey.normalize()
    ex = ey.cross(ez).normalized()
    xs = [c.dot(ex) for c in corners]
    ys = [c.dot(ey) for c in corners]
    origin = centre + ex * (min(xs) - centre.dot(ex)) + ey * (min(ys) - centre.dot(ey))
    z_face = 0.0 if side == "near" else -glass_thickness_m
    matrix = Matrix.Identity(4)
    for row in range(3):
        matrix[row][0], matrix[row][1], matrix[row][2] = ex[row], ey[row], ez[row]
        matrix[row][3] = origin[row] - z_face * ez[row]
    return Pane(max(xs) - min(xs), max(ys) - min(ys), tilt_deg, side, matrix)
