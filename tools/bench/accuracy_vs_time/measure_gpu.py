"""Section 2 of the report: GPU frame time and error per frame, through the renderer CLI.

The renderer's contract (host/render, shclip-render):

    shclip-render SCENE --method M --order N --size WxH --backend gl --frames K --out FILE.exr
                  [--reference REF.exr]

M in sh, sh-legendre, ltc, arvo, reference. On success it prints a line
    frame_ms_median=<float> frame_ms_min=<float> frame_ms_max=<float> compile_s=<float> device=<text>
and, with --reference, a line
    rmse=<float> max_error=<float>

If the binary is missing or a run fails, the result says why and the report says "not measured".
"""

import os
import re
import subprocess
import time

from progress import say

TIMING_LINE = re.compile(r"frame_ms_median=(\S+)\s+frame_ms_min=(\S+)\s+frame_ms_max=(\S+)\s+"
                         r"compile_s=(\S+)\s+device=(.*)$")
ERROR_LINE = re.compile(r"rmse=(\S+)\s+max_error=(\S+)")
# The SH methods are run at these orders; ltc and arvo have no order.
SH_METHODS = ["sh", "sh-legendre"]
REFERENCE_POINT_METHODS = ["ltc", "arvo"]


def plan_runs(scenes, sh_orders, full_size, full_size_scene, error_size):
    """[(scene, size, method, order)] for every measurement (the references come separately), the
    most important first, in case the time budget cuts the list. Groups (scene, size): the
    full-size scene at the error size, then at the full size (720p), then the other scenes at the
    error size. Within the groups, LTC and Arvo (the reference points every ratio needs) and `sh`
    come first, then `sh-legendre` for every group."""
    first = [s for s in scenes if os.path.basename(s) == full_size_scene]
    group_list = [(scene, error_size) for scene in first]
    if full_size:
        group_list += [(scene, full_size) for scene in first]
    group_list += [(scene, error_size) for scene in scenes if scene not in first]
    primary = [(m, None) for m in REFERENCE_POINT_METHODS] + [(SH_METHODS[0], n) for n in sh_orders]
    secondary = [(m, n) for m in SH_METHODS[1:] for n in sh_orders]
    return ([(scene, size, m, n) for scene, size in group_list for m, n in primary] +
            [(scene, size, m, n) for scene, size in group_list for m, n in secondary])


def parse_output(text):
    """{frame_ms_median, frame_ms_min, frame_ms_max, compile_s, device[, rmse, max_error]} or raises
    ValueError when the timing line is missing."""
    result = {}
    for line in text.splitlines():
        line = line.strip()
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


def run_renderer(binary, scene, method, order, size, frames, out_exr, reference=None, timeout_s=600,
                 require_timing=True):
    """One renderer call: a dict with the command, ok, reason and the parsed numbers. With
    require_timing False (the reference image), a zero exit status and the image are enough."""
    command = [binary, scene, "--method", method, "--size", size, "--backend", "gl", "--frames", str(frames),
               "--out", out_exr]
    if order is not None:
        command[4:4] = ["--order", str(order)]
    if reference:
        command += ["--reference", reference]
    record = {"scene": os.path.basename(scene), "size": size, "method": method, "order": order,
              "frames": frames, "command": " ".join(command), "ok": False, "reason": ""}
    say("render: " + " ".join(command))
    try:
        completed = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                   timeout=timeout_s)
    except (OSError, subprocess.TimeoutExpired) as error:
        record["reason"] = f"{type(error).__name__}: {error}"
        return record
    if completed.returncode != 0:
        tail = completed.stdout.strip().splitlines()[-1:] or ["no output"]
        record["reason"] = f"exit status {completed.returncode}: {tail[0][:200]}"
        return record
    try:
        record.update(parse_output(completed.stdout))
    except ValueError as error:
        if require_timing:
            record["reason"] = str(error)
            return record
    if reference and "rmse" not in record:
        record["reason"] = "no 'rmse=... max_error=...' line although --reference was given"
        return record
    record["ok"] = True
    return record


def measure(binary, scenes, sh_orders, full_size, full_size_scene, error_size, frames, work_dir,
            budget_s=None):
    """Every GPU measurement; once budget_s seconds have gone, the remaining runs are recorded as
    skipped instead of run. Returns {"measured": bool, "reason": str, "runs": [...],
    "references": [...]}; a missing or failing binary gives measured False with the reason, never
    an exception, so that the rest of the report is still written."""
    if not binary or not os.path.isfile(binary) or not os.access(binary, os.X_OK):
        return {"measured": False, "reason": f"the renderer {binary} does not exist or is not executable",
                "runs": [], "references": []}
    os.makedirs(work_dir, exist_ok=True)
    started = time.monotonic()

    def over_budget(record):
        if budget_s is not None and time.monotonic() - started > budget_s:
            record["reason"] = f"skipped: the renderer runs took over the time budget of {budget_s:.0f} s"
            return True
        return False

    references = {}
    reference_records = []
    for scene in scenes:
        name = os.path.splitext(os.path.basename(scene))[0]
        out = os.path.join(work_dir, f"{name}_reference_{error_size}.exr")
        record = skipped(scene, "reference", None, error_size, 1)
        if not over_budget(record):
            record = run_renderer(binary, scene, "reference", None, error_size, 1, out, timeout_s=900,
                                  require_timing=False)
        reference_records.append(record)
        if record["ok"] and os.path.isfile(out):
            references[scene] = out
        elif record["ok"]:
            record["ok"], record["reason"] = False, f"the reference run wrote no {out}"
    runs = []
    # When the first runs all fail (a renderer that does not keep the contract), stop early.
    give_up_after = 3
    for scene, size, method, order in plan_runs(scenes, sh_orders, full_size, full_size_scene, error_size):
        name = os.path.splitext(os.path.basename(scene))[0]
        out = os.path.join(work_dir, f"{name}_{method}{order or ''}_{size}.exr")
        reference = references.get(scene) if size == error_size else None
        record = skipped(scene, method, order, size, frames)
        if len(runs) >= give_up_after and not any(r["ok"] for r in runs):
            record["reason"] = f"skipped: the first {give_up_after} runs failed"
        elif not over_budget(record):
            record = run_renderer(binary, scene, method, order, size, frames, out, reference)
        runs.append(record)
    succeeded = [r for r in runs if r["ok"]]
    if not succeeded:
        failures = [r["reason"] for r in reference_records + runs if not r["ok"]]
        first = failures[0] if failures else "no runs planned"
        return {"measured": False, "reason": f"every renderer run failed (first: {first})", "runs": runs,
                "references": reference_records}
    return {"measured": True, "reason": "", "runs": runs, "references": reference_records}
