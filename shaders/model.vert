#version 450 core
// A glTF primitive's vertex, placed by its instance. Apart from the scene
// file's shapes (object.vert) because it carries more: both texture
// coordinate sets, the vertex colour and the tangent, which the built-in
// meshes would only pay for. The material is read per pixel (model.frag).
#include "common.glsl"
#include "object_storage.glsl"

layout(location = ATTR_POSITION) in vec3 a_position;
layout(location = ATTR_NORMAL) in vec3 a_normal;
layout(location = ATTR_TANGENT) in vec4 a_tangent; // w 0: the file has none
layout(location = ATTR_UV) in vec2 a_uv0;
layout(location = ATTR_UV1) in vec2 a_uv1;
layout(location = ATTR_COLOR) in vec4 a_color;
layout(location = ATTR_INSTANCE_INDEX) in uint i_instance;

out vec3 v_world;
out vec3 v_normal;
out vec4 v_tangent; // world xyz; w the handedness in the world, 0: derive the frame per pixel
out vec2 v_uv0;
out vec2 v_uv1;
out vec4 v_color;
flat out uint v_material;

void main() {
    Instance instance = b_instances[i_instance];
    vec4 world = instance.model * vec4(a_position, 1.0);
    v_world = world.xyz;
    v_normal = mat3(instance.normal) * a_normal;
    // A mirroring placement turns the bitangent, cross(n, t), the other way.
    v_tangent = vec4(mat3(instance.model) * a_tangent.xyz, a_tangent.w * instance.normal[0].w);
    v_uv0 = a_uv0;
    v_uv1 = a_uv1;
    v_color = a_color;
    v_material = instance.params.x;
    gl_Position = u_view.viewProj * world;
}
