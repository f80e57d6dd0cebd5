#pragma once
/// Parameters, declared once.
///
/// Each effect keeps a plain struct of settings and one describe() function
/// that lists every field with its name, range, unit and help through a
/// ParamBuilder. From that single list come the ImGui panel, `--set key=value`,
/// `parkfx list --params`, JSON presets, the bench report and the tests.
/// Every way of setting a value goes through Param::set(), which rejects
/// unknown names, wrong types, NaN and out-of-range values with a UsageError
/// that says what is allowed.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace pfx {

enum class ParamType { Bool, Int, Float, Choice, Vec2, Vec3, Color, Text };

struct Param {
    std::string key;   ///< "group.name", e.g. "dof.s"
    std::string group; ///< "dof"
    std::string name;  ///< "s"
    ParamType type = ParamType::Float;
    void* target = nullptr;
    double min = 0.0; ///< numbers and vec3 components
    double max = 0.0;
    std::vector<std::string> choices; ///< Choice: names by index
    /// Choice declared by ParamBuilder::size(): its values size a resource made from it,
    /// smallest first, so a tool after little work (the soak) can take the first.
    bool resourceSize = false;
    /// Changing it makes something again on the CPU (the park, a map, a texture): tools
    /// that change values at random (the soak) change it rarely. size() sets it too.
    bool rebuilds = false;
    std::string unit;
    std::string help;
    std::string defaultText;
    /// A file parameter's check (ParamBuilder::file): reads the file or directory a value
    /// names, whether its technique is on or not, and throws UsageError for a bad one.
    std::function<void(const std::string&)> checkFile;

    std::string toString() const;
    /// Parses and stores; throws UsageError naming the key and what it accepts.
    void set(std::string_view text) const;
    nlohmann::json toJson() const;
    void fromJson(const nlohmann::json& value) const;
    void reset() const { set(defaultText); }
    /// "float in [0, 0.1]", "one of per-vertex|per-pixel", "x,y,z each in [-50, 50]".
    std::string allowed() const;

    template <class T> T& as() const { return *static_cast<T*>(target); }
};

/// Handed to describe(): each call declares one field of the settings struct.
class ParamBuilder {
public:
    ParamBuilder(std::vector<Param>& out, std::string group);

    void flag(std::string_view name, bool& value, std::string_view help);
    void integer(std::string_view name, int& value, int min, int max, std::string_view help,
                 std::string_view unit = "");
    void number(std::string_view name, float& value, float min, float max, std::string_view help,
                std::string_view unit = "");
    void choice(std::string_view name, int& value, std::vector<std::string> choices,
                std::string_view help);
    /// A choice whose values are the sizes of a resource made from it (a map's side in
    /// texels), smallest first; changing it rebuilds that resource.
    void size(std::string_view name, int& value, std::vector<std::string> sizes,
              std::string_view help);
    /// Marks the parameter declared last as one whose change rebuilds something
    /// (Param::rebuilds).
    void rebuilds();
    void vec2(std::string_view name, glm::vec2& value, float min, float max, std::string_view help,
              std::string_view unit = "");
    void vec3(std::string_view name, glm::vec3& value, float min, float max, std::string_view help,
              std::string_view unit = "");
    void color(std::string_view name, glm::vec3& value, std::string_view help);
    void text(std::string_view name, std::string& value, std::string_view help);
    /// A text naming a file or directory: `check` reads what a value names (not empty)
    /// when it is set and throws UsageError for a bad one, so a value typed for a technique
    /// that is off is checked too.
    void file(std::string_view name, std::string& value, std::string_view help,
              std::function<void(const std::string&)> check);

private:
    Param& add(std::string_view name, ParamType type, void* target, std::string_view help);
    std::vector<Param>& m_out;
    std::string m_group;
};

/// The flat list of every parameter of the program.
class ParamSet {
public:
    using Describe = std::function<void(ParamBuilder&)>;

    /// Appends the parameters `describe` declares under `group`.
    void add(const std::string& group, const Describe& describe);

    const std::vector<Param>& all() const { return m_params; }
    const Param* find(std::string_view key) const;
    /// Throws UsageError for an unknown key, suggesting the nearest names.
    const Param& require(std::string_view key) const;

    /// `key=value` or key and value; throws UsageError.
    void set(std::string_view key, std::string_view value);
    void assign(std::string_view keyEqualsValue);
    void resetAll();

    /// {"dof.s": 0.01, ...} of every parameter.
    nlohmann::json toJson() const;
    /// Applies an object of key -> value; every key must exist.
    void apply(const nlohmann::json& object, std::string_view where);

    std::vector<std::string> groups() const;
    /// Grows by one on every change made through this set (the UI writes
    /// through touch() after editing a field in place).
    std::uint64_t revision() const { return m_revision; }
    void touch() { ++m_revision; }

private:
    std::vector<Param> m_params;
    std::uint64_t m_revision = 0;
};

/// Parses "WxH" (e.g. "800x600"); throws UsageError for malformed or out-of-range sizes.
struct Size2 {
    int width = 0;
    int height = 0;
};
Size2 parseSize(std::string_view text, std::string_view what, int maxSide = 16384);

} // namespace pfx
