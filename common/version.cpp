#include "common/version.hpp"

namespace wetgran {

std::string versionString() { return WETGRAN_VERSION_STRING; }

}  // namespace wetgran
