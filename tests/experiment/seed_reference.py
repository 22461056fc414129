#!/usr/bin/python3
"""Computes the expected run_seed and world_seed values of seed_plan_test.cpp independently of the C++ code,
from the derivation documented in include/intervote/experiment/seed.hpp."""
import struct
M = (1 << 64) - 1
G = 0x9e3779b97f4a7c15
def fmix(z):
    z ^= z >> 30; z = (z * 0xbf58476d1ce4e5b9) & M
    z ^= z >> 27; z = (z * 0x94d049bb133111eb) & M
    z ^= z >> 31; return z
def fnv(s):
    h = 0xcbf29ce484222325
    for b in s.encode():
        h ^= b; h = (h * 0x100000001b3) & M
    return h
def comb(h, v): return fmix(((h ^ v) + G) & M)
def run_seed(seed, method, rate, run):
    h = fmix((seed + G) & M)
    h = comb(h, fnv(method))
    h = comb(h, struct.unpack('<Q', struct.pack('<d', rate + 0.0))[0])
    return comb(h, run)
def world_seed(seed, rate, run):
    h = fmix((seed + G) & M)
    h = comb(h, 0x776f726c64)
    h = comb(h, struct.unpack('<Q', struct.pack('<d', rate + 0.0))[0])
    return comb(h, run)
print("fnv('')", hex(fnv('')), "fnv('median-after')", hex(fnv('median-after')))
for args in [(0, 'no-indiff-1', 5.0, 0), (42, 'median-after', 25.0, 199), (M, 'one-of-result', 12.5, 7),
             (1, '', 0.0, 0), (1, '', -0.0, 0), (2011, 'product', 10.0, 3)]:
    print(args, hex(run_seed(*args)))
for args in [(0, 5.0, 0), (42, 25.0, 199), (M, 12.5, 7), (2011, 10.0, 3)]:
    print('world', args, hex(world_seed(*args)))
