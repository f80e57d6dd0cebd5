// The viewer on the desktop (viewer/Platform.h): OpenGL 3.3 core, screenshots
// as files under screenshots/.

#include "viewer/Platform.h"

#include <ctime>
#include <iostream>

namespace pfx::viewer {

const char* imguiShaderVersion() { return "#version 330 core"; }

std::string saveScreenshot(const Image& image) {
    const std::time_t t = std::time(nullptr);
    char path[64];
    std::strftime(path, sizeof(path), "screenshots/parkfx-%Y%m%d-%H%M%S.png", std::localtime(&t));
    savePng(path, image);
    std::cout << "screenshot: " << path << "\n";
    return path;
}

} // namespace pfx::viewer
