"""The report's section on per-material SH orders (issue 7): `shclip-render --order auto`.

For each plain scene the sweep measured at the error size, `sh` with `--order auto
--error-budget B` for each budget B given (run.py: 0.1 and 0.05; none in --quick runs): every material at the lowest order whose estimated
error meets B (host/brdf_sh/material_order.h, from assets/brdf_sh/material_order_errors.csv, the
table of tools/bench's shclip-bench-material-order-table), the shader compiled at the largest of
them. Compared with the sweep's exact reference (the same EXR) and, in the report, with the
sweep's `sh` run at that largest order: what the per-material orders save in time and cost in
error. Shader cache disabled as in the sweep.
"""

import os
import re

import measure_gpu
from progress import say

METHOD = "sh"
# "material 'NAME': roughness R, order N, estimated error E[, over the budget ...]" (shclip-render)
MATERIAL_LINE = re.compile(r"^material '(.*)': roughness (\S+), order (\d+), estimated error (\S+?)(,|$)")
SHADER_ORDER_LINE = re.compile(r"the shader at order (\d+)")


def parse_material_orders(text):
    """([{"material", "roughness", "order", "estimated_error", "meets_budget"}], shader order or None)."""
    materials = []
    for line in text.splitlines():
        match = MATERIAL_LINE.match(line.strip())
        if match:
            materials.append({"material": match.group(1), "roughness": float(match.group(2)),
                              "order": int(match.group(3)), "estimated_error": float(match.group(4)),
                              "meets_budget": "over the budget" not in line})
    shader = SHADER_ORDER_LINE.search(text)
    return materials, (int(shader.group(1)) if shader else None)


def measure(renderer, scene_references, budgets, size, frames, work_dir, budget_s=None):
    """{"measured", "reason", "rows": [{"scene", "size", "budget", "run", "materials", "shader_order"}]}
    for scene_references {scene path: reference EXR} and the error budgets; rows past budget_s
    seconds are skipped."""
    if not budgets:
        return {"measured": False, "reason": "no error budget to measure (a --quick run)", "rows": []}
    if not measure_gpu.executable(renderer):
        return {"measured": False, "reason": f"no renderer at {renderer}", "rows": []}
    rows, spent = [], 0.0
    for scene, reference in scene_references.items():
        for budget in budgets:
            row = {"scene": os.path.basename(scene), "size": size, "budget": budget, "materials": [],
                   "shader_order": None}
            if budget_s is not None and spent > budget_s:
                row["run"] = measure_gpu.skipped(scene, METHOD, "auto", size, frames)
                row["run"]["reason"] = f"skipped: the per-material runs took over their budget of {budget_s:.0f} s"
                rows.append(row)
                continue
            say(f"material orders: {os.path.basename(scene)}, error budget {budget}")
            run = measure_gpu.run_renderer(renderer, scene, METHOD, "auto", size, frames,
                                           os.path.join(work_dir, "material_orders.exr"), reference,
                                           extra_arguments=["--error-budget", str(budget)], keep_stdout=True)
            row["materials"], row["shader_order"] = parse_material_orders(run.get("stdout", ""))
            run.pop("stdout", None)
            row["run"] = run
            spent += run.get("wall_s", 0)
            rows.append(row)
    measured = any(r["run"].get("ok") for r in rows)
    reason = "" if measured else ("no scene with a reference" if not rows else rows[0]["run"].get("reason", "?"))
    return {"measured": measured, "reason": reason, "rows": rows}
