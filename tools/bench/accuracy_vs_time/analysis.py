"""Section 3 of the report: what SH costs against LTC, computed from the GPU runs.

Every comparison is within one scene and one image size, against that scene's LTC run at the same
size, as a ratio (SH time / LTC time) since absolute times on a shared machine are noisy.
"""

# The aim from the issue: `sh` at order 5 within 1.5x of LTC's frame time at lower error than LTC.
AIM_ORDER = 5
AIM_TIME_RATIO = 1.5
# For roughness >= 0.5: the SH order matching LTC's error at no more than 1.2x LTC's time
# (measure_gpu.ROUGHNESS_RANGES's "0.5:" is roughness >= 0.5).
ROUGH_TIME_RATIO = 1.2
ROUGH_RANGE = "0.5:"


def ms(value):
    """A frame time in milliseconds, with a sensible number of digits."""
    return f"{value:.0f} ms" if value >= 100 else f"{value:.1f} ms" if value >= 10 else f"{value:.2f} ms"


def successful(runs):
    return [r for r in runs if r.get("ok")]


def groups(runs):
    """{(scene, size): [runs]} of the successful runs, in first-seen order."""
    result = {}
    for run in successful(runs):
        result.setdefault((run["scene"], run["size"]), []).append(run)
    return result


def find(runs, method, order=None):
    for run in runs:
        if run["method"] == method and (order is None or run["order"] == order):
            return run
    return None


def time_ratio(run, ltc):
    if run is None or ltc is None or not ltc["frame_ms_median"]:
        return None
    return run["frame_ms_median"] / ltc["frame_ms_median"]


def with_ratios(runs):
    """Copies of the successful runs with `ltc_time_ratio` (same scene and size)."""
    result = []
    for (_scene, _size), members in groups(runs).items():
        ltc = find(members, "ltc")
        for run in members:
            result.append(dict(run, ltc_time_ratio=time_ratio(run, ltc)))
    return result


def answer_questions(ltc, sh_runs, rmse_of):
    """The two questions for one comparison, with the errors rmse_of(run) (None: not measured):
    {at_ltc_time, to_ltc_error (texts), reaching (the lowest-order run with error <= LTC's, or
    None), has_error}. Times are the runs' frame times."""
    ltc_rmse = rmse_of(ltc)
    has_error = ltc_rmse is not None and all(rmse_of(r) is not None for r in sh_runs)
    result = {"has_error": has_error, "reaching": None}
    # Q1: at LTC's frame time, which order (the highest whose time is <= LTC's) and what error?
    affordable = [r for r in sh_runs if r["frame_ms_median"] <= ltc["frame_ms_median"]]
    if affordable:
        best = max(affordable, key=lambda r: r["order"])
        error = f", RMSE {rmse_of(best):.3g} (LTC {ltc_rmse:.3g})" if has_error else ""
        result["at_ltc_time"] = (f"order {best['order']}: {ms(best['frame_ms_median'])} = "
                                 f"{time_ratio(best, ltc):.2f}x LTC{error}")
    else:
        cheapest = sh_runs[0]
        error = f" (RMSE {rmse_of(cheapest):.3g}, LTC {ltc_rmse:.3g})" if has_error else ""
        result["at_ltc_time"] = (f"none: the cheapest measured, order {cheapest['order']}, takes "
                                 f"{ms(cheapest['frame_ms_median'])} = {time_ratio(cheapest, ltc):.2f}x LTC"
                                 f"{error}")
    # Q2: to reach LTC's error, what does SH cost (the lowest order with RMSE <= LTC's)?
    if not has_error:
        result["to_ltc_error"] = "not measured (no RMSE: the reference render failed)"
    else:
        reaching = [r for r in sh_runs if rmse_of(r) <= ltc_rmse]
        if reaching:
            first = reaching[0]
            result["reaching"] = first
            result["to_ltc_error"] = (f"order {first['order']} (RMSE {rmse_of(first):.3g} <= {ltc_rmse:.3g}): "
                                      f"{ms(first['frame_ms_median'])} = {time_ratio(first, ltc):.2f}x LTC")
        else:
            result["to_ltc_error"] = (f"not reached up to order {sh_runs[-1]['order']} (best RMSE "
                                      f"{min(rmse_of(r) for r in sh_runs):.3g} > LTC {ltc_rmse:.3g})")
    return result


def whole_frame_rmse(run):
    return run.get("rmse")


