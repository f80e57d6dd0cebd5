#include "core/Camera.h"

#include "core/Error.h"
#include "core/Numbers.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

namespace pfx {
namespace {
constexpr float kLookDegreesPerPixel = 0.15f;
constexpr float kMaxPitch = 89.0f;

float wrapYaw(float yaw) {
    yaw = std::fmod(yaw, 360.0f);
    return yaw < -180.0f ? yaw + 360.0f : (yaw > 180.0f ? yaw - 360.0f : yaw);
}
} // namespace

CameraPose parseCameraPose(std::string_view text) {
    std::vector<float> v;
    std::size_t start = 0;
    const std::string t(text);
    while (start <= t.size()) {
        std::size_t end = t.find(',', start);
        if (end == std::string::npos) {
            end = t.size();
        }
        const char* b = t.data() + start;
        const char* e = t.data() + end;
        while (b < e && *b == ' ') {
            ++b;
        }
        const std::optional<double> parsed = parseNumber(std::string_view(b, e - b));
        const auto f = static_cast<float>(parsed.value_or(0.0));
        if (!parsed || !std::isfinite(f)) {
            throw UsageError("--camera '" + t +
                             "' is not five numbers x,y,z,yaw,pitch (metres and degrees)");
        }
        v.push_back(f);
        start = end + 1;
    }
    if (v.size() != 5) {
        throw UsageError("--camera '" + t + "' has " + std::to_string(v.size()) +
                         " numbers; expected five: x,y,z,yaw,pitch (metres and degrees)");
    }
    if (std::abs(v[4]) > kMaxPitch) {
        throw UsageError("--camera pitch " + std::to_string(v[4]) +
                         " is outside [-89, 89] degrees");
    }
    return CameraPose{{v[0], v[1], v[2]}, v[3], v[4]};
}

void Camera::setPose(const CameraPose& pose) {
    m_pose = pose;
    m_pose.yaw = wrapYaw(pose.yaw);
    m_pose.pitch = std::clamp(pose.pitch, -kMaxPitch, kMaxPitch);
    m_target = m_pose.position + forward() * m_distance;
}

void Camera::lookAt(glm::vec3 eye, glm::vec3 target) {
    const glm::vec3 d = target - eye;
    const float len = glm::length(d);
    if (len < 1e-5f) {
        return;
    }
    const glm::vec3 f = d / len;
    m_pose.position = eye;
    m_pose.pitch =
        std::clamp(glm::degrees(std::asin(std::clamp(f.y, -1.0f, 1.0f))), -kMaxPitch, kMaxPitch);
    m_pose.yaw = glm::degrees(std::atan2(f.x, -f.z));
    m_target = target;
    m_distance = len;
}

void Camera::setMode(Mode mode) {
    if (mode == Mode::Orbit && m_mode != Mode::Orbit) {
        m_target = m_pose.position + forward() * m_distance;
    }
    m_mode = mode;
}

glm::vec3 Camera::forward() const {
    const float yaw = glm::radians(m_pose.yaw);
    const float pitch = glm::radians(m_pose.pitch);
    return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

glm::vec3 Camera::right() const {
    const float yaw = glm::radians(m_pose.yaw);
    return {std::cos(yaw), 0.0f, std::sin(yaw)};
}

glm::vec3 Camera::up() const {
    return glm::cross(right(), forward());
}

glm::mat4 Camera::view() const {
    return glm::lookAt(m_pose.position, m_pose.position + forward(), glm::vec3(0, 1, 0));
}

void Camera::fly(glm::vec3 move, float dt, bool fast) {
    const float s = m_speed * (fast ? 4.0f : 1.0f) * dt;
    m_pose.position += (right() * move.x + glm::vec3(0, 1, 0) * move.y + forward() * move.z) * s;
    m_target = m_pose.position + forward() * m_distance;
}

void Camera::look(float dxPixels, float dyPixels) {
    m_pose.yaw = wrapYaw(m_pose.yaw + dxPixels * kLookDegreesPerPixel);
    m_pose.pitch =
        std::clamp(m_pose.pitch - dyPixels * kLookDegreesPerPixel, -kMaxPitch, kMaxPitch);
    m_target = m_pose.position + forward() * m_distance;
}

void Camera::placeFromOrbit() {
    m_pose.position = m_target - forward() * m_distance;
}

void Camera::orbit(float dxPixels, float dyPixels) {
    m_pose.yaw = wrapYaw(m_pose.yaw + dxPixels * kLookDegreesPerPixel * 2.0f);
    m_pose.pitch =
        std::clamp(m_pose.pitch - dyPixels * kLookDegreesPerPixel * 2.0f, -kMaxPitch, kMaxPitch);
    placeFromOrbit();
}

void Camera::pan(float dxPixels, float dyPixels) {
    const float scale = m_distance * 0.0015f;
    const glm::vec3 delta = (-right() * dxPixels + up() * dyPixels) * scale;
    m_target += delta;
    m_pose.position += delta;
}

void Camera::zoom(float steps) {
    m_distance = std::clamp(m_distance * std::pow(0.9f, steps), 0.5f, 500.0f);
    placeFromOrbit();
}

void Camera::changeSpeed(float steps) {
    m_speed = std::clamp(m_speed * std::pow(1.2f, steps), 0.25f, 200.0f);
}

} // namespace pfx
