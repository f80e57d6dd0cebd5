#pragma once
/// For a pass whose result may be kept for a few frames (the glass's cube map, the
/// spot lamp's shadow map): says whether this frame must make it again.

namespace pfx {

class UpdateCadence {
public:
    /// True every `every` frames (1: every frame), and at once when the kept result is
    /// `stale` (new targets, changed settings) or none was made yet.
    bool due(int every, bool stale) {
        if (!m_made || stale || m_since + 1 >= every) {
            m_made = true;
            m_since = 0;
            return true;
        }
        ++m_since;
        return false;
    }

private:
    int m_since = 0;
    bool m_made = false;
};

} // namespace pfx
