#!/usr/bin/env python3
"""Summaries for ci/device_probe.sh.

device_probe_passes.py VOXEL FILE      FILE: `build --json` lines of repeated builds; prints the
                                       min GPU time of every pass and the atlas readback.
device_probe_passes.py --winner PREFIX KERNEL...
                                       PREFIX<KERNEL>.json: `bench --json-out` of each kernel;
                                       prints each kernel's eval min at the finest voxel size,
                                       and last the fastest kernel's name.
"""
import json
import sys


def passes(voxel, path):
    runs = [json.loads(line) for line in open(path) if line.strip()]
    if not runs:
        print(f"passes voxel {voxel}: no build succeeded")
        return
    t = {k: min(r["timings_ms"].get(k, 0.0) for r in runs) for k in runs[0]["timings_ms"]}
    e = runs[0]["edits_per_brick"]
    rb_ms = min(r.get("readback_ms", 0.0) for r in runs)
    rb_gbs = max(r.get("readback_gb_per_s", 0.0) for r in runs)
    print(f"passes voxel {voxel}: bricks {runs[0]['bricks']} edits/brick {e['mean']:.2f} "
          + " ".join(f"{k} {v:.3f}" for k, v in t.items())
          + f" | readback {rb_ms:.1f} ms {rb_gbs:.1f} GB/s")


def winner(prefix, kernels):
    best = None
    for k in kernels:
        try:
            rows = json.load(open(f"{prefix}{k}.json"))["results"]
        except (OSError, ValueError, KeyError) as e:
            print(f"kernel {k}: no result ({e})")
            continue
        row = min(rows, key=lambda r: r["voxel_size"])
        ms = row["eval_ms_min"]
        print(f"kernel {k}: eval min {ms:.3f} ms at {row['bricks']} bricks")
        if best is None or ms < best[1]:
            best = (k, ms)
    print(f"fastest eval kernel: {best[0] if best else 'column'}")


if __name__ == "__main__":
    if sys.argv[1] == "--winner":
        winner(sys.argv[2], sys.argv[3:])
    else:
        passes(sys.argv[1], sys.argv[2])
