// A plugin built for another API version: it must be refused before anything of it runs.
#include <cstdlib>

#include <boost/config.hpp>

#include "lam/core/plugin.hpp"

extern "C" BOOST_SYMBOL_EXPORT int lam_plugin_api_version() { return 999; }
extern "C" BOOST_SYMBOL_EXPORT void lam_register_plugin(lam::PluginRegistrar&) { std::abort(); }
