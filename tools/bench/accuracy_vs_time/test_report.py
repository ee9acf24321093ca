#!/usr/bin/env python3
"""Tests of the accuracy-vs-time report (ctest bench_report_canned): the report generator on the
canned inputs in testdata/ (one order of a real shclip-bench-cpu JSON, a fake accuracy table, fake
renderer results), the renderer driver against a fake renderer that follows the CLI contract, and
the "not measured" path."""

import csv
import json
import os
import stat
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import analysis  # noqa: E402
import machine  # noqa: E402
import measure_effects  # noqa: E402
import measure_material_orders  # noqa: E402
import measure_gpu  # noqa: E402
import plot  # noqa: E402
import report  # noqa: E402

DATA = os.path.join(HERE, "testdata")
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"

FAKE_RENDERER = r"""#!/usr/bin/env python3
import os, sys
args = sys.argv[1:]
value = lambda flag: args[args.index(flag) + 1] if flag in args else None
method, order = value("--method"), int(value("--order") or 0)
if os.environ.get("MESA_SHADER_CACHE_DISABLE") != "true":
    print("renderer: run with the shader cache on"); sys.exit(4)
open(value("--out"), "w").write("fake exr")
reference = value("--reference")
if method == "arvo" and (reference is None or "phong" not in reference):
    print("renderer: arvo compared with " + str(reference)); sys.exit(5)
if method == "sh-legendre" and order == 5:
    print("renderer: sh-legendre crashed"); sys.exit(3)
ms = {"sh": 2.0 + order, "sh-legendre": 2.5 + order, "ltc": 6.0, "arvo": 5.0}[method]
print("device: fake")
print(f"frame_ms_median={ms} frame_ms_min={ms * 0.9} frame_ms_max={ms * 1.2} compile_s=0.1 device=Fake GL 4.5 (test)")
if reference:
    print(f"rmse={0.1 / (1 + order) if method != 'ltc' else 0.03} max_error=0.5")
    ranges = [args[i + 1] for i, a in enumerate(args) if a == "--error-roughness-range"]
    for r in ranges:
        print(f"error_roughness_range={r} pixels=7 rmse={0.01 * (1 + order) if method != 'ltc' else 0.02} max_error=0.4")
"""

FAKE_REFERENCE = r"""#!/usr/bin/env python3
import sys
args = sys.argv[1:]
value = lambda flag: args[args.index(flag) + 1] if flag in args else None
if value("--brdf") not in ("ggx", "phong"):
    sys.exit(2)
open(value("--out"), "w").write("fake exr " + value("--brdf"))
print("wrote " + value("--out"))
"""

# Two materials used (roughness 0.3 and the glTF default 1.0), one unused (0.1).
FAKE_SCENE = {"materials": [{"pbrMetallicRoughness": {"roughnessFactor": 0.3}},
                            {"pbrMetallicRoughness": {"roughnessFactor": 0.1}}, {}],
              "meshes": [{"primitives": [{"material": 0}, {"material": 2}]}]}


def write_executable(path, text):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    os.chmod(path, os.stat(path).st_mode | stat.S_IEXEC)


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


