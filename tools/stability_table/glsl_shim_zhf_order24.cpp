// The GLSL library compiled as C++ (tests/glsl/glsl_shim_instance.inc) at its largest order (24),
// ZHF route (SHCLIP_INTEGRATOR_ZHF): the GLSL columns of the stability suite.
#define SHCLIP_MAX_ORDER 24
#define SHCLIP_INTEGRATOR_ZHF
#define SHCLIP_SHIM_NAMESPACE stability_glsl_zhf
#include "glsl_shim_instance.inc"
