#include "core/Params.h"

#include "core/Error.h"
#include "core/Numbers.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace pfx {
namespace {

std::string formatNumber(double v) {
    return formatShortest(static_cast<float>(v));
}

std::string trim(std::string_view s) {
    std::size_t b = 0;
    std::size_t e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) {
        ++b;
    }
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) {
        --e;
    }
    return std::string(s.substr(b, e - b));
}

std::vector<std::string> split(std::string_view s, char sep) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t pos = s.find(sep, start);
        out.push_back(trim(s.substr(start, pos == std::string_view::npos ? s.npos : pos - start)));
        if (pos == std::string_view::npos) {
            break;
        }
        start = pos + 1;
    }
    return out;
}

[[noreturn]] void reject(const Param& p, std::string_view text, std::string_view why) {
    throw UsageError("parameter '" + p.key + "': '" + std::string(text) + "' " + std::string(why) +
                     "; allowed: " + p.allowed());
}

double parseFinite(const Param& p, const std::string& text, std::string_view original) {
    const std::optional<double> parsed = parseNumber(text);
    if (!parsed) {
        reject(p, original, "is not a number");
    }
    const double v = *parsed;
    if (!std::isfinite(v)) {
        reject(p, original, "is not a finite number");
    }
    return v;
}

void checkRange(const Param& p, double v, std::string_view original) {
    // Limits were declared as floats (0.05f is not 0.05): compare at float precision
    // for float parameters, so a value typed exactly at a limit is accepted.
    const bool floats = p.type == ParamType::Float || p.type == ParamType::Vec2 ||
                        p.type == ParamType::Vec3 || p.type == ParamType::Color;
    const double value = floats ? static_cast<double>(static_cast<float>(v)) : v;
    const double lo = floats ? static_cast<double>(static_cast<float>(p.min)) : p.min;
    const double hi = floats ? static_cast<double>(static_cast<float>(p.max)) : p.max;
    if (value < lo || value > hi) {
        reject(p, original, "is out of range");
    }
}

/// Optimal-string-alignment distance: a swap of two neighbouring letters costs 1.
int editDistance(std::string_view a, std::string_view b) {
    const std::size_t n = a.size();
    const std::size_t m = b.size();
    std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) {
        d[i][0] = static_cast<int>(i);
    }
    for (std::size_t j = 0; j <= m; ++j) {
        d[0][j] = static_cast<int>(j);
    }
    for (std::size_t i = 1; i <= n; ++i) {
        for (std::size_t j = 1; j <= m; ++j) {
            const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[n][m];
}

/// n comma-separated components, each range-checked.
std::vector<float> parseComponents(const Param& p, std::string_view text, std::size_t n) {
    const std::vector<std::string> parts = split(trim(text), ',');
    if (parts.size() != n) {
        reject(p, text,
               n == 2 ? "does not have two comma-separated components"
                      : "does not have three comma-separated components");
    }
    std::vector<float> v;
    for (const std::string& part : parts) {
        const double c = parseFinite(p, part, text);
        checkRange(p, c, text);
        v.push_back(static_cast<float>(c));
    }
    return v;
}

glm::vec3 parseVec3(const Param& p, std::string_view text) {
    const std::string t = trim(text);
    if (p.type == ParamType::Color && t.size() == 7 && t[0] == '#') {
        unsigned rgb = 0;
        const auto r = std::from_chars(t.data() + 1, t.data() + 7, rgb, 16);
        if (r.ec != std::errc() || r.ptr != t.data() + 7) {
            reject(p, text, "is not a colour");
        }
        return glm::vec3((rgb >> 16) & 0xff, (rgb >> 8) & 0xff, rgb & 0xff) / 255.0f;
    }
    const std::vector<float> c = parseComponents(p, t, 3);
    return {c[0], c[1], c[2]};
}

} // namespace

