#!/usr/bin/env python3
"""Writes the accuracy-vs-time report from saved measurements: CSV files, PNG charts and the
Markdown report that embeds them.

    report.py --cpu-json cpu_benchmark.json --accuracy-table accuracy_table.txt \
              --gpu-json gpu_runs.json --meta-json run.json --out-dir docs

writes docs/accuracy-vs-time.md and docs/accuracy-vs-time/{*.csv,*.png}. Any input may be missing
(or --gpu-json may hold {"measured": false, "reason": ...}): its section then says "not measured"
and the rest is still written. tools/bench/run measures and then calls this; the ctest
bench_report_canned calls it on the canned inputs in testdata/.
"""

import argparse
import csv
import datetime
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import analysis  # noqa: E402
import machine  # noqa: E402
import measure_cpu  # noqa: E402
import measure_gpu  # noqa: E402
import plot  # noqa: E402
from progress import say  # noqa: E402

REPORT_NAME = "accuracy-vs-time"
PRECISIONS = ["double", "float"]
METHODS = ["legendre", "zhf"]

ISSUE_TARGETS = """\
> the paper (Fig. 12, 720p, Intel Iris 6100): LTC 17.1 ms; Arvo 15.8/26.3 ms; the SH method 31.1 ms
> (multi-lobe BRDF), 27.6 ms (diffuse + multi-lobe emitter), 48.9 ms (multi-lobe BRDF and emitter),
> i.e. 1.6x to 2.9x LTC. Our aim: `sh` at order 5 within 1.5x of LTC's frame time at lower error than
> LTC; for roughness >= 0.5 the SH order matching LTC's error at no more than 1.2x LTC's time."""

PAPER_TARGETS = """\
| source | method | frame time |
|---|---|---:|
| paper (Fig. 12, 720p, Intel Iris 6100) | LTC | 17.1 ms |
| paper | Arvo | 15.8 / 26.3 ms |
| paper | SH, multi-lobe BRDF | 31.1 ms |
| paper | SH, diffuse + multi-lobe emitter | 27.6 ms |
| paper | SH, multi-lobe BRDF and emitter | 48.9 ms |
| paper | SH / LTC | 1.6x to 2.9x |
| our aim | `sh` at order 5 | within 1.5x of LTC's frame time, at lower error than LTC |
| our aim | roughness >= 0.5 | the SH order matching LTC's error at no more than 1.2x LTC's time |
"""


# ---------------------------------------------------------------------------------------------
# Formatting helpers.

def fmt_us(value):
    return measure_cpu.summarize_cpu_benchmark.format_us(value)


def fmt_ms(value):
    return "-" if value is None else (f"{value:.1f}" if value >= 10 else f"{value:.2f}")


def fmt_ratio(value):
    return "-" if value is None else f"{value:.2f}x"


def fmt_err(value):
    return "-" if value is None else f"{value:.2e}"


def spread_percent(row):
    """Half the min-max range over the median, in percent."""
    median = row["time_us_median"]
    return 0.0 if not median else 50.0 * (row["time_us_max"] - row["time_us_min"]) / median


def write_csv(path, rows, columns):
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            writer.writerow({c: ("" if row.get(c) is None else row.get(c)) for c in columns})


def relative(path, start):
    return os.path.relpath(path, start)


# ---------------------------------------------------------------------------------------------
# Section 1: CPU.

