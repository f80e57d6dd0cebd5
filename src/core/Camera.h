#pragma once
/// The viewer's camera: fly mode (WASD + mouse look, Q/E down/up, Shift
/// faster, scroll changes speed) and orbit mode (orbit / pan / zoom around a
/// target). Angles are in degrees; yaw 0 looks along -Z, yaw 90 along +X,
/// positive pitch looks up.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <string_view>

namespace pfx {

/// A camera bookmark: where it is and where it looks.
struct CameraPose {
    glm::vec3 position{0.0f, 1.7f, 10.0f};
    float yaw = 0.0f;   ///< degrees
    float pitch = 0.0f; ///< degrees, clamped to [-89, 89]

    bool operator==(const CameraPose&) const = default;
};

/// Parses "x,y,z,yaw,pitch"; throws UsageError.
CameraPose parseCameraPose(std::string_view text);

class Camera {
public:
    enum class Mode { Fly, Orbit };

    Camera() = default;
    explicit Camera(const CameraPose& pose) { setPose(pose); }

    void setPose(const CameraPose& pose);
    const CameraPose& pose() const { return m_pose; }
    /// Places the camera at `eye` looking at `target` (also the orbit target).
    void lookAt(glm::vec3 eye, glm::vec3 target);

    Mode mode() const { return m_mode; }
    /// Switching to orbit keeps the view: the target is put in front of the camera.
    void setMode(Mode mode);

    glm::vec3 position() const { return m_pose.position; }
    glm::vec3 forward() const;
    glm::vec3 right() const;
    glm::vec3 up() const;
    glm::mat4 view() const;

    /// Fly: `move` = (right, up, forward) in [-1, 1]; metres per second = speed().
    void fly(glm::vec3 move, float dt, bool fast);
    /// Mouse look (fly) by a pixel delta.
    void look(float dxPixels, float dyPixels);
    /// Orbit mode: rotate around the target / pan in the view plane / dolly.
    void orbit(float dxPixels, float dyPixels);
    void pan(float dxPixels, float dyPixels);
    void zoom(float steps);
    /// Scroll in fly mode: speed x 1.2 per step, within [0.25, 200] m/s.
    void changeSpeed(float steps);

    float speed() const { return m_speed; }
    glm::vec3 target() const { return m_target; }
    float orbitDistance() const { return m_distance; }

private:
    void placeFromOrbit();

    CameraPose m_pose;
    Mode m_mode = Mode::Fly;
    glm::vec3 m_target{0.0f};
    float m_distance = 10.0f;
    float m_speed = 6.0f;
};

} // namespace pfx
