#!/usr/bin/env python3
"""Writes tests/data/fuzz/: deterministic mutations of small valid inputs, replayed through every reader by
tests/mesh/test_fuzz_corpus.cpp (each must load or raise InputError, nothing else). CC0-1.0.

Mutations: bit flips, truncation, byte runs inserted or deleted, a chunk duplicated, numbers replaced by
hostile ones (huge counts, negative and out-of-range indices, nan/inf, 2^32-1). A fixed LCG drives them.
"""
import os
import re

HERE = os.path.dirname(os.path.abspath(__file__))
SEEDS = ["cube/cube.obj", "cube/cube_ascii.stl", "cube/cube_binary.stl", "cube/cube_ascii.ply",
         "cube/cube_binary.ply", "cube/cube.off", "cube/cube.gltf", "cube/cube.glb", "gltf/modes.gltf",
         "gltf/transforms.gltf", "obj/textured/lshape.obj"]
PER_SEED = 14
HOSTILE = [b"-1", b"0", b"4294967295", b"2147483647", b"99999999999", b"1e308", b"nan", b"-inf", b"65535", b"3"]


class Lcg:
    def __init__(self, seed):
        self.s = seed & 0xFFFFFFFFFFFFFFFF

    def next(self, n):
        self.s = (self.s * 6364136223846793005 + 1442695040888963407) & 0xFFFFFFFFFFFFFFFF
        return (self.s >> 33) % n if n > 0 else 0


def mutate(data, rng):
    data = bytearray(data)
    kind = rng.next(6)
    if kind == 0 and data:  # flip a few bits
        for _ in range(1 + rng.next(8)):
            i = rng.next(len(data))
            data[i] ^= 1 << rng.next(8)
    elif kind == 1 and data:  # truncate
        del data[rng.next(len(data)):]
    elif kind == 2:  # insert a run of bytes
        i = rng.next(len(data) + 1)
        data[i:i] = bytes(rng.next(256) for _ in range(1 + rng.next(16)))
    elif kind == 3 and len(data) > 2:  # delete a run
        i = rng.next(len(data))
        del data[i:i + 1 + rng.next(32)]
    elif kind == 4 and len(data) > 2:  # duplicate a chunk
        i = rng.next(len(data))
        j = min(len(data), i + 1 + rng.next(64))
        data[j:j] = data[i:j]
    else:  # replace a number by a hostile one
        nums = [m for m in re.finditer(rb"-?\d+(\.\d+)?", bytes(data))]
        if nums:
            m = nums[rng.next(len(nums))]
            data[m.start():m.end()] = HOSTILE[rng.next(len(HOSTILE))]
        elif data:
            data[rng.next(len(data))] = 0xFF
    return bytes(data)


def main():
    out = os.path.join(HERE, "fuzz")
    os.makedirs(out, exist_ok=True)
    # regress_*: inputs fuzz/smoke.sh found, committed by hand; they stay.
    for f in os.listdir(out):
        if not f.startswith("regress_"):
            os.remove(os.path.join(out, f))
    rng = Lcg(20261213)
    for seed in SEEDS:
        with open(os.path.join(HERE, seed), "rb") as f:
            base = f.read()
        stem = seed.replace("/", "_")
        for k in range(PER_SEED):
            data = base
            for _ in range(1 + rng.next(3)):
                data = mutate(data, rng)
            with open(os.path.join(out, "%s.%02d" % (stem, k)), "wb") as f:
                f.write(data[:8192])


if __name__ == "__main__":
    main()