def cpu_section(cpu_rows, cpu_reason, accuracy_rows, accuracy_summary, accuracy_reason, report_dir, meta, charts):
    lines = ["## 1. CPU: one polygon integral, single thread", ""]
    settings = meta.get("settings", {})
    if cpu_rows:
        orders = measure_cpu.orders_in(cpu_rows)
        note = "" if orders == list(range(1, 41)) else " (a subset of 1..40, to fit the time budget)"
        lines += [f"`shclip-bench-cpu` (Google Benchmark), CPU time per integral in microseconds, the median of "
                  f"{settings.get('repetitions', '?')} repetitions of {settings.get('min_time', '?')} s each "
                  f"(± = half the min-max range over the median). Orders: {', '.join(map(str, orders))}{note}. "
                  "Cases: `cached` (the SH-to-zonal conversion done once per SH vector, "
                  "`ZonalHarmonicExpansion::integrate_unguarded`), `uncached` "
                  "(`integrate_spherical_harmonics_over_polygon`: projection and dot product every call), "
                  "`lobe_hg` (one Henyey-Greenstein zonal lobe, g = 0.6). Shapes: a 3-vertex and an 8-vertex "
                  "polygon (tools/bench/README.md).", ""]
        if "cpu_time" in charts:
            lines += [f"![time per integral vs N^2]({relative(charts['cpu_time'], report_dir)})", ""]
        lines += ["Cells marked **+** are runs in which the public API's ZHF guard substituted Legendre "
                  "(above `max_stable_order`, polygon_integrator.h), labelled `ZHF guard: Legendre` by the "
                  "benchmark; they time Legendre, not ZHF, and are drawn as crosses, not on the ZHF lines. "
                  "The `cached` ZHF case times the ZHF route itself at every order. Cells marked * timed the "
                  "small-polygon rule.", ""]
        for shape in sorted({r["shape"] for r in cpu_rows}, key=lambda s: (s != "triangle", s)):
            members = [r for r in cpu_rows if r["shape"] == shape]
            columns = sorted({(r["method"], r["precision"], r["case"]) for r in members},
                             key=lambda c: (METHODS.index(c[0]) if c[0] in METHODS else 9,
                                            PRECISIONS.index(c[1]) if c[1] in PRECISIONS else 9,
                                            measure_cpu.CASES.index(c[2])))
            lookup = {(r["method"], r["precision"], r["case"], r["order"]): r for r in members}
            lines += [f"### {shape}: median us per integral", "",
                      "| order | N^2 | " + " | ".join("/".join(c) for c in columns) + " |",
                      "|---:|---:|" + "---:|" * len(columns)]
            for order in measure_cpu.orders_in(members):
                cells = []
                for column in columns:
                    row = lookup.get(column + (order,))
                    if row is None:
                        cells.append("-")
                        continue
                    mark = ("+" if row["zhf_guard"] else "") + \
                           ("*" if measure_cpu.SMALL_POLYGON_LABEL in row["label"] else "")
                    cells.append(f"{fmt_us(row['time_us_median'])}{mark} ±{spread_percent(row):.0f}%")
                lines.append(f"| {order} | {order * order} | " + " | ".join(cells) + " |")
            lines.append("")
    else:
        lines += [f"Time per integral: not measured: {cpu_reason}", ""]

    lines += ["### Accuracy per order", ""]
    if accuracy_rows:
        lines += [f"`shclip-accuracy-table --polygons {settings.get('polygons', '?')}`: the largest error of each "
                  "integrator and precision against the ground truth (adaptive quadrature in long double), as "
                  "a basis integral error over the region's solid angle. Targets: 1e-10 (double), 1e-4 (float). "
                  "The ZHF errors are those of the ZHF route itself at every order (unguarded, like the `cached` "
                  "timings); the public API uses Legendre above max_stable_order. The float series stop at the "
                  f"study's largest float order. {accuracy_summary}", ""]
        if "error" in charts:
            lines += [f"![error vs order]({relative(charts['error'], report_dir)})", ""]
        lines += ["| integrator | precision | orders measured | highest order with every order up to it on target |",
                  "|---|---|---|---:|"]
        for method in METHODS:
            for precision in PRECISIONS:
                series = sorted((r for r in accuracy_rows if r["method"] == method and r["precision"] == precision),
                                key=lambda r: r["order"])
                if not series:
                    continue
                good = 0
                for r in series:
                    if not r["meets_target"]:
                        break
                    good = r["order"]
                lines.append(f"| {method} | {precision} | {series[0]['order']}..{series[-1]['order']} | "
                             f"{good if good else 'none'} |")
        lines.append("")
        if cpu_rows:
            lines += cost_of_accuracy_table(cpu_rows, accuracy_rows)
    else:
        lines += [f"Accuracy: not measured: {accuracy_reason}", ""]
    return lines


def cost_of_accuracy_table(cpu_rows, accuracy_rows):
    """Per order: error and cached time on the triangle, for each integrator and precision."""
    errors = {(r["method"], r["precision"], r["order"]): r["max_error"] for r in accuracy_rows}
    times = {(r["method"], r["precision"], r["order"]): r for r in cpu_rows
             if r["shape"] == "triangle" and r["case"] == "cached"}
    if not times:
        return []
    series = [(m, p) for m in METHODS for p in PRECISIONS]
    lines = ["### What accuracy costs (triangle, cached)", "",
             "Error from the accuracy table, time from the benchmark, at the orders both measured; "
             "errors above the target are in bold.", "",
             "| order | " + " | ".join(f"{m} {p}: error, us" for m, p in series) + " |",
             "|---:|" + "---:|" * len(series)]
    for order in sorted({k[2] for k in times}):
        cells = []
        for method, precision in series:
            error = errors.get((method, precision, order))
            row = times.get((method, precision, order))
            if error is None and row is None:
                cells.append("-")
                continue
            error_text = "-" if error is None else fmt_err(error)
            if error is not None and error > measure_cpu.ERROR_TARGETS[precision]:
                error_text = f"**{error_text}**"
            time_text = "-" if row is None else fmt_us(row["time_us_median"])
            cells.append(f"{error_text}, {time_text}")
        lines.append(f"| {order} | " + " | ".join(cells) + " |")
    lines.append("")
    return lines


# ---------------------------------------------------------------------------------------------
# Sections 2 and 3: GPU.

