#!/usr/bin/env python3
"""Summarise shclip-bench-cpu results as Markdown tables (and optionally a CSV).

Reads Google Benchmark JSON (from --benchmark_format=json on stdout, or --benchmark_out=FILE with
--benchmark_out_format=json). Benchmarks named

    BM_Integrate/<method>/<precision>/<case>/<shape>/<order>

give one table per shape: rows = order, columns = method/precision/case, cells = the median time
per integral in microseconds (CPU time unless --metric=real_time). With --benchmark_repetitions=N the
"median" aggregate is used; without aggregates, the median of the individual runs (one per
repetition) is used. Other benchmarks, and runs that reported an error, are skipped. A cell marked
'*' timed the small-polygon rule instead of the boundary formulas, and '+' the Legendre method
that the ZHF guard substitutes above max_stable_order (the run's label says so).

Examples:
    shclip-bench-cpu --benchmark_repetitions=5 --benchmark_out=cpu.json --benchmark_out_format=json
    summarize_cpu_benchmark.py cpu.json --csv cpu.csv
    shclip-bench-cpu --orders=quick --benchmark_format=json | summarize_cpu_benchmark.py -
"""

import argparse
import csv
import json
import re
import signal
import statistics
import sys

UNIT_TO_US = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}
METHOD_ORDER = ["legendre", "zhf"]
PRECISION_ORDER = ["double", "float"]
CASE_ORDER = ["cached", "uncached", "projection", "lobe_hg"]
SHAPE_ORDER = ["triangle", "octagon"]
# The label shclip-bench-cpu gives a run in which the small-polygon rule replaced the boundary route.
SMALL_POLYGON_LABEL = "small-polygon rule"
# The label of a run in which the library's ZHF guard replaced ZHF by Legendre (public functions).
ZHF_GUARD_LABEL = "ZHF guard: Legendre"


def rank(value, preferred):
    """Sort key: the preferred values first, in their order, then the rest alphabetically."""
    return (preferred.index(value), "") if value in preferred else (len(preferred), value)


def parse_name(name):
    """(method, precision, case, shape, order) from a benchmark name, or None."""
    # Drop Google Benchmark's own suffixes ("/min_time:0.1", "/repeats:5", "/real_time", ...).
    parts = [p for p in name.split("/") if ":" not in p and p not in ("real_time", "manual_time")]
    if len(parts) != 6 or parts[0] != "BM_Integrate":
        return None
    order = re.sub(r"_(mean|median|stddev|cv)$", "", parts[5])
    if not order.isdigit():
        return None
    return parts[1], parts[2], parts[3], parts[4], int(order)


def load(paths):
    """Yields (source, document) for every JSON input ('-' reads stdin)."""
    for path in paths:
        if path == "-":
            text = sys.stdin.read()
        else:
            with open(path, encoding="utf-8") as f:
                text = f.read()
        # Tolerate console text before the JSON document (e.g. stderr merged into stdout).
        start = text.find("{")
        if start < 0:
            raise SystemExit(f"{path}: no JSON document found")
        try:
            yield path, json.loads(text[start:])
        except json.JSONDecodeError as error:
            raise SystemExit(f"{path}: not valid JSON: {error}") from None


def collect(documents, metric):
    """{key: {"median": [...], "runs": [...]}} with times in microseconds."""
    results = {}
    for path, document in documents:
        for bench in document.get("benchmarks", []):
            if bench.get("error_occurred"):
                continue
            key = parse_name(bench.get("run_name") or bench.get("name", ""))
            if key is None:
                continue
            unit = bench.get("time_unit", "ns")
            if unit not in UNIT_TO_US or metric not in bench:
                raise SystemExit(f"{path}: {bench.get('name')}: no {metric} in a known unit")
            value = float(bench[metric]) * UNIT_TO_US[unit]
            entry = results.setdefault(key, {"median": [], "runs": [], "repetitions": 0, "label": ""})
            entry["label"] = entry["label"] or bench.get("label", "")
            run_type = bench.get("run_type", "iteration")
            if run_type == "aggregate":
                if bench.get("aggregate_name") == "median":
                    entry["median"].append(value)
                    entry["repetitions"] += int(bench.get("repetitions", 1))
            else:
                entry["runs"].append(value)
    summary = {}
    for key, entry in results.items():
        if entry["median"]:
            # Several files with the same benchmark: the median of their medians.
            summary[key] = (statistics.median(entry["median"]), "median", entry["repetitions"], entry["label"])
        elif entry["runs"]:
            statistic = "median" if len(entry["runs"]) > 1 else "single run"
            summary[key] = (statistics.median(entry["runs"]), statistic, len(entry["runs"]), entry["label"])
    return summary


