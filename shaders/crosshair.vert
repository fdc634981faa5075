#version 450 core
// Two bars through the viewport's centre, made from gl_VertexID alone.

layout(location = 0) uniform vec2 u_pixelNdc; // size of one pixel in NDC

const float HALF_LENGTH = 9.0; // pixels
const float HALF_WIDTH = 1.0;

void main() {
    const vec2 corners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
    vec2 c = corners[gl_VertexID % 6];
    vec2 halfSize = gl_VertexID < 6 ? vec2(HALF_LENGTH, HALF_WIDTH) : vec2(HALF_WIDTH, HALF_LENGTH);
    gl_Position = vec4(c * halfSize * u_pixelNdc, 0.0, 1.0);
}
