#!/usr/bin/env python3
"""Prints a parkfx bench JSON file as the Markdown tables of docs/performance.md:
   scripts/bench-table.py FILE.json
one row per preset and size (GPU frame, CPU frame, draw calls, instances,
triangles), the limit reference's rates per size, and every full-screen
pass against its limit. Standard library only."""

import json
import sys


def fmt(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: scripts/bench-table.py FILE.json")
    with open(sys.argv[1], encoding="utf-8") as f:
        bench = json.load(f)
    print(f"Renderer: `{bench['renderer']}`, {bench['date']}, "
          f"{bench['warmup']} warm-up + {bench['frames']} frames.\n")
    s = bench["startup_ms"]
    print(f"Start-up: context {s['context']:.0f} ms, shaders {s['shaders']:.0f} ms, "
          f"park {s['park']:.0f} ms, first frame {s.get('first_frame', 0):.0f} ms, "
          f"total to the first frame {s.get('total_to_first_frame', 0):.0f} ms.\n")
    print("| preset | size | GPU ms | CPU ms | draw calls | instances (culled) | triangles |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for e in bench["presets"]:
        size = "x".join(str(v) for v in e.get("size", bench["size"]))
        print(f"| {e['name']} | {size} | {e['gpu_frame_ms']['median']:.2f} | "
              f"{e['cpu_ms']['median']:.2f} | {e['draw_calls']} | "
              f"{e.get('instances_drawn', '-')} ({e.get('instances_culled', '-')}) | "
              f"{e.get('triangles', '-')} |")
    limits = bench.get("limits", [])
    if limits:
        formats = list(limits[0]["fetch_taps_per_ns"].keys())
        print("\n| size | rate | " + " | ".join(formats) + " |")
        print("|---|---|" + "---:|" * len(formats))
        for lim in limits:
            size = "x".join(str(v) for v in lim["size"])
            sets = [("", lim)] + ([("compute ", lim["compute"])] if "compute" in lim else [])
            for prefix, rates in sets:
                for key, label in (("fetch_taps_per_ns", "fetch, taps/ns"),
                                   ("fill_px_per_ns", "fill, px/ns")):
                    print(f"| {size} | {prefix}{label} | " +
                          " | ".join(fmt(rates[key].get(f)) for f in formats) + " |")
    rows = [(e, p) for e in bench["presets"] for p in e.get("fullscreen", [])]
    if rows:
        compute = any("compute_limit_ms" in p for _, p in rows)
        print("\n| preset | size | pass | taps/px | limit ms | measured ms | measured/limit |" +
              (" compute limit ms |" if compute else ""))
        print("|---|---|---|---:|---:|---:|---:|" + ("---:|" if compute else ""))
        for e, p in rows:
            size = "x".join(str(v) for v in e.get("size", bench["size"]))
            print(f"| {e['name']} | {size} | {p['name']} | {p['taps_per_pixel']:.1f} | "
                  f"{fmt(p['limit_ms'], 3)} | {fmt(p['measured_ms'], 3)} | {fmt(p['ratio'])} |" +
                  (f" {fmt(p.get('compute_limit_ms'), 3)} |" if compute else ""))


if __name__ == "__main__":
    main()