def gpu_section(gpu, runs, settings):
    lines = ["## 2. GPU: one frame", ""]
    if not gpu.get("measured"):
        lines += [f"not measured: {gpu.get('reason', 'no GPU results')}", ""]
        return lines
    error_size = settings.get("error_size", "320x180")
    cache = gpu.get("shader_cache", "not recorded (this run predates the setting: a warm cache is likely)")
    lines += [f"`shclip-render --backend gl`, frames per run: {settings.get('frames', '?')} (after one untimed "
              "frame); the median frame time from GL timer queries, with min-max, and the ratio to LTC's median "
              "in the same scene at the same size (absolute times on a shared machine are noisy; the ratios less "
              f"so). Errors (RMSE and max error over pixels and channels) are against that scene's exact CPU "
              f"reference (`shclip-render-reference`) at {error_size}, **of the method's own BRDF** (column "
              "`reference`: `ggx`, the shared Lambert + GGX BRDF of sh, sh-legendre and ltc; `phong`, "
              "`--brdf phong`, the Lambert + Phong BRDF of arvo, so arvo's error is not comparable with the "
              f"others' as a GGX error); the rows at other sizes show the error measured at {error_size}.", "",
              f"`compile s (cold)`: Mesa's on-disk shader cache is {cache}, in every renderer run (the "
              "variable Mesa 22.3 reads; MESA_GLSL_CACHE_DISABLE is its deprecated older name), so no run reuses "
              "a shader compiled before. It is the renderer's `compile_s`: building the program plus the first, untimed frame "
              "(llvmpipe compiles the shader to machine code at the first draw), so it includes about one frame "
              "time.", ""]
    reference_lines = []
    for r in gpu.get("references", []):
        if r.get("ok"):
            reference_lines.append(f"{r['scene']} {r.get('brdf', 'ggx')} {r.get('wall_s', 0):.1f} s")
    if reference_lines:
        lines += [f"References rendered (`shclip-render-reference --brdf B`, 2 threads, at {error_size}; wall "
                  "time): " + "; ".join(reference_lines) + ".", ""]
    by_group = {}
    for run in runs:
        by_group.setdefault((run["scene"], run["size"]), []).append(run)
    for (scene, size), members in by_group.items():
        lines += [f"### {scene} at {size}", ""]
        skipped = [r for r in members if not r.get("ok") and r["reason"].startswith("skipped")]
        members = [r for r in members if r not in skipped]
        if members:
            lines += ["| method | order | frame ms (median) | min-max | x LTC | compile s (cold) | reference | RMSE | "
                      "max error |",
                      "|---|---:|---:|---:|---:|---:|---|---:|---:|"]
        for r in members:
            if not r.get("ok"):
                lines.append(f"| {r['method']} | {r['order'] or ''} | failed: {r['reason']} | | | | "
                             f"{r.get('reference', '')} | | |")
                continue
            error_note = "" if r.get("error_from") in (None, size) else f" (at {r['error_from']})"
            lines.append(f"| {r['method']} | {r['order'] or ''} | {fmt_ms(r['frame_ms_median'])} | "
                         f"{fmt_ms(r['frame_ms_min'])}-{fmt_ms(r['frame_ms_max'])} | "
                         f"{fmt_ratio(r.get('ltc_time_ratio'))} | {r.get('compile_s', 0):.2f} | "
                         f"{r.get('reference', 'ggx')} | "
                         f"{fmt_err(r.get('rmse'))}{error_note} | {fmt_err(r.get('max_error'))} |")
        if skipped:
            names = ", ".join(f"{r['method']} {r['order']}" if r["order"] else r["method"] for r in skipped)
            lines += ([""] if members else []) + [f"Not measured ({skipped[0]['reason']}): {names}."]
        lines.append("")
    failed_references = [r for r in gpu.get("references", []) if not r.get("ok")]
    for r in failed_references:
        lines += [f"The {r.get('brdf', 'ggx')} reference for {r['scene']} failed: {r['reason']} (no errors for "
                  "the runs that need it).", ""]
    lines += range_error_section(gpu, runs, settings)
    return lines


