#!/usr/bin/env python3
"""Writes the two meshes of cases/obstacle_body as ASCII STL (run once; the files are committed).

  obstacle.stl  a hexagonal prism (a pier), circumradius 0.04 m, from z = 0 to z = 0.12 m,
                axis at the origin; in metres. Placed by the case XML.
  rock.stl      an irregular octahedron (a rough stone, about 90 x 70 x 60 mm), centred near
                the origin; in millimetres (the case says units="mm").
Faces are written counter-clockwise seen from outside (outward normals).
"""
import math
import os


def write_stl(path, name, vertices, faces):
    with open(path, "w", newline="\n") as out:
        out.write(f"solid {name}\n")
        for a, b, c in faces:
            pa, pb, pc = vertices[a], vertices[b], vertices[c]
            u = [pb[i] - pa[i] for i in range(3)]
            v = [pc[i] - pa[i] for i in range(3)]
            n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            length = math.sqrt(sum(x * x for x in n))
            n = [x / length for x in n]
            out.write(f"  facet normal {n[0]:.6e} {n[1]:.6e} {n[2]:.6e}\n    outer loop\n")
            for p in (pa, pb, pc):
                out.write(f"      vertex {p[0]:.6e} {p[1]:.6e} {p[2]:.6e}\n")
            out.write("    endloop\n  endfacet\n")
        out.write(f"endsolid {name}\n")


def hexagonal_prism(radius, height):
    vertices = []
    for z in (0.0, height):
        for k in range(6):
            angle = math.pi / 3 * k
            vertices.append((radius * math.cos(angle), radius * math.sin(angle), z))
    bottom_centre, top_centre = len(vertices), len(vertices) + 1
    vertices += [(0.0, 0.0, 0.0), (0.0, 0.0, height)]
    faces = []
    for k in range(6):
        j = (k + 1) % 6
        faces.append((k, j, 6 + j))  # sides, counter-clockwise from outside
        faces.append((k, 6 + j, 6 + k))
        faces.append((bottom_centre, j, k))  # bottom cap faces -z
        faces.append((top_centre, 6 + k, 6 + j))  # top cap faces +z
    return vertices, faces


def irregular_octahedron():
    # +x, -x, +y, -y, +z, -z tips, moved off the axes to make it irregular (mm).
    vertices = [(45.0, 6.0, 4.0), (-42.0, -5.0, 2.0), (3.0, 36.0, -3.0), (-4.0, -33.0, 5.0),
                (5.0, -4.0, 31.0), (-3.0, 4.0, -28.0)]
    px, nx, py, ny, pz, nz = range(6)
    faces = [(px, py, pz), (py, nx, pz), (nx, ny, pz), (ny, px, pz),
             (py, px, nz), (nx, py, nz), (ny, nx, nz), (px, ny, nz)]
    return vertices, faces


if __name__ == "__main__":
    folder = os.path.dirname(os.path.abspath(__file__))
    write_stl(os.path.join(folder, "obstacle.stl"), "obstacle", *hexagonal_prism(0.04, 0.12))
    write_stl(os.path.join(folder, "rock.stl"), "rock", *irregular_octahedron())
