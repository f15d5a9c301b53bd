// toml++'s implementation, compiled once for the whole program (tl_toml, common/CMakeLists.txt):
// every other file includes its headers with TOML_HEADER_ONLY=0, as declarations only.
#define TOML_IMPLEMENTATION
#include <toml++/toml.h>
