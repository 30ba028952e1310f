"""End-to-end check in ParaView itself (run with pvpython, under xvfb-run for the screenshot).

Opens what scree-postproc wrote for the run make_fixture.py built and checks it against
RUN/expected.json:
  RUN/vtk/particles.pvd  time steps, point count, point arrays and their ranges;
  RUN/vtk/bodies.pvd     time steps, the surfaces' point count, arrays, and their bounds at
                         every time against the case's body_surfaces.vtp moved by the poses;
  RUN/piv/piv.pvd        time steps, image extent (windows), arrays;
then renders particles and bodies at the last time to a PNG.
Prints one line per check and exits 1 naming every failed one.

Usage: pvpython paraview_check.py RUN_DIR OUTPUT_PNG [--data-only | --screenshot-only]
(the data checks need no display; the screenshot needs an X server)
"""
import json
import math
import os
import sys

# scripts/paraview-check.sh may unpack python3-paraview privately (it conflicts with the
# python3-vtk9 that libvtk9-dev needs). pvpython puts the system's dist-packages, with VTK 9.1's
# vtkmodules, first on sys.path, so the private modules must go in front of it by hand.
if os.environ.get("SCREE_PARAVIEW_PYTHONPATH"):
    sys.path.insert(0, os.environ["SCREE_PARAVIEW_PYTHONPATH"])

from paraview import servermanager  # noqa: E402 (after the path set-up above)
from paraview.simple import (ColorBy, GetActiveViewOrCreate, PVDReader, Render,  # noqa: E402
                             ResetCamera, SaveScreenshot, Show, XMLPolyDataReader)

failures = []


def check(condition, message):
    print(("ok    " if condition else "FAIL  ") + message)
    if not condition:
        failures.append(message)
    return condition


def time_steps(reader):
    values = reader.TimestepValues
    if isinstance(values, (int, float)):
        return [float(values)]
    return [float(value) for value in values]


def same_times(found, expected):
    return len(found) == len(expected) and all(
        abs(a - b) <= 1e-12 + 1e-9 * abs(b) for a, b in zip(found, expected))


def check_arrays(label, arrays, expected):
    names = list(arrays.keys())
    for name, components in expected.items():
        if check(name in names, "%s: array '%s' present (has %s)" % (label, name, names)):
            check(arrays[name].GetNumberOfComponents() == components,
                  "%s: '%s' has %d component(s)" % (label, name, components))


def rotated_about_y(vector, angle):
    x, y, z = vector
    return (math.cos(angle) * x + math.sin(angle) * z, y, -math.sin(angle) * x + math.cos(angle) * z)


def main():
    modes = {"--data-only", "--screenshot-only"}
    arguments = [a for a in sys.argv[1:] if a not in modes]
    if len(arguments) != 2 or len(sys.argv) > 4:
        sys.exit(__doc__)
    run, png = arguments
    data_checks = "--screenshot-only" not in sys.argv
    screenshot = "--data-only" not in sys.argv
    with open(os.path.join(run, "expected.json")) as stream:
        expected = json.load(stream)
    frame_times = expected["frame_times"]

    particles = PVDReader(FileName=os.path.join(run, "vtk", "particles.pvd"))
    bodies = PVDReader(FileName=os.path.join(run, "vtk", "bodies.pvd"))
    if data_checks:
        check_data(run, expected, particles, bodies)
    if screenshot:
        save_screenshot(png, frame_times, particles, bodies)
    if failures:
        print("paraview_check: %d check(s) FAILED:" % len(failures))
        for failure in failures:
            print("  " + failure)
        sys.exit(1)
    print("paraview_check: all checks passed")


