// The viewer's panels: presets and camera, parameters generated from the
// declared parameter list (one widget per type), per-pass GPU timings, the
// buffers panel (any named target), shader reload status.

#include "viewer/Panels.h"

#include "core/Error.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <type_traits>

namespace pfx::viewer {

void UiState::recordItem(const std::string& name) {
    if (recordItems) {
        const ImVec2 lo = ImGui::GetItemRectMin();
        const ImVec2 hi = ImGui::GetItemRectMax();
        items[name] = {lo.x, lo.y, hi.x, hi.y};
    }
}

namespace {

/// An OpenGL texture name as ImGui's texture id: a pointer up to ImGui 1.91.3 (void*), a
/// 64-bit integer from 1.91.4 on (ImU64), whatever an imconfig.h makes it.
template <typename Id = ImTextureID> Id textureId(GLuint name) {
    if constexpr (std::is_pointer_v<Id>) {
        return reinterpret_cast<Id>(static_cast<std::uintptr_t>(name));
    } else {
        return static_cast<Id>(name);
    }
}

/// One widget for one declared parameter; true when the value changed.
bool paramWidget(const Param& p, UiState& ui) {
    ImGui::PushID(p.key.c_str());
    bool changed = false;
    const char* label = p.name.c_str();
    switch (p.type) {
    case ParamType::Bool:
        changed = ImGui::Checkbox(label, &p.as<bool>());
        break;
    case ParamType::Int: {
        int& v = p.as<int>();
        if (p.max - p.min <= 4096) {
            changed = ImGui::SliderInt(label, &v, static_cast<int>(p.min), static_cast<int>(p.max));
        } else {
            changed = ImGui::InputInt(label, &v);
        }
        v = std::clamp(v, static_cast<int>(p.min), static_cast<int>(p.max));
        break;
    }
    case ParamType::Float: {
        float& v = p.as<float>();
        const bool wide = p.max / std::max(p.min, 1e-6) > 1000.0 && p.min > 0.0;
        changed =
            ImGui::SliderFloat(label, &v, static_cast<float>(p.min), static_cast<float>(p.max),
                               "%.4g", wide ? ImGuiSliderFlags_Logarithmic : 0);
        v = std::clamp(v, static_cast<float>(p.min), static_cast<float>(p.max));
        break;
    }
    case ParamType::Choice: {
        int& v = p.as<int>();
        if (ImGui::BeginCombo(label, p.toString().c_str())) {
            for (int i = 0; i < static_cast<int>(p.choices.size()); ++i) {
                if (ImGui::Selectable(p.choices[static_cast<std::size_t>(i)].c_str(), v == i)) {
                    v = i;
                    changed = true;
                }
            }
            ImGui::EndCombo();
        }
        break;
    }
    case ParamType::Vec2: {
        glm::vec2& v = p.as<glm::vec2>();
        const float speed = static_cast<float>(p.max - p.min) * 0.002f;
        changed = ImGui::DragFloat2(label, &v.x, speed, static_cast<float>(p.min),
                                    static_cast<float>(p.max), "%.4g");
        v = glm::clamp(v, glm::vec2(static_cast<float>(p.min)),
                       glm::vec2(static_cast<float>(p.max)));
        break;
    }
    case ParamType::Vec3: {
        glm::vec3& v = p.as<glm::vec3>();
        const float speed = static_cast<float>(p.max - p.min) * 0.002f;
        changed = ImGui::DragFloat3(label, &v.x, speed, static_cast<float>(p.min),
                                    static_cast<float>(p.max), "%.3g");
        v = glm::clamp(v, glm::vec3(static_cast<float>(p.min)),
                       glm::vec3(static_cast<float>(p.max)));
        break;
    }
    case ParamType::Color:
        changed = ImGui::ColorEdit3(label, &p.as<glm::vec3>().x, ImGuiColorEditFlags_Float);
        break;
    case ParamType::Text:
        changed =
            ImGui::InputText(label, &p.as<std::string>(), ImGuiInputTextFlags_EnterReturnsTrue);
        break;
    }
    ui.recordItem(p.key);
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("%s\n%s\nallowed: %s\ndefault: %s", p.key.c_str(), p.help.c_str(),
                          p.allowed().c_str(), p.defaultText.c_str());
    }
    ImGui::PopID();
    return changed;
}

void presetPanel(Camera& camera, UiState& ui) {
    const auto& presets = builtinPresets();
    const char* current = ui.presetName.c_str();
    if (ImGui::BeginCombo("preset", current)) {
        for (int i = 0; i < static_cast<int>(presets.size()); ++i) {
            const Preset& p = presets[static_cast<std::size_t>(i)];
            if (ImGui::Selectable(p.name.c_str(), p.name == ui.presetName)) {
                ui.requestPreset = i;
            }
            if (ImGui::IsItemHovered() && !p.description.empty()) {
                ImGui::SetTooltip("%s", p.description.c_str());
            }
        }
        ImGui::EndCombo();
    }
    int mode = camera.mode() == Camera::Mode::Fly ? 0 : 1;
    ImGui::TextUnformatted("camera");
    ImGui::SameLine();
    if (ImGui::RadioButton("fly", &mode, 0)) {
        camera.setMode(Camera::Mode::Fly);
    }
    ImGui::SameLine();
    if (ImGui::RadioButton("orbit (C)", &mode, 1)) {
        camera.setMode(Camera::Mode::Orbit);
    }
    if (ImGui::Button("bookmark (B)")) {
        ui.requestBookmark = true;
    }
    if (ui.tourAvailable) {
        ImGui::SameLine();
        bool touring = ui.touring;
        if (ImGui::Checkbox("tour (T)", &touring)) {
            ui.touring = false;
            ui.requestTour = touring;
        }
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("the camera flies the preset's tour; moving it takes over");
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("screenshot (F12)")) {
        ui.requestScreenshot = true;
    }
    ui.recordItem("screenshot");
    const CameraPose& pose = camera.pose();
    ImGui::Text("--camera %.2f,%.2f,%.2f,%.1f,%.1f", pose.position.x, pose.position.y,
                pose.position.z, pose.yaw, pose.pitch);
    ImGui::Text("speed %.1f m/s (scroll)", camera.speed());
    ImGui::Checkbox("pause time", &ui.paused);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120 * ui.scale);
    ImGui::SliderFloat("time scale", &ui.timeScale, 0.0f, 4.0f, "%.2f");
    for (const EffectAction& a : ui.actions) {
        const std::string label =
            a.label + (a.key != 0 ? std::string(" (") + a.key + ")" : std::string());
        if (ImGui::Button(label.c_str())) {
            a.run();
        }
    }
}