std::string Param::toString() const {
    switch (type) {
    case ParamType::Bool:
        return as<bool>() ? "true" : "false";
    case ParamType::Int:
        return std::to_string(as<int>());
    case ParamType::Float:
        return formatNumber(as<float>());
    case ParamType::Choice: {
        const int i = as<int>();
        return (i >= 0 && i < static_cast<int>(choices.size()))
                   ? choices[static_cast<std::size_t>(i)]
                   : std::to_string(i);
    }
    case ParamType::Vec2: {
        const glm::vec2& v = as<glm::vec2>();
        return formatNumber(v.x) + "," + formatNumber(v.y);
    }
    case ParamType::Vec3:
    case ParamType::Color: {
        const glm::vec3& v = as<glm::vec3>();
        return formatNumber(v.x) + "," + formatNumber(v.y) + "," + formatNumber(v.z);
    }
    case ParamType::Text:
        return as<std::string>();
    }
    return {};
}

std::string Param::allowed() const {
    switch (type) {
    case ParamType::Bool:
        return "true or false";
    case ParamType::Int:
        return "an integer in [" + std::to_string(static_cast<long long>(min)) + ", " +
               std::to_string(static_cast<long long>(max)) + "]";
    case ParamType::Float:
        return "a number in [" + formatNumber(min) + ", " + formatNumber(max) + "]";
    case ParamType::Choice: {
        std::string s = "one of ";
        for (std::size_t i = 0; i < choices.size(); ++i) {
            s += (i ? "|" : "") + choices[i];
        }
        return s;
    }
    case ParamType::Vec2:
        return "x,y with each component in [" + formatNumber(min) + ", " + formatNumber(max) + "]";
    case ParamType::Vec3:
        return "x,y,z with each component in [" + formatNumber(min) + ", " + formatNumber(max) +
               "]";
    case ParamType::Color:
        return "r,g,b each in [0, 1], or #rrggbb";
    case ParamType::Text:
        return "a text (a file path)";
    }
    return {};
}

void Param::set(std::string_view text) const {
    const std::string t = trim(text);
    switch (type) {
    case ParamType::Bool: {
        std::string l = t;
        std::transform(l.begin(), l.end(), l.begin(),
                       [](unsigned char c) { return std::tolower(c); });
        if (l == "true" || l == "1" || l == "on" || l == "yes") {
            as<bool>() = true;
        } else if (l == "false" || l == "0" || l == "off" || l == "no") {
            as<bool>() = false;
        } else {
            reject(*this, text, "is not a boolean");
        }
        return;
    }
    case ParamType::Int: {
        long long v = 0;
        const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
        if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size()) {
            reject(*this, text, "is not an integer");
        }
        checkRange(*this, static_cast<double>(v), text);
        as<int>() = static_cast<int>(v);
        return;
    }
    case ParamType::Float: {
        const double v = parseFinite(*this, t, text);
        checkRange(*this, v, text);
        as<float>() = static_cast<float>(v);
        return;
    }
    case ParamType::Choice: {
        const auto it = std::find(choices.begin(), choices.end(), t);
        if (it == choices.end()) {
            reject(*this, text, "is not a choice");
        }
        as<int>() = static_cast<int>(it - choices.begin());
        return;
    }
    case ParamType::Vec2: {
        const std::vector<float> c = parseComponents(*this, text, 2);
        as<glm::vec2>() = {c[0], c[1]};
        return;
    }
    case ParamType::Vec3:
    case ParamType::Color:
        as<glm::vec3>() = parseVec3(*this, text);
        return;
    case ParamType::Text:
        if (checkFile && !t.empty()) {
            try {
                checkFile(t);
            } catch (const UsageError& e) {
                throw UsageError(key + ": " + e.what());
            }
        }
        as<std::string>() = t;
        return;
    }
}

nlohmann::json Param::toJson() const {
    switch (type) {
    case ParamType::Bool:
        return as<bool>();
    case ParamType::Int:
        return as<int>();
    case ParamType::Float:
        return as<float>();
    case ParamType::Choice:
        return toString();
    case ParamType::Vec2: {
        const glm::vec2& v = as<glm::vec2>();
        return nlohmann::json::array({v.x, v.y});
    }
    case ParamType::Vec3:
    case ParamType::Color: {
        const glm::vec3& v = as<glm::vec3>();
        return nlohmann::json::array({v.x, v.y, v.z});
    }
    case ParamType::Text:
        return as<std::string>();
    }
    return nullptr;
}