def range_error_section(gpu, runs, settings):
    """The error per roughness range of each run (the surface pixels whose material roughness r is
    in the range: LO:HI is LO <= r < HI, LO: is r >= LO)."""
    with_ranges = [r for r in runs if r.get("ok") and r.get("range_errors")]
    if not with_ranges:
        return []
    error_size = settings.get("error_size", "320x180")
    lines = ["### Error per roughness range", "",
             "`shclip-render --error-roughness-range LO:HI`: the RMSE and max error over the surface pixels whose "
             "material roughness r (glTF roughnessFactor) has LO <= r < HI (`LO:` is r >= LO), from the G-buffer's "
             f"material index, against the same reference as above, at {error_size}. The ranges: "
             + ", ".join(f"`{r}`" for r in measure_gpu.ROUGHNESS_RANGES)
             + ", chosen for the asset scenes' materials (room_spheres: 0.1, 0.3, 0.5, 0.7, 0.9; glossy_plane: "
             "0.25; polygon_lights: 0.3, 0.35); each scene is measured on the ranges its materials fall in: "
             + "; ".join(f"{scene}: {', '.join(ranges) or 'none'}"
                         for scene, ranges in sorted(gpu.get("roughness_ranges", {}).items())) + ".", ""]
    by_scene = {}
    for r in with_ranges:
        if r.get("error_from") not in (None, r["size"]):
            continue  # the rows at other sizes would repeat the error-size figures
        by_scene.setdefault(r["scene"], []).append(r)
    for scene, members in by_scene.items():
        ranges = [t for t in measure_gpu.ROUGHNESS_RANGES if any(t in r["range_errors"] for r in members)]
        pixels = {t: next(r["range_errors"][t]["pixels"] for r in members if t in r["range_errors"]) for t in ranges}
        lines += [f"{scene} at {members[0]['size']}: RMSE (max error) per range", "",
                  "| method | order | reference | " + " | ".join(f"`{t}` ({pixels[t]} px)" for t in ranges) + " |",
                  "|---|---:|---|" + "---:|" * len(ranges)]
        for r in members:
            cells = []
            for t in ranges:
                error = r["range_errors"].get(t)
                cells.append("-" if error is None else f"{fmt_err(error['rmse'])} ({fmt_err(error['max_error'])})")
            lines.append(f"| {r['method']} | {r['order'] or ''} | {r.get('reference', 'ggx')} | " + " | ".join(cells)
                         + " |")
        lines.append("")
    return lines


def pareto_section(gpu, runs, charts, report_dir):
    lines = ["## 3. Error against frame time", ""]
    if not gpu.get("measured"):
        lines += [f"Pareto chart and answers: not measured: {gpu.get('reason', 'no GPU results')}", ""]
    else:
        for key, path in charts.items():
            if key.startswith("pareto:"):
                lines += [f"![{key[7:]}]({relative(path, report_dir)})", ""]
        lines += ["Computed from the runs above, per scene and size (times at that size; errors at the error "
                  "size):", "",
                  "| scene | size | method | LTC ms | LTC RMSE | at LTC's frame time | to reach LTC's error | "
                  "aim: order 5 within 1.5x LTC, lower error |",
                  "|---|---|---|---:|---:|---|---|---|"]
        for method in ("sh", "sh-legendre"):
            for a in analysis.answers(runs, method):
                lines.append(f"| {a['scene']} | {a['size']} | {method} | {fmt_ms(a['ltc_ms'])} | "
                             f"{fmt_err(a['ltc_rmse'])} | {a['at_ltc_time']} | {a['to_ltc_error']} | "
                             + (f"**{a['aim']}**: {a['aim_detail']} |" if method == "sh" else "(aim is for `sh`) |"))
        lines.append("")
        per_range = analysis.range_answers(runs, "sh") + analysis.range_answers(runs, "sh-legendre")
        lines += ["### Per roughness range", ""]
        if per_range:
            lines += ["The same two questions with the errors over each roughness range's surface pixels (section 2, "
                      "\"Error per roughness range\"). The times are the whole frame's (one frame shades every range "
                      "at once, so there is no per-range frame time); the errors are the range's. LTC is compared "
                      "with the GGX reference, as `sh`.", "",
                      "| scene | size | range | method | LTC ms | LTC RMSE (range) | at LTC's frame time | "
                      "to reach LTC's error |",
                      "|---|---|---|---|---:|---:|---|---|"]
            for a in per_range:
                lines.append(f"| {a['scene']} | {a['size']} | `{a['range']}` ({a['pixels']} px) | {a['method']} | "
                             f"{fmt_ms(a['ltc_ms'])} | {fmt_err(a['ltc_rmse'])} | {a['at_ltc_time']} | "
                             f"{a['to_ltc_error']} |")
            lines.append("")
        else:
            lines += ["not measured: no run has errors per roughness range (the renderer's "
                      "`--error-roughness-range` lines are missing)", ""]
    lines += ["### Targets", "", "From the issue, verbatim, to compare against:", "", ISSUE_TARGETS, "",
              "The same as a table:", "", PAPER_TARGETS,
              "Against this run's data:", "", "| target | status |", "|---|---|"]
    statuses = [a for a in analysis.answers(runs, "sh")] if gpu.get("measured") else []
    if statuses:
        for a in statuses:
            lines.append(f"| `sh` order 5 within 1.5x LTC at lower error ({a['scene']}, {a['size']}) | "
                         f"**{a['aim']}**: {a['aim_detail']} |")
    else:
        lines.append(f"| `sh` order 5 within 1.5x LTC at lower error | **not measured**: "
                     f"{gpu.get('reason', 'no GPU results')} |")
    rough = [a for a in analysis.range_answers(runs, "sh") if a["range"] == analysis.ROUGH_RANGE] \
        if gpu.get("measured") else []
    devices = ", ".join(sorted({r["device"] for r in runs if r.get("device")})) or "no device"
    if rough:
        for a in rough:
            lines.append(f"| roughness >= 0.5: the `sh` order matching LTC's error at <= {analysis.ROUGH_TIME_RATIO}x "
                         f"LTC's time ({a['scene']}, {a['size']}, range `{a['range']}`, {a['pixels']} px; {devices}) | "
                         f"**{a['rough_aim']}**: {a['rough_aim_detail']} |")
        scenes_without = sorted({r["scene"] for r in runs if r.get("ok")} - {a["scene"] for a in rough})
        if scenes_without:
            lines.append(f"| roughness >= 0.5 on {', '.join(scenes_without)} | **not measured**: no material with "
                         "roughness >= 0.5 in these scenes |")
    else:
        reason = gpu.get("reason") if not gpu.get("measured") else \
            f"no LTC run with an error over the range `{analysis.ROUGH_RANGE}`"
        lines.append(f"| roughness >= 0.5: the order matching LTC's error at <= {analysis.ROUGH_TIME_RATIO}x LTC's "
                     f"time | **not measured**: {reason} |")
    lines.append("")
    lines.append(f"Device of these statuses: {devices}. " + real_gpu_statement(runs))
    lines.append("")
    return lines


