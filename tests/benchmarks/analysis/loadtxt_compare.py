#!/usr/bin/python3
"""Time numpy.loadtxt on the files the C++ benchmark generated, for the docs' comparison.

Usage: loadtxt_compare.py AVETIME_FILE DUMP_FILE
The ave/time file is read whole (comments '#'); the dump's atom lines are read with the
frame-header lines skipped by a generator (loadtxt cannot parse the ITEM blocks itself), which
is the fairest numpy equivalent of streaming the frames.
"""
import os
import sys
import time

import numpy as np


def rate(path, load):
    size = os.path.getsize(path)
    t, c = time.perf_counter(), time.process_time()
    arr = load(path)
    dt, dc = time.perf_counter() - t, time.process_time() - c
    return size / dt / 1e6, size / dc / 1e6, arr.shape


def atom_lines(path):
    with open(path) as f:
        skip = 0
        for line in f:
            if skip:
                skip -= 1
                continue
            if line.startswith("ITEM:"):
                # TIMESTEP, NUMBER OF ATOMS: 1 value line; BOX BOUNDS: 3; ATOMS: data follow
                skip = 3 if line.startswith("ITEM: BOX") else (0 if line.startswith("ITEM: ATOMS") else 1)
                continue
            yield line


def main():
    ave, dump = sys.argv[1], sys.argv[2]
    # MB = 1e6 bytes here; Google Benchmark's "M/s" is MiB (2^20 bytes) per CPU second.
    wall, cpu, shape = rate(ave, lambda p: np.loadtxt(p, comments="#"))
    print(f"numpy.loadtxt ave/time: {wall:.1f} MB/s wall, {cpu:.1f} MB/s CPU ({shape[0]} rows x {shape[1]} cols)")
    wall, cpu, shape = rate(dump, lambda p: np.loadtxt(atom_lines(p)))
    print(f"numpy.loadtxt dump:     {wall:.1f} MB/s wall, {cpu:.1f} MB/s CPU ({shape[0]} atom lines)")


if __name__ == "__main__":
    main()
