// stb_image's and stb_image_write's implementations, for builds whose stb is the headers
// alone (a package manager's on Windows, the browser's copies); Debian's libstb has them
// compiled in (cmake/Dependencies.cmake).

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image.h>
#include <stb_image_write.h>
