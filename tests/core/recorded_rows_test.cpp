// Rows recorded earlier (core/formfactors/recorded_rows.h) assemble the same system as the rows
// computed on the spot: the exact point-to-polygon rows of two opposed squares, recorded, then
// replayed.
#include "core/formfactors/formfactor_analytic.h"
#include "core/formfactors/recorded_rows.h"
#include "core/scene/builtin_scenes.h"
#include "core/solvers/radiosity_system.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace rad;

namespace {

TEST(RecordedRows, AssembleTheSameSystemAsTheSourceItself) {
    Mesh mesh = meshScene(twoSquares(), {0, 0.5});
    AnalyticRow exact(mesh);
    const size_t n = mesh.elements.size();
    std::vector<std::vector<double>> rows(n);
    for (size_t i = 0; i < n; ++i)
        exact.computeRow({mesh.elementPolygon(int(i)), 1, {int(i)}, {}}, rows[i]);
    RecordedRows recorded(rows, n, "analytic, recorded");
    RadiositySystem direct(mesh, exact), replayed(mesh, recorded);
    ASSERT_EQ(replayed.size(), direct.size());
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j) // the same doubles rounded to float: identical
            EXPECT_EQ(replayed.formFactor(i, j), direct.formFactor(i, j)) << i << ", " << j;
    EXPECT_STREQ(recorded.name(), "analytic, recorded");
}

TEST(RecordedRows, RefusesAShooterItHasNoRowFor) {
    RecordedRows recorded({{0.0, 0.5}}, 2, "test");
    std::vector<double> row;
    EXPECT_THROW(recorded.computeRow({Polygon{}, 1, {}, {}}, row), std::out_of_range);
    EXPECT_THROW(recorded.computeRow({Polygon{}, 1, {1}, {}}, row), std::out_of_range);
    recorded.computeRow({Polygon{}, 1, {0}, {}}, row);
    EXPECT_EQ(row, (std::vector<double>{0.0, 0.5}));
}

} // namespace
