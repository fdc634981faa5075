#pragma once
// tinygltf as dimple builds it, for the two files that use it: without its
// file system (its ExpandFilePath runs wordexp, a shell expansion) and
// without stb_image: files come through preflightGltf, images through
// gltf_image, and the exporter embeds its own PNG. Every includer must see
// the same switches, or the writer's defaults name functions not compiled.
// gltf_file.cpp defines TINYGLTF_IMPLEMENTATION first: it compiles it.

#define TINYGLTF_NO_FS
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <tiny_gltf.h>
#pragma GCC diagnostic pop