# The issue's limit for the whole command on the CI machine (2 cores, no GPU).
TIME_LIMIT_S = 20 * 60


def section_start(title, result, missing):
    """(the section's first lines, whether it was measured): a "Not measured" line when not."""
    lines = [title, ""]
    if not result.get("measured"):
        return lines + [f"Not measured: {result.get('reason', missing)}.", ""], False
    return lines, True


def effects_section(effects):
    """The effects a scene calls for: each effect scene's frame time with and without the effect."""
    lines, measured = section_start("## Effects: time per frame with and without (issue 7)", effects,
                                    "no effect results")
    if not measured:
        return lines
    lines += ["Each asset scene whose feature set (`shclip-render --features`) has a medium, portals or "
              "band-limited emitters is left out of the method sweep above and rendered here twice: as it is, and "
              "with the effect removed from the glTF (the renderer then compiles and runs none of that effect's "
              "code or passes). A scene with `shadows` stays in the sweep (unshadowed there) and is rendered here "
              "with `--shadows on` (control variates, progressive) and `--shadows off`. Shader cache disabled, as "
              "above.", "",
              "| scene | effect | method, order, size | with the effect (ms/frame) | without (ms/frame) | ratio |",
              "|---|---|---|---|---|---|"]
    for row in effects["rows"]:
        with_run, without_run = row.get("with", {}), row.get("without", {})
        cell = lambda run: fmt_ms(run.get("frame_ms_median")) if run.get("ok") else \
            f"not measured ({run.get('reason', '?')})"
        lines.append(f"| {row['scene']} | {row['effect']} | {with_run.get('method', '?')} {row['order']}, "
                     f"{row['size']} | {cell(with_run)} | {cell(without_run)} | "
                     f"{fmt_ratio(row['ratio']) if row.get('ratio') else '-'} |")
    return lines + [""] + effect_free_build_lines(effects.get("builds"))


def effect_free_build_lines(builds):
    """The effect-free scene through the effect-capable build and a build without the effects."""
    lines = ["### An effect-free scene: the effect-capable build against a build without the effects", ""]
    if not builds or not builds.get("measured"):
        reason = builds.get("reason", "?") if builds else "no build comparison in the results"
        return lines + [f"Not measured: {reason}.", ""]
    lines += [f"`{builds['scene']}` (polygon lights, diffuse: no effect) through `shclip-render` and through "
              "`shclip-render-polygon-lights`, the same tool built with `SHCLIP_RENDER_EFFECTS=0` (the OpenGL "
              "renderer's effect buffers, passes, uniforms and checks compiled out), "
              f"{builds['method']} {builds['order']}, {builds['size']}, {builds['frames']} frames a run, "
              f"{builds['repeats']} runs of each, alternated; the median of the runs' medians.", "",
              "| scene | effect-capable build (ms/frame) | without the effects (ms/frame) | ratio | runs (ms/frame) |",
              "|---|---|---|---|---|"]
    runs = lambda key: ", ".join(fmt_ms(r.get("frame_ms_median")) for r in builds[key]["runs"])
    lines.append(f"| {builds['scene']} | {fmt_ms(builds['with']['frame_ms_median'])} | "
                 f"{fmt_ms(builds['without']['frame_ms_median'])} | "
                 f"{fmt_ratio(builds['ratio']) if builds.get('ratio') else '-'} | "
                 f"with: {runs('with')}; without: {runs('without')} |")
    return lines + [""]


