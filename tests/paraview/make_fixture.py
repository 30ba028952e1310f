#!/usr/bin/env python3
"""Builds a small run for the ParaView check, with the real tools where they exist:

  scree-gencase cases/obstacle_body/case.xml RUN/case   (particles, bodies.txt, body_surfaces.vtp)
  RUN/frames/frame_00000K.bin   the case's particles.bin with time 0.05 K s (K = 0..4), the
                                header's step, time and frame index patched and the CRC redone
  RUN/body_poses.csv            body 0 moving at (0.4, 0, 0.02) m/s and turning about y at
                                2 rad/s about its centre, every 0.025 s from 0 to 0.2 s
  RUN/expected.json             what paraview_check.py checks against (the particle arrays
                                from the frame's fields: gencase writes no pressure)

Usage: make_fixture.py BUILD_DIR RUN_DIR   (standard library only: runs before ParaView exists)
"""
import json
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import zlib

FRAME_TIMES = [0.05 * k for k in range(5)]
POSE_TIMES = [0.025 * k for k in range(9)]
VELOCITY = (0.4, 0.0, 0.02)  # m/s
SPIN_Y = 2.0  # rad/s
# PIV plane through the middle of the tank (cases/obstacle_body: tank 0.5 x 0.25 x 0.3 m).
PIV = {"origin": [0.0, 0.125, 0.0], "axis1": [0.5, 0.0, 0.0], "axis2": [0.0, 0.0, 0.3],
       "window": 0.04, "spacing": 0.02, "thickness": 0.03}


def frame_with_time(particles_bin, time, index):
    """particles.bin (docs/formats.md frame layout) with step, time and frame index replaced."""
    data = bytearray(particles_bin)
    if data[:8] != b"SCREEFRM" or data[-8:] != b"SCREEEND":
        sys.exit("make_fixture: particles.bin is not a Scree frame file")
    struct.pack_into("<Q", data, 16, 10 * index)  # step
    struct.pack_into("<d", data, 24, time)
    struct.pack_into("<Q", data, 40, index)
    struct.pack_into("<I", data, len(data) - 12, zlib.crc32(bytes(data[:-12])) & 0xFFFFFFFF)
    return bytes(data), struct.unpack_from("<Q", data, 48)[0]


def frame_field_names(frame):
    """The field names of a frame file (solver/io/frame.cpp: metadata, then fields)."""
    def string_at(offset):
        length = struct.unpack_from("<I", frame, offset)[0]
        return frame[offset + 4:offset + 4 + length].decode(), offset + 4 + length
    version = struct.unpack_from("<I", frame, 8)[0]
    offset = 56
    metadata_count = struct.unpack_from("<I", frame, offset)[0]
    offset += 4
    for _ in range(2 * metadata_count):
        _, offset = string_at(offset)
    field_count = struct.unpack_from("<I", frame, offset)[0]
    offset += 4
    names = []
    for _ in range(field_count):
        name, offset = string_at(offset)
        offset += 8  # type, components
        if version >= 2:
            offset += 8  # element count (version 2: tables beside the particles)
        byte_count = struct.unpack_from("<Q", frame, offset)[0]
        offset += 8 + byte_count
        names.append(name)
    return names


def pose_row(time, centre0):
    centre = [centre0[a] + VELOCITY[a] * time for a in range(3)]
    half = 0.5 * SPIN_Y * time
    return [time, 0] + centre + [math.cos(half), 0.0, math.sin(half), 0.0] + list(VELOCITY) + \
        [0.0, SPIN_Y, 0.0]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    build, run = sys.argv[1], sys.argv[2]
    source = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    gencase = os.path.join(build, "gencase", "scree-gencase")
    shutil.rmtree(run, ignore_errors=True)
    os.makedirs(os.path.join(run, "frames"))
    subprocess.run([gencase, os.path.join(source, "cases", "obstacle_body", "case.xml"),
                    os.path.join(run, "case"), "--quiet"], check=True)
    surfaces = os.path.join(run, "case", "body_surfaces.vtp")
    if not os.path.exists(surfaces):
        sys.exit("make_fixture: scree-gencase wrote no " + surfaces +
                 " (built without geometry or postproc?)")
    with open(os.path.join(run, "case", "particles.bin"), "rb") as stream:
        particles_bin = stream.read()
    count = 0
    for index, time in enumerate(FRAME_TIMES):
        frame, count = frame_with_time(particles_bin, time, index)
        with open(os.path.join(run, "frames", "frame_%06d.bin" % index), "wb") as stream:
            stream.write(frame)
    with open(os.path.join(run, "case", "bodies.txt")) as stream:
        bodies = stream.read()
    match = re.search(r"^particles\.centre\s*=\s*(\S+)\s+(\S+)\s+(\S+)", bodies, re.M)
    body_particles = re.search(r"^particle_count\s*=\s*(\d+)", bodies, re.M)
    if not match or not body_particles or len(re.findall(r"^\[body \d+\]", bodies, re.M)) != 1:
        sys.exit("make_fixture: expected one body with particles.centre in " +
                 os.path.join(run, "case", "bodies.txt"))
    centre0 = [float(match.group(a)) for a in (1, 2, 3)]
    with open(os.path.join(run, "body_poses.csv"), "w") as stream:
        stream.write("time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz\n")
        for time in POSE_TIMES:
            stream.write(",".join(repr(value) for value in pose_row(time, centre0)) + "\n")
    # What `scree-postproc vtk` makes of the frame's fields (postproc/vtk_particles.hpp).
    fields = frame_field_names(particles_bin)
    arrays = {"velocity": 3, "type": 1, "body_id": 1, "id": 1}
    for optional in ("density", "pressure"):
        if optional in fields:
            arrays[optional] = 1
    expected = {"frame_times": FRAME_TIMES, "particle_count": count, "particle_arrays": arrays,
                "body_particle_count": int(body_particles.group(1)), "centre0": centre0,
                "velocity": VELOCITY, "spin_y": SPIN_Y, "piv": PIV,
                "body_surfaces": surfaces}
    with open(os.path.join(run, "expected.json"), "w") as stream:
        json.dump(expected, stream, indent=1)
    print("make_fixture: %d frames of %d particles, one body, in %s" %
          (len(FRAME_TIMES), count, run))


if __name__ == "__main__":
    main()