class CannedReport(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="bench_report_test_")
        cls.out = cls.tmp.name
        report.main(["--cpu-json", os.path.join(DATA, "cpu_benchmark.json"),
                     "--accuracy-table", os.path.join(DATA, "accuracy_table.txt"),
                     "--gpu-json", os.path.join(DATA, "gpu_runs.json"),
                     "--meta-json", os.path.join(DATA, "run.json"), "--out-dir", cls.out])
        cls.assets = os.path.join(cls.out, report.REPORT_NAME)
        with open(os.path.join(cls.out, "accuracy-vs-time.md"), encoding="utf-8") as f:
            cls.markdown = f.read()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_cpu_csv_has_every_benchmark_and_marks_the_zhf_guard(self):
        rows = read_csv(os.path.join(self.assets, "cpu_time.csv"))
        self.assertEqual(len(rows), 12)  # 2 methods x 2 precisions x 3 cases, triangle, order 10
        self.assertEqual({r["order"] for r in rows}, {"10"})
        guarded = {(r["method"], r["precision"], r["case"]) for r in rows if r["zhf_guard"] == "True"}
        self.assertEqual(guarded, {("zhf", "float", "uncached"), ("zhf", "float", "lobe_hg")})
        for r in rows:
            self.assertLessEqual(float(r["time_us_min"]), float(r["time_us_median"]))
            self.assertLessEqual(float(r["time_us_median"]), float(r["time_us_max"]))

    def test_accuracy_csv(self):
        rows = read_csv(os.path.join(self.assets, "accuracy.csv"))
        self.assertEqual(len(rows), 18)  # 5 double orders x 2 + 4 float orders x 2
        zhf_float_10 = [r for r in rows if (r["method"], r["precision"], r["order"]) == ("zhf", "float", "10")]
        self.assertEqual(zhf_float_10[0]["meets_target"], "False")

    def test_gpu_csv_and_ratios(self):
        rows = read_csv(os.path.join(self.assets, "gpu_frames.csv"))
        self.assertEqual(len(rows), 13)
        sh5 = [r for r in rows if r["method"] == "sh" and r["order"] == "5" and r["size"] == "1280x720"][0]
        self.assertAlmostEqual(float(sh5["ltc_time_ratio"]), 1.2)
        self.assertEqual(sh5["error_from"], "320x180")  # the 720p row borrows the 320x180 error
        self.assertIn("canned failure", [r for r in rows if r["ok"] == "False"][0]["reason"])
        self.assertEqual({r["reference"] for r in rows if r["method"] == "arvo"}, {"phong"})
        self.assertEqual({r["reference"] for r in rows if r["method"] != "arvo"}, {"ggx"})
        ranges = read_csv(os.path.join(self.assets, "gpu_range_errors.csv"))
        self.assertEqual(len(ranges), 24)  # 6 runs x 2 ranges x 2 sizes (720p borrows)
        targets = read_csv(os.path.join(self.assets, "targets_by_roughness.csv"))
        rough = [t for t in targets if t["method"] == "sh" and t["range"] == "0.5:" and t["size"] == "320x180"][0]
        self.assertEqual(rough["rough_aim"], "met")

    def test_charts(self):
        if not plot.available():
            self.fail(plot.MATPLOTLIB_ERROR + " (install python3-matplotlib)")
        for name in ("cpu_time_vs_coefficients.png", "error_vs_order.png", "pareto_room_spheres_320x180.png",
                     "pareto_room_spheres_1280x720.png"):
            with open(os.path.join(self.assets, name), "rb") as f:
                self.assertEqual(f.read(8), PNG_MAGIC, name)
            self.assertIn(f"({report.REPORT_NAME}/{name})", self.markdown)

    def test_markdown_sections_rows_and_targets(self):
        md = self.markdown
        positions = [md.index(h) for h in ("## 1. CPU", "### Accuracy per order", "## 2. GPU", "## 3. Error")]
        self.assertEqual(positions, sorted(positions))
        self.assertIn("| 10 | 100 |", md)
        self.assertIn("+ ±", md)  # a guard-substituted cell is marked
        self.assertIn("LTC 17.1 ms; Arvo 15.8/26.3 ms", md)
        self.assertIn("| `sh` order 5 within 1.5x LTC at lower error (room_spheres.gltf, 1280x720) | **met**", md)
        self.assertIn("Device (GPU section): canned llvmpipe device (not a measurement)", md)
        self.assertIn("No real-GPU section: no GPU was available", md)
        self.assertIn("Generated by `canned (bench_report_canned)`", md)
        self.assertIn("at the start 1.5, 1.25, 1.0; at the end 2.5, 2.0, 1.75", md)
        self.assertIn("- Duration: 1 s = 0.0 min (within the issue's limit of 20 min", md)
        self.assertIn("over the issue's limit", report.duration_line({"duration_s": 1201}))
        self.assertIn("MESA_SHADER_CACHE_DISABLE=true", md)
        self.assertIn("| arvo |  | 2.40 | 2.28-2.64 | 0.96x | 0.50 | phong | 3.00e-02 |", md)
        self.assertIn("room_spheres.gltf phong 60.0 s", md)
        # Per roughness range: >= 0.5, sh order 2 (RMSE 0.028 <= LTC's 0.03) at 2.0 ms = 0.80x LTC's 2.5 ms;
        # below 0.25 no order reaches LTC's 0.01.
        self.assertIn("| room_spheres.gltf | 320x180 | `0.5:` (500 px) | sh | 2.50 | 3.00e-02 | order 2: 2.00 ms = "
                      "0.80x LTC, RMSE 0.028 (LTC 0.03) | order 2 (RMSE 0.028 <= 0.03): 2.00 ms = 0.80x LTC |", md)
        self.assertIn("| room_spheres.gltf | 320x180 | `0:0.25` (100 px) | sh | 2.50 | 1.00e-02 | order 2: 2.00 ms = "
                      "0.80x LTC, RMSE 0.2 (LTC 0.01) | not reached up to order 5 (best RMSE 0.1 > LTC 0.01) |", md)
        self.assertIn("(room_spheres.gltf, 320x180, range `0.5:`, 500 px; canned llvmpipe device (not a measurement)) "
                      "| **met**: order 2 reaches LTC's RMSE (0.028 <= 0.03) at 2.00 ms = 0.80x LTC's 2.50 ms", md)
        self.assertNotIn("the renderer reports one RMSE per frame", md)