def material_orders_section(material_orders, runs):
    """sh with per-material orders from error budgets (--order auto) against sh at one order."""
    lines, measured = section_start("## Per-material SH orders from an error budget (issue 7)", material_orders,
                                    "no per-material results")
    if not measured:
        return lines
    lines += ["`shclip-render --method sh --order auto --error-budget B`: every material at the lowest order whose "
              "estimated error meets B (host/brdf_sh/material_order.h, from `assets/brdf_sh/"
              "material_order_errors.csv`, the table `shclip-bench-material-order-table` writes), the shader "
              "compiled at the largest of them; against the same exact reference as the sweep, and next to the "
              "sweep's `sh` run at that largest order (the uniform alternative with the same bands for the most "
              "demanding material), where the sweep measured it. Shader cache disabled, as above.", "",
              "| scene, size | budget | orders per material | shader order | per-material (ms/frame) | RMSE | "
              "sh at the shader order (ms/frame) | its RMSE | time ratio |",
              "|---|---|---|---|---|---|---|---|---|"]
    for row in material_orders["rows"]:
        run = row.get("run", {})
        orders = ", ".join(f"{m['material']} {m['order']}" + ("" if m["meets_budget"] else "*")
                           for m in row.get("materials", []))
        uniform = next((r for r in runs if r.get("ok") and r["scene"] == row["scene"] and r["size"] == row["size"]
                        and r["method"] == "sh" and r["order"] == row.get("shader_order")), None)
        if run.get("ok"):
            ratio = run["frame_ms_median"] / uniform["frame_ms_median"] if uniform else None
            lines.append(f"| {row['scene']}, {row['size']} | {row['budget']:g} | {orders or '-'} | "
                         f"{row.get('shader_order') or '-'} | {fmt_ms(run.get('frame_ms_median'))} | "
                         f"{fmt_err(run.get('rmse'))} | "
                         f"{fmt_ms(uniform['frame_ms_median']) if uniform else 'not in the sweep'} | "
                         f"{fmt_err(uniform.get('rmse')) if uniform else '-'} | {fmt_ratio(ratio)} |")
        else:
            lines.append(f"| {row['scene']}, {row['size']} | {row['budget']:g} | - | - | "
                         f"not measured ({run.get('reason', '?')}) | - | - | - | - |")
    return lines + ["", "`*`: no order up to 16 meets the budget for that material; it gets the order with the least "
                        "estimated error.", ""]


def source_line(meta):
    """The commit the run measured (run.py's meta["source"], machine.source_revision)."""
    source = meta.get("source")
    if not source or not source.get("commit"):
        return "- Source: not recorded"
    return (f"- Source: commit {source['commit']}"
            + (", with uncommitted changes to tracked files" if source.get("modified") else ""))


def duration_line(meta):
    """The run's duration against the issue's 20-minute limit."""
    duration = meta.get("duration_s")
    if duration is None:
        return "- Duration: not recorded"
    over = duration > TIME_LIMIT_S
    budget = (meta.get("settings") or {}).get("total_budget_s")
    if not over:
        why = ""
    elif budget and budget > TIME_LIMIT_S:
        why = f"; the run was given a total budget of {budget:.0f} s (--total-budget-s)"
    else:
        why = "; this machine was shared, see the load average"
    return (f"- Duration: {duration:.0f} s = {duration / 60:.1f} min ("
            + ("over" if over else "within") + " the issue's limit of 20 min for the 2-core CI machine" + why + ")")


def load_line(meta):
    """The report's line on the machine's load during the run (run.py records it)."""
    points = [(label, meta[key]) for key, label in (("load_average_start", "at the start"),
                                                    ("load_average_gpu_start", "before the renderer runs"),
                                                    ("load_average_end", "at the end")) if meta.get(key)]
    if not points:
        return "- Load average: not recorded"
    return ("- Load average (1, 5, 15 min, as `uptime` prints it; on a shared machine other processes slow every "
            "figure): " + "; ".join(f"{label} {', '.join(map(str, values))}" for label, values in points))


SOFTWARE_DEVICES = ("llvmpipe", "lavapipe", "softpipe", "swrast")


def real_gpu_statement(runs):
    """Whether the GPU section had a hardware device; says so when there was none."""
    devices = sorted({r["device"] for r in runs if r.get("device")})
    hardware = [d for d in devices if not any(name in d.lower() for name in SOFTWARE_DEVICES)]
    if not devices:
        return "No GPU section: no renderer run succeeded."
    if hardware:
        return f"Hardware device(s): {', '.join(hardware)}."
    return ("No real-GPU section: no GPU was available on this machine; every frame time is of a CPU rasterizer ("
            f"{', '.join(devices)}), where the SH/LTC ratio follows the arithmetic alone (on a GPU memory and "
            "occupancy count too).")


# ---------------------------------------------------------------------------------------------

