#version 450 core

layout(location = 0) out vec4 o_color;

void main() {
    // Drawn with a one-minus-destination blend: readable on any background.
    o_color = vec4(1.0);
}