class NotMeasured(unittest.TestCase):
    def test_missing_renderer_gives_a_reason_and_the_report_is_still_written(self):
        with tempfile.TemporaryDirectory() as out:
            gpu = measure_gpu.measure(os.path.join(out, "no-such-renderer"), os.path.join(out, "no-such-reference"),
                                      ["a.gltf"], [2], None, "a.gltf", "32x18", 1, out)
            self.assertFalse(gpu["measured"])
            gpu_json = os.path.join(out, "gpu.json")
            with open(gpu_json, "w", encoding="utf-8") as f:
                json.dump(gpu, f)
            report.main(["--accuracy-table", os.path.join(DATA, "accuracy_table.txt"), "--gpu-json", gpu_json,
                         "--out-dir", out])
            with open(os.path.join(out, "accuracy-vs-time.md"), encoding="utf-8") as f:
                md = f.read()
            self.assertIn("not measured: the renderer", md)
            self.assertIn("Time per integral: not measured", md)
            self.assertIn("| `sh` order 5 within 1.5x LTC at lower error | **not measured**", md)
            self.assertIn("| roughness >= 0.5: the order matching LTC's error at <= 1.2x LTC's time | **not measured**: "
                          "the renderer", md)


class FakeRenderer(unittest.TestCase):
    def test_contract_lines_are_parsed_and_failures_kept(self):
        with tempfile.TemporaryDirectory() as work:
            binary, reference = os.path.join(work, "shclip-render"), os.path.join(work, "shclip-render-reference")
            write_executable(binary, FAKE_RENDERER)
            write_executable(reference, FAKE_REFERENCE)
            scene = os.path.join(work, "scene.gltf")
            with open(scene, "w", encoding="utf-8") as f:
                json.dump(FAKE_SCENE, f)
            self.assertEqual(measure_gpu.scene_roughness_ranges(scene), ["0.25:0.5", "0.5:"])
            gpu = measure_gpu.measure(binary, reference, [scene], [2, 5], "64x36", "scene.gltf", "32x18", 2, work)
            self.assertTrue(gpu["measured"], gpu["reason"])
            self.assertEqual(gpu["shader_cache"], "disabled: MESA_SHADER_CACHE_DISABLE=true")
            self.assertEqual([(r["brdf"], r["ok"]) for r in gpu["references"]], [("ggx", True), ("phong", True)])
            runs = gpu["runs"]
            self.assertEqual(len(runs), 12)  # (2 sh + 2 sh-legendre + ltc + arvo) x 2 sizes
            sh5 = [r for r in runs if r["method"] == "sh" and r["order"] == 5 and r["size"] == "32x18"][0]
            self.assertEqual(sh5["frame_ms_median"], 7.0)
            self.assertAlmostEqual(sh5["rmse"], 0.1 / 6)
            self.assertEqual(sh5["device"], "Fake GL 4.5 (test)")
            self.assertIn("--order 5", sh5["command"])
            self.assertIn("--error-roughness-range 0.25:0.5 --error-roughness-range 0.5:", sh5["command"])
            self.assertEqual(sh5["range_errors"]["0.5:"], {"pixels": 7, "rmse": 0.06, "max_error": 0.4})
            self.assertEqual(sh5["reference"], "ggx")
            # arvo ran (the fake exits 5 unless given the Phong reference) and its row says so.
            arvo = [r for r in runs if r["method"] == "arvo" and r["size"] == "32x18"][0]
            self.assertTrue(arvo["ok"], arvo["reason"])
            self.assertEqual(arvo["reference"], "phong")
            broken = [r for r in runs if r["method"] == "sh-legendre" and r["order"] == 5]
            self.assertTrue(all(not r["ok"] and "exit status 3" in r["reason"] for r in broken))
            # sh order 5: 7 ms / LTC 6 ms = 1.17x, RMSE 0.0167 < 0.03: met; 64x36 borrows the error.
            borrowed = analysis.borrow_errors(runs, "32x18")
            answers = analysis.answers(borrowed, "sh")
            self.assertEqual([a["aim"] for a in answers], ["met", "met"])
            self.assertIn("order 5 (RMSE 0.0167 <= 0.03): 7.00 ms = 1.17x LTC", answers[0]["to_ltc_error"])
            # Per range: the fake's range RMSE 0.01 (1 + order) never reaches LTC's 0.02 -> not met.
            rough = [a for a in analysis.range_answers(borrowed, "sh") if a["range"] == "0.5:"]
            self.assertEqual([a["rough_aim"] for a in rough], ["not met", "not met"])
            self.assertIn("no order up to 5 reaches LTC's RMSE 0.02 (best 0.03)", rough[0]["rough_aim_detail"])

    def test_rough_aim_not_met_when_the_matching_order_is_too_slow(self):
        def run(method, order, ms, rmse):
            return {"scene": "s", "size": "1x1", "method": method, "order": order, "ok": True, "frame_ms_median": ms,
                    "rmse": rmse, "range_errors": {"0.5:": {"pixels": 3, "rmse": rmse, "max_error": 1}}}
        runs = [run("ltc", None, 10.0, 0.1), run("sh", 2, 8.0, 0.3), run("sh", 5, 15.0, 0.05)]
        answer = analysis.range_answers(runs, "sh")[0]
        self.assertEqual(answer["rough_aim"], "not met")
        self.assertIn("order 5 reaches LTC's RMSE (0.05 <= 0.1) at 15.0 ms = 1.50x LTC's 10.0 ms (> 1.2x)",
                      answer["rough_aim_detail"])
        self.assertIn("order 2: 8.00 ms = 0.80x LTC, RMSE 0.3 (LTC 0.1)", answer["at_ltc_time"])

    def test_real_gpu_statement(self):
        self.assertIn("No real-GPU section: no GPU was available",
                      report.real_gpu_statement([{"device": "OpenGL 4.5 Mesa on llvmpipe (LLVM 15)"}]))
        self.assertEqual(report.real_gpu_statement([{"device": "NVIDIA H100"}]), "Hardware device(s): NVIDIA H100.")

    def test_a_run_with_the_drivers_optimisation_off_says_so(self):
        with tempfile.TemporaryDirectory() as work:
            with open(os.path.join(DATA, "run.json"), encoding="utf-8") as f:
                meta = json.load(f)
            texts = []
            for value in ("", "nopt"):
                meta_json = os.path.join(work, f"run_{value or 'plain'}.json")
                with open(meta_json, "w", encoding="utf-8") as f:
                    json.dump(dict(meta, gallivm_perf=value), f)
                out = os.path.join(work, value or "plain")
                report.main(["--meta-json", meta_json, "--out-dir", out])
                with open(os.path.join(out, "accuracy-vs-time.md"), encoding="utf-8") as f:
                    texts.append(f.read())
            self.assertNotIn("GALLIVM_PERF", texts[0])
            self.assertIn("**GALLIVM_PERF=nopt**", texts[1])

    def test_the_source_line_names_the_commit_measured(self):
        self.assertEqual(report.source_line({}), "- Source: not recorded")
        self.assertEqual(report.source_line({"source": {"commit": "abc1234", "modified": False}}),
                         "- Source: commit abc1234")
        self.assertIn("abc1234, with uncommitted changes",
                      report.source_line({"source": {"commit": "abc1234", "modified": True}}))
        # This checkout's own revision, as run.py records it (None where git or .git is missing).
        revision = machine.source_revision(ROOT)
        if revision is not None:
            self.assertRegex(revision["commit"], r"^[0-9a-f]{7,}$")

    def test_the_duration_line_names_the_reason_for_a_long_run(self):
        self.assertIn("within", report.duration_line({"duration_s": 600}))
        self.assertIn("shared", report.duration_line({"duration_s": 1500, "settings": {"total_budget_s": 1140}}))
        self.assertIn("a total budget of 2400 s",
                      report.duration_line({"duration_s": 2373, "settings": {"total_budget_s": 2400}}))

    def test_range_parsing(self):
        self.assertTrue(measure_gpu.in_range(0.5, "0.5:"))
        self.assertFalse(measure_gpu.in_range(0.5, "0.25:0.5"))
        self.assertTrue(measure_gpu.in_range(0.25, "0.25:0.5"))
        parsed = measure_gpu.parse_output("frame_ms_median=1 frame_ms_min=1 frame_ms_max=2 compile_s=3 device=d\n"
                                          "rmse=0.5 max_error=2\n"
                                          "error_roughness_range=0:0.25 pixels=12 rmse=0.25 max_error=1 relative_rmse=0.1\n")
        self.assertEqual(parsed["rmse"], 0.5)  # the range line does not overwrite the whole-frame error
        self.assertEqual(parsed["range_errors"], {"0:0.25": {"pixels": 12, "rmse": 0.25, "max_error": 1.0}})

    def test_aim_not_met_when_ltc_is_more_accurate(self):
        runs = [{"scene": "s", "size": "1x1", "method": "sh", "order": 5, "ok": True, "frame_ms_median": 1.0,
                 "rmse": 0.2},
                {"scene": "s", "size": "1x1", "method": "ltc", "order": None, "ok": True, "frame_ms_median": 1.0,
                 "rmse": 0.1}]
        answer = analysis.answers(runs, "sh")[0]
        self.assertEqual(answer["aim"], "not met")
        self.assertIn("not reached up to order 5", answer["to_ltc_error"])


