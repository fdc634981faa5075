// A scene object's vertex, placed by its instance (object.vert). Instances
// and materials are the frame's lists (render/uniforms.h); the instance
// attribute says which entry this copy draws.

layout(location = ATTR_POSITION) in vec3 a_position;
layout(location = ATTR_NORMAL) in vec3 a_normal;
layout(location = ATTR_INSTANCE_INDEX) in uint i_instance;

#include "object_storage.glsl"

out vec3 v_world;
out vec3 v_normal;
// The material, read here once per vertex rather than per pixel: llvmpipe
// pays for every fragment's work, and flat inputs cost it less than loads.
flat out vec3 v_origin; // the instance's origin, where its checker starts
flat out vec4 v_baseColor;
flat out vec4 v_checker;
flat out uint v_model;

void placeInstance(mat4 viewProj) {
    // Field by field: copying the whole of a glTF-sized material would load
    // what the built-in shapes never read.
    mat4 model = b_instances[i_instance].model;
    uint material = b_instances[i_instance].params.x;
    vec4 world = model * vec4(a_position, 1.0);
    v_world = world.xyz;
    v_normal = mat3(b_instances[i_instance].normal) * a_normal;
    v_origin = model[3].xyz;
    v_baseColor = b_materials[material].baseColor;
    v_checker = b_materials[material].checker;
    v_model = b_materials[material].params.x;
    gl_Position = viewProj * world;
}
