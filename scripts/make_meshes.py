#!/usr/bin/env python3
"""Writes the robot's meshes in three formats (binary STL, OBJ, COLLADA).

The meshes are committed; this script records how they were made, so a
change of dimensions is a re-run rather than a hand edit. Units: metres.
"""
import math
import os
import struct
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "robots", "pioneer3dx", "meshes")


def prism(outline, z0, z1):
    """Triangles of a vertical prism over a convex CCW outline."""
    tris = []
    n = len(outline)
    cx = sum(p[0] for p in outline) / n
    cy = sum(p[1] for p in outline) / n
    for i in range(n):
        a, b = outline[i], outline[(i + 1) % n]
        tris.append(((cx, cy, z1), (a[0], a[1], z1), (b[0], b[1], z1)))   # top
        tris.append(((cx, cy, z0), (b[0], b[1], z0), (a[0], a[1], z0)))   # bottom
        tris.append(((a[0], a[1], z0), (b[0], b[1], z0), (b[0], b[1], z1)))
        tris.append(((a[0], a[1], z0), (b[0], b[1], z1), (a[0], a[1], z1)))
    return tris


def normal(t):
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = t
    ux, uy, uz = bx - ax, by - ay, bz - az
    vx, vy, vz = cx - ax, cy - ay, cz - az
    nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
    length = math.sqrt(nx * nx + ny * ny + nz * nz) or 1.0
    return nx / length, ny / length, nz / length


def write_stl(path, tris):
    with open(path, "wb") as f:
        f.write(b"nodsim pioneer3dx chassis".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", *normal(t)))
            for v in t:
                f.write(struct.pack("<3f", *v))
            f.write(struct.pack("<H", 0))


def cylinder_y(radius, width, segments):
    """Vertices and faces of a cylinder whose axis is y, centred."""
    verts, faces = [], []
    for side in (-1, 1):
        for i in range(segments):
            a = 2 * math.pi * i / segments
            verts.append((radius * math.cos(a), side * width / 2, radius * math.sin(a)))
    for i in range(segments):
        j = (i + 1) % segments
        faces.append((i, j, segments + j))
        faces.append((i, segments + j, segments + i))
    for i in range(1, segments - 1):
        faces.append((0, i + 1, i))
        faces.append((segments, segments + i, segments + i + 1))
    return verts, faces


def write_obj(path, verts, faces):
    with open(path, "w") as f:
        f.write("# nodsim pioneer3dx wheel, metres\n")
        for v in verts:
            f.write("v %.6f %.6f %.6f\n" % v)
        for a, b, c in faces:
            f.write("f %d %d %d\n" % (a + 1, b + 1, c + 1))


def box(sx, sy, sz, cx=0.0, cy=0.0, cz=0.0):
    outline = [(cx - sx / 2, cy - sy / 2), (cx + sx / 2, cy - sy / 2), (cx + sx / 2, cy + sy / 2), (cx - sx / 2, cy + sy / 2)]
    return prism(outline, cz - sz / 2, cz + sz / 2)


def write_dae(path, tris):
    positions = " ".join("%.6f %.6f %.6f" % v for t in tris for v in t)
    indices = " ".join(str(i) for i in range(3 * len(tris)))
    count = 3 * len(tris)
    with open(path, "w") as f:
        f.write(f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="lms" name="lms">
      <mesh>
        <source id="lms-pos">
          <float_array id="lms-pos-array" count="{3 * count}">{positions}</float_array>
          <technique_common><accessor source="#lms-pos-array" count="{count}" stride="3">
            <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
          </accessor></technique_common>
        </source>
        <vertices id="lms-vtx"><input semantic="POSITION" source="#lms-pos"/></vertices>
        <triangles count="{len(tris)}"><input semantic="VERTEX" source="#lms-vtx" offset="0"/><p>{indices}</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene"><node id="lms-node"><instance_geometry url="#lms"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
""")


def main():
    os.makedirs(ROOT, exist_ok=True)
    # Chassis: Pioneer 3-DX body between the wheels, 455 mm long, with bevelled corners.
    hl, hw, bevel = 0.2275, 0.14, 0.06
    outline = [(-hl + bevel, -hw), (hl - bevel, -hw), (hl, -hw + bevel), (hl, hw - bevel),
               (hl - bevel, hw), (-hl + bevel, hw), (-hl, hw - bevel), (-hl, -hw + bevel)]
    write_stl(os.path.join(ROOT, "chassis.stl"), prism(outline, 0.06, 0.237))
    write_obj(os.path.join(ROOT, "wheel.obj"), *cylinder_y(0.0975, 0.05, 24))
    # SICK LMS 2xx housing: 156 x 155 mm footprint, 185 mm tall, about the mirror centre.
    write_dae(os.path.join(ROOT, "lms2xx.dae"), box(0.156, 0.155, 0.185, 0.0, 0.0, -0.02))
    return 0


if __name__ == "__main__":
    sys.exit(main())
