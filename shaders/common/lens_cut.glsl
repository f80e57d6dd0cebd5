// The fisheye's cut behind the eye in the fragment shader, where the platform
// has no gl_ClipDistance (WebGL2 without WEBGL_clip_cull_distance):
// projection.glsl passes the clip distance on as vLensCut and every fragment
// shader drawn through the lens calls cutBehindLens() first. Under the lens
// p.w = 1, so vLensCut interpolates across a triangle as the clip distance
// does and the pixels kept are the ones clipping keeps.

#ifndef PLATFORM_CLIP_DISTANCE
in float vLensCut;
#endif

void cutBehindLens() {
#ifndef PLATFORM_CLIP_DISTANCE
    if (vLensCut < 0.0) {
        discard;
    }
#endif
}
