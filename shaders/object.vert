#version 450 core
#include "common.glsl"
#include "object_instance.glsl"

void main() {
    placeInstance(u_view.viewProj);
}
