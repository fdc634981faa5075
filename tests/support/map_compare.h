#pragma once
// Comparing two normal maps of one size, texel by texel.

#include "scene/normal_map_file.h"

namespace dimple::test {

// Texels whose bits differ: what an edit touched, or what an undo failed
// to put back.
int changedTexels(const NormalMapImage& a, const NormalMapImage& b);

// The largest difference in any component, for maps that went through a
// 16-bit PNG: quantisation (1/65535 of the -1..1 range) and the
// normalisation on load leave well under 1e-3, where a crater's normals
// lean by tenths.
float largestTexelDifference(const NormalMapImage& a, const NormalMapImage& b);

} // namespace dimple::test
