#!/usr/bin/env python3
"""The accuracy-vs-time benchmark: builds what it needs, measures, and writes the report.

Called by tools/bench/run (see tools/bench/README.md); the steps, each announced on stderr:
  1. configure the build directory if needed (Release) and build shclip-bench-cpu,
     shclip-accuracy-table, shclip-render and shclip-render-reference (a renderer that does not
     build only makes section 2 "not measured");
  2. CPU: shclip-bench-cpu (time per integral) and shclip-accuracy-table (error per order);
  3. GPU: the scenes with an effect (fog, portals, emitters; shadows by --shadows on/off) with and
     without it (measure_effects.py), then
     shclip-render per plain scene, method and order (measure_gpu.py), then sh with per-material
     orders from error budgets against the same references (measure_material_orders.py);
  4. report.py: CSV, PNG and OUT/accuracy-vs-time.md from the raw files saved in
     OUT/accuracy-vs-time/raw/ (so the report can be regenerated without measuring again).
"""

import argparse
import datetime
import glob
import json
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import machine  # noqa: E402
import measure_cpu  # noqa: E402
import measure_effects  # noqa: E402
import measure_material_orders  # noqa: E402
import measure_gpu  # noqa: E402
import report  # noqa: E402
from progress import say  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))
SUBSET_ORDERS = [1, 2, 3, 4, 5, 6, 8, 10, 12, 16, 20, 24, 28, 32, 36, 40]
FULL_SETTINGS = {"orders": SUBSET_ORDERS, "min_time": 0.1, "repetitions": 3, "polygons": 500,
                 "sh_orders": list(range(2, 9)), "full_size": "1280x720", "full_size_scene": "room_spheres.gltf",
                 "error_size": "320x180", "frames": 3, "scenes": "all", "gpu_budget_s": None,
                 "total_budget_s": 1140, "material_order_budgets": [0.1, 0.05], "material_orders_budget_s": 180,
                 "build_repeats": measure_effects.BUILD_REPEATS}
QUICK_SETTINGS = {"orders": [2, 5, 10, 20], "min_time": 0.01, "repetitions": 2, "polygons": 10,
                  "sh_orders": [2, 5], "full_size": None, "full_size_scene": "room_spheres.gltf",
                  "error_size": "160x90", "frames": 1, "scenes": ["room_spheres.gltf"], "gpu_budget_s": 150,
                  "total_budget_s": None, "material_order_budgets": [], "material_orders_budget_s": 0,
                  "build_repeats": 1}


def gpu_time_budget(settings, elapsed_s):
    """Seconds the renderer runs may take: the GPU budget, capped by what is left of the total
    budget after elapsed_s seconds of measuring (at least 60 s, so that LTC and one sh run are
    measured); None for no limit."""
    budgets = [b for b in (settings.get("gpu_budget_s"),) if b is not None]
    if settings.get("total_budget_s") is not None:
        budgets.append(max(60.0, settings["total_budget_s"] - elapsed_s))
    return min(budgets) if budgets else None


def last_line(text):
    lines = [line for line in (text or "").strip().splitlines() if line.strip()]
    return lines[-1][:300] if lines else "no output"


def repository_relative(text):
    """Paths inside the repository written relative to its root (for the report)."""
    return text.replace(ROOT + os.sep, "")


def cmake_cache_value(build_dir, name):
    try:
        with open(os.path.join(build_dir, "CMakeCache.txt"), encoding="utf-8") as f:
            for line in f:
                if line.startswith(name + ":"):
                    return line.split("=", 1)[1].strip()
    except OSError:
        pass
    return None