def answers(runs, method="sh"):
    """Per (scene, size) with an LTC run: the answers to the two questions and the aim.
    Each entry: scene, size, ltc_ms, ltc_rmse, at_ltc_time (text), to_ltc_error (text),
    aim (met / not met / not measured) and aim_detail."""
    results = []
    for (scene, size), members in groups(runs).items():
        ltc = find(members, "ltc")
        sh_runs = sorted((r for r in members if r["method"] == method), key=lambda r: r["order"])
        entry = {"scene": scene, "size": size, "method": method,
                 "ltc_ms": ltc["frame_ms_median"] if ltc else None, "ltc_rmse": ltc.get("rmse") if ltc else None}
        if ltc is None or not sh_runs:
            entry.update(at_ltc_time="not measured (no LTC run)" if ltc is None else f"not measured (no {method} run)",
                         to_ltc_error="not measured", aim="not measured",
                         aim_detail="no LTC run" if ltc is None else f"no {method} run")
            results.append(entry)
            continue
        questions = answer_questions(ltc, sh_runs, whole_frame_rmse)
        entry.update(at_ltc_time=questions["at_ltc_time"], to_ltc_error=questions["to_ltc_error"])
        # The aim: order 5 within 1.5x LTC's time at lower error than LTC.
        aim_run = find(sh_runs, method, AIM_ORDER)
        if aim_run is None:
            entry.update(aim="not measured", aim_detail=f"no order-{AIM_ORDER} run")
        elif not questions["has_error"]:
            ratio = time_ratio(aim_run, ltc)
            entry.update(aim="not measured", aim_detail=f"time {ratio:.2f}x LTC; no RMSE at this size")
        else:
            ratio = time_ratio(aim_run, ltc)
            fast = ratio <= AIM_TIME_RATIO
            accurate = aim_run["rmse"] < ltc["rmse"]
            entry.update(aim="met" if fast and accurate else "not met",
                         aim_detail=(f"time {ratio:.2f}x LTC ({'<=' if fast else '>'} {AIM_TIME_RATIO}x), RMSE "
                                     f"{aim_run['rmse']:.3g} {'<' if accurate else '>='} LTC {ltc['rmse']:.3g}"))
        results.append(entry)
    return results


def range_rmse(range_text):
    """rmse_of for one roughness range: the run's RMSE over that range's surface pixels, or None."""
    def rmse_of(run):
        error = (run.get("range_errors") or {}).get(range_text)
        return None if error is None else error["rmse"]
    return rmse_of


def range_answers(runs, method="sh"):
    """Per (scene, size, roughness range) that the scene's LTC run has an error for: the two
    questions with the errors over the range's surface pixels (the times are the whole frame's:
    a frame shades every range at once), and for the range ROUGH_RANGE the aim "the order that
    matches LTC's error at no more than ROUGH_TIME_RATIO x LTC's time".
    Each entry: scene, size, method, range, pixels, ltc_ms, ltc_rmse, at_ltc_time, to_ltc_error,
    and for ROUGH_RANGE rough_aim (met / not met / not measured) and rough_aim_detail."""
    results = []
    for (scene, size), members in groups(runs).items():
        ltc = find(members, "ltc")
        sh_runs = sorted((r for r in members if r["method"] == method), key=lambda r: r["order"])
        if ltc is None or not sh_runs:
            continue
        for range_text, error in (ltc.get("range_errors") or {}).items():
            rmse_of = range_rmse(range_text)
            questions = answer_questions(ltc, sh_runs, rmse_of)
            entry = {"scene": scene, "size": size, "method": method, "range": range_text,
                     "pixels": error.get("pixels"), "ltc_ms": ltc["frame_ms_median"], "ltc_rmse": error["rmse"],
                     "at_ltc_time": questions["at_ltc_time"], "to_ltc_error": questions["to_ltc_error"]}
            if range_text == ROUGH_RANGE:
                reaching = questions["reaching"]
                if not questions["has_error"]:
                    entry.update(rough_aim="not measured", rough_aim_detail="no error for this range in every run")
                elif reaching is None:
                    entry.update(rough_aim="not met", rough_aim_detail=(
                        f"no order up to {sh_runs[-1]['order']} reaches LTC's RMSE {error['rmse']:.3g} "
                        f"(best {min(rmse_of(r) for r in sh_runs):.3g})"))
                else:
                    ratio = time_ratio(reaching, ltc)
                    entry.update(rough_aim="met" if ratio <= ROUGH_TIME_RATIO else "not met", rough_aim_detail=(
                        f"order {reaching['order']} reaches LTC's RMSE ({rmse_of(reaching):.3g} <= "
                        f"{error['rmse']:.3g}) at {ms(reaching['frame_ms_median'])} = {ratio:.2f}x LTC's "
                        f"{ms(ltc['frame_ms_median'])} ({'<=' if ratio <= ROUGH_TIME_RATIO else '>'} "
                        f"{ROUGH_TIME_RATIO}x)"))
            results.append(entry)
    return results


def borrow_errors(runs, error_size):
    """Copies of the runs where a run at another size than error_size (the 720p timing runs) takes
    the RMSE and max error of the same scene, method and order at error_size, with `error_from`
    naming the size the error was measured at."""
    errors = {(r["scene"], r["method"], r["order"]): r for r in successful(runs)
              if r["size"] == error_size and r.get("rmse") is not None}
    result = []
    for run in runs:
        run = dict(run)
        if run.get("rmse") is not None:
            run["error_from"] = run["size"]
        else:
            source = errors.get((run["scene"], run["method"], run["order"]))
            if source is not None:
                run.update(rmse=source["rmse"], max_error=source["max_error"], error_from=error_size)
                if source.get("range_errors"):
                    run["range_errors"] = source["range_errors"]
        result.append(run)
    return result
