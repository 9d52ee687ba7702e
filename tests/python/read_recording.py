"""Decode every message of an MCAP recording with the independent Python readers
(`mcap` and `mcap-ros2-support` from PyPI) and print what was read as JSON.

Usage: python3 read_recording.py RECORDING.mcap
"""
import json
import sys

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory


def main(path):
    counts = {}
    samples = {}
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        summary = reader.get_summary()
        profile = reader.get_header().profile
        meta = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
        for schema, channel, message, decoded in reader.iter_decoded_messages():
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            if channel.topic not in samples:
                if schema.name == "sensor_msgs/msg/LaserScan":
                    samples[channel.topic] = {
                        "frame_id": decoded.header.frame_id,
                        "n_ranges": len(decoded.ranges),
                        "first_range": float(decoded.ranges[0]),
                        "angle_min": float(decoded.angle_min),
                    }
                elif schema.name == "engage_msgs/msg/Skeletons":
                    b = decoded.bodies[0]
                    samples[channel.topic] = {
                        "tracking_id": int(b.tracking_id),
                        "head_z": float(b.joints[3].z),
                        "n_joints": len(b.joints),
                    }
                elif schema.name == "tf2_msgs/msg/TFMessage":
                    t = decoded.transforms[0]
                    samples[channel.topic] = {
                        "child": t.child_frame_id,
                        "z": float(t.transform.translation.z),
                    }
                elif schema.name == "audio_common_msgs/msg/AudioDataStamped":
                    samples[channel.topic] = {"bytes": len(decoded.audio.data)}
    print(json.dumps({
        "profile": profile,
        "counts": counts,
        "samples": samples,
        "metadata": meta,
        "chunk_compression": sorted({c.compression for c in summary.chunk_indexes}),
    }))


if __name__ == "__main__":
    main(sys.argv[1])