# A renderer for the effects section: --features reads the scene's extensions (and a made-up
# top-level "occluder" field for shadows); a scene with the medium renders in 40 ms a frame,
# without it in 10 ms; --shadows on adds 15 ms.
FAKE_EFFECT_RENDERER = r"""#!/usr/bin/env python3
import json, os, sys
args = sys.argv[1:]
if args[0] == "--features":
    document = json.load(open(args[1]))
    print("polygon-lights")
    if "SHCLIP_medium" in document.get("extensions", {}):
        print("medium")
    if document.get("occluder"):
        print("shadows")
    print("diffuse")
    sys.exit(0)
value = lambda flag: args[args.index(flag) + 1] if flag in args else None
if os.environ.get("MESA_SHADER_CACHE_DISABLE") != "true":
    sys.exit(4)
document = json.load(open(args[0]))
ms = 40.0 if "SHCLIP_medium" in document.get("extensions", {}) else 10.0
if value("--shadows") == "on":
    ms += 15.0
open(value("--out"), "w").write("fake exr")
print(f"frame_ms_median={ms} frame_ms_min={ms} frame_ms_max={ms} compile_s=0.1 device=Fake GL 4.5 (test)")
"""


# A renderer for the build comparison: logs its NAME to LOG, renders in MILLISECONDS a frame.
FAKE_BUILD_RENDERER = r"""#!/usr/bin/env python3
import os, sys
args = sys.argv[1:]
value = lambda flag: args[args.index(flag) + 1] if flag in args else None
if os.environ.get("MESA_SHADER_CACHE_DISABLE") != "true":
    sys.exit(4)
open("LOG", "a").write("NAME\n")
open(value("--out"), "w").write("fake exr")
print("frame_ms_median=MILLISECONDS frame_ms_min=MILLISECONDS frame_ms_max=MILLISECONDS compile_s=0.1 device=Fake GL 4.5 (test)")
"""