void Param::fromJson(const nlohmann::json& value) const {
    // JSON values go through the same text parser so every rule applies once.
    if (value.is_string()) {
        if (type == ParamType::Bool || type == ParamType::Int || type == ParamType::Float) {
            reject(*this, value.get<std::string>(),
                   "is a JSON string, not a " +
                       std::string(type == ParamType::Bool ? "boolean" : "number"));
        }
        set(value.get<std::string>());
    } else if (value.is_boolean()) {
        if (type != ParamType::Bool) {
            reject(*this, value.dump(), "is a boolean");
        }
        as<bool>() = value.get<bool>();
    } else if (value.is_number()) {
        if (type != ParamType::Int && type != ParamType::Float) {
            reject(*this, value.dump(), "is a number");
        }
        if (type == ParamType::Int && !value.is_number_integer()) {
            reject(*this, value.dump(), "is not an integer");
        }
        set(value.dump());
    } else if (value.is_array()) {
        if (type != ParamType::Vec2 && type != ParamType::Vec3 && type != ParamType::Color) {
            reject(*this, value.dump(), "is an array");
        }
        const std::size_t n = type == ParamType::Vec2 ? 2 : 3;
        if (value.size() != n ||
            !std::all_of(value.begin(), value.end(), [](const auto& c) { return c.is_number(); })) {
            reject(*this, value.dump(),
                   n == 2 ? "is not an array of two numbers" : "is not an array of three numbers");
        }
        std::string text;
        for (const auto& c : value) {
            text += (text.empty() ? "" : ",") + c.dump();
        }
        set(text);
    } else {
        reject(*this, value.dump(), "has the wrong JSON type");
    }
}

ParamBuilder::ParamBuilder(std::vector<Param>& out, std::string group)
    : m_out(out), m_group(std::move(group)) {}

Param& ParamBuilder::add(std::string_view name, ParamType type, void* target,
                         std::string_view help) {
    Param p;
    p.group = m_group;
    p.name = std::string(name);
    p.key = m_group + "." + p.name;
    p.type = type;
    p.target = target;
    p.help = std::string(help);
    m_out.push_back(std::move(p));
    return m_out.back();
}

void ParamBuilder::flag(std::string_view name, bool& value, std::string_view help) {
    add(name, ParamType::Bool, &value, help).defaultText = value ? "true" : "false";
}

void ParamBuilder::integer(std::string_view name, int& value, int min, int max,
                           std::string_view help, std::string_view unit) {
    Param& p = add(name, ParamType::Int, &value, help);
    p.min = min;
    p.max = max;
    p.unit = std::string(unit);
    p.defaultText = p.toString();
}

void ParamBuilder::number(std::string_view name, float& value, float min, float max,
                          std::string_view help, std::string_view unit) {
    Param& p = add(name, ParamType::Float, &value, help);
    p.min = min;
    p.max = max;
    p.unit = std::string(unit);
    p.defaultText = p.toString();
}

void ParamBuilder::choice(std::string_view name, int& value, std::vector<std::string> choices,
                          std::string_view help) {
    Param& p = add(name, ParamType::Choice, &value, help);
    p.choices = std::move(choices);
    p.min = 0;
    p.max = static_cast<double>(p.choices.size()) - 1;
    p.defaultText = p.toString();
}

void ParamBuilder::size(std::string_view name, int& value, std::vector<std::string> sizes,
                        std::string_view help) {
    choice(name, value, std::move(sizes), help);
    m_out.back().resourceSize = true;
    m_out.back().rebuilds = true;
}

void ParamBuilder::rebuilds() {
    if (m_out.empty()) {
        throw RuntimeError("internal error: rebuilds() before any parameter");
    }
    m_out.back().rebuilds = true;
}

void ParamBuilder::vec2(std::string_view name, glm::vec2& value, float min, float max,
                        std::string_view help, std::string_view unit) {
    Param& p = add(name, ParamType::Vec2, &value, help);
    p.min = min;
    p.max = max;
    p.unit = std::string(unit);
    p.defaultText = p.toString();
}

void ParamBuilder::vec3(std::string_view name, glm::vec3& value, float min, float max,
                        std::string_view help, std::string_view unit) {
    Param& p = add(name, ParamType::Vec3, &value, help);
    p.min = min;
    p.max = max;
    p.unit = std::string(unit);
    p.defaultText = p.toString();
}

void ParamBuilder::color(std::string_view name, glm::vec3& value, std::string_view help) {
    Param& p = add(name, ParamType::Color, &value, help);
    p.min = 0.0;
    p.max = 1.0;
    p.defaultText = p.toString();
}

