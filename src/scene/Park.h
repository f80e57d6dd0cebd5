#pragma once
/// The procedural park every technique is shown on: a lawn on a finely tessellated grid,
/// gravel paths (a ring round the fountain and four avenues), two kinds of
/// trees, bushes, hedges, benches, lamp posts, a fountain, a pavilion whose
/// back wall is the paint wall, three stone-wall pieces for relief mapping,
/// a pedestal with the glass object, sculptures at three distances from the
/// depth-of-field viewpoint, and the spot lamp that lights a bench and a tree
/// by the north avenue. Fixed structures stand in the same place for every
/// seed; the seed places the trees and bushes. Same seed, same park.

#include "scene/Scene.h"

#include <cstdint>

namespace pfx {

struct ParkOptions {
    std::uint32_t seed = 1;
    int trees = 44; ///< randomly placed trees (the fixed ones come on top)
    int bushes = 30;
};

/// Half the side of the square park, in metres.
inline constexpr float kParkHalfSize = 50.0f;

Scene buildPark(const ParkOptions& options);

} // namespace pfx
