#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes a damaged copy of a .gltf (and its .bin) that `assimp export` made, as the hostile
tests need it: damage_gltf.py IN.gltf OUT.gltf MODE, MODE one of
  nan-value   a NaN in the first animation channel's values
  inf-value   an infinity there
  nan-time    a NaN key time in that channel
  equal-time  a key time equal to the one before
  late-key    its last key at t = 20000 s (2.4 million frames at 120 Hz)
  fifo-buffer the buffer's uri names OUT.bin, which the caller makes a FIFO (no .bin written)
  two-characters  a second copy of the skeleton (nodes named with a "2" suffix, no mesh) beside
              the first, animated by the same samplers
"""
import json
import struct
import sys
from pathlib import Path


def main(source, target, mode):
    scene = json.loads(Path(source).read_text())
    data = bytearray((Path(source).parent / scene["buffers"][0]["uri"]).read_bytes())
    animation = scene["animations"][0]
    sampler = animation["samplers"][animation["channels"][0]["sampler"]]

    def floats(accessor_index):
        accessor = scene["accessors"][accessor_index]
        view = scene["bufferViews"][accessor["bufferView"]]
        return view.get("byteOffset", 0) + accessor.get("byteOffset", 0), accessor

    times_at, times = floats(sampler["input"])
    values_at, _ = floats(sampler["output"])
    if mode in ("nan-value", "inf-value"):
        struct.pack_into("<f", data, values_at + 4 * 13, float("nan" if mode == "nan-value" else "inf"))
    elif mode == "nan-time":
        struct.pack_into("<f", data, times_at + 4 * 7, float("nan"))
        times.pop("min", None)
        times.pop("max", None)
    elif mode == "equal-time":
        struct.pack_into("<f", data, times_at + 4 * 10, struct.unpack_from("<f", data, times_at + 4 * 9)[0])
    elif mode == "late-key":
        struct.pack_into("<f", data, times_at + 4 * (times["count"] - 1), 20000.0)
        times["max"] = [20000.0]
    elif mode == "two-characters":
        count = len(scene["nodes"])
        for node in list(scene["nodes"]):
            copy = {key: value for key, value in node.items() if key not in ("mesh", "skin")}
            copy["name"] = node.get("name", "node") + "2"
            if "children" in node:
                copy["children"] = [child + count for child in node["children"]]
            scene["nodes"].append(copy)
        roots = scene["scenes"][scene.get("scene", 0)]["nodes"]
        roots.extend([root + count for root in roots])
        animation["channels"].extend(
            [dict(channel, target=dict(channel["target"], node=channel["target"]["node"] + count))
             for channel in animation["channels"]])
    elif mode != "fifo-buffer":
        sys.exit("unknown mode " + mode)
    binary = Path(target).with_suffix(".bin")
    scene["buffers"][0]["uri"] = binary.name
    Path(target).write_text(json.dumps(scene))
    if mode != "fifo-buffer":
        binary.write_bytes(data)


if __name__ == "__main__":
    main(*sys.argv[1:4])
