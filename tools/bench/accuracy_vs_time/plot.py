"""The report's charts (matplotlib, Agg backend: no display needed). Only this module imports
matplotlib; without it the report is still written, with the charts listed as not drawn."""

import math

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    MATPLOTLIB_ERROR = None
except ImportError as error:  # the report says so; install python3-matplotlib
    plt = None
    MATPLOTLIB_ERROR = f"matplotlib is not installed ({error})"

COLORS = {("legendre", "double"): "tab:blue", ("legendre", "float"): "tab:cyan",
          ("zhf", "double"): "tab:red", ("zhf", "float"): "tab:orange"}
CASE_STYLES = {"cached": "-", "uncached": "--", "lobe_hg": ":"}
METHOD_COLORS = {"sh": "tab:red", "sh-legendre": "tab:blue", "ltc": "black", "arvo": "tab:green"}
# Errors of exactly zero cannot be drawn on a log axis: they are drawn at this floor.
ERROR_FLOOR = 1e-17


def available():
    return plt is not None


def cpu_time_chart(rows, path):
    """(a) time per integral vs N^2, log-log, one subplot per shape, one line per
    method/precision/case; runs where the ZHF guard substituted Legendre are drawn as crosses and
    not joined to the ZHF line; a dashed line of slope 1 (linear in N^2)."""
    shapes = sorted({r["shape"] for r in rows}, key=lambda s: ["triangle", "octagon"].index(s)
                    if s in ("triangle", "octagon") else 9)
    figure, axes = plt.subplots(1, len(shapes), figsize=(7 * len(shapes), 7), squeeze=False)
    for axis, shape in zip(axes[0], shapes):
        series = {}
        for r in rows:
            if r["shape"] == shape:
                series.setdefault((r["method"], r["precision"], r["case"]), []).append(r)
        guard_drawn = False
        for (method, precision, case), members in sorted(series.items()):
            members.sort(key=lambda r: r["coefficients"])
            color = COLORS.get((method, precision), "gray")
            own = [r for r in members if not r["zhf_guard"]]
            guarded = [r for r in members if r["zhf_guard"]]
            if own:
                x = [r["coefficients"] for r in own]
                y = [r["time_us_median"] for r in own]
                low = [r["time_us_median"] - r["time_us_min"] for r in own]
                high = [r["time_us_max"] - r["time_us_median"] for r in own]
                axis.errorbar(x, y, yerr=[low, high], color=color, linestyle=CASE_STYLES.get(case, "-"),
                              marker="o", markersize=3, capsize=2, label=f"{method} {precision} {case}")
            if guarded:
                axis.plot([r["coefficients"] for r in guarded], [r["time_us_median"] for r in guarded],
                          linestyle="none", marker="x", markersize=6, color=color,
                          label="ZHF guard: Legendre (public API substituted)" if not guard_drawn else None)
                guard_drawn = True
        # Slope-1 reference through the geometric middle of the data.
        xs = [r["coefficients"] for r in rows if r["shape"] == shape]
        ys = [r["time_us_median"] for r in rows if r["shape"] == shape]
        if xs:
            x0, x1 = min(xs), max(xs)
            if x1 == x0:
                x0, x1 = x0 / 2, x0 * 2
            y_mid = math.exp(sum(math.log(y) for y in ys) / len(ys))
            x_mid = math.sqrt(x0 * x1)
            axis.plot([x0, x1], [y_mid * x0 / x_mid, y_mid * x1 / x_mid], color="gray", linestyle="--",
                      linewidth=1, label="slope 1 (linear in N^2)")
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xlabel("SH coefficients N^2")
        axis.set_ylabel("time per integral (us, CPU, median; bars: min-max)")
        axis.set_title(f"one integral over a {shape}, single thread")
        axis.grid(True, which="both", alpha=0.3)
    # One legend for both panels, below them (the series are the same in each).
    handles, labels = axes[0][0].get_legend_handles_labels()
    for axis in axes[0][1:]:
        for handle, label in zip(*axis.get_legend_handles_labels()):
            if label not in labels:
                handles.append(handle)
                labels.append(label)
    figure.legend(handles, labels, loc="lower center", ncol=4, fontsize=8, frameon=False)
    figure.tight_layout(rect=(0, 0.16, 1, 1))
    figure.savefig(path, dpi=100)
    plt.close(figure)


