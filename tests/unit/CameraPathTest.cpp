// Camera paths: still, orbit, keys (the tour and --camera-path FILE), and the key files.

#include "core/CameraPath.h"

#include "core/Error.h"
#include "render/Presets.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <string>

namespace pfx {
namespace {

CameraPose pose(float x, float y, float z, float yaw, float pitch) {
    return CameraPose{{x, y, z}, yaw, pitch};
}

TEST(CameraPath, StillIsTheSameAtEveryTime) {
    const CameraPath p = CameraPath::still(pose(1, 2, 3, 40, -10));
    EXPECT_FALSE(p.moves());
    EXPECT_EQ(p.at(0.0), pose(1, 2, 3, 40, -10));
    EXPECT_EQ(p.at(17.5), pose(1, 2, 3, 40, -10));
}

TEST(CameraPath, AnOrbitKeepsItsRadiusAndHeightAndLooksAtTheCentre) {
    const glm::vec3 centre{-12.0f, 2.0f, 12.0f};
    const CameraPath p = CameraPath::orbit(pose(-12, 4, 18, 0, 0), centre, 8.0);
    EXPECT_DOUBLE_EQ(p.duration(), 8.0);
    for (double t = 0.0; t <= 8.0; t += 0.5) {
        const CameraPose c = p.at(t);
        const glm::vec3 d = c.position - centre;
        EXPECT_NEAR(std::sqrt(d.x * d.x + d.z * d.z), 6.0f, 1e-4f) << t;
        EXPECT_FLOAT_EQ(c.position.y, 4.0f);
        // Looking at the centre: the point 'distance' ahead is the centre.
        const glm::vec3 ahead = pointAhead(c, glm::length(centre - c.position));
        EXPECT_NEAR(glm::length(ahead - centre), 0.0f, 1e-3f) << t;
    }
    // A quarter turn in a quarter of the time, and back to the start at the end.
    const glm::vec3 q = p.at(2.0).position - centre;
    EXPECT_NEAR(std::abs(q.x), 6.0f, 1e-3f);
    EXPECT_NEAR(q.z, 0.0f, 1e-3f);
    EXPECT_NEAR(glm::length(p.at(8.0).position - p.at(0.0).position), 0.0f, 1e-3f);
    EXPECT_THROW((void)CameraPath::orbit(pose(-12, 9, 12, 0, 0), centre, 8.0), UsageError);
    EXPECT_THROW((void)CameraPath::orbit(pose(0, 9, 12, 0, 0), centre, 0.0), UsageError);
}

TEST(CameraPath, KeysArePassedThroughAndJoinedSmoothly) {
    const CameraPath p = CameraPath::keys({{0.0, pose(0, 1, 0, 0, 0)},
                                           {2.0, pose(10, 1, 0, 90, -10)},
                                           {5.0, pose(10, 3, -10, 180, 0)}},
                                          "test");
    EXPECT_DOUBLE_EQ(p.duration(), 5.0);
    EXPECT_EQ(p.at(0.0), pose(0, 1, 0, 0, 0));
    const CameraPose k = p.at(2.0);
    EXPECT_NEAR(k.position.x, 10.0f, 1e-4f);
    EXPECT_NEAR(k.yaw, 90.0f, 1e-4f);
    EXPECT_NEAR(k.pitch, -10.0f, 1e-4f);
    EXPECT_EQ(p.at(99.0), pose(10, 3, -10, 180, 0));
    EXPECT_EQ(p.at(-1.0), pose(0, 1, 0, 0, 0));
    // No jumps: small steps in time, small steps in space.
    CameraPose last = p.at(0.0);
    for (double t = 0.01; t <= 5.0; t += 0.01) {
        const CameraPose c = p.at(t);
        EXPECT_LT(glm::length(c.position - last.position), 0.2f) << t;
        EXPECT_LT(std::abs(c.yaw - last.yaw), 2.0f) << t;
        last = c;
    }
}

/// The camera's velocity (position and yaw per second) just before or after `t`.
std::array<float, 4> velocity(const CameraPath& p, double t, double h) {
    const CameraPose a = p.at(t);
    const CameraPose b = p.at(t + h);
    const float s = static_cast<float>(1.0 / h);
    return {(b.position.x - a.position.x) * s, (b.position.y - a.position.y) * s,
            (b.position.z - a.position.z) * s, (b.yaw - a.yaw) * s};
}

TEST(CameraPath, TheSpeedDoesNotJumpAtAKeyBetweenUnevenGaps) {
    // Keys 1 s and then 4 s apart: a spline that ignored the times would pass the middle
    // key at two speeds.
    const CameraPath p = CameraPath::keys({{0.0, pose(0, 1, 0, 0, 0)},
                                           {1.0, pose(4, 1, 0, 20, 0)},
                                           {5.0, pose(12, 1, 6, 60, 0)},
                                           {8.0, pose(14, 1, 12, 90, 0)}},
                                          "test");
    for (const double key : {1.0, 5.0}) {
        const auto before = velocity(p, key - 1e-3, 1e-3);
        const auto after = velocity(p, key, 1e-3);
        for (std::size_t k = 0; k < before.size(); ++k) {
            EXPECT_NEAR(before[k], after[k], 0.02f * (1.0f + std::abs(before[k])))
                << "component " << k << " at " << key << " s";
        }
    }
}

TEST(CameraPath, APathThatEndsWhereItStartsLoopsSmoothly) {
    // A square, ending at its start with a full turn of yaw: the motion going into the end
    // is the motion coming out of the start.
    const CameraPath p = CameraPath::keys({{0.0, pose(0, 2, 0, 0, -5)},
                                           {2.0, pose(10, 2, 0, 90, -5)},
                                           {5.0, pose(10, 2, 10, 180, -5)},
                                           {7.0, pose(0, 2, 10, 270, -5)},
                                           {10.0, pose(0, 2, 0, 360, -5)}},
                                          "test");
    const auto end = velocity(p, 10.0 - 1e-3, 1e-3);
    const auto start = velocity(p, 0.0, 1e-3);
    for (std::size_t k = 0; k < end.size(); ++k) {
        EXPECT_NEAR(end[k], start[k], 0.02f * (1.0f + std::abs(end[k]))) << "component " << k;
    }
    EXPECT_GT(std::abs(start[2]) + std::abs(start[0]), 1.0f) << "it moves at the seam";
}

TEST(CameraPath, YawTurnsTheShorterWay) {
    const CameraPath p =
        CameraPath::keys({{0.0, pose(0, 1, 0, 170, 0)}, {1.0, pose(0, 1, 0, -170, 0)}}, "test");
    const float mid = p.at(0.5).yaw;
    EXPECT_NEAR(std::remainder(mid - 180.0f, 360.0f), 0.0f, 1.0f) << mid;
}

TEST(CameraPath, BadKeysAreRefusedByName) {
    const auto message = [](std::vector<CameraKey> keys) {
        try {
            (void)CameraPath::keys(std::move(keys), "path.json");
        } catch (const UsageError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(message({{0.0, {}}}).find("at least two keys"), std::string::npos);
    EXPECT_NE(message({{1.0, {}}, {2.0, {}}}).find("first key's time must be 0"),
              std::string::npos);
    EXPECT_NE(message({{0.0, {}}, {0.0, {}}}).find("key 2: times must increase"),
              std::string::npos);
    EXPECT_NE(message({{0.0, {}}, {1.0, pose(NAN, 0, 0, 0, 0)}}).find("key 2 has a number"),
              std::string::npos);
    EXPECT_NE(message({{0.0, {}}, {1.0, pose(0, 0, 0, 0, 95)}}).find("pitch must be in"),
              std::string::npos);
    EXPECT_NE(message({{0.0, {}}, {1e9, {}}}).find("beyond the longest path, 600 s"),
              std::string::npos);
}

TEST(CameraPath, KeysParseFromJsonWithClearErrors) {
    const auto keys = parseCameraKeys(nlohmann::json::parse(R"([
        {"time": 0, "position": [0, 1, 2], "yaw": 10, "pitch": -5},
        {"time": 3, "position": [4, 1, 2], "yaw": 20, "pitch": 0}])"),
                                      "tour");
    ASSERT_EQ(keys.size(), 2u);
    EXPECT_DOUBLE_EQ(keys[1].time, 3.0);
    EXPECT_EQ(keys[1].pose, pose(4, 1, 2, 20, 0));
    const auto refused = [](const char* text) {
        try {
            (void)parseCameraKeys(nlohmann::json::parse(text), "tour");
        } catch (const UsageError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(refused(R"({"time": 0})").find("must be an array"), std::string::npos);
    EXPECT_NE(refused(R"([{"time": 0, "position": [0, 1], "yaw": 0, "pitch": 0},
                          {"time": 1, "position": [0, 1, 2], "yaw": 0, "pitch": 0}])")
                  .find("key 1 must be"),
              std::string::npos);
    EXPECT_NE(refused(R"([{"time": 0, "position": [0, 1, 2], "yaw": 0, "pitch": 0},
                          {"time": 1, "position": [0, 1, 2], "yaw": 1e300, "pitch": 0}])")
                  .find("key 2.yaw is 1e+300, beyond a float's range"),
              std::string::npos);
    EXPECT_NE(refused(R"([{"time": 0, "position": [0, 1, 2], "yaw": 0, "pitch": 0, "fov": 3},
                          {"time": 1, "position": [0, 1, 2], "yaw": 0, "pitch": 0}])")
                  .find("unknown key 'fov'"),
              std::string::npos);
    EXPECT_NE(refused(R"([{"position": [0, 1, 2], "yaw": 0, "pitch": 0},
                          {"time": 1, "position": [0, 1, 2], "yaw": 0, "pitch": 0}])")
                  .find("key 1.time must be a number"),
              std::string::npos);
}

TEST(CameraPath, APresetsTourIsItsCameraPath) {
    const Preset p = parsePreset(R"({"name": "t", "tour": [
        {"time": 0, "position": [0, 1, 2], "yaw": 10, "pitch": -5},
        {"time": 3, "position": [4, 1, 2], "yaw": 20, "pitch": 0}]})",
                                 "t.json");
    ASSERT_EQ(p.tour.size(), 2u);
    ASSERT_TRUE(p.camera.has_value());
    EXPECT_EQ(*p.camera, pose(0, 1, 2, 10, -5)); // no "camera": the first key
    EXPECT_THROW((void)parsePreset(R"({"name": "t", "tour": []})", "t.json"), UsageError);
}

} // namespace
} // namespace pfx
