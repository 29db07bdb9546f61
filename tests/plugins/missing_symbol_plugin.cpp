// Half a plugin: it says its API version but has no registration function.
#include <boost/config.hpp>

#include "lam/core/plugin.hpp"

extern "C" BOOST_SYMBOL_EXPORT int lam_plugin_api_version() { return lam::plugin_api_version; }
