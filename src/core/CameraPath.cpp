#include "core/CameraPath.h"

#include "core/Error.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <array>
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

/// A pose as five numbers: x, y, z, yaw, pitch.
using Values = std::array<float, 5>;

Values valuesOf(const CameraPose& p) {
    return {p.position.x, p.position.y, p.position.z, p.yaw, p.pitch};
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
    if (!(seconds > 0.0) || !(seconds <= kMaxSeconds)) {
        throw UsageError("an orbit needs a duration of more than 0 and at most " +
                         std::to_string(static_cast<int>(kMaxSeconds)) + " s");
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
        if (keys[i].time > kMaxSeconds) {
            throw UsageError(key + ": time " + std::to_string(keys[i].time) +
                             " s is beyond the longest path, " +
                             std::to_string(static_cast<int>(kMaxSeconds)) + " s");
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
    // Each key's rate of change: the difference of its neighbours over the time between them
    // (a Catmull-Rom spline that knows the keys' times, so the speed does not jump at a key
    // where the gaps differ). A path that ends where it starts is joined round its end.
    const std::size_t n = keys.size();
    const CameraPose& first = keys.front().pose;
    const CameraPose& last = keys.back().pose;
    const bool loops = glm::length(first.position - last.position) < 1e-3f &&
                       std::abs(std::remainder(first.yaw - last.yaw, 360.0f)) < 1e-3f &&
                       std::abs(first.pitch - last.pitch) < 1e-3f && n > 2;
    const double total = keys.back().time;
    const float turns = last.yaw - first.yaw; // the yaw the loop gains, a multiple of 360
    std::vector<Values> tangents(n);
    for (std::size_t i = 0; i < n; ++i) {
        Values before = valuesOf(keys[i == 0 ? 0 : i - 1].pose);
        Values after = valuesOf(keys[i + 1 == n ? n - 1 : i + 1].pose);
        double tBefore = keys[i == 0 ? 0 : i - 1].time;
        double tAfter = keys[i + 1 == n ? n - 1 : i + 1].time;
        if (loops && (i == 0 || i + 1 == n)) {
            before = valuesOf(keys[n - 2].pose);
            after = valuesOf(keys[1].pose);
            tBefore = keys[n - 2].time - total;
            tAfter = keys[1].time;
            before[3] -= turns;
            if (i + 1 == n) { // the same tangent at both ends, seen from the end
                before[3] += turns;
                after[3] += turns;
                tBefore += total;
                tAfter += total;
            }
        }
        const auto dt = static_cast<float>(tAfter - tBefore);
        for (std::size_t k = 0; k < tangents[i].size(); ++k) {
            tangents[i][k] = (after[k] - before[k]) / dt;
        }
    }
    CameraPath p;
    p.m_kind = Kind::Keys;
    p.m_start = first;
    p.m_duration = total;
    p.m_keys = std::move(keys);
    p.m_tangents = std::move(tangents);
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
    // Cubic Hermite on the segment, its tangents scaled by the segment's length in time.
    const double span = m_keys[i + 1].time - m_keys[i].time;
    const auto u = static_cast<float>((t - m_keys[i].time) / span);
    const float u2 = u * u;
    const float u3 = u2 * u;
    const float h00 = 2.0f * u3 - 3.0f * u2 + 1.0f;
    const float h10 = u3 - 2.0f * u2 + u;
    const float h01 = -2.0f * u3 + 3.0f * u2;
    const float h11 = u3 - u2;
    const Values a = valuesOf(m_keys[i].pose);
    const Values b = valuesOf(m_keys[i + 1].pose);
    Values v{};
    for (std::size_t k = 0; k < v.size(); ++k) {
        v[k] = h00 * a[k] + h01 * b[k] +
               static_cast<float>(span) * (h10 * m_tangents[i][k] + h11 * m_tangents[i + 1][k]);
    }
    CameraPose p;
    p.position = {v[0], v[1], v[2]};
    p.yaw = v[3];
    p.pitch = std::clamp(v[4], -89.0f, 89.0f);
    return p;
}

} // namespace pfx
