"""Section 3 of the report: the effects a scene calls for (issue 7), time per frame with and without.

The method sweep (measure_gpu) times plain polygon-light scenes; a scene whose feature set
(`shclip-render --features SCENE`, host/features/README.md) has an effect in EFFECTS is left out of
it and measured here instead: the scene as it is and the same scene with that effect removed (the
glTF rewritten without the effect's extension, in a temporary file), each with sh-legendre at
ORDER, SIZE and FRAMES, the shader cache disabled as in the sweep. The ratio with / without is
what the effect costs per frame; the scene without it runs the plan without the effect's code and
pass (host/features: no ray-march pass, no medium code without a medium).

Shadows are a render option, not an extension (`shclip-render --shadows on|off`): a scene with
the `shadows` feature stays in the sweep (which renders it with `--shadows off`, as its references
are unshadowed) and is also measured here, with `--shadows on` (the control variates: the SH
integral plus the occluded residual's Monte Carlo estimate, traced against the scene's BVH in the
lighting shader) against `--shadows off` (the plan without the visibility code).

The effect-capable build against a build without the effects (measure_builds): the diffuse-only
quad-light scene through shclip-render and through shclip-render-polygon-lights (the same tool
built with SHCLIP_RENDER_EFFECTS=0: the OpenGL renderer's effect buffers, passes, uniforms and
checks compiled out, host/render/gl_deferred_renderer.cpp), runs alternated, BUILD_REPEATS of each,
BUILD_FRAMES frames at BUILD_SIZE. The ratio of the two medians says what being able to draw the
effects costs a scene that calls for none (issue 7: it should be 1).
"""

import json
import os
import statistics
import subprocess

import measure_gpu
from progress import say

ORDER = 6
SIZE = "160x90"
FRAMES = 3
METHOD = "sh-legendre"
# measure_builds: larger and longer than the effect rows (the two builds differ by little, if at all).
BUILD_SCENE = "diffuse_quad.gltf"
BUILD_SIZE = "320x180"
BUILD_FRAMES = 20
BUILD_REPEATS = 5


def strip_medium(document):
    """The glTF document without its SHCLIP_medium (the file-level extension)."""
    extensions = dict(document.get("extensions", {}))
    extensions.pop("SHCLIP_medium", None)
    stripped = dict(document)
    if extensions:
        stripped["extensions"] = extensions
    else:
        stripped.pop("extensions", None)
    for key in ("extensionsUsed", "extensionsRequired"):
        if key in stripped:
            stripped[key] = [name for name in stripped[key] if name != "SHCLIP_medium"]
    return stripped


def strip_portals(document):
    """The glTF document without its portals (the SHCLIP_portal node extensions): the nodes stay,
    so the scene keeps its meshes and camera and is lit by nothing else the portals light."""
    stripped = dict(document)
    nodes = []
    for node in document.get("nodes", []):
        node = dict(node)
        extensions = dict(node.get("extensions", {}))
        extensions.pop("SHCLIP_portal", None)
        if extensions:
            node["extensions"] = extensions
        else:
            node.pop("extensions", None)
        nodes.append(node)
    stripped["nodes"] = nodes
    for key in ("extensionsUsed", "extensionsRequired"):
        if key in stripped:
            stripped[key] = [name for name in stripped[key] if name != "SHCLIP_portal"]
    return stripped


def strip_emission(document):
    """The glTF document without its lights' emission profiles (SHCLIP_polygon_light.emission):
    the lights stay, with uniform emission."""
    stripped = dict(document)
    nodes = []
    for node in document.get("nodes", []):
        light = node.get("extensions", {}).get("SHCLIP_polygon_light")
        if light is not None and "emission" in light:
            light = {key: value for key, value in light.items() if key != "emission"}
            node = dict(node, extensions=dict(node["extensions"], SHCLIP_polygon_light=light))
        nodes.append(node)
    stripped["nodes"] = nodes
    return stripped


def with_absolute_references(document, scene_directory):
    """The document with its relative file references (buffer and image URIs, the portals'
    environment maps) made absolute against scene_directory, so that a copy written elsewhere
    (the stripped scenes, in the work directory) loads the same files."""
    def absolute(path):
        if not isinstance(path, str) or path.startswith("data:") or os.path.isabs(path):
            return path
        return os.path.normpath(os.path.join(os.path.abspath(scene_directory), path))
    result = dict(document)
    for key in ("buffers", "images"):
        if key in document:
            result[key] = [dict(item, uri=absolute(item["uri"])) if "uri" in item else item for item in document[key]]
    nodes = []
    for node in document.get("nodes", []):
        portal = node.get("extensions", {}).get("SHCLIP_portal")
        if portal is not None and "environment" in portal:
            portal = dict(portal, environment=absolute(portal["environment"]))
            node = dict(node, extensions=dict(node["extensions"], SHCLIP_portal=portal))
        nodes.append(node)
    if "nodes" in document:
        result["nodes"] = nodes
    return result


# The effects measured here that a scene carries in its glTF: feature name -> how to remove it.
EFFECTS = {"medium": strip_medium, "portals": strip_portals, "emitters": strip_emission}
# The effects that are a render option: measured with the option on and off, the scene unchanged.
OPTION_EFFECTS = {"shadows"}


