"""Count the messages per topic of an MCAP file with the Python `mcap` reader (no decoding).

Usage: python3 count_topics.py RECORDING.mcap
"""
import json
import sys

from mcap.reader import make_reader

with open(sys.argv[1], "rb") as f:
    counts = {}
    for _, channel, _ in make_reader(f).iter_messages(log_time_order=False):
        counts[channel.topic] = counts.get(channel.topic, 0) + 1
    print(json.dumps(counts))
