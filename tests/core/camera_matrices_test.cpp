// Camera matrices: the eye goes to the view origin, the target onto the view axis (-z) and to
// the centre of the image; the depth range encloses the box; orbit and zoom keep the target.
#include "core/base/error.h"
#include "core/display/camera_matrices.h"

#include <gtest/gtest.h>

using namespace rad;

TEST(CameraMatrices, EyeAndTargetLandWhereTheyShould) {
    Camera c;
    c.eye = {1, 2, 3};
    c.target = {-2, 0, 1};
    glm::dmat4 v = viewFromWorld(c);
    glm::dvec4 eye = v * glm::dvec4(c.eye, 1), target = v * glm::dvec4(c.target, 1);
    EXPECT_NEAR(glm::length(glm::dvec3(eye)), 0, 1e-12);
    EXPECT_NEAR(target.x, 0, 1e-12);
    EXPECT_NEAR(target.y, 0, 1e-12);
    EXPECT_NEAR(target.z, -glm::length(c.target - c.eye), 1e-12);
    glm::dvec4 clip = clipFromWorld(c, 16.0 / 9, DepthRange{0.1, 100}) * glm::dvec4(c.target, 1);
    EXPECT_NEAR(clip.x / clip.w, 0, 1e-12);
    EXPECT_NEAR(clip.y / clip.w, 0, 1e-12);
    // A point at the top edge of the field of view maps to y = 1 in normalised coordinates.
    double d = glm::length(c.target - c.eye);
    glm::dvec4 top = clipFromView(c, 1.0, DepthRange{0.1, 100}) *
                     glm::dvec4(0, d * std::tan(glm::radians(c.fovYDegrees / 2)), -d, 1);
    EXPECT_NEAR(top.y / top.w, 1, 1e-12);
}

TEST(CameraMatrices, DepthRangeEnclosesTheBox) {
    Bounds b;
    b.add({-1, -1, -1});
    b.add({1, 1, 1});
    Camera c;
    c.eye = {0, 0, 5};
    DepthRange d = depthRangeFor(c, b);
    EXPECT_LE(d.near, 4);
    EXPECT_GE(d.far, 6);
    EXPECT_GT(d.near, 0);
}

TEST(CameraMatrices, OrbitAndZoomKeepTheTarget) {
    Camera c;
    c.eye = {0, 0, 5};
    orbit(c, 0.5, 0.3);
    EXPECT_NEAR(glm::length(c.eye - c.target), 5, 1e-12);
    EXPECT_GT(c.eye.y, 0); // pitched up
    orbit(c, 0, 10);       // never past the pole
    EXPECT_LT(glm::dot(glm::normalize(c.eye - c.target), c.up), 1.0);
    zoom(c, 0.5);
    EXPECT_NEAR(glm::length(c.eye - c.target), 2.5, 1e-12);
}
