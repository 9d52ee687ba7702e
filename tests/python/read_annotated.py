"""Decode every message of an annotated recording (`engage detect --out`) with the
independent Python readers (`mcap` and `mcap-ros2-support`) and print, as JSON, the
message count per topic, the schema of each topic and what the engage topics held.

Usage: python3 read_annotated.py ANNOTATED.mcap
"""
import json
import sys

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory


def main(path):
    counts, schemas = {}, {}
    classes, onsets, levels = [], 0, []
    n_features, n_scores = set(), set()
    markers = {"deleteall_first": 0, "cylinders": 0, "texts": 0}
    last_time = {}
    in_order = True
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        meta = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
        for schema, channel, message, decoded in reader.iter_decoded_messages(log_time_order=False):
            t = channel.topic
            counts[t] = counts.get(t, 0) + 1
            schemas[t] = schema.name
            if t in last_time and message.log_time < last_time[t]:
                in_order = False
            last_time[t] = message.log_time
            if t == "/engage/prediction":
                s = decoded.status[0]
                classes.append(s.message)
                levels.append(int(s.level))
                values = {kv.key: kv.value for kv in s.values}
                onsets += values["onset"] == "true"
            elif t == "/engage/features":
                n_features.add(len(decoded.data))
                label = decoded.layout.dim[0].label
            elif t == "/engage/scores":
                n_scores.add(len(decoded.data))
                score_label = decoded.layout.dim[0].label
            elif t == "/engage/pedestrians":
                ms = decoded.markers
                markers["deleteall_first"] += ms[0].action == 3
                markers["cylinders"] += sum(m.type == 3 for m in ms)
                markers["texts"] += sum(m.type == 9 for m in ms)
    print(json.dumps({
        "counts": counts,
        "schemas": schemas,
        "metadata": sorted(meta),
        "classes": classes,
        "onsets": onsets,
        "active_frames": sum(levels),
        "n_features": sorted(n_features),
        "n_scores": sorted(n_scores),
        "feature_label": label,
        "score_label": score_label,
        "markers": markers,
        "per_topic_time_order": in_order,
    }))


if __name__ == "__main__":
    main(sys.argv[1])
