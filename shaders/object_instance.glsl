// A scene object's vertex, placed by its instance: shared by the one-view
// pass (object.vert) and the layered capture (object_layered.vert), which
// differ only in the view they project with.

layout(location = ATTR_POSITION) in vec3 a_position;
layout(location = ATTR_NORMAL) in vec3 a_normal;
layout(location = ATTR_INSTANCE_CENTER) in vec4 i_center;
layout(location = ATTR_INSTANCE_SCALE) in vec4 i_scale;
layout(location = ATTR_INSTANCE_COLOR) in vec4 i_color;
layout(location = ATTR_INSTANCE_CHECKER) in vec4 i_checker;

out vec3 v_world;
out vec3 v_normal;
flat out vec4 v_center;
flat out vec4 v_color;
flat out vec4 v_checker;
flat out float v_unlit;

void placeInstance(mat4 viewProj) {
    v_world = i_center.xyz + a_position * i_scale.xyz;
    // Axis-aligned scale: the inverse-transpose is the reciprocal scale.
    v_normal = a_normal / i_scale.xyz;
    v_center = i_center;
    v_color = i_color;
    v_checker = i_checker;
    v_unlit = i_scale.w;
    gl_Position = viewProj * vec4(v_world, 1.0);
}
