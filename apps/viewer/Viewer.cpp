// The viewer: a session of window, ImGui, renderer, camera and panels, and
// its frame: input -> camera, Renderer::render(), the output blitted to the
// window, ImGui on top, swap. Hot reload polls the shader directory; F12
// saves a screenshot where the platform keeps them (viewer/Platform.h).

#include "viewer/Viewer.h"

#include "common/FrontEnd.h"
#include "core/Error.h"
#include "core/Image.h"
#include "core/Paths.h"
#include "render/Presets.h"
#include "render/Renderer.h"
#include "viewer/Panels.h"
#include "viewer/Platform.h"
#include "viewer/Window.h"

#include <GLFW/glfw3.h>
#include <glm/geometric.hpp>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <vector>

namespace pfx::viewer {
namespace {

// What differs between the Dear ImGui releases the viewer builds with: Debian's 1.86 and the
// newer ones a package manager brings (1.90 to 1.92). Everything version dependent is here.
//
// Mouse and wheel: up to 1.86 the GLFW backend read the cursor position itself every frame;
// from 1.87 on it only learns it from GLFW's cursor callback, which the viewer installs for
// itself, so the viewer passes each move on. In the browser, newer backends ignore GLFW's
// wheel and wait for the browser's wheel events, which the page handles itself
// (Session::scroll): that wheel goes straight into ImGui's input queue.
//
// Fonts: up to 1.91 a font has one size, baked into a texture the OpenGL backend uploads: a new
// scale means a new font and a new texture. From 1.92 on a font is drawn sharp at any size and
// the backend keeps its textures up to date itself: the font is loaded once and drawn at the
// scaled size.

/// ImGui learns that the cursor moved to (x, y) in window coordinates.
void imguiCursorMoved([[maybe_unused]] GLFWwindow* window, [[maybe_unused]] double x,
                      [[maybe_unused]] double y) {
#if IMGUI_VERSION_NUM >= 18700
    ImGui_ImplGlfw_CursorPosCallback(window, x, y);
#endif
}

/// ImGui learns of a wheel turned by (dx, dy) notches that did not come through GLFW.
void imguiWheel([[maybe_unused]] GLFWwindow* window, double dx, double dy) {
#if IMGUI_VERSION_NUM >= 18700
    ImGui::GetIO().AddMouseWheelEvent(static_cast<float>(dx), static_cast<float>(dy));
#else
    ImGui_ImplGlfw_ScrollCallback(window, dx, dy);
#endif
}

/// ImGui's lifetime inside the window's context, and its scale: the panel's font and
/// spacing follow the screen's pixels per point (2 on a 2x screen), so it reads the same
/// everywhere.
struct ImGuiScope {
    explicit ImGuiScope(GLFWwindow* window) {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr; // no imgui.ini written next to the user's files
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init(imguiShaderVersion());
#if IMGUI_VERSION_NUM >= 19200
        m_fontPixels = addFont(1.0f); // once: setScale() only changes the size it is drawn at
#endif
        setScale(1.0f);
    }
    ~ImGuiScope() {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    ImGuiScope(const ImGuiScope&) = delete;
    ImGuiScope& operator=(const ImGuiScope&) = delete;

    /// The font at `scale` times its size (sharp, not stretched) and the style's sizes scaled
    /// with it.
    void setScale(float scale) {
        scale = std::clamp(scale, 0.5f, 4.0f);
        if (scale == m_scale) {
            return;
        }
#if IMGUI_VERSION_NUM < 19200
        ImGui::GetIO().Fonts->Clear();
        addFont(scale);
        ImGui_ImplOpenGL3_DestroyFontsTexture();
        ImGui_ImplOpenGL3_CreateFontsTexture();
#endif
        ImGuiStyle& style = ImGui::GetStyle();
        style = ImGuiStyle();
        ImGui::StyleColorsDark(&style);
        style.ScaleAllSizes(scale);
#if IMGUI_VERSION_NUM >= 19200
        // The same pixel size as a font made at this scale: its size rounded to whole pixels.
        style.FontSizeBase = m_fontPixels;
        style.FontScaleMain = std::round(m_fontPixels * scale) / m_fontPixels;
#endif
        m_scale = scale;
    }
    float scale() const {
        return m_scale;
    }

private:
    /// Adds the panel's font at `scale` times its size; returns its size in pixels.
    static float addFont(float scale) {
        constexpr float kFontPixels = 15.0f;
        ImGuiIO& io = ImGui::GetIO();
        const std::string font = uiFontPath();
        std::error_code ec;
        if (!font.empty() && std::filesystem::is_regular_file(font, ec)) {
            const float pixels = std::round(kFontPixels * scale);
            io.Fonts->AddFontFromFileTTF(font.c_str(), pixels);
            return pixels;
        }
        // ImGui's own 13-pixel font, scaled
        ImFontConfig config;
        config.SizePixels = std::round(13.0f * scale);
        io.Fonts->AddFontDefault(&config);
        return config.SizePixels;
    }

    float m_scale = 0.0f;
#if IMGUI_VERSION_NUM >= 19200
    float m_fontPixels = 13.0f; ///< the size the font was added at
#endif
};

/// Where hot reload reads shaders: --shaders DIR, else the source tree this
/// binary was built from (when it is still there), else nowhere (embedded only).
std::string reloadDirectory(const app::Options& o) {
    if (!o.shaderDir.empty()) {
        return o.shaderDir;
    }
    std::error_code ec;
    if (std::filesystem::is_directory(PARKFX_SOURCE_SHADER_DIR, ec)) {
        return PARKFX_SOURCE_SHADER_DIR;
    }
    return {};
}

struct Input {
    double lastX = 0.0;
    double lastY = 0.0;
    bool dragging = false;
    float scroll = 0.0f;
    std::vector<int> pressedKeys; ///< since the last frame: a slow frame must not miss a tap
    /// Whether the cursor is over the window, and whether it has moved there since the
    /// window opened: until it has, its position means nothing (a page's cursor reads
    /// 0, 0 before the first move) and dof's mouse focus falls back as headless, on
    /// dof.focus_px or dof.focus_distance.
    bool inside = false;
    bool seen = false;
    glm::dvec2 cursor{0.0};
};

/// The wheel turns the camera's speed or zoom unless it is over the panel.
void scrollCamera(GLFWwindow* window, double dy) {
    if (!ImGui::GetIO().WantCaptureMouse) {
        static_cast<Input*>(glfwGetWindowUserPointer(window))->scroll += static_cast<float>(dy);
    }
}

void scrollCallback(GLFWwindow* window, double dx, double dy) {
    ImGui_ImplGlfw_ScrollCallback(window, dx, dy);
    scrollCamera(window, dy);
}

void keyCallback(GLFWwindow* window, int key, int scancode, int action, int mods) {
    ImGui_ImplGlfw_KeyCallback(window, key, scancode, action, mods);
    if (action == GLFW_PRESS && !ImGui::GetIO().WantCaptureKeyboard) {
        static_cast<Input*>(glfwGetWindowUserPointer(window))->pressedKeys.push_back(key);
    }
}

void cursorEnterCallback(GLFWwindow* window, int entered) {
    ImGui_ImplGlfw_CursorEnterCallback(window, entered);
    Input& input = *static_cast<Input*>(glfwGetWindowUserPointer(window));
    input.inside = entered == GLFW_TRUE;
}

void cursorPosCallback(GLFWwindow* window, double x, double y) {
    imguiCursorMoved(window, x, y);
    Input& input = *static_cast<Input*>(glfwGetWindowUserPointer(window));
    input.inside = true; // moves are reported over the window only
    input.seen = true;
}

bool keyDown(GLFWwindow* w, int key) {
    return glfwGetKey(w, key) == GLFW_PRESS;
}

void moveCamera(GLFWwindow* w, Camera& camera, Input& input, float dt) {
    double x = 0.0;
    double y = 0.0;
    glfwGetCursorPos(w, &x, &y);
    const auto dx = static_cast<float>(x - input.lastX);
    const auto dy = static_cast<float>(y - input.lastY);
    input.lastX = x;
    input.lastY = y;
    const ImGuiIO& io = ImGui::GetIO();
    const bool left = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    const bool right = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    const bool middle = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    if (!left && !right && !middle) {
        input.dragging = false;
    } else if (!input.dragging && !io.WantCaptureMouse) {
        input.dragging = true;
    }
    if (camera.mode() == Camera::Mode::Fly) {
        if (input.dragging && (right || left)) {
            camera.look(dx, dy);
        }
        if (!io.WantCaptureKeyboard) {
            glm::vec3 move{0.0f};
            move.x =
                (keyDown(w, GLFW_KEY_D) ? 1.0f : 0.0f) - (keyDown(w, GLFW_KEY_A) ? 1.0f : 0.0f);
            move.y =
                (keyDown(w, GLFW_KEY_E) ? 1.0f : 0.0f) - (keyDown(w, GLFW_KEY_Q) ? 1.0f : 0.0f);
            move.z =
                (keyDown(w, GLFW_KEY_W) ? 1.0f : 0.0f) - (keyDown(w, GLFW_KEY_S) ? 1.0f : 0.0f);
            const bool fast = keyDown(w, GLFW_KEY_LEFT_SHIFT) || keyDown(w, GLFW_KEY_RIGHT_SHIFT);
            camera.fly(move, dt, fast);
        }
        camera.changeSpeed(input.scroll);
    } else {
        if (input.dragging && left) {
            camera.orbit(dx, dy);
        } else if (input.dragging && (right || middle)) {
            camera.pan(dx, dy);
        }
        camera.zoom(input.scroll);
    }
    input.scroll = 0.0f;
}

/// What the command line asked that can be checked before a window opens: the --set
/// values, and a --screenshot's name and folder.
void checkOptions(const Preset& first, const app::Options& o) {
    app::validateSettings(first, o.sets);
    if (!o.screenshot.empty()) {
        checkWritable(pathFromUtf8(o.screenshot), "--screenshot file");
        checkPngName(pathFromUtf8(o.screenshot), "--screenshot file");
    }
}

} // namespace

/// Everything one viewer holds, in the order it is made (and the reverse it goes).
struct Session::State {
    explicit State(const app::Options& options)
        : o(options), first(findPreset(o.preset)),
          window(
              (checkOptions(first, o), // bad options before a window opens
               WindowContext::create(windowSize(o), "parkfx", app::contextOptions(o, o.glDebug)))),
          imgui(window->window()) {}

