#pragma once
/// Move-only ownership of one GL object name. Every wrapper in src/gl derives
/// from Object<T>: default-constructed means empty (id() == 0), destruction or
/// move-assignment deletes the owned name, copies are impossible.

#include "gl/Gl.h"
#include "gl/LiveObjects.h"

#include <utility>

namespace pfx::gl {

namespace detail {
void deleteObject(ObjectType type, GLuint id);
}

template <ObjectType Type> class Object {
public:
    Object() = default;
    ~Object() { reset(); }

    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;

    Object(Object&& other) noexcept : m_id(std::exchange(other.m_id, 0)) {}
    Object& operator=(Object&& other) noexcept {
        if (this != &other) {
            reset();
            m_id = std::exchange(other.m_id, 0);
        }
        return *this;
    }

    /// The GL name; 0 when empty.
    GLuint id() const { return m_id; }
    explicit operator bool() const { return m_id != 0; }

    /// Deletes the object now; the wrapper becomes empty.
    void reset() {
        if (m_id != 0) {
            detail::deleteObject(Type, m_id);
            detail::countDestroyed(Type);
            m_id = 0;
        }
    }

protected:
    /// Takes ownership of a freshly created name.
    explicit Object(GLuint id) : m_id(id) {
        if (m_id != 0) {
            detail::countCreated(Type);
        }
    }

private:
    GLuint m_id = 0;
};

} // namespace pfx::gl
