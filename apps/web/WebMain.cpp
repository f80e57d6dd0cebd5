// The browser's page: its state from the URL's fragment (#preset=glass&
// glass.dispersion=0.3&camera=x,y,z,yaw,pitch), the viewer's session stepped
// once an animation frame, and what the page's script calls (embind): files
// the user opens, the canvas's size and pixel ratio, the URL of the view.

#include "common/CommandLine.h"
#include "common/FrontEnd.h"
#include "core/Camera.h"
#include "core/Error.h"
#include "core/Image.h"
#include "render/Presets.h"
#include "render/Renderer.h"
#include "render/Settings.h"
#include "viewer/Panels.h"
#include "viewer/Viewer.h"

#include <emscripten.h>
#include <emscripten/bind.h>

#include <charconv>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace pfx::web {
namespace {

/// `text` with its %XX escapes and '+' decoded.
std::string percentDecoded(std::string_view text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '+') {
            out += ' ';
        } else if (text[i] == '%' && i + 2 < text.size()) {
            int value = 0;
            const auto [end, ec] = std::from_chars(text.data() + i + 1, text.data() + i + 3, value, 16);
            if (ec == std::errc() && end == text.data() + i + 3) {
                out += static_cast<char>(value);
                i += 2;
            } else {
                out += text[i];
            }
        } else {
            out += text[i];
        }
    }
    return out;
}

/// `text` as a fragment's value: what is not a letter, digit or one of -_.,~ escaped.
std::string percentEncoded(std::string_view text) {
    std::string out;
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (std::isalnum(u) != 0 || c == '-' || c == '_' || c == '.' || c == ',' || c == '~') {
            out += c;
        } else {
            char hex[4];
            std::snprintf(hex, sizeof(hex), "%%%02X", u);
            out += hex;
        }
    }
    return out;
}

std::string number(float v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.2f", static_cast<double>(v));
    return buf;
}

} // namespace

/// The page: the session and the messages of what the URL asked for that could not be.
class Page {
public:
    /// Reads the fragment (without '#'), keeps every item that is good and a message
    /// for each that is not, and opens the viewer on the canvas.
    explicit Page(const std::string& fragment) {
        app::Options o;
        o.command = app::Command::View;
        o.glDebug = false;
        for (const std::string& item : app::splitOn(fragment, '&')) {
            if (item.empty()) {
                continue;
            }
            const std::size_t eq = item.find('=');
            const std::string key = percentDecoded(item.substr(0, eq));
            const std::string value =
                eq == std::string::npos ? std::string() : percentDecoded(item.substr(eq + 1));
            try {
                take(o, key, value);
            } catch (const UsageError& e) {
                m_messages.push_back("in the URL, " + key + ": " + e.what() +
                                     " (left out; the rest is loaded)");
            }
        }
        try {
            m_session = std::make_unique<viewer::Session>(o);
        } catch (const std::exception& e) {
            m_messages.push_back(std::string("parkfx cannot start: ") + e.what());
        }
    }

    bool running() const { return m_session != nullptr; }
    /// Every message so far, one a line, and forgets them.
    std::string takeMessages() {
        std::string out;
        for (const std::string& m : m_messages) {
            out += m + "\n";
        }
        m_messages.clear();
        return out;
    }

    /// Steps the viewer once an animation frame from now on.
    void start() {
        if (m_session) {
            emscripten_set_main_loop_arg(&Page::frame, this, 0, false);
        }
    }

    /// The panel scaled by `ratio`: the canvas's pixels per CSS pixel (the device's pixel
    /// ratio times the render scale), so it reads the same at every ratio.
    void setScale(double ratio) {
        if (m_session) {
            m_session->setUiScale(static_cast<float>(ratio));
        }
    }

