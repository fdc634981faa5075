#version 450 core
#extension GL_ARB_shader_viewport_layer_array : require
#include "common.glsl"
#include "object_instance.glsl"

// The capture's faces in one draw: each object's instance is repeated once
// per face being drawn (the instance divisor is that count), and each copy
// goes to its face's layer of the cube. See CubeCapture::draw.
layout(std140, binding = UBO_CUBE_FACES) uniform CubeFaces {
    mat4 viewProj[6]; // by GL face
    ivec4 faces[2];   // the GL faces being drawn, in order, then unused
    ivec4 count;      // x how many
} u_faces;

void main() {
    int slot = gl_InstanceID % u_faces.count.x;
    int face = u_faces.faces[slot >> 2][slot & 3];
    placeInstance(u_faces.viewProj[face]);
    gl_Layer = face;
}
