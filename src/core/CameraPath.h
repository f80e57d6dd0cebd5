#pragma once
/// A camera that moves with time: still, an orbit around a point, or keyframes (a tour),
/// for `parkfx record` and the viewer's tour. Poses between keys follow a Catmull-Rom
/// spline through them that knows the keys' times (position, yaw and pitch alike), so the
/// camera passes every key without stopping, turning sharply or changing speed at once,
/// and a path that ends where it starts loops smoothly.

#include "core/Camera.h"

#include <glm/vec3.hpp>

#include <array>
#include <string>
#include <vector>

namespace pfx {

/// The longest path (an orbit's turn, a key's time), s.
inline constexpr double kMaxSeconds = 600.0;

struct CameraKey {
    double time = 0.0; ///< seconds from the start
    CameraPose pose;
};

class CameraPath {
public:
    /// The same pose at every time.
    static CameraPath still(const CameraPose& pose);
    /// One full turn around the vertical axis through `centre` in `seconds` (> 0), from
    /// `start` (kept at its height and distance), always looking at `centre`.
    static CameraPath orbit(const CameraPose& start, glm::vec3 centre, double seconds);
    /// Keys: at least two, the first at time 0, times strictly increasing up to kMaxSeconds,
    /// every number finite, pitch in [-89, 89]; throws UsageError naming `where` and the key.
    static CameraPath keys(std::vector<CameraKey> keys, const std::string& where);

    /// The pose at `t` seconds; before 0 the first, after duration() the last.
    CameraPose at(double t) const;
    /// 0 for a still camera; an orbit's turn; the last key's time.
    double duration() const { return m_duration; }
    bool moves() const { return m_duration > 0.0; }

private:
    enum class Kind { Still, Orbit, Keys };
    Kind m_kind = Kind::Still;
    CameraPose m_start;
    glm::vec3 m_centre{0.0f};
    double m_duration = 0.0;
    std::vector<CameraKey> m_keys;
    std::vector<std::array<float, 5>> m_tangents; ///< per key: d(x, y, z, yaw, pitch)/dt
};

/// The point `distance` ahead of `pose` along its view direction.
glm::vec3 pointAhead(const CameraPose& pose, float distance);

} // namespace pfx