# A renderer for the per-material section: with --order auto it prints shclip-render's lines for
# two materials (orders 3 and 7, the second over the budget at 0.01), 20 ms a frame and an error.
FAKE_AUTO_RENDERER = r"""#!/usr/bin/env python3
import sys
args = sys.argv[1:]
value = lambda flag: args[args.index(flag) + 1] if flag in args else None
assert value("--order") == "auto" and value("--error-budget") is not None
budget = float(value("--error-budget"))
print(f"per-material SH orders for an error budget of {budget:g} (host/brdf_sh/material_order.h), the shader at order 7:")
print("material 'matte': roughness 1, order 3, estimated error 0.049")
print("material 'gold': roughness 0.3, order 7, estimated error 0.061" + (", over the budget (the order with the least estimated error)" if budget < 0.05 else ""))
open(value("--out"), "w").write("fake exr")
print("frame_ms_median=20.0 frame_ms_min=19.0 frame_ms_max=21.0 compile_s=0.1 device=Fake GL 4.5 (test)")
if value("--reference"):
    print("rmse=0.01 max_error=0.1 relative_rmse=0.02")
"""


class MaterialOrders(unittest.TestCase):
    def test_parses_the_per_material_lines(self):
        materials, shader = measure_material_orders.parse_material_orders(
            "per-material SH orders for an error budget of 0.05 (x), the shader at order 10:\n"
            "material 'floor': roughness 0.7, order 7, estimated error 0.028\n"
            "material 'a, b': roughness 0.1, order 9, estimated error 0.255, over the budget (the order ...)\n")
        self.assertEqual(shader, 10)
        self.assertEqual(materials, [
            {"material": "floor", "roughness": 0.7, "order": 7, "estimated_error": 0.028, "meets_budget": True},
            {"material": "a, b", "roughness": 0.1, "order": 9, "estimated_error": 0.255, "meets_budget": False}])

    def test_runs_each_budget_and_reports_against_the_uniform_order(self):
        with tempfile.TemporaryDirectory() as work:
            binary = os.path.join(work, "shclip-render")
            write_executable(binary, FAKE_AUTO_RENDERER)
            scene, reference = os.path.join(work, "room.gltf"), os.path.join(work, "ref.exr")
            result = measure_material_orders.measure(binary, {scene: reference}, [0.1, 0.01], "32x18", 1, work)
            self.assertTrue(result["measured"], result["reason"])
            self.assertEqual([r["budget"] for r in result["rows"]], [0.1, 0.01])
            self.assertEqual(result["rows"][0]["shader_order"], 7)
            self.assertIn("--order auto", result["rows"][0]["run"]["command"])
            self.assertIn("--error-budget 0.01", result["rows"][1]["run"]["command"])
            self.assertNotIn("stdout", result["rows"][0]["run"])
            uniform = {"scene": "room.gltf", "size": "32x18", "method": "sh", "order": 7, "ok": True,
                       "frame_ms_median": 40.0, "rmse": 0.008}
            lines = report.material_orders_section(result, [uniform])
            text = "\n".join(lines)
            self.assertIn("| room.gltf, 32x18 | 0.1 | matte 3, gold 7 | 7 | 20.0 | 1.00e-02 | 40.0 | 8.00e-03 | 0.50x |",
                          text)
            self.assertIn("| room.gltf, 32x18 | 0.01 | matte 3, gold 7* | 7 |", text)
            # Without the uniform run: said so; without budgets (--quick): not measured.
            self.assertIn("not in the sweep", "\n".join(report.material_orders_section(result, [])))
            quick = measure_material_orders.measure(binary, {scene: reference}, [], "32x18", 1, work)
            self.assertFalse(quick["measured"])
            self.assertIn("Not measured: no error budget", "\n".join(report.material_orders_section(quick, [])))


