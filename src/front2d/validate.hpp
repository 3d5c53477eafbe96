// The validators a debug run (--validate) applies between steps (docs/algorithm.md,
// "Validators"): they state the invariants of the front and the elements made so far.
#pragma once
#include <string>
#include <vector>

#include "front2d/front.hpp"

namespace ila::front2d {

/// Checks, in this order: the front's own links (Front::validate: mutual links, closed loops,
/// bucket grid, no zero-length segment, no spike); no two front segments cross; the unmeshed
/// region is on the left of every loop (winding number 1 just left of each loop's first
/// segment); the loops' signed areas plus the quads' areas equal `domain_area` (the front bounds
/// exactly what is not meshed); the newest quad is not inverted. Returns "" when all hold, else
/// what is wrong and where.
std::string check_state(const Front& front, const std::vector<Vec2>& nodes,
                        const std::vector<Quad>& quads, double domain_area);

}  // namespace ila::front2d
