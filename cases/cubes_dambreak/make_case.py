#!/usr/bin/env python3
"""Writes the cubes_dambreak case XML (and cube.stl): 0.15 m cubes of density 800 hit by a
0.40 m dam-break wave in a 0.70 m wide flume, the cubes' front face 1.70 m downstream of the gate.

  make_case.py [--cubes 1|3] [--reservoir L] [--flume L] [--dp DP] [--time-max T]
               [--shell-layers N] [--output FILE]

--reservoir: water length behind the gate (m, default 1.0); --flume: flume length from the back
wall (m, default 5.0: at the wave's ~2 m/s the cubes stay inside for 1.5 s); --cubes 3 stacks
three cubes; --shell-layers N makes each cube a shell of N particle layers (fill="shell"; its mass
and inertia stay the solid cube's). The gate is not modelled: the water column is released at
t = 0.
"""
import argparse

SIDE = 0.15
WIDTH = 0.70
WATER = 0.40
DISTANCE = 1.70  # gate to the cubes' front face
STACK_GAP = 0.001  # between stacked cubes: a lattice point on a shared face belongs to one cube


def cube_stl(path):
    corners = [(x, y, z) for z in (0, SIDE) for y in (0, SIDE) for x in (0, SIDE)]
    # Two outward triangles per face, corners indexed x + 2 y + 4 z.
    faces = [(0, 2, 3), (0, 3, 1), (4, 5, 7), (4, 7, 6), (0, 1, 5), (0, 5, 4),
             (2, 6, 7), (2, 7, 3), (0, 4, 6), (0, 6, 2), (1, 3, 7), (1, 7, 5)]
    with open(path, "w") as out:
        out.write("solid cube\n")
        for a, b, c in faces:
            out.write("  facet normal 0 0 0\n    outer loop\n")
            for index in (a, b, c):
                out.write("      vertex %g %g %g\n" % corners[index])
            out.write("    endloop\n  endfacet\n")
        out.write("endsolid cube\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cubes", type=int, choices=(1, 3), default=1)
    parser.add_argument("--reservoir", type=float, default=1.0)
    parser.add_argument("--flume", type=float, default=5.0)
    parser.add_argument("--dp", type=float, default=0.02)
    parser.add_argument("--time-max", type=float, default=1.5)
    parser.add_argument("--shell-layers", type=int, default=0)
    parser.add_argument("--output", default=None)
    arguments = parser.parse_args()
    if arguments.flume < arguments.reservoir + DISTANCE + SIDE + 0.5:
        parser.error("--flume must leave room for the cubes to move (at least reservoir + 2.35 m)")
    gate = arguments.reservoir
    front = gate + DISTANCE
    fill = f' fill="shell" layers="{arguments.shell_layers}"' if arguments.shell_layers > 0 else ""
    cubes = []
    for level in range(arguments.cubes):
        cubes.append(
            '    <mesh role="body" name="cube%d" file="cube.stl" units="m" material="pine" '
            'density="800"%s\n          translate="%.4f %.4f %.4f"/>'
            % (level, fill, front, 0.5 * (WIDTH - SIDE), level * (SIDE + STACK_GAP)))
    name = "cubes_dambreak" if arguments.cubes == 1 else "cubes_dambreak_stack"
    if arguments.shell_layers > 0:
        name += "_shell"
    text = f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by make_case.py (cases/cubes_dambreak/README.md): {arguments.cubes} cube(s) of 0.15 m{', shells of ' + str(arguments.shell_layers) + ' layers' if arguments.shell_layers > 0 else ''},
     density 800, front face {DISTANCE} m downstream of the gate at x = {gate} m; 0.40 m of water
     behind it; flume {arguments.flume} m long, {WIDTH} m wide; dp = {arguments.dp} m. -->
<case name="{name}" dimensions="3">
  <constants gravity="0 0 -9.81" rhop0="1000" gamma="7" coefsound="20" hdp="2" cflnumber="0.2"/>
  <materials walls="pvc"/>
  <geometry dp="{arguments.dp}" domain_min="-0.2 -0.2 -0.2" domain_max="{arguments.flume + 0.2:g} {WIDTH + 0.2:g} 0.9">
    <box role="boundary" min="0 0 0" max="{arguments.flume} {WIDTH} 0.7" open="top" layers="3"/>
    <box role="fluid" min="0 0 0" max="{gate} {WIDTH} {WATER}" hydrostatic="true"/>
{chr(10).join(cubes)}
  </geometry>
  <execution StepAlgorithm="symplectic" Kernel="wendland" ViscoTreatment="artificial" Visco="0.05"
             DensityDT="fourtakas" DensityDTvalue="0.1" RigidAlgorithm="dem"
             TimeMax="{arguments.time_max}" TimeOut="0.02" RhopOutMin="700" RhopOutMax="1300"/>
</case>
"""
    output = arguments.output or ("case.xml" if arguments.cubes == 1 else "stack.xml")
    with open(output, "w") as out:
        out.write(text)
    cube_stl("cube.stl")


if __name__ == "__main__":
    main()