class Effects(unittest.TestCase):
    def test_strip_portals_removes_the_portal_extensions_and_keeps_the_nodes(self):
        document = {"extensionsUsed": ["SHCLIP_portal"], "nodes": [
            {"name": "floor", "mesh": 0},
            {"name": "skylight", "extensions": {"SHCLIP_portal": {"vertices": [], "environment": "sky.exr"}}},
            {"name": "both", "extensions": {"SHCLIP_portal": {}, "OTHER": {"x": 1}}}]}
        stripped = measure_effects.strip_portals(document)
        self.assertEqual(stripped["extensionsUsed"], [])
        self.assertEqual(stripped["nodes"], [{"name": "floor", "mesh": 0}, {"name": "skylight"},
                                             {"name": "both", "extensions": {"OTHER": {"x": 1}}}])
        self.assertIn("SHCLIP_portal", document["nodes"][1]["extensions"])  # the input is left as it was

    def test_a_stripped_copy_elsewhere_keeps_the_scenes_files(self):
        document = {"buffers": [{"uri": "data:application/octet-stream;base64,AAAA"}, {"uri": "mesh.bin"}],
                    "nodes": [{"extensions": {"SHCLIP_portal": {"environment": "../environments/sky.exr"}}},
                              {"extensions": {"SHCLIP_portal": {"environment": "/abs/sky.exr"}}}, {"mesh": 0}]}
        moved = measure_effects.with_absolute_references(document, "/scenes/room")
        self.assertEqual([b["uri"] for b in moved["buffers"]],
                         ["data:application/octet-stream;base64,AAAA", "/scenes/room/mesh.bin"])
        self.assertEqual([n.get("extensions", {}).get("SHCLIP_portal", {}).get("environment") for n in moved["nodes"]],
                         ["/scenes/environments/sky.exr", "/abs/sky.exr", None])
        self.assertEqual(document["buffers"][1]["uri"], "mesh.bin")  # the original is left alone

    def test_strip_emission_keeps_the_lights_with_uniform_emission(self):
        light = {"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "radiance": [1, 1, 1], "emission": {"zonal": [1, 1]}}
        document = {"nodes": [{"name": "floor", "mesh": 0},
                              {"name": "panel", "extensions": {"SHCLIP_polygon_light": light, "OTHER": {}}}]}
        stripped = measure_effects.strip_emission(document)
        self.assertEqual(stripped["nodes"][0], {"name": "floor", "mesh": 0})
        self.assertEqual(stripped["nodes"][1]["extensions"]["SHCLIP_polygon_light"],
                         {"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "radiance": [1, 1, 1]})
        self.assertEqual(stripped["nodes"][1]["extensions"]["OTHER"], {})
        self.assertIn("emission", light)  # the input is left as it was

    def test_a_shadowing_scene_stays_in_the_sweep_and_is_timed_with_shadows_on_and_off(self):
        with tempfile.TemporaryDirectory() as work:
            binary = os.path.join(work, "shclip-render")
            write_executable(binary, FAKE_EFFECT_RENDERER)
            room = os.path.join(work, "room.gltf")
            with open(room, "w", encoding="utf-8") as f:
                json.dump(dict(FAKE_SCENE, occluder=True), f)
            sweep, scene_effects = measure_effects.split_scenes(binary, [room])
            self.assertEqual(sweep, [room])
            self.assertEqual(scene_effects, [(room, "shadows")])
            row = measure_effects.measure(binary, scene_effects, work)["rows"][0]
            self.assertEqual((row["with"]["frame_ms_median"], row["without"]["frame_ms_median"]), (25.0, 10.0))
            self.assertIn("--shadows on", row["with"]["command"])
            self.assertIn("--shadows off", row["without"]["command"])
            self.assertEqual(row["ratio"], 2.5)

    def test_effect_scenes_leave_the_sweep_and_are_timed_with_and_without(self):
        with tempfile.TemporaryDirectory() as work:
            binary = os.path.join(work, "shclip-render")
            write_executable(binary, FAKE_EFFECT_RENDERER)
            plain, fog = os.path.join(work, "plain.gltf"), os.path.join(work, "fog.gltf")
            with open(plain, "w", encoding="utf-8") as f:
                json.dump(FAKE_SCENE, f)
            with open(fog, "w", encoding="utf-8") as f:
                json.dump(dict(FAKE_SCENE, extensionsUsed=["SHCLIP_polygon_light", "SHCLIP_medium"],
                               extensions={"SHCLIP_medium": {"extinction": 0.1}}), f)
            sweep, scene_effects = measure_effects.split_scenes(binary, [plain, fog])
            self.assertEqual(sweep, [plain])
            self.assertEqual(scene_effects, [(fog, "medium")])
            # A scene with an effect and shadows gets a shadows row too (on against off).
            foggy_room = os.path.join(work, "foggy_room.gltf")
            with open(foggy_room, "w", encoding="utf-8") as f:
                json.dump(dict(FAKE_SCENE, occluder=True, extensionsUsed=["SHCLIP_polygon_light", "SHCLIP_medium"],
                               extensions={"SHCLIP_medium": {"extinction": 0.1}}), f)
            self.assertEqual(measure_effects.split_scenes(binary, [foggy_room]),
                             ([], [(foggy_room, "medium"), (foggy_room, "shadows")]))
            effects = measure_effects.measure(binary, scene_effects, work)
            self.assertTrue(effects["measured"], effects["reason"])
            row = effects["rows"][0]
            self.assertEqual((row["with"]["frame_ms_median"], row["without"]["frame_ms_median"]), (40.0, 10.0))
            self.assertEqual(row["ratio"], 4.0)
            # The stripped scene lost the extension and its extensionsUsed entry, nothing else.
            with open(os.path.join(work, "without_medium_fog.gltf"), encoding="utf-8") as f:
                stripped = json.load(f)
            self.assertNotIn("extensions", stripped)
            self.assertEqual(stripped["extensionsUsed"], ["SHCLIP_polygon_light"])
            self.assertEqual(stripped["materials"], FAKE_SCENE["materials"])
            # The report's section.
            effects_json = os.path.join(work, "effects.json")
            with open(effects_json, "w", encoding="utf-8") as f:
                json.dump(effects, f)
            out = os.path.join(work, "out")
            report.main(["--effects-json", effects_json, "--out-dir", out])
            with open(os.path.join(out, "accuracy-vs-time.md"), encoding="utf-8") as f:
                text = f.read()
            self.assertIn("## Effects: time per frame with and without (issue 7)", text)
            self.assertIn("| fog.gltf | medium | sh-legendre 6, 160x90 | 40.0 | 10.0 | 4.00x |", text)
            self.assertEqual(read_csv(os.path.join(out, "accuracy-vs-time", "effects.csv"))[0]["ratio"], "4.0")

    def test_the_effect_free_scene_is_timed_through_both_builds_alternately(self):
        with tempfile.TemporaryDirectory() as work:
            log = os.path.join(work, "calls.txt")
            # Each fake build appends its name to the log; the one without the effects is 2 ms slower.
            for name, ms in (("shclip-render", 10.0), ("shclip-render-polygon-lights", 12.0)):
                write_executable(os.path.join(work, name), FAKE_BUILD_RENDERER.replace("NAME", name)
                                 .replace("LOG", log).replace("MILLISECONDS", str(ms)))
            scene = os.path.join(work, "plain.gltf")
            with open(scene, "w", encoding="utf-8") as f:
                json.dump(FAKE_SCENE, f)
            builds = measure_effects.measure_builds(os.path.join(work, "shclip-render"),
                                                    os.path.join(work, "shclip-render-polygon-lights"), scene, work,
                                                    repeats=2)
            self.assertTrue(builds["measured"], builds["reason"])
            with open(log, encoding="utf-8") as f:
                self.assertEqual(f.read().split(), ["shclip-render", "shclip-render-polygon-lights"] * 2)
            self.assertEqual((builds["with"]["frame_ms_median"], builds["without"]["frame_ms_median"]), (10.0, 12.0))
            self.assertAlmostEqual(builds["ratio"], 10.0 / 12.0)
            effects_json = os.path.join(work, "effects.json")
            with open(effects_json, "w", encoding="utf-8") as f:
                json.dump({"measured": True, "rows": [], "builds": builds}, f)
            out = os.path.join(work, "out")
            report.main(["--effects-json", effects_json, "--out-dir", out])
            with open(os.path.join(out, "accuracy-vs-time.md"), encoding="utf-8") as f:
                text = f.read()
            self.assertIn("| plain.gltf | 10.0 | 12.0 | 0.83x | with: 10.0, 10.0; without: 12.0, 12.0 |", text)
            rows = read_csv(os.path.join(out, "accuracy-vs-time", "effect_free_build.csv"))
            self.assertEqual([r["build"] for r in rows], ["shclip-render"] * 2 + ["shclip-render-polygon-lights"] * 2)
            # A missing build is a reason, not a crash.
            missing = measure_effects.measure_builds(os.path.join(work, "shclip-render"),
                                                     os.path.join(work, "nothing-here"), scene, work)
            self.assertFalse(missing["measured"])
            self.assertIn("no renderer at", missing["reason"])

    def test_no_effect_results_say_not_measured(self):
        with tempfile.TemporaryDirectory() as work:
            report.main(["--out-dir", work])
            with open(os.path.join(work, "accuracy-vs-time.md"), encoding="utf-8") as f:
                self.assertIn("Not measured: no effect results.", f.read())


class TimeBudget(unittest.TestCase):
    """The renderer runs get what the CPU part left of the total budget (run.gpu_time_budget)."""

    def test_the_total_budget_caps_the_renderer_runs(self):
        import run  # noqa: E402 (tools/bench/accuracy_vs_time/run.py)
        full = dict(run.FULL_SETTINGS)
        self.assertEqual(run.gpu_time_budget(full, 490.0), full["total_budget_s"] - 490.0)
        self.assertEqual(run.gpu_time_budget(full, 5000.0), 60.0)  # at least LTC and one sh run
        self.assertEqual(run.gpu_time_budget(dict(full, gpu_budget_s=300.0), 100.0), 300.0)
        self.assertEqual(run.gpu_time_budget(dict(run.QUICK_SETTINGS), 1000.0), run.QUICK_SETTINGS["gpu_budget_s"])
        self.assertIsNone(run.gpu_time_budget({"gpu_budget_s": None, "total_budget_s": None}, 10.0))


if __name__ == "__main__":
    unittest.main(verbosity=2)
