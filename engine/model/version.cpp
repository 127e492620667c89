#include "dualeye/version.hpp"

namespace dualeye {

const char* version() { return DUALEYE_VERSION_STRING; }

}  // namespace dualeye
