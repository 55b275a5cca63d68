#pragma once
#include <string>

namespace wetgran {

// "MAJOR.MINOR.PATCH+git-describe", written into every output file's metadata (by
// dem/ and rheology/ alike) so a result can always be traced to the code that made it.
std::string versionString();

}  // namespace wetgran