    /// A file the user opened (written to the page's file system at `path`): a PNG or JPEG
    /// goes on the paint wall, an OBJ into the glass, through the parameters the command
    /// line sets. Returns what went wrong, or "".
    std::string openFile(const std::string& path) {
        if (!m_session) {
            return "parkfx is not running";
        }
        std::string lower = path;
        for (char& c : lower) {
            c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        }
        const bool image = lower.ends_with(".png") || lower.ends_with(".jpg") ||
                           lower.ends_with(".jpeg");
        const bool model = lower.ends_with(".obj");
        if (!image && !model) {
            return "'" + path.substr(path.rfind('/') + 1) +
                   "' is neither an image (PNG, JPEG: the paint wall) nor an OBJ model (the glass)";
        }
        ParamSet& params = m_session->renderer().params();
        try {
            if (image) {
                params.set("paint.enabled", "true");
                params.set("paint.image", path);
            } else {
                params.set("glass.enabled", "true");
                params.set("glass.model", path);
            }
        } catch (const UsageError& e) {
            return e.what();
        }
        return "";
    }

    /// The fragment of the current view: the preset, the camera and every parameter that
    /// differs from the preset's value.
    std::string fragment() {
        if (!m_session) {
            return "";
        }
        const Preset& preset = m_session->preset();
        std::string out = "preset=" + percentEncoded(preset.name);
        const CameraPose c = m_session->camera().pose();
        out += "&camera=" + number(c.position.x) + "," + number(c.position.y) + "," +
               number(c.position.z) + "," + number(c.yaw) + "," + number(c.pitch);
        Settings reference;
        app::configure(reference, preset, {});
        for (const Param& p : m_session->renderer().params().all()) {
            const Param* r = reference.params().find(p.key);
            const std::string value = p.toString();
            if (r != nullptr && r->toString() != value) {
                out += "&" + percentEncoded(p.key) + "=" + percentEncoded(value);
            }
        }
        return out;
    }

    /// The last frame's image as a PNG in the page's file system (the tests read it).
    std::string writeOutput(const std::string& path) {
        if (!m_session) {
            return "";
        }
        try {
            savePng(path, m_session->renderer().readOutput());
        } catch (const std::exception& e) {
            m_messages.push_back(std::string("cannot read the image back: ") + e.what());
            return "";
        }
        return path;
    }

    /// The last GL or parameter error the panel shows ("" for none).
    std::string lastError() { return m_session ? m_session->ui().lastError : ""; }

private:
    static void frame(void* self) {
        auto* page = static_cast<Page*>(self);
        try {
            if (!page->m_session->step()) {
                emscripten_cancel_main_loop();
            }
        } catch (const std::exception& e) {
            page->m_messages.push_back(std::string("parkfx stopped: ") + e.what());
            emscripten_cancel_main_loop();
        }
    }

    /// One item of the fragment into `o`; throws UsageError naming what is allowed.
    static void take(app::Options& o, const std::string& key, const std::string& value) {
        if (key == "preset") {
            findPreset(value); // a known one, or the message listing them
            o.preset = value;
        } else if (key == "camera") {
            o.camera = parseCameraPose(value);
        } else if (key == "frames") {
            int frames = 0;
            const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), frames);
            if (ec != std::errc() || end != value.data() + value.size() || frames < 1 ||
                frames > 100000) {
                throw UsageError("'" + value + "' is not a whole number in [1, 100000]");
            }
            o.frames = frames;
        } else if (key == "size" || key == "render_scale") {
            // The page's own (the canvas's size, the render scale).
        } else {
            Settings check; // the parameter and its value as --set checks them
            check.params().set(key, value);
            o.sets.push_back(key + "=" + value);
        }
    }

    std::unique_ptr<viewer::Session> m_session;
    std::vector<std::string> m_messages;
};

} // namespace pfx::web

EMSCRIPTEN_BINDINGS(parkfx) {
    emscripten::class_<pfx::web::Page>("Page")
        .constructor<std::string>()
        .function("running", &pfx::web::Page::running)
        .function("takeMessages", &pfx::web::Page::takeMessages)
        .function("start", &pfx::web::Page::start)
        .function("setScale", &pfx::web::Page::setScale)
        .function("openFile", &pfx::web::Page::openFile)
        .function("fragment", &pfx::web::Page::fragment)
        .function("writeOutput", &pfx::web::Page::writeOutput)
        .function("lastError", &pfx::web::Page::lastError);
}

int main() { return 0; } // the page's script makes the Page once the runtime is up
