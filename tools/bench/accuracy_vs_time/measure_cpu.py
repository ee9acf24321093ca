"""Section 1 of the report: CPU time per polygon integral and accuracy per order.

Runs shclip-bench-cpu (Google Benchmark JSON) and shclip-accuracy-table (a Markdown table), and
parses both into rows. The parsers are separate from the runners so that the report can be made
from saved or canned files (the ctest does that).
"""

import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import summarize_cpu_benchmark  # noqa: E402  (tools/bench/summarize_cpu_benchmark.py)

from progress import say  # noqa: E402

# The cases the report shows (the benchmark's `projection` case is not part of it).
CASES = ["cached", "uncached", "lobe_hg"]
ZHF_GUARD_LABEL = summarize_cpu_benchmark.ZHF_GUARD_LABEL
SMALL_POLYGON_LABEL = summarize_cpu_benchmark.SMALL_POLYGON_LABEL
# Accuracy targets: the largest error per order (over the region's solid angle) to stay below.
ERROR_TARGETS = {"double": 1e-10, "float": 1e-4}


def run_cpu_benchmark(binary, orders, min_time, repetitions, out_json, shapes=("triangle", "octagon")):
    """Runs shclip-bench-cpu for `orders` (list of ints) into out_json; returns the command."""
    pattern = "/(" + "|".join(CASES) + ")/(" + "|".join(shapes) + ")/"
    command = [binary, "--orders=" + ",".join(str(o) for o in orders), "--benchmark_filter=" + pattern,
               f"--benchmark_min_time={min_time}", f"--benchmark_repetitions={repetitions}",
               "--benchmark_out=" + out_json, "--benchmark_out_format=json"]
    say("CPU benchmark: " + " ".join(command))
    # The console table goes to stderr as progress (one line per benchmark).
    subprocess.run(command, check=True, stdout=sys.stderr)
    return command


def run_accuracy_table(binary, polygons, out_text):
    """Runs shclip-accuracy-table --polygons N, saving its stdout; returns the command."""
    command = [binary, "--polygons", str(polygons)]
    say("accuracy table: " + " ".join(command))
    result = subprocess.run(command, check=True, stdout=subprocess.PIPE, text=True)
    with open(out_text, "w", encoding="utf-8") as f:
        f.write(result.stdout)
    return command


def load_cpu_rows(json_path, metric="cpu_time"):
    """One dict per benchmark: shape, method, precision, case, order, coefficients, time_us_median,
    time_us_min, time_us_max (over the repetitions), repetitions, label, zhf_guard."""
    documents = list(summarize_cpu_benchmark.load([json_path]))
    medians = summarize_cpu_benchmark.collect(documents, metric)
    runs = {}
    for _, document in documents:
        for bench in document.get("benchmarks", []):
            if bench.get("error_occurred") or bench.get("run_type", "iteration") != "iteration":
                continue
            key = summarize_cpu_benchmark.parse_name(bench.get("run_name") or bench.get("name", ""))
            if key is None or metric not in bench:
                continue
            unit = summarize_cpu_benchmark.UNIT_TO_US[bench.get("time_unit", "ns")]
            runs.setdefault(key, []).append(float(bench[metric]) * unit)
    rows = []
    for key, (median, _statistic, samples, label) in medians.items():
        method, precision, case, shape, order = key
        if case not in CASES:
            continue
        values = runs.get(key, [median])
        rows.append({
            "shape": shape, "method": method, "precision": precision, "case": case, "order": order,
            "coefficients": order * order, "time_us_median": median, "time_us_min": min(values),
            "time_us_max": max(values), "repetitions": samples, "label": label or "",
            "zhf_guard": ZHF_GUARD_LABEL in (label or ""),
        })
    rows.sort(key=lambda r: (summarize_cpu_benchmark.rank(r["shape"], summarize_cpu_benchmark.SHAPE_ORDER),
                             r["method"], r["precision"], CASES.index(r["case"]), r["order"]))
    return rows


def cpu_context(json_path):
    """The benchmark's context block (date, host, CPU count, ...)."""
    for _, document in summarize_cpu_benchmark.load([json_path]):
        return document.get("context", {})
    return {}


def parse_accuracy_table(text):
    """Rows (order, method, precision, max_error, target, meets_target) from shclip-accuracy-table's
    Markdown ('| order N | legendre double | zhf double | ... |'), and its closing summary line."""
    header = None
    rows = []
    summary = ""
    for line in text.splitlines():
        line = line.strip()
        if not line.startswith("|"):
            if line and header is not None:
                summary = line
            continue
        cells = [c.strip() for c in line.strip("|").split("|")]
        if header is None:
            header = cells
            continue
        if not cells[0].isdigit():
            continue  # the |---| line
        order = int(cells[0])
        for name, cell in zip(header[1:], cells[1:]):
            if not cell:
                continue  # the series does not go this far (float stops at 20)
            method, precision = name.split()
            error = float(cell)
            rows.append({"order": order, "method": method, "precision": precision, "max_error": error,
                         "target": ERROR_TARGETS[precision], "meets_target": error <= ERROR_TARGETS[precision]})
    if header is None or not rows:
        raise ValueError("no accuracy table found (expected '| order N | legendre double | ...')")
    return rows, summary


def orders_in(rows):
    return sorted({r["order"] for r in rows})
