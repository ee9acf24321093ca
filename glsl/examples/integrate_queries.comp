// shclip example: a compute shader that answers integration queries from a storage buffer, one
// invocation per query. This is the layout the GPU parity backends use (glsl/README.md,
// "Buffer layout of integrate_queries.comp"); keep the two in step.
//
// Per query: the polygon (up to 32 vertices), the SH order, an optional clipping normal, the
// offset of the query's SH vector in the coefficient buffer, and an optional zonal lobe. Per query
// result: the order^2 SH basis integrals, the integral of the SH vector, the lobe's integral and
// the solid angle.
#version 450
#extension GL_GOOGLE_include_directive : require

#include "integrate_query.glsl"

layout(local_size_x = 64) in;

void main() {
  answer_query(int(gl_GlobalInvocationID.x));
}