def check_data(run, expected, particles, bodies):
    frame_times = expected["frame_times"]
    # Particles.
    found = time_steps(particles)
    check(same_times(found, frame_times),
          "particles.pvd: time steps %s (expected %s)" % (found, frame_times))
    for time in frame_times:
        particles.UpdatePipeline(time)
        points = particles.GetDataInformation().GetNumberOfPoints()
        check(points == expected["particle_count"],
              "particles.pvd at t = %g: %d points (expected %d)" %
              (time, points, expected["particle_count"]))
    check_arrays("particles.pvd", particles.PointData, expected["particle_arrays"])
    if "type" in particles.PointData.keys():
        type_range = particles.PointData["type"].GetRange(0)
        check(tuple(type_range) == (0.0, 2.0),
              "particles.pvd: type spans fluid (0) to body (2): %s" % (type_range,))
    if "body_id" in particles.PointData.keys():
        body_range = particles.PointData["body_id"].GetRange(0)
        check(tuple(body_range) == (-1.0, 0.0), "particles.pvd: body_id in [-1, 0]: %s" %
              (body_range,))

    # Body surfaces: the case's surfaces at t = 0 moved by the fixture's poses.
    initial = servermanager.Fetch(XMLPolyDataReader(FileName=[expected["body_surfaces"]]))
    vertices = [initial.GetPoint(i) for i in range(initial.GetNumberOfPoints())]
    check(len(vertices) > 0, "body_surfaces.vtp: %d vertices" % len(vertices))
    found = time_steps(bodies)
    check(same_times(found, frame_times),
          "bodies.pvd: time steps %s (expected %s)" % (found, frame_times))
    centre0, velocity = expected["centre0"], expected["velocity"]
    for time in frame_times:
        bodies.UpdatePipeline(time)
        information = bodies.GetDataInformation()
        check(information.GetNumberOfPoints() == len(vertices),
              "bodies.pvd at t = %g: %d points (the surfaces have %d)" %
              (time, information.GetNumberOfPoints(), len(vertices)))
        angle = expected["spin_y"] * time
        moved = []
        for vertex in vertices:
            arm = rotated_about_y([vertex[a] - centre0[a] for a in range(3)], angle)
            moved.append([centre0[a] + velocity[a] * time + arm[a] for a in range(3)])
        bounds_expected = []
        for axis in range(3):
            bounds_expected += [min(p[axis] for p in moved), max(p[axis] for p in moved)]
        bounds = list(information.GetBounds())
        error = max(abs(a - b) for a, b in zip(bounds, bounds_expected))
        check(error < 1e-6, "bodies.pvd at t = %g: bounds %s match the poses (off by %.2e m)" %
              (time, ["%.5f" % b for b in bounds], error))
    check_arrays("bodies.pvd", bodies.PointData, {"velocity": 3, "body": 1})
    check("body" in bodies.CellData.keys(), "bodies.pvd: cell array 'body' present")

    # PIV field.
    piv_expected = expected["piv"]
    piv = PVDReader(FileName=os.path.join(run, "piv", "piv.pvd"))
    found = time_steps(piv)
    check(same_times(found, frame_times), "piv.pvd: time steps %s (expected %s)" %
          (found, frame_times))
    piv.UpdatePipeline(frame_times[-1])
    length1 = math.sqrt(sum(c * c for c in piv_expected["axis1"]))
    length2 = math.sqrt(sum(c * c for c in piv_expected["axis2"]))
    columns = int(math.floor((length1 - piv_expected["window"]) / piv_expected["spacing"] + 1e-9)) + 1
    rows = int(math.floor((length2 - piv_expected["window"]) / piv_expected["spacing"] + 1e-9)) + 1
    points = piv.GetDataInformation().GetNumberOfPoints()
    check(points == columns * rows, "piv.pvd: %d windows (expected %d x %d)" %
          (points, columns, rows))
    check_arrays("piv.pvd", piv.PointData, {"velocity": 3, "u": 1, "v": 1, "vorticity": 1,
                                             "fluid_fraction": 1, "valid": 1})



def save_screenshot(png, frame_times, particles, bodies):
    """Particles coloured by type and the bodies' surfaces at the last time."""
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [900, 600]
    view.ViewTime = frame_times[-1]
    particles_display = Show(particles, view)
    ColorBy(particles_display, ("POINTS", "type"))
    Show(bodies, view)
    ResetCamera(view)
    Render(view)
    SaveScreenshot(png, view, ImageResolution=[900, 600])
    size = os.path.getsize(png) if os.path.exists(png) else 0
    check(size > 5000, "screenshot %s: %d bytes" % (png, size))


if __name__ == "__main__":
    main()