void parameterPanel(Renderer& renderer, UiState& ui) {
    ParamSet& params = renderer.params();
    for (const std::string& group : params.groups()) {
        const bool open = ImGui::CollapsingHeader(group.c_str());
        ui.recordItem("group:" + group);
        if (!open) {
            continue;
        }
        for (const Param& p : params.all()) {
            if (p.group != group) {
                continue;
            }
            const std::string before = p.toString();
            if (paramWidget(p, ui)) {
                // Every value goes through the same checks as --set.
                const std::string after = p.toString();
                try {
                    p.set(after);
                    params.touch();
                } catch (const UsageError& e) {
                    // Back to the value before the edit: a text as it was (its file is not
                    // read again: it may have gone since), others through set().
                    if (p.type == ParamType::Text) {
                        p.as<std::string>() = before;
                    } else {
                        p.set(before);
                    }
                    ui.lastError = e.what();
                }
            }
        }
        if (ImGui::SmallButton(("reset " + group).c_str())) {
            for (const Param& p : params.all()) {
                if (p.group == group) {
                    p.reset();
                }
            }
            params.touch();
        }
    }
}

void timingPanel(const Renderer& renderer) {
    const FrameStats& f = renderer.frameStats();
    ImGui::Text("%.1f fps, CPU %.2f ms/frame, %d draw calls", ImGui::GetIO().Framerate, f.cpuMs,
                f.drawCalls);
    if (ImGui::BeginTable("passes", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
        ImGui::TableSetupColumn("pass");
        ImGui::TableSetupColumn("GPU ms");
        ImGui::TableHeadersRow();
        double total = 0.0;
        for (const PassStats& p : renderer.passStats()) {
            if (!p.ranLastFrame) {
                continue;
            }
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(p.name.c_str());
            ImGui::TableNextColumn();
            if (p.gpuMs) {
                ImGui::Text("%.3f", *p.gpuMs);
                total += *p.gpuMs;
            } else {
                ImGui::TextUnformatted("-");
            }
        }
        for (const PassStats& p : renderer.partStats()) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextDisabled("  part: %s", p.name.c_str());
            ImGui::TableNextColumn();
            if (p.gpuMs) {
                ImGui::TextDisabled("%.3f", *p.gpuMs);
            } else {
                ImGui::TextDisabled("-");
            }
        }
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted("total");
        ImGui::TableNextColumn();
        ImGui::Text("%.3f", total);
        ImGui::EndTable();
    }
    // The renderer, and what this driver lacks (no timer queries: the table above stays
    // "-"), wrapped to the panel's width.
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s", renderer.context().info().summary().c_str());
    ImGui::PopStyleColor();
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.3f, 1.0f));
    for (const std::string& note : gl::driverNotes(renderer.context().info())) {
        ImGui::TextWrapped("note: %s", note.c_str());
    }
    ImGui::PopStyleColor();
}

