// The frame's instances and materials as shader storage (render/uniforms.h),
// read by the scene file's shapes (object_instance.glsl) and glTF
// primitives (model.vert, model.frag) alike.

struct Instance {
    mat4 model;    // object -> world
    mat3x4 normal; // object -> world for normals; [0].w the sign of det(model)
    uvec4 params;  // x material
};

struct Material {
    vec4 baseColor;   // linear rgb, a alpha
    vec4 checker;     // linear rgb of the odd cells, w their size (0: none)
    uvec4 params;     // x MATERIAL_* model, y TEXTURE_* bits, z ALPHA_* mode
    vec4 surface;     // metallic, roughness, alpha cutoff, normal scale
    vec4 emissive;    // linear rgb, w occlusion strength
    vec4 uvTransform[2 * MATERIAL_TEXTURES]; // per texture: rows of a 2x3 matrix; [2i].w the TEXCOORD set
};

layout(std430, binding = SSBO_INSTANCES) readonly buffer Instances {
    Instance b_instances[];
};

layout(std430, binding = SSBO_MATERIALS) readonly buffer Materials {
    Material b_materials[];
};
