// shclip example: the queries of integrate_queries.comp answered in a fragment shader, the way a
// renderer calls the library (one fragment per query; query index = row * 64 + column of the
// fragment in a 64-pixel-wide target). The GPU parity test draws a full-screen triangle with it and
// compares the results with the compute shader's.
#version 450
#extension GL_GOOGLE_include_directive : require

#include "integrate_query.glsl"

layout(location = 0) out vec4 fragment_color;

void main() {
  answer_query(int(gl_FragCoord.y) * 64 + int(gl_FragCoord.x));
  fragment_color = vec4(0.0);
}
