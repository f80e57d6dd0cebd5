// The browser's page: its state from the URL's fragment (#preset=glass&
// glass.dispersion=0.3&camera=x,y,z,yaw,pitch), the viewer's session stepped
// once an animation frame, and what the page's script calls (embind): files
// the user opens, the canvas's size and pixel ratio, the URL of the view.

#include "common/CommandLine.h"
#include "common/FrontEnd.h"
#include "core/Camera.h"
#include "core/Error.h"
#include "core/Image.h"
#include "core/Params.h"
#include "gl/Debug.h"
#include "render/Presets.h"
#include "render/Renderer.h"
#include "render/Settings.h"
#include "viewer/Panels.h"
#include "viewer/Viewer.h"

#include <emscripten.h>
#include <emscripten/bind.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <iterator>
#include <memory>
#include <optional>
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
            const auto [end, ec] =
                std::from_chars(text.data() + i + 1, text.data() + i + 3, value, 16);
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

    /// Whether the viewer runs (it stops when a frame throws; the message says why).
    bool running() const { return m_session != nullptr && !m_stopped; }
    /// The URL's good size=WxH as "WxH" ("" for the full window) and render_scale.
    std::string fixedSize() const {
        return m_fixedSize
                   ? std::to_string(m_fixedSize->width) + "x" + std::to_string(m_fixedSize->height)
                   : "";
    }
    double renderScale() const { return m_renderScale; }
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

    /// The wheel turned by (dx, dy) notches, up and right positive.
    void scroll(double dx, double dy) {
        if (m_session) {
            m_session->scroll(dx, dy);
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
        const bool image =
            lower.ends_with(".png") || lower.ends_with(".jpg") || lower.ends_with(".jpeg");
        const bool model = lower.ends_with(".obj");
        if (!image && !model) {
            return "'" + path.substr(path.rfind('/') + 1) +
                   "' is neither an image (PNG, JPEG: the paint wall) nor an OBJ model (the glass)";
        }
        ParamSet& params = m_session->renderer().params();
        try {
            // The file first: a refused one leaves its technique as it was.
            if (image) {
                params.set("paint.image", path);
                params.set("paint.enabled", "true");
            } else {
                params.set("glass.model", path);
                params.set("glass.enabled", "true");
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
            // A file the user opened lives in this page only: a link cannot carry it.
            const bool upload = p.type == ParamType::Text && value.starts_with("/uploads/");
            if (r != nullptr && r->toString() != value && !upload) {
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

    /// What the panel notes of the browser's WebGL2 (the fallbacks in use), one a line.
    std::string notes() {
        std::string out;
        if (m_session) {
            for (const std::string& note :
                 gl::driverNotes(m_session->renderer().context().info())) {
                out += note + "\n";
            }
        }
        return out;
    }

    /// The last GL or parameter error the panel shows ("" for none).
    std::string lastError() { return m_session ? m_session->ui().lastError : ""; }

    // What the page's tests read (tests/web): frames, figures, values and where the panel's
    // widgets are, so that they click them as a user would.
    int frames() const { return m_session ? m_session->frames() : 0; }
    double stat(const std::string& name) {
        if (m_session) {
            for (const auto& [key, value] : m_session->renderer().stats()) {
                if (key == name) {
                    return value;
                }
            }
        }
        return -1.0;
    }
    /// The last frame's passes on the GPU (the sum of their timers; -1 without timers).
    double gpuFrameMs() {
        double sum = -1.0;
        if (m_session) {
            for (const PassStats& p : m_session->renderer().passStats()) {
                if (p.ranLastFrame && p.gpuMs) {
                    sum = std::max(sum, 0.0) + *p.gpuMs;
                }
            }
        }
        return sum;
    }
    /// The renderer's start: "shaders" (the wait for the compiler beyond the park) or "park".
    double startupMs(const std::string& part) {
        if (!m_session) {
            return -1.0;
        }
        const StartUpTimes& t = m_session->renderer().startUpTimes();
        return part == "park" ? t.parkMs : part == "shaders" ? t.programsMs - t.parkMs : -1.0;
    }
    std::string value(const std::string& key) {
        const Param* p = m_session ? m_session->renderer().params().find(key) : nullptr;
        return p != nullptr ? p->toString() : "";
    }
    void recordItems(bool on) {
        if (m_session) {
            m_session->ui().recordItems = on;
        }
    }
    /// "x0,y0,x1,y1" in canvas pixels of the widget `name` drew last frame, or "".
    std::string item(const std::string& name) {
        if (!m_session) {
            return "";
        }
        const auto& items = m_session->ui().items;
        const auto it = items.find(name);
        if (it == items.end()) {
            return "";
        }
        const auto& r = it->second;
        return number(r[0]) + "," + number(r[1]) + "," + number(r[2]) + "," + number(r[3]);
    }

private:
    static void frame(void* self) {
        auto* page = static_cast<Page*>(self);
        try {
            if (!page->m_session->step()) {
                page->m_stopped = true;
                emscripten_cancel_main_loop();
            }
        } catch (const std::exception& e) {
            page->m_messages.push_back(std::string("parkfx stopped: ") + e.what());
            page->m_stopped = true;
            emscripten_cancel_main_loop();
        }
    }

    /// One item of the fragment into `o` or the page's own (size, render_scale); throws
    /// UsageError naming what is allowed.
    void take(app::Options& o, const std::string& key, const std::string& value) {
        if (key == "preset") {
            findPreset(value); // a known one, or the message listing them
            o.preset = value;
        } else if (key == "camera") {
            o.camera = parseCameraPose(value);
        } else if (key == "frames") {
            int frames = 0;
            const auto [end, ec] =
                std::from_chars(value.data(), value.data() + value.size(), frames);
            if (ec != std::errc() || end != value.data() + value.size() || frames < 1 ||
                frames > 100000) {
                throw UsageError("'" + value + "' is not a whole number in [1, 100000]");
            }
            o.frames = frames;
        } else if (key == "size") {
            m_fixedSize = parseSize(value, "size", 8192);
        } else if (key == "render_scale") {
            constexpr const char* kScales[] = {"0.5", "0.75", "1"};
            if (std::find(std::begin(kScales), std::end(kScales), value) == std::end(kScales)) {
                throw UsageError("'" + value + "' is not one of 0.5, 0.75, 1");
            }
            m_renderScale = std::stod(value);
        } else {
            Settings check; // the parameter and its value as --set checks them
            check.params().set(key, value);
            o.sets.push_back(key + "=" + value);
        }
    }

    std::unique_ptr<viewer::Session> m_session;
    bool m_stopped = false;
    std::vector<std::string> m_messages;
    std::optional<Size2> m_fixedSize; ///< the URL's size=WxH: the canvas's CSS pixels
    double m_renderScale = 1.0;       ///< the URL's render_scale
};

} // namespace pfx::web

EMSCRIPTEN_BINDINGS(parkfx) {
    emscripten::class_<pfx::web::Page>("Page")
        .constructor<std::string>()
        .function("running", &pfx::web::Page::running)
        .function("fixedSize", &pfx::web::Page::fixedSize)
        .function("renderScale", &pfx::web::Page::renderScale)
        .function("takeMessages", &pfx::web::Page::takeMessages)
        .function("start", &pfx::web::Page::start)
        .function("setScale", &pfx::web::Page::setScale)
        .function("scroll", &pfx::web::Page::scroll)
        .function("openFile", &pfx::web::Page::openFile)
        .function("fragment", &pfx::web::Page::fragment)
        .function("writeOutput", &pfx::web::Page::writeOutput)
        .function("notes", &pfx::web::Page::notes)
        .function("lastError", &pfx::web::Page::lastError)
        .function("frames", &pfx::web::Page::frames)
        .function("stat", &pfx::web::Page::stat)
        .function("gpuFrameMs", &pfx::web::Page::gpuFrameMs)
        .function("startupMs", &pfx::web::Page::startupMs)
        .function("value", &pfx::web::Page::value)
        .function("recordItems", &pfx::web::Page::recordItems)
        .function("item", &pfx::web::Page::item);
}

int main() {
    return 0;
} // the page's script makes the Page once the runtime is up
