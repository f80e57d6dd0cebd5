// The implementations of the header-only libraries the desktop build links from
// Debian's shared libraries (libstb, libtinyobjloader): the browser and Windows builds
// have none to link, so they are compiled here from the same headers (cmake/SourceDeps.cmake).

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image.h>
#include <stb_image_write.h>

#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
