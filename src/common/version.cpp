// The library's version, as set by `project(hatp VERSION …)` in the top-level CMakeLists.txt.
#include <hatp/hatp.hpp>

namespace hatp {

const char* version() { return HATP_VERSION; }

} // namespace hatp
