#!/usr/bin/env python3
"""The main job's comparison: renders one scene with every method and writes a labelled
side-by-side image (each method and its error heat map) and a table of time per frame and error.

    tools/compare_methods/compare_methods.py [--scene assets/scenes/room_spheres.gltf]
        [--size 320x180] [--orders 2,5,8] [--frames 5] [--build build] [--out out]

Steps (progress on stderr):
  1. the exact CPU references with shclip-render-reference: the shared GGX BRDF (every method but
     arvo is compared with it) and the Phong BRDF (--brdf phong, arvo's BRDF);
  2. each GPU method with shclip-render --reference: sh at each order, sh-legendre at the
     largest, ltc, arvo and mc (--mc-frames frames, 1 sample each); the figures come from the lines
     `frame_ms_median=...` and `rmse=... max_error=...` that shclip-render prints;
  3. each method's heat map of |method - reference| (shclip-render --method diff);
  4. OUT/comparison.png (a grid: the reference, then per method its image and heat map, titled
     with its time and error) and OUT/comparison.md (the table), both naming the device.
A method that fails is reported (its error in the table) and the others still run.
"""

import argparse
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from reference_brdf import BRDFS, reference_brdf, reference_command  # noqa: E402

KEY_VALUE = re.compile(r"([a-z_]+)=(\S+)")


def log(message):
    print(f"[compare] {message}", file=sys.stderr, flush=True)


def run(command):
    """Runs a command; returns (exit code, stdout, stderr) and passes stderr's progress through."""
    log(" ".join(command))
    process = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return process.returncode, process.stdout, process.stderr


def parse_figures(stdout):
    """The key=value figures shclip-render prints (frame_ms_median, rmse, max_error, device, ...)."""
    figures = {}
    for line in stdout.splitlines():
        if line.startswith("frame_ms_median=") and " device=" in line:
            figures["device"] = line.split(" device=", 1)[1].strip()
            line = line.split(" device=", 1)[0]
        if line.startswith(("frame_ms_median=", "rmse=")):
            for key, value in KEY_VALUE.findall(line):
                try:
                    figures[key] = float(value)
                except ValueError:
                    figures[key] = value
    return figures


def method_label(method, order):
    return f"{method} N={order}" if method in ("sh", "sh-legendre") else method


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scene", default="assets/scenes/room_spheres.gltf")
    parser.add_argument("--size", default="320x180")
    parser.add_argument("--orders", default="2,5,8", help="SH orders of the sh method (comma-separated)")
    parser.add_argument("--frames", type=int, default=5, help="frames timed per method")
    parser.add_argument("--mc-frames", type=int, default=64, help="progressive frames of mc (its image is their mean)")
    parser.add_argument("--build", default="build", help="the CMake build tree")
    parser.add_argument("--out", default="out")
    arguments = parser.parse_args()

    orders = [int(o) for o in arguments.orders.split(",") if o]
    render = os.path.join(arguments.build, "host/render/shclip-render")
    render_reference = os.path.join(arguments.build, "host/reference/shclip-render-reference")
    for tool in (render, render_reference):
        if not os.access(tool, os.X_OK):
            sys.exit(f"compare_methods: {tool} is missing (build the targets shclip-render and "
                     "shclip-render-reference first)")
    if not os.path.isfile(arguments.scene):
        sys.exit(f"compare_methods: no scene file {arguments.scene}")
    os.makedirs(arguments.out, exist_ok=True)
    name = os.path.splitext(os.path.basename(arguments.scene))[0]
    prefix = os.path.join(arguments.out, name)

    # 1. The references.
    references = {}
    for brdf in BRDFS:
        exr = f"{prefix}_reference_{brdf}.exr"
        started = time.monotonic()
        code, _, err = run(reference_command(render_reference, arguments.scene, arguments.size, brdf, exr,
                                             png=exr[:-4] + ".png"))
        if code != 0:
            sys.exit(f"compare_methods: the {brdf} reference failed:\n{err}")
        references[brdf] = (exr, time.monotonic() - started)
        log(f"reference ({brdf}) in {references[brdf][1]:.1f} s")

    # 2. and 3. Every method, then its heat map.
    methods = [("sh", order) for order in orders] + [("sh-legendre", max(orders)), ("ltc", 0), ("arvo", 0), ("mc", 0)]
    rows = []
    for method, order in methods:
        reference_exr = references[reference_brdf(method)][0]
        base = f"{prefix}_{method}" + (f"_order{order}" if order else "")
        # --shadows off: the exact reference is unshadowed, so are the renders compared with it.
        common = ["--order", str(order or 1), "--size", arguments.size, "--backend", "gl",
                  "--reference", reference_exr, "--shadows", "off"]
        # mc's image is the mean of its frames: it gets --mc-frames of them (1 sample each).
        frames = arguments.mc_frames if method == "mc" else arguments.frames
        code, out, err = run([render, arguments.scene, "--method", method, "--frames", str(frames),
                              "--out", base + ".png"] + common)
        row = {"method": method, "order": order, "image": base + ".png",
               "reference": reference_brdf(method)}
        if code != 0:
            row["error"] = (err.strip().splitlines() or ["failed"])[-1]
            log(f"{method_label(method, order)} failed: {row['error']}")
            rows.append(row)
            continue
        row.update(parse_figures(out))
        code, _, err = run([render, arguments.scene, "--method", "diff", "--diff-of", method, "--frames",
                            str(frames if method == "mc" else 1), "--out", base + "_diff.png"] + common)
        if code == 0:
            row["heat_map"] = base + "_diff.png"
        rows.append(row)

    write_table(arguments, name, references, rows)
    write_figure(arguments, name, references, rows)


