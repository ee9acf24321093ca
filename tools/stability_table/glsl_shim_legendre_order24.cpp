// The GLSL library compiled as C++ (tests/glsl/glsl_shim_instance.inc) at its largest order (24,
// the generated tables' limit), default (Legendre) route: the GLSL columns of the stability suite.
#define SHCLIP_MAX_ORDER 24
#define SHCLIP_SHIM_NAMESPACE stability_glsl_legendre
#include "glsl_shim_instance.inc"