def format_us(value):
    if value >= 100:
        return f"{value:.0f}"
    if value >= 10:
        return f"{value:.1f}"
    if value >= 1:
        return f"{value:.2f}"
    return f"{value:.3f}"


def markdown_tables(summary):
    lines = []
    shapes = sorted({key[3] for key in summary}, key=lambda s: rank(s, SHAPE_ORDER))
    for shape in shapes:
        keys = [key for key in summary if key[3] == shape]
        columns = sorted({key[:3] for key in keys},
                         key=lambda c: (rank(c[0], METHOD_ORDER), rank(c[1], PRECISION_ORDER),
                                        rank(c[2], CASE_ORDER)))
        orders = sorted({key[4] for key in keys})
        lines.append(f"### {shape}: median time per integral (us)")
        lines.append("")
        lines.append("| order | " + " | ".join("/".join(c) for c in columns) + " |")
        lines.append("|---:|" + "---:|" * len(columns))
        for order in orders:
            cells = []
            for column in columns:
                result = summary.get(column + (shape, order))
                if result is None:
                    cells.append("-")
                else:
                    cells.append(format_us(result[0]) + ("*" if SMALL_POLYGON_LABEL in result[3] else "")
                                 + ("+" if ZHF_GUARD_LABEL in result[3] else ""))
            lines.append(f"| {order} | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def context_line(documents):
    for _, document in documents:
        context = document.get("context", {})
        if context:
            mhz = context.get("mhz_per_cpu")
            cpus = context.get("num_cpus")
            build = context.get("library_build_type")
            parts = [context.get("host_name", "?"), f"{cpus} x {mhz} MHz" if cpus and mhz else None,
                     context.get("date"), f"libbenchmark built as {build}" if build else None]
            orders = context.get("shclip_orders")
            if orders:
                parts.append(f"orders {orders}")
            return "Run: " + ", ".join(p for p in parts if p)
    return None


def write_csv(path, summary):
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f)
        writer.writerow(["shape", "method", "precision", "case", "order", "time_us", "statistic", "samples",
                         "label"])
        for key in sorted(summary, key=lambda k: (rank(k[3], SHAPE_ORDER), rank(k[0], METHOD_ORDER),
                                                  rank(k[1], PRECISION_ORDER), rank(k[2], CASE_ORDER),
                                                  k[4])):
            value, statistic, samples, label = summary[key]
            method, precision, case, shape, order = key
            writer.writerow([shape, method, precision, case, order, f"{value:.6g}", statistic, samples, label])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("inputs", nargs="+", metavar="JSON", help="Google Benchmark JSON file(s); '-' for stdin")
    parser.add_argument("--csv", metavar="FILE", help="also write the medians as CSV (one row per benchmark)")
    parser.add_argument("--metric", choices=["cpu_time", "real_time"], default="cpu_time",
                        help="which time to summarise (default: cpu_time, the less sensitive to other "
                             "processes on a busy machine; the benchmarks are single-threaded)")
    parser.add_argument("--filter", metavar="REGEX",
                        help="keep only benchmarks whose method/precision/case/shape matches (re.search)")
    args = parser.parse_args()

    documents = list(load(args.inputs))
    summary = collect(documents, args.metric)
    if args.filter:
        pattern = re.compile(args.filter)
        summary = {k: v for k, v in summary.items() if pattern.search("/".join(k[:4]))}
    if not summary:
        raise SystemExit("no BM_Integrate/<method>/<precision>/<case>/<shape>/<order> results found")

    line = context_line(documents)
    if line:
        print(line)
        print()
    statistics_used = sorted({v[1] for v in summary.values()})
    print(f"Times: {args.metric}, microseconds per integral; statistic: {', '.join(statistics_used)}.")
    print()
    print(markdown_tables(summary))
    if any(SMALL_POLYGON_LABEL in v[3] for v in summary.values()):
        print("\\* the small-polygon rule (cubature), not the boundary formulas, was timed.")
        print()
    if any(ZHF_GUARD_LABEL in v[3] for v in summary.values()):
        print("\\+ the public function's ZHF guard used Legendre at this order (max_stable_order).")
        print()
    if args.csv:
        write_csv(args.csv, summary)
        print(f"CSV written to {args.csv}", file=sys.stderr)


if __name__ == "__main__":
    if hasattr(signal, "SIGPIPE"):
        signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # quiet when piped into head
    main()