def scene_features(renderer, scene):
    """The feature names shclip-render prints for the scene, or None if it fails."""
    try:
        completed = subprocess.run([renderer, "--features", scene], stdout=subprocess.PIPE,
                                   stderr=subprocess.STDOUT, text=True, timeout=120)
    except (OSError, subprocess.TimeoutExpired):
        return None
    if completed.returncode != 0:
        return None
    return [line.strip() for line in completed.stdout.splitlines() if line.strip()]


def split_scenes(renderer, scenes):
    """(plain scenes for the method sweep, [(scene, effect)] for this section). A scene with an
    effect of EFFECTS leaves the sweep; a scene with shadows is timed with them on and off too,
    whether or not it stays in the sweep (the combined scene: shadows in a medium and through a
    portal). A scene whose features cannot be read stays in the sweep (which reports its
    failure)."""
    plain, effects = [], []
    for scene in scenes:
        features = scene_features(renderer, scene) or []
        present = [name for name in EFFECTS if name in features]
        effects += [(scene, name) for name in present]
        if not present:
            plain.append(scene)
        effects += [(scene, name) for name in sorted(OPTION_EFFECTS) if name in features]
    return plain, effects


def measure(renderer, scene_effects, work_dir, budget_s=None):
    """{"measured", "reason", "rows": [{"scene", "effect", "order", "size", "frames", "with",
    "without", "ratio"}]} where "with" and "without" are measure_gpu.run_renderer records."""
    if not measure_gpu.executable(renderer):
        return {"measured": False, "reason": f"no renderer at {renderer}", "rows": []}
    rows = []
    spent = 0.0
    for scene, effect in scene_effects:
        row = {"scene": os.path.basename(scene), "effect": effect, "order": ORDER, "size": SIZE, "frames": FRAMES}
        if budget_s is not None and spent > budget_s:
            row["with"] = row["without"] = measure_gpu.skipped(scene, METHOD, ORDER, SIZE, FRAMES)
            rows.append(row)
            continue
        if effect in OPTION_EFFECTS:
            stripped, shadows = scene, True  # the same file, the option off for "without"
        else:
            with open(scene, encoding="utf-8") as f:
                document = json.load(f)
            stripped, shadows = os.path.join(work_dir, f"without_{effect}_" + os.path.basename(scene)), False
            with open(stripped, "w", encoding="utf-8") as f:
                json.dump(with_absolute_references(EFFECTS[effect](document), os.path.dirname(scene)), f)
        say(f"effects: {os.path.basename(scene)} with and without {effect}")
        row["with"] = measure_gpu.run_renderer(renderer, scene, METHOD, ORDER, SIZE, FRAMES,
                                               os.path.join(work_dir, "effect_with.exr"), shadows=shadows)
        row["without"] = measure_gpu.run_renderer(renderer, stripped, METHOD, ORDER, SIZE, FRAMES,
                                                  os.path.join(work_dir, "effect_without.exr"))
        spent += row["with"].get("wall_s", 0) + row["without"].get("wall_s", 0)
        if row["with"].get("ok") and row["without"].get("ok") and row["without"]["frame_ms_median"] > 0:
            row["ratio"] = row["with"]["frame_ms_median"] / row["without"]["frame_ms_median"]
        rows.append(row)
    return {"measured": bool(rows), "reason": "" if rows else "no asset scene has an effect", "rows": rows}


def measure_builds(renderer, polygon_lights_renderer, scene, work_dir, repeats=BUILD_REPEATS):
    """{"measured", "reason", "scene", "method", "order", "size", "frames", "with", "without",
    "ratio"}: the scene through both builds, runs alternated (with, without, with, ...); "with" and
    "without" hold each build's runs (measure_gpu.run_renderer records) and the median of their
    per-run median frame times ("frame_ms_median"); ratio = with / without."""
    result = {"measured": False, "reason": "", "scene": os.path.basename(scene), "method": METHOD, "order": ORDER,
              "size": BUILD_SIZE, "frames": BUILD_FRAMES, "repeats": repeats}
    for binary in (renderer, polygon_lights_renderer):
        if not measure_gpu.executable(binary):
            return dict(result, reason=f"no renderer at {binary}")
    if not os.path.isfile(scene):
        return dict(result, reason=f"no scene {scene}")
    runs = {"with": [], "without": []}
    for repeat in range(repeats):
        for key, binary in (("with", renderer), ("without", polygon_lights_renderer)):
            say(f"effects: {os.path.basename(scene)} through {os.path.basename(binary)} ({repeat + 1} of {repeats})")
            record = measure_gpu.run_renderer(binary, scene, METHOD, ORDER, BUILD_SIZE, BUILD_FRAMES,
                                              os.path.join(work_dir, f"build_{key}.exr"))
            if not record.get("ok"):
                return dict(result, reason=f"{os.path.basename(binary)} failed: {record.get('reason', '?')}")
            runs[key].append(record)
    for key in runs:
        result[key] = {"runs": runs[key], "frame_ms_median": statistics.median([r["frame_ms_median"] for r in runs[key]]),
                       "device": runs[key][0].get("device", "")}
    if result["without"]["frame_ms_median"] > 0:
        result["ratio"] = result["with"]["frame_ms_median"] / result["without"]["frame_ms_median"]
    result["measured"] = True
    return result
