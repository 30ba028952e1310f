#!/usr/bin/env python3
"""Writes tests/malformed/inputs/ (the broken inputs of the malformed-input suite) from a good
tiny case. Run once by hand; the inputs are committed, so the suite needs no Python.

    python3 tests/malformed/make_inputs.py GOOD_CASE_DIR GOOD_RUN_DIR

GOOD_CASE_DIR: scree-gencase tests/malformed/inputs/xml/good_tiny.xml GOOD_CASE_DIR
GOOD_RUN_DIR:  scree-solver GOOD_CASE_DIR GOOD_RUN_DIR (three frames)
"""
import os
import shutil
import struct
import sys

here = os.path.dirname(os.path.abspath(__file__))
inputs = os.path.join(here, "inputs")
good_case, good_run = sys.argv[1], sys.argv[2]


def write(path, data):
    path = os.path.join(inputs, path)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


def read(path):
    with open(path, "rb") as f:
        return f.read()


def case_copy(name, replace=None, drop=()):
    """A copy of the good case directory with some files replaced or left out."""
    for file in ("parameters.txt", "particles.bin"):
        if file in drop:
            continue
        data = read(os.path.join(good_case, file))
        if replace and file in replace:
            data = replace[file](data)
        write(os.path.join("cases", name, file), data)


def parameters_edit(old, new):
    return lambda data: data.decode().replace(old, new, 1).encode()


def flip_byte(offset):
    def edit(data):
        data = bytearray(data)
        data[offset] ^= 0x40
        return bytes(data)
    return edit


def run_copy(name, edit_last=None, edit_all=None, drop_frames=False):
    """A copy of the good run's frames/ with the last (or every) frame edited."""
    frames = sorted(os.listdir(os.path.join(good_run, "frames")))
    os.makedirs(os.path.join(inputs, "runs", name, "frames"), exist_ok=True)
    for i, frame in enumerate(frames):
        if drop_frames:
            break
        data = read(os.path.join(good_run, "frames", frame))
        if edit_all:
            data = edit_all(data)
        if edit_last and i == len(frames) - 1:
            data = edit_last(data)
        write(os.path.join("runs", name, "frames", frame), data)
    if drop_frames:
        write(os.path.join("runs", name, "frames", "README.txt"), "no frames here\n")


# The good case itself (for --restart and postproc rows).
case_copy("good_tiny")

# Case directories given to scree-solver.
case_copy("missing_parameters", drop=("parameters.txt",))
case_copy("missing_particles", drop=("particles.bin",))
case_copy("parameters_truncated", replace={"parameters.txt": lambda d: d[: len(d) // 2]})
case_copy("parameters_nan_dp", replace={"parameters.txt": lambda d: __import__("re").sub(
    rb"\ndp = [^\n]*", b"\ndp = nan", d)})
case_copy("parameters_unknown_key",
          replace={"parameters.txt": lambda d: d + b"colour = blue\n"})
case_copy("parameters_repeated_key",
          replace={"parameters.txt": lambda d: d + b"TimeMax = 3\n"})
case_copy("parameters_negative_count", replace={"parameters.txt": lambda d: __import__("re").sub(
    rb"\nfluid_count = [^\n]*", b"\nfluid_count = -6", d)})
case_copy("parameters_count_mismatch", replace={"parameters.txt": lambda d: __import__("re").sub(
    rb"\nfluid_count = [^\n]*", b"\nfluid_count = 7", d)})
case_copy("parameters_negative_dp", replace={"parameters.txt": lambda d: __import__("re").sub(
    rb"\ndp = [^\n]*", b"\ndp = -0.01", d)})
case_copy("parameters_binary_garbage", replace={"parameters.txt": lambda d: bytes(range(256))})
case_copy("particles_truncated", replace={"particles.bin": lambda d: d[: len(d) - 100]})
case_copy("particles_corrupt", replace={"particles.bin": flip_byte(300)})
case_copy("particles_not_a_frame", replace={"particles.bin": lambda d: b"hello, not a frame\n"})
case_copy("particles_empty", replace={"particles.bin": lambda d: b""})
case_copy("particles_future_version", replace={"particles.bin": lambda d: d})  # fixed below
body_table_good = read(os.path.join(here, "..", "fuzz", "corpus", "body_table", "one_body.txt"))
case_copy("bodies_truncated")
write("cases/bodies_truncated/bodies.txt", body_table_good[: len(body_table_good) // 2])
case_copy("bodies_without_body_particles")
write("cases/bodies_without_body_particles/bodies.txt", body_table_good)

# A frame of another format version with a correct CRC: the version field changed and the CRC
# recomputed (zlib's CRC-32).
import zlib
data = bytearray(read(os.path.join(good_case, "particles.bin")))
data[8:12] = struct.pack("<I", 99)
body = len(data) - 12
data[body:body + 4] = struct.pack("<I", zlib.crc32(bytes(data[:body])))
write("cases/particles_future_version/particles.bin", bytes(data))

# Output folders given to scree-solver --restart and scree-postproc.
run_copy("all_frames_corrupt", edit_all=flip_byte(200))
run_copy("no_frames", drop_frames=True)
run_copy("last_frame_truncated", edit_last=lambda d: d[:300])
run_copy("last_frame_zero_bytes", edit_last=lambda d: b"")

# A probe file for the `scree-postproc probe` rows.
write("probes/one_point.txt",
      "# one pressure point inside the good tiny case (for the postproc rows)\npoint P1 0.01 0 0.01\n")