    static glm::ivec2 windowSize(const app::Options& o) {
        const Size2 size = o.size.value_or(Size2{1280, 800});
        return {size.width, size.height};
    }

    app::Options o;
    Preset first;
    std::unique_ptr<WindowContext> window;
    ImGuiScope imgui;
    Input input;
    UiState ui;
    std::shared_ptr<const gl::ShaderFiles> reloadFiles;
    std::unique_ptr<Renderer> renderer;
    Camera camera;
    Preset preset;
    std::optional<CameraPath> tour; ///< the preset's, if it has one
    double tourStart = 0.0;         ///< ui.time when it last started
    long long shaderStamp = 0;
    std::chrono::steady_clock::time_point lastStampCheck;
    std::chrono::steady_clock::time_point last;
    int frame = 0;

    bool pressed(int key) const {
        return std::find(input.pressedKeys.begin(), input.pressedKeys.end(), key) !=
               input.pressedKeys.end();
    }
    /// The preset (with the command line's --set values after it) and its bookmark.
    void applyPreset(const Preset& p) {
        app::configure(*renderer, p, o.sets);
        const bool ownCamera = o.camera && p.name == first.name;
        camera.setPose(ownCamera ? *o.camera : presetCamera(p));
        preset = p;
        ui.presetName = p.name;
        ui.time = 0.0;
        // A preset's tour plays from the start, unless --camera put the camera elsewhere or
        // the frames are fixed steps made as `parkfx render` makes them (its still camera).
        tour.reset();
        if (!p.tour.empty()) {
            tour = CameraPath::keys(p.tour, p.source);
        }
        ui.tourAvailable = tour.has_value();
        ui.touring = tour.has_value() && !ownCamera && !o.frames;
        tourStart = 0.0;
    }
    /// On the tour: the camera where the tour is now (it loops); a camera the user moved
    /// since ends it.
    void followTour(GLFWwindow* w, float dt) {
        if (ui.requestTour && tour) {
            ui.touring = true;
            tourStart = ui.time;
        }
        ui.requestTour = false;
        if (!ui.touring || !tour) {
            moveCamera(w, camera, input, dt);
            return;
        }
        const double t = std::fmod(std::max(ui.time - tourStart, 0.0), tour->duration());
        camera.setPose(tour->at(t));
        const CameraPose onTour = camera.pose();
        moveCamera(w, camera, input, dt);
        // The user took the camera. (The orbit mode recomputes the pose from its target
        // each frame: rounding is not a move.)
        const CameraPose now = camera.pose();
        if (glm::length(now.position - onTour.position) > 1e-3f ||
            std::abs(std::remainder(now.yaw - onTour.yaw, 360.0f)) > 0.01f ||
            std::abs(now.pitch - onTour.pitch) > 0.01f) {
            ui.touring = false;
        }
    }
    void keys();
    void reloadShaders(std::chrono::steady_clock::time_point now);
    void requests();
};

Session::Session(const app::Options& o) : m(std::make_unique<State>(o)) {
    State& s = *m;
    GLFWwindow* w = s.window->window();
    glfwSetWindowUserPointer(w, &s.input);
    glfwSetScrollCallback(w, scrollCallback);
    glfwSetKeyCallback(w, keyCallback);
    glfwSetCursorEnterCallback(w, cursorEnterCallback);
    glfwSetCursorPosCallback(w, cursorPosCallback);
    // Start from the built-in shaders (or --shaders); reloads read the directory.
    const std::string reloadDir = reloadDirectory(o);
    if (!reloadDir.empty()) {
        s.reloadFiles = std::make_shared<gl::DirectoryShaderFiles>(reloadDir);
    }
    s.ui.reloadAvailable = s.reloadFiles != nullptr;
    s.ui.shaderSource =
        "running: " +
        (o.shaderDir.empty() ? std::string("the built-in shaders") : s.reloadFiles->describe()) +
        (s.reloadFiles ? "; reload reads " + s.reloadFiles->describe()
                       : "; no shader directory to reload from");
    // The first preset's park is made while the programs compile.
    s.renderer = std::make_unique<Renderer>(
        *s.window, app::shaderFiles(o.shaderDir), StartUp::ProgramsAndPark,
        [&](Settings& settings) { app::configure(settings, s.first, o.sets); });
    app::printCacheProblems(*s.window);
    s.ui.actions = s.renderer->actions();
    s.ui.recordItems = o.viewFrames > 0; // finish() reports the panel's size
    applyPreset(s.first);
    s.shaderStamp = s.reloadFiles ? s.reloadFiles->stamp() : 0;
    s.lastStampCheck = std::chrono::steady_clock::now();
    s.last = std::chrono::steady_clock::now();
}

Session::~Session() = default;

Renderer& Session::renderer() {
    return *m->renderer;
}
UiState& Session::ui() {
    return m->ui;
}
Camera& Session::camera() {
    return m->camera;
}
const Preset& Session::preset() const {
    return m->preset;
}
void Session::setUiScale(float scale) {
    m->imgui.setScale(scale);
}

void Session::scroll(double dx, double dy) {
    GLFWwindow* w = m->window->window();
    imguiWheel(w, dx, dy);
    scrollCamera(w, dy);
}
glm::ivec2 Session::framebufferSize() const {
    return m->window->framebufferSize();
}

void Session::applyPreset(const Preset& p) {
    m->applyPreset(p);
}

void Session::State::keys() {
    if (escapeQuits() && pressed(GLFW_KEY_ESCAPE)) {
        glfwSetWindowShouldClose(window->window(), GLFW_TRUE);
    }
    if (pressed(GLFW_KEY_TAB)) {
        ui.visible = !ui.visible;
    }
    if (pressed(GLFW_KEY_C)) {
        camera.setMode(camera.mode() == Camera::Mode::Fly ? Camera::Mode::Orbit
                                                          : Camera::Mode::Fly);
    }
    if (pressed(GLFW_KEY_B)) {
        ui.requestBookmark = true;
    }
    if (pressed(GLFW_KEY_T)) {
        if (ui.touring) {
            ui.touring = false;
        } else {
            ui.requestTour = true;
        }
    }
    if (pressed(GLFW_KEY_F5)) {
        ui.requestReload = true;
    }
    if (pressed(GLFW_KEY_F12)) {
        ui.requestScreenshot = true;
    }
    for (const EffectAction& a : ui.actions) {
        if (a.key != 0 && pressed(a.key)) {
            a.run();
        }
    }
    input.pressedKeys.clear();
}

void Session::State::reloadShaders(std::chrono::steady_clock::time_point now) {
    // Auto reload: poll the directory twice a second.
    if (ui.autoReload && reloadFiles && now - lastStampCheck > std::chrono::milliseconds(500)) {
        lastStampCheck = now;
        const long long stamp = reloadFiles->stamp();
        if (stamp != shaderStamp) {
            shaderStamp = stamp;
            ui.requestReload = true;
        }
    }
    if (ui.requestReload && ui.reloadAvailable) {
        const auto result = renderer->shaders().reload(reloadFiles);
        ui.reloadErrors = result.errors;
        ui.reloadStatus = std::to_string(result.rebuilt) + " programs rebuilt, " +
                          std::to_string(result.errors.size()) +
                          " failed (those keep their last good version)";
    }
    ui.requestReload = false;
}

int Session::frames() const {
    return m->frame;
}

bool Session::step() {
    State& s = *m;
    GLFWwindow* w = s.window->window();
    if (glfwWindowShouldClose(w)) {
        return false;
    }
    glfwPollEvents();
    if (s.window->minimised()) {
        glfwWaitEventsTimeout(0.1); // nothing to draw while minimised
        s.last = std::chrono::steady_clock::now();
        return true;
    }
    // --ui-scale, else the monitor's content scale (followed when the window moves).
    if (const float scale = s.o.uiScale > 0.0f ? s.o.uiScale : windowContentScale(w);
        scale > 0.0f) {
        s.imgui.setScale(scale);
    }
    const auto now = std::chrono::steady_clock::now();
    // With --frames N: N frames at the fixed time step from 0 (as `parkfx render` makes
    // them), then the last one held.
    const bool fixedStep = s.o.frames.has_value();
    const bool held = fixedStep && s.frame >= *s.o.frames;
    const float dt = fixedStep ? s.o.timeStep
                               : std::min(std::chrono::duration<float>(now - s.last).count(), 0.1f);
    s.last = now;
    if (fixedStep) {
        s.ui.time = static_cast<double>(std::min(s.frame, *s.o.frames - 1)) * s.o.timeStep;
    } else if (!s.ui.paused) {
        s.ui.time += static_cast<double>(dt * s.ui.timeScale);
    }
    s.keys();
    s.followTour(w, dt);
    s.reloadShaders(now);

    FrameInput in;
    in.size = s.window->framebufferSize();
    in.camera = s.camera.pose();
    in.time = s.ui.time;
    in.dt = s.ui.paused ? 0.0f : dt * s.ui.timeScale;
    if (s.input.inside) { // outside, the last position inside holds
        glfwGetCursorPos(w, &s.input.cursor.x, &s.input.cursor.y);
    }
    if (s.input.seen) {
        glm::ivec2 winSize{1};
        glfwGetWindowSize(w, &winSize.x, &winSize.y);
        const glm::dvec2 c =
            s.input.cursor * glm::dvec2(in.size) / glm::dvec2(glm::max(winSize, glm::ivec2(1)));
        in.cursor = glm::ivec2(static_cast<int>(c.x), in.size.y - 1 - static_cast<int>(c.y));
    }
    if (!held || in.size != s.renderer->size()) {
        try {
            s.renderer->render(in);
        } catch (const UsageError& e) {
            s.ui.lastError = e.what();
        }
    }
    s.renderer->blitOutputToDefault(in.size);

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    s.ui.scale = s.imgui.scale();
    s.ui.items.clear();
    drawPanels(*s.renderer, s.camera, s.ui);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glfwSwapBuffers(w);
    s.requests();

    ++s.frame;
    return s.o.viewFrames <= 0 || s.frame < s.o.viewFrames;
}

void Session::State::requests() {
    if (ui.requestPreset >= 0) {
        try {
            applyPreset(builtinPresets()[static_cast<std::size_t>(ui.requestPreset)]);
        } catch (const UsageError& e) {
            ui.lastError = e.what();
        }
        ui.requestPreset = -1;
    }
    if (ui.requestBookmark) {
        camera.setPose(presetCamera(preset));
        ui.touring = false;
    }
    ui.requestBookmark = false;
    if (ui.requestScreenshot) {
        try {
            ui.lastScreenshot = saveScreenshot(renderer->readOutput());
        } catch (const std::runtime_error& e) { // a bad folder, or a full disk

            ui.lastError = std::string("screenshot failed: ") + e.what();
        }
    }
    ui.requestScreenshot = false;
}

int Session::finish() {
    State& s = *m;
    if (!s.o.screenshot.empty() && s.frame > 0) {
        savePng(pathFromUtf8(s.o.screenshot), s.renderer->readOutput());
        std::cout << s.o.screenshot << "\n";
    }
    // With --frames (a test's run): how large the panel came out.
    if (s.o.viewFrames > 0) {
        const auto it = s.ui.items.find("screenshot");
        if (it != s.ui.items.end()) {
            const auto& [x0, y0, x1, y1] = it->second;
            std::cout << "panel: scale " << s.imgui.scale() << ", the screenshot button "
                      << std::lround(x1 - x0) << "x" << std::lround(y1 - y0) << " px\n";
        }
    }
    s.window->debug().checkErrors();
    if (s.window->debug().errorCount() > 0) {
        for (const std::string& message : s.window->debug().messages()) {
            std::cerr << message << "\n";
        }
        throw RuntimeError("GL errors in the viewer (see above)");
    }
    return kExitOk;
}

int run(const app::Options& o) {
    Session session(o);
    while (session.step()) {
    }
    return session.finish();
}

} // namespace pfx::viewer
