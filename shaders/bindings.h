// Binding points and attribute locations, shared by C++ and GLSL (both read
// this file, so it may hold only #defines). Nothing is looked up by name.
#ifndef DIMPLE_BINDINGS_H
#define DIMPLE_BINDINGS_H

// Vertex attributes of scene/mesh.h's Vertex.
#define ATTR_POSITION 0
#define ATTR_NORMAL 1
#define ATTR_TANGENT 2
#define ATTR_UV 3
// Per-instance attribute of a scene object: its entry in SSBO_INSTANCES. An
// attribute rather than gl_InstanceID + gl_BaseInstance, which need GL 4.6.
#define ATTR_INSTANCE_INDEX 4
// glTF primitives only (render/gpu_mesh.h's ModelVertex), from binding VBO_MODEL.
#define ATTR_UV1 5
#define ATTR_COLOR 6

// Vertex buffer binding indices of a VAO.
#define VBO_MESH 0
#define VBO_INSTANCES 1
#define VBO_MODEL 2 // a glTF primitive's second texture coordinates and vertex colours

// Uniform blocks.
#define UBO_VIEW 0   // the camera of the pass being drawn
#define UBO_SCENE 1  // sky and ambient light
#define UBO_MIRROR 2 // the mirror's transform and shading parameters
#define UBO_STAMP 3  // one crater being stamped
#define UBO_LIGHTS 4 // LightListHeader, then a LightBlock per light

// The lights one frame shades with. Uniform rather than storage: every
// lit pixel loops over them, and llvmpipe reads a uniform block far
// faster (WebGL2, which has no storage blocks, needs it so too). 64 of 80
// bytes keep the block well inside the 16 KiB every GL allows.
#define MAX_LIGHTS 64

// Shader storage blocks, std430 (render/uniforms.h), written once a frame.
#define SSBO_INSTANCES 0 // InstanceBlock per instance of the frame
#define SSBO_MATERIALS 1 // MaterialBlock per material

// Material models (MaterialBlock::params.x).
#define MATERIAL_LAMBERT 0 // diffuse under the lights, plus ambient
#define MATERIAL_UNLIT 1   // the base colour exactly
#define MATERIAL_PBR 2     // glTF metallic-roughness under the lights, plus ambient

// A glTF material's textures (MaterialBlock::params.y, a bit each), in the
// order of their texture units (from TEX_MATERIAL) and UV transforms.
#define MATERIAL_TEXTURES 5
#define TEXTURE_BASE_COLOR 0
#define TEXTURE_METALLIC_ROUGHNESS 1
#define TEXTURE_NORMAL 2
#define TEXTURE_OCCLUSION 3
#define TEXTURE_EMISSIVE 4

// glTF alpha modes (MaterialBlock::params.z).
#define ALPHA_OPAQUE 0
#define ALPHA_MASK 1
#define ALPHA_BLEND 2

// Light kinds (LightBlock::params.x).
#define LIGHT_DIRECTIONAL 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2

// Texture units.
#define TEX_ENVIRONMENT 0 // cube map captured around the mirror: rgb linear, a unused
#define TEX_NORMAL_MAP 1  // tangent-space normals (rgb) and height (a)
#define TEX_SOURCE 2      // whatever a full-screen pass reads
#define TEX_DISTANCE 3    // the capture's distance alone, R16F (CubeCapture::distanceTexture)
#define TEX_MATERIAL 4    // a glTF material's textures: units TEX_MATERIAL + TEXTURE_*
#define TEX_MIRROR_SEARCH (TEX_MATERIAL + MATERIAL_TEXTURES) // the mirror's reduced-rate search, R32F

// Sky texels in the distance cube: farther than anything in a scene,
// and still finite in half floats (max 65504).
#define SKY_DISTANCE 60000.0

// Mirror view modes.
#define VIEW_SHADED 0
#define VIEW_NORMALS 1

// Reflection modes.
#define REFLECT_CENTRE 0
#define REFLECT_CORRECTED 1

#endif
