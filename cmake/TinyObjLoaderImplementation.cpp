// tinyobjloader's implementation, for the browser build, which has no library to link
// (cmake/SourceDeps.cmake); Linux and Windows link the library of its CMake package.

#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
