"""Which exact CPU reference each GPU method of shclip-render is compared with, and the command
that renders it (shclip-render-reference). Shared by tools/compare_methods/compare_methods.py and
the accuracy-vs-time benchmark (tools/bench/accuracy_vs_time/measure_gpu.py), so that both compare
every method with the reference of its own BRDF:

  - `arvo` integrates Lambert + a normalised Phong lobe (Arvo 1995): the Phong reference
    (shclip-render-reference --brdf phong, the material's integer Phong exponent);
  - every other method (sh, sh-legendre, ltc, mc) the shared Lambert + GGX BRDF: the GGX reference
    (--brdf ggx).
"""

BRDFS = ("ggx", "phong")
PHONG_METHODS = ("arvo",)


def reference_brdf(method):
    """'phong' for the methods whose BRDF is Phong (arvo), 'ggx' for the others."""
    return "phong" if method in PHONG_METHODS else "ggx"


def reference_command(render_reference, scene, size, brdf, out_exr, png=None, quiet=False):
    """The shclip-render-reference command line for one reference image."""
    if brdf not in BRDFS:
        raise ValueError(f"unknown reference BRDF '{brdf}' ({', '.join(BRDFS)})")
    command = [render_reference, scene, "--size", size, "--brdf", brdf, "--out", out_exr]
    if png:
        command += ["--png", png]
    if quiet:
        command.append("--quiet")
    return command
