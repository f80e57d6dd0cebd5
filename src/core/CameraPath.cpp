#include "core/CameraPath.h"

#include "core/Error.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace pfx {
namespace {

constexpr double kTwoPi = 6.283185307179586;

/// The pose at `position` looking at `target`.
CameraPose looking(glm::vec3 position, glm::vec3 target) {
    const glm::vec3 f = target - position;
    const float horizontal = std::sqrt(f.x * f.x + f.z * f.z);
    CameraPose p;
    p.position = position;
    p.yaw = glm::degrees(std::atan2(f.x, -f.z));
    p.pitch = std::clamp(glm::degrees(std::atan2(f.y, horizontal)), -89.0f, 89.0f);
    return p;
}

/// Catmull-Rom through b (u = 0) and c (u = 1), a before and d after.
float catmullRom(float a, float b, float c, float d, float u) {
    const float u2 = u * u;
    const float u3 = u2 * u;
    return 0.5f * ((2.0f * b) + (-a + c) * u + (2.0f * a - 5.0f * b + 4.0f * c - d) * u2 +
                   (-a + 3.0f * b - 3.0f * c + d) * u3);
}

bool finite(const CameraPose& p) {
    return std::isfinite(p.position.x) && std::isfinite(p.position.y) &&
           std::isfinite(p.position.z) && std::isfinite(p.yaw) && std::isfinite(p.pitch);
}

} // namespace

glm::vec3 pointAhead(const CameraPose& pose, float distance) {
    const float yaw = glm::radians(pose.yaw);
    const float pitch = glm::radians(pose.pitch);
    const glm::vec3 f{std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                      -std::cos(yaw) * std::cos(pitch)};
    return pose.position + f * distance;
}

CameraPath CameraPath::still(const CameraPose& pose) {
    CameraPath p;
    p.m_start = pose;
    return p;
}

CameraPath CameraPath::orbit(const CameraPose& start, glm::vec3 centre, double seconds) {
    if (!(seconds > 0.0) || !std::isfinite(seconds)) {
        throw UsageError("an orbit needs a positive, finite duration");
    }
    const glm::vec3 d = start.position - centre;
    if (std::sqrt(d.x * d.x + d.z * d.z) < 0.01f) {
        throw UsageError("the orbit's centre is straight below or above the camera; give a "
                         "centre to one side of it");
    }
    CameraPath p;
    p.m_kind = Kind::Orbit;
    p.m_start = start;
    p.m_centre = centre;
    p.m_duration = seconds;
    return p;
}

CameraPath CameraPath::keys(std::vector<CameraKey> keys, const std::string& where) {
    if (keys.size() < 2) {
        throw UsageError(where + ": a camera path needs at least two keys, got " +
                         std::to_string(keys.size()));
    }
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const std::string key = where + ": key " + std::to_string(i + 1);
        if (!std::isfinite(keys[i].time) || !finite(keys[i].pose)) {
            throw UsageError(key + " has a number that is not finite");
        }
        if (i == 0 && keys[i].time != 0.0) {
            throw UsageError(key + ": the first key's time must be 0");
        }
        if (i > 0 && !(keys[i].time > keys[i - 1].time)) {
            throw UsageError(key + ": times must increase from key to key (" +
                             std::to_string(keys[i - 1].time) + " then " +
                             std::to_string(keys[i].time) + ")");
        }
        if (keys[i].pose.pitch < -89.0f || keys[i].pose.pitch > 89.0f) {
            throw UsageError(key + ": pitch must be in [-89, 89] degrees");
        }
        // The shorter way round from the key before.
        if (i > 0) {
            const float prev = keys[i - 1].pose.yaw;
            float& yaw = keys[i].pose.yaw;
            yaw = prev + std::remainder(yaw - prev, 360.0f);
        }
    }
    CameraPath p;
    p.m_kind = Kind::Keys;
    p.m_start = keys.front().pose;
    p.m_duration = keys.back().time;
    p.m_keys = std::move(keys);
    return p;
}

CameraPose CameraPath::at(double t) const {
    switch (m_kind) {
    case Kind::Still:
        return m_start;
    case Kind::Orbit: {
        const glm::vec3 d = m_start.position - m_centre;
        const float radius = std::sqrt(d.x * d.x + d.z * d.z);
        const double turn = std::clamp(t, 0.0, m_duration) / m_duration;
        const auto angle = static_cast<float>(std::atan2(d.x, d.z) + kTwoPi * turn);
        const glm::vec3 position{m_centre.x + radius * std::sin(angle), m_start.position.y,
                                 m_centre.z + radius * std::cos(angle)};
        return looking(position, m_centre);
    }
    case Kind::Keys:
        break;
    }
    if (t <= 0.0) {
        return m_keys.front().pose;
    }
    if (t >= m_duration) {
        return m_keys.back().pose;
    }
    std::size_t i = 0;
    while (m_keys[i + 1].time <= t) {
        ++i;
    }
    const std::size_t last = m_keys.size() - 1;
    const CameraPose& a = m_keys[i == 0 ? 0 : i - 1].pose;
    const CameraPose& b = m_keys[i].pose;
    const CameraPose& c = m_keys[i + 1].pose;
    const CameraPose& d = m_keys[std::min(i + 2, last)].pose;
    const auto u = static_cast<float>((t - m_keys[i].time) / (m_keys[i + 1].time - m_keys[i].time));
    CameraPose p;
    for (int k = 0; k < 3; ++k) {
        p.position[k] = catmullRom(a.position[k], b.position[k], c.position[k], d.position[k], u);
    }
    p.yaw = catmullRom(a.yaw, b.yaw, c.yaw, d.yaw, u);
    p.pitch = std::clamp(catmullRom(a.pitch, b.pitch, c.pitch, d.pitch, u), -89.0f, 89.0f);
    return p;
}

} // namespace pfx
