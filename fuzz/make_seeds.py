#!/usr/bin/env python3
"""Writes the named seeds of the tick targets (fuzz/corpus/{com_tick,robot_tick}/seed-*) from the
table below, and, with --deep DIR, the large generated inputs of the loaders into DIR (a deeply
nested XML and YAML, not committed).

A tick target's input is one configuration byte (bit 7: no nominal start, the first record is the
first sample; com_tick bit 0: the commanded CoMM uses the IMU; robot_tick: base orientation source
= byte % 3, 0 stance foot, 1 IMU, 2 fused) and then records of 10 bytes: the field, the number of
ticks minus one (0-7), the value as a little-endian double (fuzz/fuzz_support.hpp).

  fuzz/make_seeds.py            # rewrites the seeds
  fuzz/make_seeds.py --deep DIR # writes DIR/deep.urdf, DIR/deep.yaml
"""
import math
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
NAN = float("nan")

# field numbers: com_tick.cpp / robot_tick.cpp spoil()
COM = {"dt": 1, "stamp": 2, "gyro_x": 3, "gyro_y": 4, "accel_x": 6, "accel_z": 8, "quat_w": 9,
       "pitch": 13, "pos_x": 14, "pos_z": 16, "vel_x": 17, "cov_all": 27, "cov_00": 28,
       "cov_03": 29, "cov_asym": 30, "imu_all": 31}
ROBOT = {"dt": 1, "stamp": 2, "gyro_x": 3, "gyro_y": 4, "accel_x": 6, "accel_z": 8, "quat_w": 9,
         "imu_pitch": 13, "q_knee": 15, "dq_knee": 23, "q_cmd": 30, "fz_left": 41,
         "load_scale": 51, "imu_all": 52}


def record(field, value, ticks=1):
    return bytes([field, ticks - 1]) + struct.pack("<d", value)


def seed(config, records):
    return bytes([config]) + b"".join(records)


def com_seeds(f):
    return {
        "nominal": seed(0, []),
        "gyro-1.4e306-bitflip": seed(0, [record(f["gyro_x"], 1.4e306)]),
        "dt-4.9e-324": seed(0, [record(f["dt"], 4.9e-324), record(f["dt"], 4.9e-324, 8)]),
        "gyro-spike-50-1ms": seed(0, [record(f["gyro_y"], 50.0)]),
        "gyro-spike-1000-1ms": seed(0, [record(f["gyro_y"], 1000.0)]),
        "accel-spike-1e4": seed(0, [record(f["accel_x"], 1e4)]),
        "first-sample-1e300": seed(0x80, [record(f["imu_all"], 1e300), record(f["pos_x"], 1e300)]),
        "kinematic-covariance-negative": seed(0, [record(f["cov_00"], -1e-6, 8)]),
        "kinematic-covariance-zero": seed(0, [record(f["cov_all"], 0.0, 8)]),
        "kinematic-covariance-asymmetric": seed(0, [record(f["cov_asym"], 1e-3, 4)]),
        "pitch-plus-90deg": seed(0, [record(f["pitch"], math.pi / 2, 8)] * 4),
        "pitch-minus-90deg": seed(0, [record(f["pitch"], -math.pi / 2, 8)] * 4),
        "nan-gyro-and-stamp": seed(1, [record(f["gyro_x"], NAN), record(f["stamp"], NAN)]),
        "stamp-backwards": seed(0, [record(f["stamp"], -1.0), record(f["dt"], 0.5)]),
        "quaternion-zero": seed(0, [record(f["quat_w"], 0.0, 3)]),
    }


def robot_seeds(f):
    s = {
        "nominal": seed(2, []),
        "gyro-1.4e306-bitflip": seed(2, [record(f["gyro_x"], 1.4e306)]),
        "dt-4.9e-324": seed(2, [record(f["dt"], 4.9e-324), record(f["dt"], 4.9e-324, 8)]),
        "gyro-spike-50-1ms": seed(2, [record(f["gyro_y"], 50.0)]),
        "gyro-spike-1000-1ms": seed(2, [record(f["gyro_y"], 1000.0)]),
        "accel-spike-1e4": seed(2, [record(f["accel_x"], 1e4)]),
        "first-sample-1e300": seed(0x82, [record(f["imu_all"], 1e300), record(f["q_knee"], 1e300)]),
        "imu-pitch-plus-90deg": seed(1, [record(f["imu_pitch"], math.pi / 2, 8)] * 4),
        "imu-pitch-minus-90deg": seed(2, [record(f["imu_pitch"], -math.pi / 2, 8)] * 4),
        "nan-joint-and-wrench": seed(2, [record(f["q_knee"], NAN), record(f["fz_left"], NAN)]),
        "feet-unloaded": seed(0, [record(f["load_scale"], 0.0, 8)] * 3),
        "stamp-backwards": seed(2, [record(f["stamp"], -1.0), record(f["dt"], 0.5)]),
    }
    return s


def write(folder, seeds):
    os.makedirs(folder, exist_ok=True)
    for name, data in seeds.items():
        with open(os.path.join(folder, "seed-" + name), "wb") as out:
            out.write(data)


def deep(folder, depth=100000):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "deep.urdf"), "w") as out:
        out.write('<?xml version="1.0"?>\n<robot name="deep">' + "<a>" * depth + "</a>" * depth +
                  "</robot>\n")
    with open(os.path.join(folder, "deep.yaml"), "w") as out:
        out.write("duration_s: " + "[" * depth + "]" * depth + "\n")


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--deep":
        deep(sys.argv[2])
    elif len(sys.argv) == 1:
        write(os.path.join(HERE, "corpus", "com_tick"), com_seeds(COM))
        write(os.path.join(HERE, "corpus", "robot_tick"), robot_seeds(ROBOT))
    else:
        sys.exit(__doc__)