def load_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cpu-json", help="shclip-bench-cpu --benchmark_out JSON")
    parser.add_argument("--accuracy-table", help="shclip-accuracy-table's output")
    parser.add_argument("--gpu-json", help="measure_gpu.measure()'s result as JSON")
    parser.add_argument("--meta-json", help="the run's command, date, settings and machine")
    parser.add_argument("--effects-json", help="measure_effects.measure()'s result as JSON")
    parser.add_argument("--material-orders-json", help="measure_material_orders.measure()'s result as JSON")
    parser.add_argument("--out-dir", required=True, help="writes OUT/accuracy-vs-time.md and OUT/accuracy-vs-time/")
    args = parser.parse_args(argv)

    meta = load_json(args.meta_json) if args.meta_json and os.path.isfile(args.meta_json) else {}
    settings = meta.get("settings", {})
    report_dir = args.out_dir
    assets = os.path.join(report_dir, REPORT_NAME)
    os.makedirs(assets, exist_ok=True)

    cpu_rows, cpu_reason = [], "no benchmark output"
    if args.cpu_json and os.path.isfile(args.cpu_json):
        try:
            cpu_rows = measure_cpu.load_cpu_rows(args.cpu_json)
        except (SystemExit, ValueError, KeyError) as error:
            cpu_reason = f"could not read {args.cpu_json}: {error}"
    elif meta.get("cpu_reason"):
        cpu_reason = meta["cpu_reason"]
    accuracy_rows, accuracy_summary, accuracy_reason = [], "", "no accuracy table"
    if args.accuracy_table and os.path.isfile(args.accuracy_table):
        with open(args.accuracy_table, encoding="utf-8") as f:
            try:
                accuracy_rows, accuracy_summary = measure_cpu.parse_accuracy_table(f.read())
            except ValueError as error:
                accuracy_reason = f"could not read {args.accuracy_table}: {error}"
    elif meta.get("accuracy_reason"):
        accuracy_reason = meta["accuracy_reason"]
    gpu = {"measured": False, "reason": meta.get("gpu_reason", "no GPU results")}
    if args.gpu_json and os.path.isfile(args.gpu_json):
        gpu = load_json(args.gpu_json)
    effects = {"measured": False, "reason": "no effect results"}
    if args.effects_json and os.path.isfile(args.effects_json):
        effects = load_json(args.effects_json)
    material_orders = {"measured": False, "reason": "no per-material results"}
    if args.material_orders_json and os.path.isfile(args.material_orders_json):
        material_orders = load_json(args.material_orders_json)
    runs = analysis.with_ratios(analysis.borrow_errors(gpu.get("runs", []), settings.get("error_size", "320x180")))
    failed = [r for r in gpu.get("runs", []) if not r.get("ok")]

    say(f"report: {len(cpu_rows)} CPU rows, {len(accuracy_rows)} accuracy rows, {len(runs)} GPU runs "
        f"({len(failed)} failed)")
    write_csv(os.path.join(assets, "cpu_time.csv"), cpu_rows,
              ["shape", "method", "precision", "case", "order", "coefficients", "time_us_median", "time_us_min",
               "time_us_max", "repetitions", "zhf_guard", "label"])
    write_csv(os.path.join(assets, "accuracy.csv"), accuracy_rows,
              ["order", "method", "precision", "max_error", "target", "meets_target"])
    gpu_columns = ["scene", "size", "method", "order", "frames", "ok", "frame_ms_median", "frame_ms_min",
                   "frame_ms_max", "ltc_time_ratio", "compile_s", "reference", "rmse", "max_error", "error_from",
                   "device", "reason", "command"]
    write_csv(os.path.join(assets, "gpu_frames.csv"), runs + failed, gpu_columns)
    write_csv(os.path.join(assets, "gpu_range_errors.csv"),
              [dict(r, range=t, pixels=e["pixels"], rmse=e["rmse"], max_error=e["max_error"])
               for r in runs for t, e in (r.get("range_errors") or {}).items()],
              ["scene", "size", "method", "order", "reference", "range", "pixels", "rmse", "max_error", "error_from",
               "frame_ms_median", "ltc_time_ratio"])
    write_csv(os.path.join(assets, "effects.csv"),
              [{"scene": r["scene"], "effect": r["effect"], "order": r["order"], "size": r["size"],
                "with_ms": r.get("with", {}).get("frame_ms_median"), "without_ms": r.get("without", {}).get(
                    "frame_ms_median"), "ratio": r.get("ratio"),
                "reason": r.get("with", {}).get("reason") or r.get("without", {}).get("reason")}
               for r in effects.get("rows", [])],
              ["scene", "effect", "order", "size", "with_ms", "without_ms", "ratio", "reason"])
    builds = effects.get("builds") or {}
    write_csv(os.path.join(assets, "effect_free_build.csv"),
              [{"scene": builds["scene"], "build": build, "run": k + 1, "order": builds["order"],
                "size": builds["size"], "frames": builds["frames"], "frame_ms_median": run.get("frame_ms_median")}
               for key, build in (("with", "shclip-render"), ("without", "shclip-render-polygon-lights"))
               for k, run in enumerate(builds[key]["runs"])] if builds.get("measured") else [],
              ["scene", "build", "run", "order", "size", "frames", "frame_ms_median"])
    write_csv(os.path.join(assets, "material_orders.csv"),
              [{"scene": r["scene"], "size": r["size"], "budget": r["budget"], "shader_order": r.get("shader_order"),
                "orders": " ".join(f"{m['material']}={m['order']}" for m in r.get("materials", [])),
                "frame_ms_median": r.get("run", {}).get("frame_ms_median"), "rmse": r.get("run", {}).get("rmse"),
                "reason": r.get("run", {}).get("reason")}
               for r in material_orders.get("rows", [])],
              ["scene", "size", "budget", "shader_order", "orders", "frame_ms_median", "rmse", "reason"])
    answer_rows = analysis.answers(runs, "sh") + analysis.answers(runs, "sh-legendre") if gpu.get("measured") else []
    write_csv(os.path.join(assets, "targets.csv"), answer_rows,
              ["scene", "size", "method", "ltc_ms", "ltc_rmse", "at_ltc_time", "to_ltc_error", "aim", "aim_detail"])
    range_rows = analysis.range_answers(runs, "sh") + analysis.range_answers(runs, "sh-legendre") \
        if gpu.get("measured") else []
    write_csv(os.path.join(assets, "targets_by_roughness.csv"), range_rows,
              ["scene", "size", "method", "range", "pixels", "ltc_ms", "ltc_rmse", "at_ltc_time", "to_ltc_error",
               "rough_aim", "rough_aim_detail"])

    charts = {}
    if plot.available():
        if cpu_rows:
            charts["cpu_time"] = os.path.join(assets, "cpu_time_vs_coefficients.png")
            plot.cpu_time_chart(cpu_rows, charts["cpu_time"])
        if accuracy_rows:
            charts["error"] = os.path.join(assets, "error_vs_order.png")
            plot.error_chart(accuracy_rows, charts["error"])
        for (scene, size), members in analysis.groups(runs).items():
            if any(r.get("rmse") is not None for r in members):
                name = os.path.splitext(scene)[0]
                path = os.path.join(assets, f"pareto_{name}_{size}.png")
                error_sizes = sorted({r["error_from"] for r in members if r.get("error_from")})
                plot.pareto_chart(members, path, f"{scene}: frame time at {size}, RMSE vs reference at "
                                  f"{', '.join(error_sizes)}",
                                  f"frame time at {size} (ms, median; bars: min-max)")
                charts[f"pareto:{scene} {size}"] = path
        for path in charts.values():
            say(f"chart: {path}")
    else:
        say(f"charts not drawn: {plot.MATPLOTLIB_ERROR}")

    description = meta.get("machine") or machine.describe()
    devices = sorted({r["device"] for r in runs if r.get("device")})
    lines = ["# Accuracy vs time", "",
             f"Generated by `{meta.get('command', 'tools/bench/accuracy_vs_time/report.py')}` on "
             f"{meta.get('date', datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d %H:%M UTC'))}"
             f" in {meta.get('duration_s', 0):.0f} s; every number, table and chart here is that run's output "
             "(rerun the command to refresh them). Data: "
             f"[{REPORT_NAME}/]({REPORT_NAME}/) (CSV files; the raw benchmark and renderer output in raw/).", "",
             f"- Machine: {description.get('cpu')}, {description.get('logical_cpus')} logical CPUs"
             + (f" ({description.get('physical_cores')} physical cores)" if description.get("physical_cores") else "")
             + f", {description.get('os')}, Linux {description.get('kernel')}",
             source_line(meta),
             f"- Device (GPU section): {', '.join(devices) if devices else 'not measured'}. "
             + real_gpu_statement(runs),
             load_line(meta),
             duration_line(meta),
             f"- Settings: {json.dumps(settings, sort_keys=True)}" if settings else "- Settings: unknown",
             f"- Build type: {meta.get('build_type') or 'unknown'}"]
    for key in ("cpu_command", "accuracy_command"):
        if meta.get(key):
            lines.append(f"- `{meta[key]}`")
    lines.append("")
    if "nopt" in (meta.get("gallivm_perf") or ""):
        lines += [f"**GALLIVM_PERF={meta['gallivm_perf']}**: the CPU drivers ran with LLVM's optimisation passes off "
                  "(as scripts/run-tests.sh runs the tests, for quick shader compiles); their frame and compile "
                  "times are not those of a normal run.", ""]
    if settings.get("quick"):
        lines += ["**Quick run** (`--quick`): a smoke test with few orders, polygons and repetitions; the "
                  "figures are not for comparison.", ""]
    if not plot.available():
        lines += [f"Charts not drawn: {plot.MATPLOTLIB_ERROR}.", ""]
    lines += cpu_section(cpu_rows, cpu_reason, accuracy_rows, accuracy_summary, accuracy_reason, report_dir, meta,
                         charts)
    lines += gpu_section(gpu, runs + failed, settings)
    lines += pareto_section(gpu, runs, charts, report_dir)
    lines += effects_section(effects)
    lines += material_orders_section(material_orders, runs)
    report = os.path.join(report_dir, REPORT_NAME + ".md")
    with open(report, "w", encoding="utf-8") as f:
        f.write("\n".join(lines).rstrip() + "\n")
    say(f"report: {report}")
    return report


if __name__ == "__main__":
    main()
