"""Writes a ROS 1 bag with the `rosbags` package (independent of engage): a laser at 12.5 Hz
seeing one person walk straight across the room at a known speed, both shins drawn as
circles of 6 cm radius, plus the laser's pose on /tf_static.

usage: write_bag.py OUT.bag COMPRESSION(none|bz2|lz4) SPEED_MPS
"""

import math
import sys

import numpy as np
from rosbags.rosbag1 import Writer
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

out, compression, speed = sys.argv[1], sys.argv[2], float(sys.argv[3])
ts = get_typestore(Stores.ROS1_NOETIC)
# the ROS 1 store has no tf2_msgs; its one message is declared here
ts.register(get_types_from_msg("geometry_msgs/TransformStamped[] transforms", "tf2_msgs/msg/TFMessage"))
LaserScan = ts.types["sensor_msgs/msg/LaserScan"]
Header = ts.types["std_msgs/msg/Header"]
Time = ts.types["builtin_interfaces/msg/Time"]
TFMessage = ts.types["tf2_msgs/msg/TFMessage"]
TransformStamped = ts.types["geometry_msgs/msg/TransformStamped"]
Transform = ts.types["geometry_msgs/msg/Transform"]
Vector3 = ts.types["geometry_msgs/msg/Vector3"]
Quaternion = ts.types["geometry_msgs/msg/Quaternion"]

n_beams, amin, amax = 541, -2.356, 2.356
inc = (amax - amin) / (n_beams - 1)
wall = 6.0  # a round room of 6 m radius around the laser


def ray_circle(a, cx, cy, r):
    dx, dy = math.cos(a), math.sin(a)
    b = dx * cx + dy * cy
    c = cx * cx + cy * cy - r * r
    disc = b * b - c
    if disc < 0:
        return math.inf
    t = b - math.sqrt(disc)
    return t if t > 0 else math.inf


def stamp(ns):
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


writer = Writer(out)
if compression != "none":
    writer.set_compression(getattr(Writer.CompressionFormat, compression.upper()))
with writer as w:
    scan_c = w.add_connection("/scan", LaserScan.__msgtype__, typestore=ts)
    tf_c = w.add_connection("/tf_static", TFMessage.__msgtype__, typestore=ts, latching=1)
    t0 = 1_700_000_000 * 1_000_000_000
    tf = TFMessage(transforms=[TransformStamped(
        header=Header(seq=0, stamp=stamp(t0), frame_id="base_link"),
        child_frame_id="laser",
        transform=Transform(translation=Vector3(x=0.1, y=0.0, z=0.2),
                            rotation=Quaternion(x=0.0, y=0.0, z=0.0, w=1.0)))])
    w.write(tf_c, t0, ts.serialize_ros1(tf, TFMessage.__msgtype__))
    for k in range(100):  # 8 s
        t = t0 + k * 80_000_000
        s = k * 0.08
        # walking along y = 2.0 (laser frame x = 2.0 - 0.1), from y = -4 to +4
        px, py = 1.9, -4.0 + speed * s
        phase = math.sin(2 * math.pi * 0.9 * s)
        legs = [(px + 0.0, py + 0.15 * phase + 0.1), (px - 0.0, py - 0.15 * phase - 0.1)]
        ranges = np.empty(n_beams, dtype=np.float32)
        for i in range(n_beams):
            a = amin + i * inc
            d = min([wall] + [ray_circle(a, lx, ly, 0.06) for lx, ly in legs])
            ranges[i] = d + 0.005 * math.sin(37.0 * i + k)  # a little range noise
        msg = LaserScan(
            header=Header(seq=k, stamp=stamp(t), frame_id="laser"),
            angle_min=amin, angle_max=amax, angle_increment=inc,
            time_increment=0.0, scan_time=0.08, range_min=0.02, range_max=30.0,
            ranges=ranges, intensities=np.zeros(0, dtype=np.float32))
        w.write(scan_c, t, ts.serialize_ros1(msg, LaserScan.__msgtype__))