void ParamBuilder::text(std::string_view name, std::string& value, std::string_view help) {
    add(name, ParamType::Text, &value, help).defaultText = value;
}

void ParamBuilder::file(std::string_view name, std::string& value, std::string_view help,
                        std::function<void(const std::string&)> check) {
    Param& p = add(name, ParamType::Text, &value, help);
    p.defaultText = value;
    p.checkFile = std::move(check);
}

void ParamSet::add(const std::string& group, const Describe& describe) {
    ParamBuilder b(m_params, group);
    describe(b);
}

const Param* ParamSet::find(std::string_view key) const {
    for (const Param& p : m_params) {
        if (p.key == key) {
            return &p;
        }
    }
    return nullptr;
}

const Param& ParamSet::require(std::string_view key) const {
    if (const Param* p = find(key)) {
        return *p;
    }
    std::vector<std::pair<int, std::string>> near;
    for (const Param& p : m_params) {
        near.emplace_back(editDistance(key, p.key), p.key);
    }
    std::sort(near.begin(), near.end());
    std::string msg = "unknown parameter '" + std::string(key) + "'";
    if (!near.empty() && near[0].first <= 3) {
        msg += "; did you mean '" + near[0].second + "'?";
    }
    msg += " (groups:";
    for (const std::string& g : groups()) {
        msg += " " + g;
    }
    msg += "; 'parkfx list --params' lists every parameter)";
    throw UsageError(msg);
}

void ParamSet::set(std::string_view key, std::string_view value) {
    require(key).set(value);
    ++m_revision;
}

void ParamSet::assign(std::string_view keyEqualsValue) {
    const std::size_t eq = keyEqualsValue.find('=');
    if (eq == std::string_view::npos || eq == 0) {
        throw UsageError("--set expects key=value, got '" + std::string(keyEqualsValue) + "'");
    }
    set(trim(keyEqualsValue.substr(0, eq)), keyEqualsValue.substr(eq + 1));
}

void ParamSet::resetAll() {
    for (const Param& p : m_params) {
        p.reset();
    }
    ++m_revision;
}

nlohmann::json ParamSet::toJson() const {
    nlohmann::json out = nlohmann::json::object();
    for (const Param& p : m_params) {
        out[p.key] = p.toJson();
    }
    return out;
}

void ParamSet::apply(const nlohmann::json& object, std::string_view where) {
    if (!object.is_object()) {
        throw UsageError(std::string(where) + ": \"params\" must be an object of key: value");
    }
    for (const auto& [key, value] : object.items()) {
        try {
            require(key).fromJson(value);
        } catch (const UsageError& e) {
            throw UsageError(std::string(where) + ": " + e.what());
        }
    }
    ++m_revision;
}

std::vector<std::string> ParamSet::groups() const {
    std::vector<std::string> out;
    for (const Param& p : m_params) {
        if (std::find(out.begin(), out.end(), p.group) == out.end()) {
            out.push_back(p.group);
        }
    }
    return out;
}

Size2 parseSize(std::string_view text, std::string_view what, int maxSide) {
    const std::string t = trim(text);
    const std::size_t x = t.find_first_of("xX");
    const auto bad = [&](const std::string& why) {
        throw UsageError(std::string(what) + " '" + t + "' " + why +
                         "; expected WIDTHxHEIGHT with each side in [1, " +
                         std::to_string(maxSide) + "], e.g. 800x600");
    };
    if (x == std::string::npos) {
        bad("is not of the form WxH");
    }
    Size2 s;
    long long w = 0;
    long long h = 0;
    const auto rw = std::from_chars(t.data(), t.data() + x, w);
    const auto rh = std::from_chars(t.data() + x + 1, t.data() + t.size(), h);
    if (x == 0 || rw.ec != std::errc() || rw.ptr != t.data() + x || x + 1 >= t.size() ||
        rh.ec != std::errc() || rh.ptr != t.data() + t.size()) {
        bad("is not of the form WxH");
    }
    if (w < 1 || h < 1) {
        bad("has a side smaller than 1");
    }
    if (w > maxSide || h > maxSide) {
        bad("is too large");
    }
    s.width = static_cast<int>(w);
    s.height = static_cast<int>(h);
    return s;
}

} // namespace pfx
