"""Section 2 of the report: GPU frame time and error per frame, through the renderer CLI.

The renderer's contract (host/render, shclip-render):

    shclip-render SCENE --method M --order N --size WxH --backend gl --frames K --out FILE.exr
                  [--reference REF.exr [--error-roughness-range LO:HI ...]]

M in sh, sh-legendre, ltc, arvo. On success it prints a line
    frame_ms_median=<float> frame_ms_min=<float> frame_ms_max=<float> compile_s=<float> device=<text>
with --reference, a line
    rmse=<float> max_error=<float>
and per --error-roughness-range a line
    error_roughness_range=LO:HI pixels=<int> rmse=<float> max_error=<float> ...
(the error over the surface pixels whose material roughness r has LO <= r < HI; "LO:" is r >= LO).

The references are the exact CPU images of shclip-render-reference (host/reference), one per
scene and BRDF: each method is compared with the reference of its own BRDF (arvo: Phong, the
others: GGX; tools/compare_methods/reference_brdf.py, shared with the main job's comparison).

Every renderer run has Mesa's on-disk shader cache disabled (SHADER_CACHE_ENVIRONMENT), so
compile_s is a cold compile (plus the first, untimed frame: GlDeferredRenderer::render).

If a binary is missing or a run fails, the result says why and the report says "not measured".
"""

import json
import os
import re
import subprocess
import sys
import time

from progress import say

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "compare_methods"))
from reference_brdf import reference_brdf, reference_command  # noqa: E402

TIMING_LINE = re.compile(r"frame_ms_median=(\S+)\s+frame_ms_min=(\S+)\s+frame_ms_max=(\S+)\s+"
                         r"compile_s=(\S+)\s+device=(.*)$")
ERROR_LINE = re.compile(r"^rmse=(\S+)\s+max_error=(\S+)")
RANGE_ERROR_LINE = re.compile(r"^error_roughness_range=(\S+)\s+pixels=(\d+)\s+rmse=(\S+)\s+max_error=(\S+)")
# Mesa 22.3 (util/disk_cache) reads MESA_SHADER_CACHE_DISABLE (MESA_GLSL_CACHE_DISABLE is its
# deprecated older name): set, no compiled shader is read from or written to the on-disk cache.
SHADER_CACHE_ENVIRONMENT = {"MESA_SHADER_CACHE_DISABLE": "true"}
# The roughness ranges the error is given for (LO:HI is LO <= r < HI, "LO:" is r >= LO), chosen
# for the asset scenes' materials: room_spheres 0.1 | 0.3 | 0.5, 0.7, 0.9; glossy_plane 0.25;
# polygon_lights 0.3, 0.35. The last is the "roughness >= 0.5".
ROUGHNESS_RANGES = ["0:0.25", "0.25:0.5", "0.5:"]
# The SH methods are run at these orders; ltc and arvo have no order.
SH_METHODS = ["sh", "sh-legendre"]
REFERENCE_POINT_METHODS = ["ltc", "arvo"]


def plan_runs(scenes, sh_orders, full_size, full_size_scene, error_size):
    """[(scene, size, method, order)] for every measurement (the references come when first
    needed), the most important first, in case the time budget cuts the list. Groups (scene,
    size): the full-size scene at the error size, then the other scenes at the error size (the
    errors, per roughness range too, are measured there), then the full-size scene at the full size
    (720p: timing only, the errors are the error size's). Within the groups LTC (the reference
    point every ratio needs), `sh` and then Arvo (a reference point of the chart, whose Phong
    reference is the slowest to render) come first, then `sh-legendre` for every group."""
    first = [s for s in scenes if os.path.basename(s) == full_size_scene]
    group_list = [(scene, error_size) for scene in first]
    group_list += [(scene, error_size) for scene in scenes if scene not in first]
    if full_size:
        group_list += [(scene, full_size) for scene in first]
    ltc, arvo = REFERENCE_POINT_METHODS
    primary = [(ltc, None)] + [(SH_METHODS[0], n) for n in sh_orders] + [(arvo, None)]
    secondary = [(m, n) for m in SH_METHODS[1:] for n in sh_orders]
    return ([(scene, size, m, n) for scene, size in group_list for m, n in primary] +
            [(scene, size, m, n) for scene, size in group_list for m, n in secondary])


def range_bounds(text):
    """(low, high) of "LO:HI" or "LO:" (high None)."""
    low, high = text.split(":")
    return float(low), (float(high) if high else None)


def in_range(roughness, text):
    low, high = range_bounds(text)
    return roughness >= low and (high is None or roughness < high)


