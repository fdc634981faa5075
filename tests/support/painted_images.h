#pragma once
// Images a person might hand dimple as a normal map, made in code so that a
// test can say what is in them: a photo-like picture, and a map painted by
// hand the way a person paints one.

#include "scene/png_image.h"

namespace dimple::test {

// 8-bit RGB: a landscape in daylight. A sky from deep to pale blue with soft
// clouds, green and brown ground with grain, and dark buildings: the mid and
// earth tones photos are mostly made of.
Image16 photoLikeImage(int width, int height);

// 8-bit RGB, a normal map painted with a soft brush: on the flat colour
// (128, 128, 255), round strokes whose centres tilt up to 60 degrees and
// whose edges are blended into the background in colour space, as a paint
// program blends them (so the blended normals are shorter than 1).
Image16 paintedNormalMap(int width, int height);

} // namespace dimple::test
