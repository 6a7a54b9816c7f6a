"""Reads a toponav map file's nodes and edges (docs/map_format.md) for the benchmark scripts.

  python3 scripts/map_nodes.py tour MAP.tpm OUT.yaml   every node but the first as a goal list,
                                                      last recorded first (bench_mission.sh)
  python3 scripts/map_nodes.py starts MAP.tpm N        N edge midpoints with seeded headings,
                                                      "x y yaw" per line (bench_global_start.sh)
"""
import math
import random
import struct
import sys


def sections(path):
    b = open(path, "rb").read()
    at, out = 16, {}
    while at + 16 <= len(b):
        tag = b[at:at + 4].decode()
        _crc, length = struct.unpack_from("<IQ", b, at + 4)
        out[tag] = b[at + 16:at + 16 + length]
        at += 16 + length
    return out


def nodes_and_edges(path):
    s = sections(path)
    p = s["NODE"]
    (n,) = struct.unpack_from("<I", p, 0)
    at, nodes = 4, []
    for _ in range(n):
        x, y, yaw, _place, points, dims = struct.unpack_from("<dddiII", p, at)
        at += 36 + points * 8 + dims * 4
        nodes.append((x, y, yaw))
    e = s["EDGE"]
    (m,) = struct.unpack_from("<I", e, 0)
    edges = [struct.unpack_from("<II", e, 4 + i * 40) for i in range(m)]
    return nodes, edges


def main():
    what, path = sys.argv[1], sys.argv[2]
    nodes, edges = nodes_and_edges(path)
    if what == "tour":
        with open(sys.argv[3], "w") as f:
            f.write("goals:\n")
            for x, y, yaw in reversed(nodes[1:]):
                f.write(f"  - {{x: {x:.3f}, y: {y:.3f}, yaw: {yaw:.3f}}}\n")
    elif what == "starts":
        rng = random.Random(1)
        rng.shuffle(edges)
        for a, c in edges[: int(sys.argv[3])]:
            (x0, y0, _), (x1, y1, _) = nodes[a], nodes[c]
            print(f"{(x0 + x1) / 2:.3f} {(y0 + y1) / 2:.3f} {rng.uniform(-math.pi, math.pi):.3f}")
    else:
        sys.exit(f"unknown request {what}")


if __name__ == "__main__":
    main()