def scene_roughness_ranges(scene, ranges=None):
    """The ranges (of ROUGHNESS_RANGES) that contain the roughness of a material some mesh of the
    glTF scene uses (glTF's default roughnessFactor is 1; a primitive without a material gets
    glTF's default material); [] when the file cannot be read as glTF JSON."""
    ranges = ROUGHNESS_RANGES if ranges is None else ranges
    try:
        with open(scene, encoding="utf-8") as f:
            gltf = json.load(f)
    except (OSError, ValueError):
        return []
    materials = gltf.get("materials", [])
    used = set()
    for mesh in gltf.get("meshes", []):
        for primitive in mesh.get("primitives", []):
            index = primitive.get("material")
            material = materials[index] if index is not None and 0 <= index < len(materials) else {}
            used.add(float(material.get("pbrMetallicRoughness", {}).get("roughnessFactor", 1.0)))
    return [r for r in ranges if any(in_range(value, r) for value in used)]


def parse_output(text):
    """{frame_ms_median, frame_ms_min, frame_ms_max, compile_s, device[, rmse, max_error]
    [, range_errors: {range: {pixels, rmse, max_error}}]} or raises ValueError when the timing
    line is missing."""
    result = {}
    for line in text.splitlines():
        line = line.strip()
        match = RANGE_ERROR_LINE.search(line)
        if match:
            result.setdefault("range_errors", {})[match[1]] = {
                "pixels": int(match[2]), "rmse": float(match[3]), "max_error": float(match[4])}
            continue
        match = TIMING_LINE.search(line)
        if match:
            result.update(frame_ms_median=float(match[1]), frame_ms_min=float(match[2]),
                          frame_ms_max=float(match[3]), compile_s=float(match[4]), device=match[5].strip())
        match = ERROR_LINE.search(line)
        if match:
            result.update(rmse=float(match[1]), max_error=float(match[2]))
    if "frame_ms_median" not in result:
        raise ValueError("no 'frame_ms_median=... device=...' line in the renderer's output")
    return result


def skipped(scene, method, order, size, frames):
    return {"scene": os.path.basename(scene), "size": size, "method": method, "order": order, "frames": frames,
            "command": "", "ok": False, "reason": "skipped"}


def run_command(command, record, timeout_s, environment=None):
    """Runs command; returns the CompletedProcess, or None with record["reason"] set."""
    say("render: " + " ".join(f"{k}={v}" for k, v in (environment or {}).items()) +
        (" " if environment else "") + " ".join(command))
    started = time.monotonic()
    try:
        completed = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                   timeout=timeout_s, env=dict(os.environ, **(environment or {})))
    except (OSError, subprocess.TimeoutExpired) as error:
        record["reason"] = f"{type(error).__name__}: {error}"
        return None
    record["wall_s"] = time.monotonic() - started
    if completed.returncode != 0:
        tail = completed.stdout.strip().splitlines()[-1:] or ["no output"]
        record["reason"] = f"exit status {completed.returncode}: {tail[0][:200]}"
        return None
    return completed


def run_reference(binary, scene, size, brdf, out_exr, timeout_s=900):
    """One shclip-render-reference call: a dict with the command, ok, reason and wall_s."""
    command = reference_command(binary, scene, size, brdf, out_exr, quiet=True)
    record = {"scene": os.path.basename(scene), "size": size, "method": "reference", "brdf": brdf, "order": None,
              "frames": 1, "command": " ".join(command), "ok": False, "reason": ""}
    if run_command(command, record, timeout_s) is None:
        return record
    if not os.path.isfile(out_exr):
        record["reason"] = f"the reference run wrote no {out_exr}"
        return record
    record["ok"] = True
    return record


