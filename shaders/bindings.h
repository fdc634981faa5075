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

// Vertex buffer binding indices of a VAO.
#define VBO_MESH 0
#define VBO_INSTANCES 1

// Uniform blocks.
#define UBO_VIEW 0   // the camera of the pass being drawn
#define UBO_SCENE 1  // sky and ambient light
#define UBO_MIRROR 2 // the mirror's transform and shading parameters
#define UBO_STAMP 3  // one crater being stamped

// Shader storage blocks, std430 (render/uniforms.h), written once a frame.
#define SSBO_INSTANCES 0 // InstanceBlock per instance of the frame
#define SSBO_MATERIALS 1 // MaterialBlock per material
#define SSBO_LIGHTS 2    // LightListHeader, then a LightBlock per light

// Material models (MaterialBlock::params.x).
#define MATERIAL_LAMBERT 0 // diffuse under the lights, plus ambient
#define MATERIAL_UNLIT 1   // the base colour exactly

// Light kinds (LightBlock::params.x).
#define LIGHT_DIRECTIONAL 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2

// Texture units.
#define TEX_ENVIRONMENT 0 // cube map captured around the mirror: rgb linear, a unused
#define TEX_NORMAL_MAP 1  // tangent-space normals (rgb) and height (a)
#define TEX_SOURCE 2      // whatever a full-screen pass reads
#define TEX_DISTANCE 3    // the capture's distance alone, R16F (CubeCapture::distanceTexture)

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