void buffersPanel(Renderer& renderer, UiState& ui) {
    const auto& targets = renderer.targets();
    if (targets.empty()) {
        return;
    }
    ui.targetIndex = std::clamp(ui.targetIndex, 0, static_cast<int>(targets.size()) - 1);
    const TargetDesc& desc = targets[static_cast<std::size_t>(ui.targetIndex)];
    if (ImGui::BeginCombo("target", desc.name.c_str())) {
        for (int i = 0; i < static_cast<int>(targets.size()); ++i) {
            if (ImGui::Selectable(targets[static_cast<std::size_t>(i)].name.c_str(),
                                  i == ui.targetIndex)) {
                ui.targetIndex = i;
                ui.targetLayer = 0;
            }
        }
        ImGui::EndCombo();
    }
    const gl::Texture* tex = desc.texture();
    if (tex == nullptr || tex->id() == 0) {
        ImGui::TextDisabled("(not rendered yet)");
        return;
    }
    const int layers = tex->target() == GL_TEXTURE_CUBE_MAP   ? 6
                       : tex->target() == GL_TEXTURE_2D_ARRAY ? tex->layers()
                                                              : 1;
    if (layers > 1) {
        ImGui::SliderInt(tex->target() == GL_TEXTURE_CUBE_MAP ? "face" : "layer", &ui.targetLayer,
                         0, layers - 1);
    }
    ImGui::TextDisabled("%s, %dx%d, %s; shown %g..%g", tex->info().name.data(), tex->size().x,
                        tex->size().y, desc.note.c_str(), desc.range.x, desc.range.y);
    const float width = ImGui::GetContentRegionAvail().x;
    const glm::ivec2 viewSize{static_cast<int>(width),
                              static_cast<int>(width * static_cast<float>(tex->size().y) /
                                               static_cast<float>(std::max(tex->size().x, 1)))};
    if (viewSize.x < 1 || viewSize.y < 1) {
        return;
    }
    if (ui.targetView.size() != viewSize) {
        ui.targetView = gl::Texture2D(viewSize, GL_RGBA8);
    }
    renderer.viewTargetInto(desc, ui.targetLayer, ui.targetView);
    // GL textures start at the bottom row: flip v for ImGui.
    ImGui::Image(textureId(ui.targetView.id()),
                 ImVec2(static_cast<float>(viewSize.x), static_cast<float>(viewSize.y)),
                 ImVec2(0, 1), ImVec2(1, 0));
}

void shaderPanel(UiState& ui) {
    ImGui::TextWrapped("source: %s", ui.shaderSource.c_str());
    ImGui::BeginDisabled(!ui.reloadAvailable);
    if (ImGui::Button("reload (F5)")) {
        ui.requestReload = true;
    }
    ImGui::SameLine();
    ImGui::Checkbox("reload on change", &ui.autoReload);
    ImGui::EndDisabled();
    if (!ui.reloadStatus.empty()) {
        ImGui::TextWrapped("%s", ui.reloadStatus.c_str());
    }
    for (const std::string& e : ui.reloadErrors) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
        ImGui::TextWrapped("%s", e.c_str());
        ImGui::PopStyleColor();
    }
}

} // namespace

void drawPanels(Renderer& renderer, Camera& camera, UiState& ui) {
    if (!ui.visible) {
        return;
    }
    ImGui::SetNextWindowPos(ImVec2(10 * ui.scale, 10 * ui.scale), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(380 * ui.scale, 640 * ui.scale), ImGuiCond_FirstUseEver);
    // Never taller or wider than the window, so that the panel scrolls on a small screen
    // (a laptop's browser) instead of hiding its lower part below the edge.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float margin = 20 * ui.scale;
    ImGui::SetNextWindowSizeConstraints(
        ImVec2(std::min(200 * ui.scale, display.x), std::min(100 * ui.scale, display.y)),
        ImVec2(std::max(display.x - margin, 1.0f), std::max(display.y - margin, 1.0f)));
    ImGui::Begin("parkfx (Tab hides)");
    presetPanel(camera, ui);
    if (!ui.lastError.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
        ImGui::TextWrapped("%s", ui.lastError.c_str());
        ImGui::PopStyleColor();
        if (ImGui::SmallButton("dismiss")) {
            ui.lastError.clear();
        }
    }
    if (!ui.lastScreenshot.empty()) {
        ImGui::TextDisabled("saved %s", ui.lastScreenshot.c_str());
    }
    if (ImGui::CollapsingHeader("timings", ImGuiTreeNodeFlags_DefaultOpen)) {
        timingPanel(renderer);
    }
    const bool parameters = ImGui::CollapsingHeader("parameters", ImGuiTreeNodeFlags_DefaultOpen);
    ui.recordItem("parameters");
    if (parameters) {
        ImGui::Indent(6.0f);
        parameterPanel(renderer, ui);
        ImGui::Unindent(6.0f);
    }
    if (ImGui::CollapsingHeader("buffers")) {
        buffersPanel(renderer, ui);
    }
    if (ImGui::CollapsingHeader("shaders")) {
        shaderPanel(ui);
    }
    ImGui::End();
}

} // namespace pfx::viewer