def write_table(arguments, name, references, rows):
    device = next((r["device"] for r in rows if "device" in r), "unknown device")
    ltc = next((r for r in rows if r["method"] == "ltc" and "frame_ms_median" in r), None)
    lines = [f"# Method comparison: {name}, {arguments.size}", "",
             f"Made by `tools/compare_methods/compare_methods.py` (scripts/run-main-job.sh) on "
             f"{time.strftime('%Y-%m-%d %H:%M')}; GPU methods on {device}; references on the CPU "
             f"(ggx {references['ggx'][1]:.1f} s, phong {references['phong'][1]:.1f} s).", "",
             "Times: median GPU frame time (timer queries) over the frames rendered by shclip-render; mc: per "
             f"progressive frame (1 sample per pixel per light), its image the mean of {arguments.mc_frames} frames. "
             "Error: against the exact reference of the same BRDF (arvo: the Phong reference), linear radiance, "
             "all pixels and channels (silhouette pixels that the rasteriser and the reference's ray caster "
             "assign differently included).",
             "", "| method | frame time (ms) | vs ltc | RMSE | max error | compared with |",
             "|---|---:|---:|---:|---:|---|"]
    for row in rows:
        label = method_label(row["method"], row["order"])
        if "error" in row:
            lines.append(f"| {label} | failed: {row['error']} | | | | |")
            continue
        ms = row.get("frame_ms_median")
        ratio = f"{ms / ltc['frame_ms_median']:.2f}x" if ltc and ms else "-"
        lines.append(f"| {label} | {ms:.1f} | {ratio} | {row.get('rmse', float('nan')):.4g} | "
                     f"{row.get('max_error', float('nan')):.4g} | {row['reference']} reference |")
    path = os.path.join(arguments.out, "comparison.md")
    with open(path, "w") as table:
        table.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    log(f"wrote {path}")


def write_figure(arguments, name, references, rows):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.image as mpimg
        import matplotlib.pyplot as plt
    except ImportError:
        log("matplotlib is missing: no comparison.png (scripts/install-dependencies.sh installs it)")
        return
    shown = [r for r in rows if "error" not in r]
    # Panels in reading order: the references, then each method; a grid of two bands, each band an
    # image row above its heat-map row.
    panels = [("reference", None)] + [("method", r) for r in shown]
    columns = (len(panels) + 1) // 2
    figure, axes = plt.subplots(4, columns, figsize=(3.2 * columns, 8.2), squeeze=False)
    for axis in axes.flat:
        axis.axis("off")
    for index, (kind, row) in enumerate(panels):
        band, column = divmod(index, columns)
        top, bottom = axes[2 * band][column], axes[2 * band + 1][column]
        if kind == "reference":
            top.imshow(mpimg.imread(references["ggx"][0][:-4] + ".png"))
            top.set_title("reference (GGX)\nexact, CPU", fontsize=8)
            bottom.imshow(mpimg.imread(references["phong"][0][:-4] + ".png"))
            bottom.set_title("reference (Phong), for arvo", fontsize=8)
            continue
        top.imshow(mpimg.imread(row["image"]))
        top.set_title(f"{method_label(row['method'], row['order'])}\n"
                      f"{row.get('frame_ms_median', float('nan')):.1f} ms/frame", fontsize=8)
        if "heat_map" in row:
            bottom.imshow(mpimg.imread(row["heat_map"]))
            bottom.set_title(f"|error| (own scale), RMSE {row.get('rmse', float('nan')):.3g}", fontsize=8)
    device = next((r["device"] for r in rows if "device" in r), "unknown device")
    figure.suptitle(f"{name} at {arguments.size}: each method above its |method - reference| heat map; {device}",
                    fontsize=9)
    figure.tight_layout()
    path = os.path.join(arguments.out, "comparison.png")
    figure.savefig(path, dpi=110)
    log(f"wrote {path}")


if __name__ == "__main__":
    main()
