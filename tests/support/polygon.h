// A polygon from its vertices, its derived fields set (the tests' shorthand).
#pragma once

#include "core/geometry/polygon.h"

#include <utility>
#include <vector>

namespace radtest {

inline rad::Polygon polygon(std::vector<rad::point3> vertices) {
    rad::Polygon p{std::move(vertices)};
    p.init();
    return p;
}

} // namespace radtest