def run_renderer(binary, scene, method, order, size, frames, out_exr, reference=None, timeout_s=600,
                 roughness_ranges=(), shadows=False, extra_arguments=(), keep_stdout=False):
    """One renderer call (shader cache disabled): a dict with the command, ok, reason and the
    parsed numbers; roughness_ranges (with a reference) adds the error per range; shadows: render
    with `--shadows on` (the effects section; never with a reference, which is unshadowed);
    extra_arguments are appended; keep_stdout keeps the output in record["stdout"]."""
    assert not (shadows and reference)
    command = [binary, scene, "--method", method, "--size", size, "--backend", "gl", "--frames", str(frames),
               "--out", out_exr]
    if order is not None:
        command[4:4] = ["--order", str(order)]
    # The references are unshadowed (host/reference): so are the renders compared with them.
    command += ["--shadows", "on" if shadows else "off"] + list(extra_arguments)
    if reference:
        command += ["--reference", reference]
        for text in roughness_ranges:
            command += ["--error-roughness-range", text]
    record = {"scene": os.path.basename(scene), "size": size, "method": method, "order": order,
              "frames": frames, "command": " ".join(f"{k}={v}" for k, v in SHADER_CACHE_ENVIRONMENT.items()) +
              " " + " ".join(command), "ok": False, "reason": ""}
    completed = run_command(command, record, timeout_s, SHADER_CACHE_ENVIRONMENT)
    if completed is None:
        return record
    if keep_stdout:
        record["stdout"] = completed.stdout
    try:
        record.update(parse_output(completed.stdout))
    except ValueError as error:
        record["reason"] = str(error)
        return record
    if reference and "rmse" not in record:
        record["reason"] = "no 'rmse=... max_error=...' line although --reference was given"
        return record
    record["ok"] = True
    return record


def executable(path):
    return bool(path) and os.path.isfile(path) and os.access(path, os.X_OK)


def measure(binary, reference_binary, scenes, sh_orders, full_size, full_size_scene, error_size, frames, work_dir,
            budget_s=None):
    """Every GPU measurement; once budget_s seconds have gone, the remaining runs are recorded as
    skipped instead of run. Returns {"measured": bool, "reason": str, "runs": [...],
    "references": [...], "shader_cache": ..., "roughness_ranges": {scene: [...]}}; a missing or
    failing binary gives measured False with the reason, never an exception, so that the rest of
    the report is still written."""
    for path, what in ((binary, "renderer"), (reference_binary, "reference renderer")):
        if not executable(path):
            return {"measured": False, "reason": f"the {what} {path} does not exist or is not executable",
                    "runs": [], "references": []}
    os.makedirs(work_dir, exist_ok=True)
    started = time.monotonic()

    def over_budget(record):
        if budget_s is not None and time.monotonic() - started > budget_s:
            record["reason"] = f"skipped: the renderer runs took over the time budget of {budget_s:.0f} s"
            return True
        return False

    # The references, rendered when a run first needs them (so that the time budget goes to the
    # most important scene first, and a scene whose runs are all skipped costs no reference).
    references = {}  # (scene, brdf) -> the reference's record
    reference_records = []

    def reference_for(scene, brdf):
        """The EXR of the scene's reference of that BRDF, or None (failed or over the budget)."""
        if (scene, brdf) not in references:
            name = os.path.splitext(os.path.basename(scene))[0]
            out = os.path.join(work_dir, f"{name}_reference_{brdf}_{error_size}.exr")
            record = dict(skipped(scene, "reference", None, error_size, 1), brdf=brdf)
            if not over_budget(record):
                record = run_reference(reference_binary, scene, error_size, brdf, out)
            record["out"] = out
            references[(scene, brdf)] = record
            reference_records.append(record)
        record = references[(scene, brdf)]
        return record["out"] if record["ok"] else None

    ranges = {os.path.basename(scene): scene_roughness_ranges(scene) for scene in scenes}
    runs = []
    # When the first runs all fail (a renderer that does not keep the contract), stop early.
    give_up_after = 3
    for scene, size, method, order in plan_runs(scenes, sh_orders, full_size, full_size_scene, error_size):
        name = os.path.splitext(os.path.basename(scene))[0]
        out = os.path.join(work_dir, f"{name}_{method}{order or ''}_{size}.exr")
        brdf = reference_brdf(method)
        record = skipped(scene, method, order, size, frames)
        if len(runs) >= give_up_after and not any(r["ok"] for r in runs):
            record["reason"] = f"skipped: the first {give_up_after} runs failed"
        elif not over_budget(record):
            reference = reference_for(scene, brdf) if size == error_size else None
            if not over_budget(record):
                record = run_renderer(binary, scene, method, order, size, frames, out, reference,
                                      roughness_ranges=ranges[os.path.basename(scene)])
        record["reference"] = brdf
        runs.append(record)
    succeeded = [r for r in runs if r["ok"]]
    common = {"runs": runs, "references": reference_records, "roughness_ranges": ranges,
              "shader_cache": "disabled: " + " ".join(f"{k}={v}" for k, v in SHADER_CACHE_ENVIRONMENT.items())}
    if not succeeded:
        failures = [r["reason"] for r in reference_records + runs if not r["ok"]]
        first = failures[0] if failures else "no runs planned"
        return dict(common, measured=False, reason=f"every renderer run failed (first: {first})")
    return dict(common, measured=True, reason="")
