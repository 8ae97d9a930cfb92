// Tests the --arrays parsing and the evaluator fields an array selection needs.
#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/vis/datasets/SurfaceArrays.h>

#include <gtest/gtest.h>

#include <stdexcept>

namespace seastate::vis {
namespace {

TEST(SurfaceArrays, ParsesNamesCaseInsensitivelyWithSpaces) {
    EXPECT_EQ(parseSurfaceArrays("Height"), unsigned{kArrayHeight});
    EXPECT_EQ(parseSurfaceArrays(" height , NORMALS"), unsigned{kArrayHeight | kArrayNormals});
    EXPECT_EQ(parseSurfaceArrays("all"), unsigned{kAllSurfaceArrays});
    EXPECT_EQ(parseSurfaceArrays("none"), 0U);
    EXPECT_EQ(parseSurfaceArrays("RestPosition,HorizontalDisplacement,Jacobian,Displacement"),
              unsigned{kArrayRestPosition | kArrayHorizontalDisplacement | kArrayJacobian |
                       kArrayDisplacement});
}

TEST(SurfaceArrays, RejectsUnknownNamesAndEmptyLists) {
    try {
        parseSurfaceArrays("Height,Foam");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("'Foam'"), std::string::npos) << error.what();
    }
    EXPECT_THROW(parseSurfaceArrays(""), std::invalid_argument);
    EXPECT_THROW(parseSurfaceArrays(" , "), std::invalid_argument);
}

TEST(SurfaceArrays, NamesRoundTrip) {
    const auto names = surfaceArrayNames(kAllSurfaceArrays);
    ASSERT_EQ(names.size(), 6U);
    std::string list;
    for (const auto& name : names) {
        list += name + ",";
    }
    EXPECT_EQ(parseSurfaceArrays(list), unsigned{kAllSurfaceArrays});
    EXPECT_EQ(surfaceArrayName(kArrayJacobian), "Jacobian");
    EXPECT_THROW(surfaceArrayName(static_cast<SurfaceArray>(3U)), std::invalid_argument);
}

TEST(SurfaceArrays, EvaluatorFieldsFollowTheSelection) {
    EXPECT_EQ(evaluatorFieldsFor(0U), unsigned{core::kDisplacement});
    EXPECT_EQ(evaluatorFieldsFor(kArrayHeight | kArrayRestPosition), unsigned{core::kDisplacement});
    EXPECT_EQ(evaluatorFieldsFor(kArrayNormals), unsigned{core::kDisplacement | core::kNormals});
    EXPECT_EQ(evaluatorFieldsFor(kAllSurfaceArrays), unsigned{core::kAllFields});
}

} // namespace
} // namespace seastate::vis