def configure(build_dir):
    """Configures build_dir (Ninja, Release) if it is not configured yet. Returns an error or None.
    The renderer is built by default where its packages are there (host/CMakeLists.txt skips it
    otherwise, and the build of shclip-render then fails with a reason for the report)."""
    if cmake_cache_value(build_dir, "CMAKE_GENERATOR") is not None:
        say(f"configure: {build_dir} is configured")
        return None
    command = ["cmake", "-S", ROOT, "-B", build_dir, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release"]
    say("configure: " + " ".join(command))
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        sys.stderr.write(result.stdout[-4000:])
        return f"cmake failed: {last_line(result.stdout)}"
    return None


def build(build_dir, targets, jobs):
    """cmake --build for targets; returns None or the reason it failed."""
    command = ["cmake", "--build", build_dir, "--parallel", str(jobs), "--target"] + targets
    say("build: " + " ".join(command))
    started = time.monotonic()
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        sys.stderr.write(result.stdout[-4000:])
        return f"building {' '.join(targets)} failed: {last_line(result.stdout)}"
    say(f"build: {' '.join(targets)} up to date ({time.monotonic() - started:.0f} s)")
    return None


def main():
    parser = argparse.ArgumentParser(prog="tools/bench/run",
                                     description="Measures what accuracy costs in time and writes "
                                                 "OUT/accuracy-vs-time.md with its CSV files and charts.")
    parser.add_argument("--quick", action="store_true",
                        help="a smoke run of about 3 minutes (4 orders, 10 polygons, one scene at 160x90)")
    parser.add_argument("--all-orders", action="store_true", help="CPU benchmark at every order 1..40 "
                        "(default: the subset " + ",".join(map(str, SUBSET_ORDERS)) + ")")
    parser.add_argument("--build-dir", default=os.path.join(ROOT, "build"), help="default: build/")
    parser.add_argument("--out-dir", default=os.path.join(ROOT, "docs"), help="default: docs/")
    parser.add_argument("--skip-build", action="store_true", help="use the binaries already in --build-dir")
    parser.add_argument("--no-gpu", action="store_true", help="skip section 2 (reported as not measured)")
    parser.add_argument("--renderer", help="the shclip-render binary (default: BUILD/host/render/shclip-render)")
    parser.add_argument("--reference-renderer", help="the shclip-render-reference binary (default: "
                        "BUILD/host/reference/shclip-render-reference)")
    parser.add_argument("--polygons", type=int, help="polygons for the accuracy table")
    parser.add_argument("--frames", type=int, help="frames per renderer run")
    parser.add_argument("--gpu-budget-s", type=float, help="seconds of renderer runs after which the rest are "
                        "skipped (default: what is left of the total budget; --quick 150)")
    parser.add_argument("--total-budget-s", type=float, help="seconds for the whole command, builds excluded: "
                        "the renderer runs get what the CPU part left of it (default 1140, 19 min, so that the "
                        "command stays under 20 minutes with the report; --quick: none)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 2, help="build parallelism")
    parser.add_argument("--command-line", help=argparse.SUPPRESS)  # how tools/bench/run was called
    args = parser.parse_args()

    started = time.monotonic()
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    settings = dict(QUICK_SETTINGS if args.quick else FULL_SETTINGS, quick=args.quick)
    if args.all_orders:
        settings["orders"] = list(range(1, 41))
    if args.polygons:
        settings["polygons"] = args.polygons
    if args.frames:
        settings["frames"] = args.frames
    if args.gpu_budget_s:
        settings["gpu_budget_s"] = args.gpu_budget_s
    if args.total_budget_s:
        settings["total_budget_s"] = args.total_budget_s
    build_dir = os.path.abspath(args.build_dir)
    out_dir = os.path.abspath(args.out_dir)
    assets = os.path.join(out_dir, report.REPORT_NAME)
    raw = os.path.join(assets, "raw")
    # The charts and tables must be exactly this run's: start from an empty folder.
    if os.path.isdir(assets):
        shutil.rmtree(assets)
    os.makedirs(raw)
    meta = {"command": args.command_line or " ".join(shlex.quote(a) for a in sys.argv), "date": date,
            "machine": machine.describe(), "source": machine.source_revision(ROOT), "settings": settings,
            "load_average_start": machine.load_average()}
    say(f"machine: {meta['machine']}; load average {meta['load_average_start']}")

    # 1. Build.
    want_gpu = not args.no_gpu
    cpu_reason = accuracy_reason = None
    gpu_reason = "skipped (--no-gpu)" if args.no_gpu else None
    if not args.skip_build:
        error = configure(build_dir)
        if error:
            cpu_reason = accuracy_reason = error
            gpu_reason = gpu_reason or error
        else:
            cpu_reason = build(build_dir, ["shclip-bench-cpu"], args.jobs)
            accuracy_reason = build(build_dir, ["shclip-accuracy-table"], args.jobs)
            if want_gpu and not args.renderer:
                gpu_reason = build(build_dir, ["shclip-render"], args.jobs)
                # The same tool without the scene effects (the effects section's build comparison).
                if gpu_reason is None:
                    build(build_dir, ["shclip-render-polygon-lights"], args.jobs)
            if want_gpu and not args.reference_renderer and gpu_reason is None:
                gpu_reason = build(build_dir, ["shclip-render-reference"], args.jobs)
    meta["build_type"] = cmake_cache_value(build_dir, "CMAKE_BUILD_TYPE")
    # Mesa's llvmpipe/lavapipe option (scripts/run-tests.sh sets nopt): the report says so if set.
    meta["gallivm_perf"] = os.environ.get("GALLIVM_PERF", "")
    if "nopt" in meta["gallivm_perf"]:
        say("warning: GALLIVM_PERF=nopt: the CPU drivers' optimisation passes are off; timings are not representative")
    if meta["build_type"] and meta["build_type"] != "Release":
        say(f"warning: {build_dir} is a {meta['build_type']} build; timings want Release")

    # 2. CPU.
    measuring_started = time.monotonic()  # the total budget counts from here (builds excluded)
    cpu_json = os.path.join(raw, "cpu_benchmark.json")
    accuracy_text = os.path.join(raw, "accuracy_table.txt")
    bench = os.path.join(build_dir, "tools", "bench", "shclip-bench-cpu")
    if cpu_reason is None:
        try:
            meta["cpu_command"] = repository_relative(" ".join(measure_cpu.run_cpu_benchmark(
                bench, settings["orders"], settings["min_time"], settings["repetitions"], cpu_json)))
        except (OSError, subprocess.CalledProcessError) as error:
            cpu_reason = f"{bench} failed: {error}"
    accuracy = os.path.join(build_dir, "tools", "accuracy_table", "shclip-accuracy-table")
    if accuracy_reason is None:
        try:
            meta["accuracy_command"] = repository_relative(" ".join(
                measure_cpu.run_accuracy_table(accuracy, settings["polygons"], accuracy_text)))
        except (OSError, subprocess.CalledProcessError) as error:
            accuracy_reason = f"{accuracy} failed: {error}"
    meta["cpu_reason"], meta["accuracy_reason"] = cpu_reason, accuracy_reason

    # 3. GPU.
    gpu_json = os.path.join(raw, "gpu_runs.json")
    renderer = os.path.abspath(args.renderer) if args.renderer else \
        os.path.join(build_dir, "host", "render", "shclip-render")
    reference_renderer = os.path.abspath(args.reference_renderer) if args.reference_renderer else \
        os.path.join(build_dir, "host", "reference", "shclip-render-reference")
    effects_json = os.path.join(raw, "effects.json")
    effects = {"measured": False, "reason": gpu_reason or "", "rows": []}
    material_orders_json = os.path.join(raw, "material_orders.json")
    material_orders = {"measured": False, "reason": gpu_reason or "", "rows": []}
    if gpu_reason is None:
        scenes = sorted(glob.glob(os.path.join(ROOT, "assets", "scenes", "*.gltf")))
        if settings["scenes"] != "all":
            scenes = [s for s in scenes if os.path.basename(s) in settings["scenes"]]
        work = tempfile.mkdtemp(prefix="shclip-bench-render-")
        try:
            # The scenes with an effect (fog, ...) go to the effects section (first: a few runs at
            # a small size), the others to the method sweep.
            scenes, scene_effects = measure_effects.split_scenes(renderer, scenes)
            say(f"effects: {len(scene_effects)} scene(s) with an effect")
            effects = measure_effects.measure(renderer, scene_effects, work)
            effects["builds"] = measure_effects.measure_builds(
                renderer, os.path.join(os.path.dirname(renderer), "shclip-render-polygon-lights"),
                os.path.join(ROOT, "assets", "scenes", measure_effects.BUILD_SCENE), work,
                repeats=settings["build_repeats"])
            say(f"GPU: {renderer} on {len(scenes)} scene(s)")
            meta["load_average_gpu_start"] = machine.load_average()
            gpu_budget = gpu_time_budget(settings, time.monotonic() - measuring_started)
            if gpu_budget is not None and settings["material_order_budgets"]:
                # What the per-material runs after the sweep may take comes out of the sweep's share.
                gpu_budget = max(60.0, gpu_budget - settings["material_orders_budget_s"])
            if gpu_budget is not None:
                say(f"GPU: {gpu_budget:.0f} s of renderer runs at most")
            gpu = measure_gpu.measure(renderer, reference_renderer, scenes, settings["sh_orders"],
                                      settings["full_size"], settings["full_size_scene"], settings["error_size"],
                                      settings["frames"], work, budget_s=gpu_budget)
            # Per-material orders (--order auto) against the sweep's GGX references at the error size.
            by_name = {os.path.basename(scene): scene for scene in scenes}
            scene_references = {by_name[r["scene"]]: r["out"] for r in gpu.get("references", [])
                                if r.get("ok") and r.get("brdf") == "ggx" and r["scene"] in by_name}
            material_orders = measure_material_orders.measure(
                renderer, scene_references, settings["material_order_budgets"], settings["error_size"],
                settings["frames"], work, budget_s=settings["material_orders_budget_s"])
        finally:
            shutil.rmtree(work, ignore_errors=True)
    else:
        gpu = {"measured": False, "reason": gpu_reason, "runs": [], "references": []}
    if not gpu["measured"]:
        say(f"GPU: not measured: {gpu['reason']}")
    with open(gpu_json, "w", encoding="utf-8") as f:
        json.dump(gpu, f, indent=1)
    with open(effects_json, "w", encoding="utf-8") as f:
        json.dump(effects, f, indent=1)
    with open(material_orders_json, "w", encoding="utf-8") as f:
        json.dump(material_orders, f, indent=1)

    # 4. Report.
    meta["duration_s"] = time.monotonic() - started
    meta["load_average_end"] = machine.load_average()
    meta_json = os.path.join(raw, "run.json")
    with open(meta_json, "w", encoding="utf-8") as f:
        json.dump(meta, f, indent=1)
    path = report.main(["--cpu-json", cpu_json, "--accuracy-table", accuracy_text, "--gpu-json", gpu_json,
                        "--effects-json", effects_json, "--material-orders-json", material_orders_json,
                        "--meta-json", meta_json, "--out-dir", out_dir])
    say(f"done in {time.monotonic() - started:.0f} s: {path}")
    return 0 if cpu_reason is None and accuracy_reason is None else 1


if __name__ == "__main__":
    sys.exit(main())