def error_chart(rows, path):
    """(b) max error vs order, log-y, one line per integrator and precision, targets as lines."""
    figure, axis = plt.subplots(figsize=(8, 6))
    series = {}
    for r in rows:
        series.setdefault((r["method"], r["precision"]), []).append(r)
    for (method, precision), members in sorted(series.items()):
        members.sort(key=lambda r: r["order"])
        axis.plot([r["order"] for r in members], [max(r["max_error"], ERROR_FLOOR) for r in members],
                  marker="o", markersize=3, color=COLORS.get((method, precision), "gray"),
                  label=f"{method} {precision}")
    axis.axhline(1e-10, color="black", linestyle="--", linewidth=1, label="target 1e-10 (double)")
    axis.axhline(1e-4, color="dimgray", linestyle=":", linewidth=1.5, label="target 1e-4 (float)")
    axis.set_yscale("log")
    axis.set_xlabel("order N (bands l < N)")
    axis.set_ylabel("max error vs ground truth (over the region's solid angle)")
    axis.set_title("accuracy per order")
    axis.grid(True, which="both", alpha=0.3)
    axis.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


def pareto_chart(runs, path, title, time_label):
    """Error (RMSE) vs frame time, one point per method and order; LTC and Arvo as reference
    points (Arvo's error against the Phong reference of its own BRDF, the others' against GGX);
    the SH methods joined in order of increasing order."""
    figure, axis = plt.subplots(figsize=(8, 6))
    for method in ("sh", "sh-legendre"):
        members = sorted((r for r in runs if r["method"] == method and r.get("rmse") is not None),
                         key=lambda r: r["order"])
        if not members:
            continue
        x = [r["frame_ms_median"] for r in members]
        y = [max(r["rmse"], ERROR_FLOOR) for r in members]
        xerr = [[r["frame_ms_median"] - r["frame_ms_min"] for r in members],
                [r["frame_ms_max"] - r["frame_ms_median"] for r in members]]
        axis.errorbar(x, y, xerr=xerr, color=METHOD_COLORS[method], marker="o", markersize=4, capsize=2,
                      label=method)
        for r, xi, yi in zip(members, x, y):
            axis.annotate(str(r["order"]), (xi, yi), textcoords="offset points", xytext=(4, 4), fontsize=7,
                          color=METHOD_COLORS[method])
    for r in runs:  # LTC's time and error as guides: left of / below them SH beats LTC
        if r["method"] == "ltc" and r.get("rmse") is not None:
            axis.axvline(r["frame_ms_median"], color="black", linestyle=":", linewidth=0.8)
            axis.axhline(max(r["rmse"], ERROR_FLOOR), color="black", linestyle=":", linewidth=0.8)
    for method, marker in (("ltc", "s"), ("arvo", "D")):
        for r in runs:
            if r["method"] == method and r.get("rmse") is not None:
                spread = [[r["frame_ms_median"] - r["frame_ms_min"]], [r["frame_ms_max"] - r["frame_ms_median"]]]
                axis.errorbar([r["frame_ms_median"]], [max(r["rmse"], ERROR_FLOOR)], xerr=spread,
                              color=METHOD_COLORS[method], marker=marker, markersize=8, capsize=2,
                              linestyle="none",
                              label="LTC" if method == "ltc" else "Arvo (RMSE vs the Phong reference: its BRDF)")
    axis.set_xscale("log")
    axis.set_yscale("log")
    axis.set_xlabel(time_label)
    axis.set_ylabel("RMSE vs the scene's exact reference (GGX; Arvo: Phong)")
    axis.set_title(title)
    axis.grid(True, which="both", alpha=0.3)
    axis.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)
